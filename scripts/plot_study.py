#!/usr/bin/env python3
"""Plots of a speed-against-error study from `bvhsim sweep` tables (table.json) only.

  angle.png        relative fetches, modeled cycles and traversal time against the spread angle
                   (paper Fig. 6)
  ao_length.png    the same against the AO ray length, one line per angle (paper Fig. 7)
  speed_error.png  error (mean FLIP, relMSE) against relative fetches, noise floor dashed
  convergence.png  relMSE against the converged reference over modeled cycles (log-log), exact
                   dashed and LOD solid, one curve each per angle, break-even marked: the
                   equal-cost plot of rendering papers
  sheet_<mode>.png images per angle: LOD render, difference, box-fetch heatmap, FLIP map
Rows with several spps are read at their headline spp (study_tables.headline_spp) except in
the convergence plot.

Usage: plot_study.py TABLE.json [TABLE.json ...] --out DIR
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from study_tables import (at_headline_spp, break_even, curves, default_length_rows, group,  # noqa: E402
                          load_rows, run_path)


def label(scene, mode, view="", shadow=""):
    text = f"{scene}{' ' + view if view else ''} {mode.upper()}"
    return text + (f" shadow {shadow}" if shadow and shadow != "exact" else "")


def plot_angle(rows, out):
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8))
    for (scene, mode), items in group(default_length_rows(rows), "scene", "mode").items():
        angles = [r["angle"] for r in items]
        axes[0].plot(angles, [r["relative_fetches"] for r in items], "o-", label=label(scene, mode))
        cycles = [r.get("relative_cycles") for r in items]
        if all(c is not None for c in cycles):
            axes[1].plot(angles, cycles, "o-", label=label(scene, mode))
        axes[2].plot(angles, [r["relative_time"] for r in items], "o-", label=label(scene, mode))
    for ax, title in zip(axes, ["node fetches, LOD / exact", "modeled cycles, LOD / exact",
                                "traversal wall time, LOD / exact"]):
        ax.set_xlabel("spread angle T (degrees)")
        ax.set_title(title)
        ax.axhline(1.0, color="grey", lw=0.8)
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "angle.png"), dpi=110)
    plt.close(fig)


def plot_ao_length(rows, out):
    ao = [r for r in rows if r["mode"] == "ao"]
    if len({r["ao_length"] for r in ao}) < 2:
        return False
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for (scene, angle), items in group(ao, "scene", "angle").items():
        if angle == 0:
            continue
        items.sort(key=lambda r: r["ao_length"])
        lengths = [r["ao_length"] for r in items]
        axes[0].plot(lengths, [r["relative_fetches"] for r in items], "o-", label=f"{scene} T={angle:g}")
        axes[1].plot(lengths, [r["relative_time"] for r in items], "o-", label=f"{scene} T={angle:g}")
    for ax, title in zip(axes, ["AO node fetches, LOD / exact", "AO traversal time, LOD / exact"]):
        ax.set_xlabel("AO ray length (scene units)")
        ax.set_xscale("log")
        ax.set_title(title)
        ax.axhline(1.0, color="grey", lw=0.8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "ao_length.png"), dpi=110)
    plt.close(fig)
    return True


def plot_speed_error(rows, out):
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for (scene, mode), items in group(default_length_rows(rows), "scene", "mode").items():
        items = [r for r in items if r["angle"] > 0]
        cost = [r["relative_fetches"] for r in items]
        for ax, key, noise in ((axes[0], "flip_mean", "noise_flip_mean"), (axes[1], "relmse", "noise_relmse")):
            values = [r[key] for r in items]
            if any(v is None for v in values):
                continue
            line, = ax.plot(cost, values, "o-", label=label(scene, mode))
            for r, x, y in zip(items, cost, values):
                ax.annotate(f"{r['angle']:g}°", (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
            if items[0][noise] is not None:
                ax.axhline(items[0][noise], color=line.get_color(), ls="--", lw=1,
                           label=f"{label(scene, mode)} noise floor")
    axes[0].set_ylabel("mean FLIP vs exact (same random numbers)")
    axes[1].set_ylabel("relMSE vs exact (eps 0.01)")
    axes[1].set_yscale("log")
    for ax in axes:
        ax.set_xlabel("node fetches, LOD / exact (lower = faster)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("LOD against exact under the same random numbers (labels: spread angle T)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "speed_error.png"), dpi=110)
    plt.close(fig)


def plot_convergence(rows, out):
    all_curves = curves(rows)
    panels = {}
    for (series, angle), curve in sorted(all_curves.items(), key=lambda kv: (kv[0][0], kv[0][1])):
        panels.setdefault(series, []).append((angle, curve))
    panels = {k: v for k, v in panels.items() if len(v[0][1]["spp"]) >= 2}
    if not panels:
        return False
    columns = min(3, len(panels))
    lines = (len(panels) + columns - 1) // columns
    fig, axes = plt.subplots(lines, columns, figsize=(5.2 * columns, 4.0 * lines), squeeze=False)
    for ax, (series, items) in zip(axes.flat, panels.items()):
        scene, view, mode, length, shadow = series
        exact_drawn = False
        for angle, curve in items:
            if not exact_drawn:
                cost, err, ci = zip(*curve["exact"])
                ax.errorbar(cost, err, yerr=[c or 0 for c in ci], fmt="k--o", ms=3, capsize=2, label="exact")
                for x, y, spp in zip(cost, err, curve["spp"]):
                    ax.annotate(f"{spp}", (x, y), fontsize=6, xytext=(2, -8), textcoords="offset points")
                exact_drawn = True
            if angle == 0:
                continue
            cost, err, ci = zip(*curve["lod"])
            line = ax.errorbar(cost, err, yerr=[c or 0 for c in ci], fmt="-o", ms=3, capsize=2,
                               label=f"LOD T={angle:g}°")
            even = break_even(curve)
            if even["cost"] is not None and even["how"] in ("measured", "extrapolated"):
                ax.axvline(even["cost"], color=line[0].get_color(), ls=":", lw=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("modeled cycles on the full GPU" if items[0][1]["cost"] == "full_gpu_cycles"
                      else "node fetches")
        ax.set_ylabel("relMSE vs reference (mean over seeds, 95 % CI)")
        ax.set_title(label(scene, mode, view, shadow), fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.suptitle("error against cost (labels: spp; dotted: break-even)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "convergence.png"), dpi=110)
    plt.close(fig)
    return True


def plot_sheet(rows, mode, out):
    items = [r for r in default_length_rows(rows) if r["mode"] == mode]
    if not items:
        return False
    columns = [("lod.png", "LOD render"), ("difference.png", "difference (red brighter, blue darker)"),
               ("heatmap_box_lod.png", "box fetches / pixel"), ("flip_lod.png", "FLIP map")]
    fig, axes = plt.subplots(len(items) + 1, len(columns), figsize=(3.2 * len(columns), 1.9 * (len(items) + 1)),
                             squeeze=False)
    first = items[0]
    reference = ("reference.png", "converged reference") if os.path.exists(run_path(first, "reference.png")) \
        else ("noise_floor.png", "noise floor (other seed)")
    exact_row = [("exact.png", "exact render"), reference,
                 ("heatmap_box_exact.png", "box fetches / pixel, exact"), ("flip_noise_floor.png", "FLIP, noise floor")]
    for ax, (name, title) in zip(axes[0], exact_row):
        path = run_path(first, name)
        if os.path.exists(path):
            ax.imshow(mpimg.imread(path))
        ax.set_title(title, fontsize=8)
    for i, r in enumerate(items, start=1):
        for ax, (name, title) in zip(axes[i], columns):
            path = run_path(r, name)
            if os.path.exists(path):
                ax.imshow(mpimg.imread(path))
            ax.set_title(f"T={r['angle']:g}°: {title}", fontsize=8)
    for ax in axes.flat:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"sheet_{mode}.png"), dpi=100)
    plt.close(fig)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tables", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    all_rows = load_rows(args.tables)
    rows = at_headline_spp([r for r in all_rows if (r.get("shadow_cone") or "exact") == "exact"])
    plot_angle(rows, args.out)
    plot_ao_length(rows, args.out)
    plot_speed_error(rows, args.out)
    plot_convergence(all_rows, args.out)
    for mode in ("ao", "pt"):
        plot_sheet(rows, mode, args.out)


if __name__ == "__main__":
    main()
