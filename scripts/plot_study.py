#!/usr/bin/env python3
"""Plots of a speed-against-error study from `bvhsim sweep` tables (table.json) only.

  angle.png        relative fetches, modeled cycles and traversal time against the spread angle
                   (paper Fig. 6)
  ao_length.png    the same against the AO ray length, one line per angle (paper Fig. 7)
  speed_error.png  error (mean FLIP, relMSE) against relative fetches, noise floor dashed
  convergence.png  relMSE against the converged reference over modeled cycles (log-log), exact
                   dashed and LOD solid, one curve each per angle, break-even marked: the
                   equal-cost plot of rendering papers
  pareto.png       the Pareto fronts of error against modeled cost (scripts/study_pareto.py):
                   a line of panels per scene, view and mode, every LOD configuration
                   (policy@T) and the exact renderer, dominated points hollow
  sheet_<mode>.png images per angle: LOD render, difference, box-fetch heatmap, FLIP map
Rows with several spps are read at their headline spp (study_tables.headline_spp) except in
the convergence plot.

Reads:  the TABLE.json files (`bvhsim sweep --out`) and, for the image sheets, the PNGs of
        their runs (run_dir beside each table).
Writes: the PNGs above into --out, each file whole (a plot without the rows it needs is not
        drawn, and one of these names left there by an earlier run is removed), then
        plots.json: the tables' sha256 and the pictures drawn from them (the report links no
        other). Matplotlib's non-interactive Agg backend: no display needed.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

from atomic_output import atomic_open, checked_main, write_json  # noqa: E402
from script_cli import input_error, parser  # noqa: E402
from study_pareto import COSTS, ERRORS, FRONTS, fronts, panel_title, series  # noqa: E402
from study_tables import (PLOTS_MANIFEST, at_headline_spp, break_even, curves,  # noqa: E402
                          default_length_rows, group, load_rows, run_path, tables_checksums)


def save(fig, out, name, dpi=110):
    """Writes FIG as OUT/NAME (PNG) whole and closes it."""
    with atomic_open(os.path.join(out, name), "wb") as f:
        fig.savefig(f, format="png", dpi=dpi)
    plt.close(fig)


def label(scene, mode, view="", shadow=""):
    """A curve's legend: scene, view, mode and a shadow cone other than exact."""
    text = f"{scene}{' ' + view if view else ''} {mode.upper()}"
    return text + (f" shadow {shadow}" if shadow and shadow != "exact" else "")


def finish_axes(ax, title, xlabel, legend_size=None):
    """A panel of a relative-cost plot: its title, x label, the 1.0 line, grid and legend."""
    ax.set_xlabel(xlabel)
    ax.set_title(title)
    ax.axhline(1.0, color="grey", lw=0.8)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=legend_size)


def plot_angle(rows, out):
    """angle.png: fetches, modeled cycles and wall time, LOD / exact, against T (Fig. 6)."""
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8))
    for (scene, mode), items in group(default_length_rows(rows), "scene", "mode").items():
        angles = [r["angle"] for r in items]
        reads = [r["relative_node_reads"] for r in items]
        axes[0].plot(angles, reads, "o-", label=label(scene, mode))
        cycles = [r.get("relative_cycles") for r in items]
        if all(c is not None for c in cycles):
            axes[1].plot(angles, cycles, "o-", label=label(scene, mode))
        axes[2].plot(angles, [r["relative_time"] for r in items], "o-", label=label(scene, mode))
    for ax, title in zip(axes, ["node fetches, LOD / exact", "modeled cycles, LOD / exact",
                                "traversal wall time, LOD / exact"]):
        finish_axes(ax, title, "spread angle T (degrees)")
    fig.tight_layout()
    save(fig, out, "angle.png")
    return True


def plot_ao_length(rows, out):
    """ao_length.png: AO fetches and time, LOD / exact, against the AO length (Fig. 7); False
    (nothing drawn) with fewer than two lengths."""
    ao = [r for r in rows if r["mode"] == "ao"]
    if len({r["ao_length"] for r in ao}) < 2:
        return False
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for (scene, angle), items in group(ao, "scene", "angle").items():
        if angle == 0:
            continue
        items.sort(key=lambda r: r["ao_length"])
        lengths = [r["ao_length"] for r in items]
        name = f"{scene} T={angle:g}"
        axes[0].plot(lengths, [r["relative_node_reads"] for r in items], "o-", label=name)
        axes[1].plot(lengths, [r["relative_time"] for r in items], "o-", label=name)
    for ax, title in zip(axes, ["AO node fetches, LOD / exact", "AO traversal time, LOD / exact"]):
        ax.set_xscale("log")
        finish_axes(ax, title, "AO ray length (scene units)", legend_size=7)
    fig.tight_layout()
    save(fig, out, "ao_length.png")
    return True


def draw_error_curve(ax, name, items, key, noise):
    """One curve of speed_error.png: error KEY against relative fetches, labelled with T, and
    its noise floor NOISE dashed."""
    cost = [r["relative_node_reads"] for r in items]
    values = [r[key] for r in items]
    if not items or any(v is None for v in values):
        return
    line, = ax.plot(cost, values, "o-", label=name)
    for r, x, y in zip(items, cost, values):
        ax.annotate(f"{r['angle']:g}°", (x, y), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")
    if items[0][noise] is not None:
        ax.axhline(items[0][noise], color=line.get_color(), ls="--", lw=1,
                   label=f"{name} noise floor")


def plot_speed_error(rows, out):
    """speed_error.png: mean FLIP and relMSE against exact over relative fetches."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for (scene, mode), items in group(default_length_rows(rows), "scene", "mode").items():
        items = [r for r in items if r["angle"] > 0]
        for ax, key, noise in ((axes[0], "flip_mean", "noise_flip_mean"),
                               (axes[1], "relmse", "noise_relmse")):
            draw_error_curve(ax, label(scene, mode), items, key, noise)
    axes[0].set_ylabel("mean FLIP vs exact (same random numbers)")
    axes[1].set_ylabel("relMSE vs exact (eps 0.01)")
    axes[1].set_yscale("log")
    for ax in axes:
        ax.set_xlabel("node fetches, LOD / exact (lower = faster)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("LOD against exact under the same random numbers (labels: spread angle T)")
    fig.tight_layout()
    save(fig, out, "speed_error.png")
    return True


def convergence_panels(rows):
    """{series_key: [(angle, curve)]} of the curves with at least two spps."""
    panels = {}
    for (series, angle), curve in sorted(curves(rows).items(), key=lambda kv: (kv[0][0], kv[0][1])):
        panels.setdefault(series, []).append((angle, curve))
    return {k: v for k, v in panels.items() if len(v[0][1]["spp"]) >= 2}


def draw_exact_curve(ax, curve):
    """The exact renderer's curve, dashed, its points labelled with their spp."""
    cost, err, ci = zip(*curve["exact"])
    ax.errorbar(cost, err, yerr=[c or 0 for c in ci], fmt="k--o", ms=3, capsize=2, label="exact")
    for x, y, spp in zip(cost, err, curve["spp"]):
        ax.annotate(f"{spp}", (x, y), fontsize=6, xytext=(2, -8), textcoords="offset points")


def draw_lod_curve(ax, angle, curve):
    """The LOD renderer's curve at spread angle ANGLE, its break-even dotted."""
    cost, err, ci = zip(*curve["lod"])
    line = ax.errorbar(cost, err, yerr=[c or 0 for c in ci], fmt="-o", ms=3, capsize=2,
                       label=f"LOD T={angle:g}°")
    even = break_even(curve)
    if even["cost"] is not None and even["how"] in ("measured", "extrapolated"):
        ax.axvline(even["cost"], color=line[0].get_color(), ls=":", lw=1)


def draw_convergence_panel(ax, series, items):
    """One series' panel: the exact curve once, then the LOD curve of every angle T > 0."""
    scene, view, mode, length, shadow = series[:5]
    draw_exact_curve(ax, items[0][1])
    for angle, curve in items:
        if angle != 0:
            draw_lod_curve(ax, angle, curve)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("modeled cycles on the full GPU" if items[0][1]["cost"] == "full_gpu_cycles"
                  else "node fetches")
    ax.set_ylabel("relMSE vs reference (mean over seeds, 95 % CI)")
    extra = "".join(f" {name}" for name in series[5:])  # node formats, LOD policy if not default
    ax.set_title(label(scene, mode, view, shadow) + extra, fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)


def plot_convergence(rows, out):
    """convergence.png: relMSE against the reference over modeled cost, a panel per series;
    False (nothing drawn) when no curve has two spps."""
    panels = convergence_panels(rows)
    if not panels:
        return False
    columns = min(3, len(panels))
    lines = (len(panels) + columns - 1) // columns
    fig, axes = plt.subplots(lines, columns, figsize=(5.2 * columns, 4.0 * lines), squeeze=False)
    for ax, (series, items) in zip(axes.flat, panels.items()):
        draw_convergence_panel(ax, series, items)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.suptitle("error against cost (labels: spp; dotted: break-even)")
    fig.tight_layout()
    save(fig, out, "convergence.png")
    return True


def axis_label(points, error):
    """An error axis's label: what it measures, at which spp."""
    spp = points[0]["spp"] if error == "relmse" else points[0]["bias_spp"]
    return f"{ERRORS[error]} ({spp} spp)" if spp else ERRORS[error]


def draw_pareto_point(ax, p, cost, error, colour, below=False):
    """One point: filled on the front, hollow when dominated; its band (cycles over the
    sensitivity parameters) and 95 % interval (relMSE over seeds) as bars; labelled."""
    x, y = p[cost], p[error]
    xerr = yerr = None
    if cost == "cycles" and p["cycles_min"] is not None and p["cycles_max"] is not None:
        xerr = [[max(x - p["cycles_min"], 0)], [max(p["cycles_max"] - x, 0)]]
    if error == "relmse" and p["relmse_ci95"]:
        yerr = [[min(p["relmse_ci95"], 0.999 * y)], [p["relmse_ci95"]]]
    dominated = p["dominated"][(cost, error)]
    ax.errorbar([x], [y], xerr=xerr, yerr=yerr, fmt="*" if p["exact"] else "o",
                ms=11 if p["exact"] else 6, color=colour, mfc="none" if dominated else colour,
                mew=1.3, elinewidth=0.6, capsize=2, alpha=0.9, zorder=3)
    name = p["label"] + (" (est.)" if p["exact"] and p["bias_estimated"] and error != "relmse"
                         else "")
    ax.annotate(name, (x, y), fontsize=7, xytext=(5, -10 if below else 4),
                textcoords="offset points", color="grey" if dominated else "black")


def draw_pareto_axes(ax, points, cost, error):
    """One front of one panel: a line per policy over its angles, every point, and the
    non-dominated points joined by a grey step line (the front)."""
    on = [p for p in points if p[cost] is not None and p[error] is not None]
    if not on:
        ax.axis("off")
        return
    colours = {}
    for i, (key, items) in enumerate(series(points).items()):
        colours[key] = f"C{i % 10}"
        items = [p for p in items if p in on]
        ax.plot([p[cost] for p in items], [p[error] for p in items], "-", lw=0.8,
                color=colours[key], alpha=0.5,
                label=key[0] + (f", shadow rays {key[1]}" if key[1] else ""))
    # Labels alternate above and below along the cost axis, so that neighbours do not overlap.
    for i, p in enumerate(sorted(on, key=lambda p: p[cost])):
        colour = "black" if p["exact"] else colours[(p["policy"], p["shadow_cone"])]
        draw_pareto_point(ax, p, cost, error, colour, below=i % 2 == 1)
    front = sorted((p[cost], p[error]) for p in on if not p["dominated"][(cost, error)])
    ax.step([c for c, _ in front], [e for _, e in front], where="post", color="grey", ls="--",
            lw=0.8, zorder=1, label="front")
    ax.set_yscale("log")
    ax.yaxis.set_minor_locator(ticker.LogLocator(subs=(2.0, 3.0, 5.0)))
    plain = ticker.FuncFormatter(lambda v, _: f"{v:.3g}")
    ax.yaxis.set_major_formatter(plain)
    ax.yaxis.set_minor_formatter(plain)
    ax.tick_params(axis="y", which="minor", labelsize=7)
    errors = [p[error] for p in on if p[error] > 0]
    if errors:  # the points set the range; a wide interval may run off it
        ax.set_ylim(min(errors) / 1.5, max(errors) * 1.5)
    ax.set_xlabel(COSTS[cost], fontsize=8)
    ax.set_ylabel(axis_label(points, error), fontsize=8)
    ax.grid(alpha=0.3, which="both")
    ax.margins(x=0.15)
    ax.legend(fontsize=7, loc="best")


PARETO_FRONTS = FRONTS[:3]  # the plotted ones: bias and headline relMSE over cycles, bias over
# AO fetches (the table lists FLIP's front too)


def plot_pareto(rows, out):
    """pareto.png: a line of panels per scene, view, mode (AO length, formats), one panel per
    front; False (nothing drawn) without a point against a reference."""
    panels = fronts(rows)
    if not panels:
        return False
    columns = len(PARETO_FRONTS)
    fig, axes = plt.subplots(len(panels), columns, figsize=(5.4 * columns, 3.9 * len(panels)),
                             squeeze=False)
    for line, (key, points) in zip(axes, panels.items()):
        for ax, (cost, error) in zip(line, PARETO_FRONTS):
            draw_pareto_axes(ax, points, cost, error)
            ax.set_title(panel_title(key), fontsize=9)
    fig.suptitle("Pareto fronts: error against cost, LOD / exact. Filled: on the front (dashed), "
                 "hollow: dominated; labels policy@T; star: exact, (est.): the noise of an exact"
                 " render at the bias spp; bars: cycle band, 95 % CI over seeds", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.35 / fig.get_figheight()))
    save(fig, out, "pareto.png")
    return True


SHEET_COLUMNS = [("lod.png", "LOD render"),
                 ("difference.png", "difference (red brighter, blue darker)"),
                 ("heatmap_box_lod.png", "box fetches / pixel"), ("flip_lod.png", "FLIP map")]


def show_image(ax, path, title):
    """The image at PATH (an empty panel when the run has none) under TITLE."""
    if os.path.exists(path):
        ax.imshow(mpimg.imread(path))
    ax.set_title(title, fontsize=8)


def exact_sheet_row(first):
    """The sheet's first line: the exact render, the reference (or the noise floor), the exact
    heatmap and the noise floor's FLIP map."""
    reference = ("reference.png", "converged reference")
    if not os.path.exists(run_path(first, "reference.png")):
        reference = ("noise_floor.png", "noise floor (other seed)")
    return [("exact.png", "exact render"), reference,
            ("heatmap_box_exact.png", "box fetches / pixel, exact"),
            ("flip_noise_floor.png", "FLIP, noise floor")]


def plot_sheet(rows, mode, out):
    """sheet_<mode>.png: the exact images, then a line per angle; False without rows."""
    items = [r for r in default_length_rows(rows) if r["mode"] == mode]
    if not items:
        return False
    size = (3.2 * len(SHEET_COLUMNS), 1.9 * (len(items) + 1))
    fig, axes = plt.subplots(len(items) + 1, len(SHEET_COLUMNS), figsize=size, squeeze=False)
    for ax, (name, title) in zip(axes[0], exact_sheet_row(items[0])):
        show_image(ax, run_path(items[0], name), title)
    for i, r in enumerate(items, start=1):
        for ax, (name, title) in zip(axes[i], SHEET_COLUMNS):
            show_image(ax, run_path(r, name), f"T={r['angle']:g}°: {title}")
    for ax in axes.flat:
        ax.axis("off")
    fig.tight_layout()
    save(fig, out, f"sheet_{mode}.png", dpi=100)
    return True


def command_line():
    cli = parser(__doc__)
    cli.add_argument("tables", nargs="+", metavar="TABLE.json",
                     help="`bvhsim sweep` tables (table.json), one or more")
    cli.add_argument("--out", required=True, metavar="DIR", help="the folder for the plots")
    return cli


PLOT_NAMES = ("angle.png", "ao_length.png", "speed_error.png", "convergence.png", "pareto.png",
              "sheet_ao.png", "sheet_pt.png")


def draw_all(all_rows, out):
    """Every plot the rows can fill, into OUT; the names drawn, in PLOT_NAMES order."""
    rows = at_headline_spp([r for r in all_rows if (r.get("shadow_cone") or "exact") == "exact"])
    os.makedirs(out, exist_ok=True)
    drawn = {"angle.png": plot_angle(rows, out), "ao_length.png": plot_ao_length(rows, out),
             "speed_error.png": plot_speed_error(rows, out),
             "convergence.png": plot_convergence(all_rows, out),
             "pareto.png": plot_pareto(all_rows, out)}
    for mode in ("ao", "pt"):
        drawn[f"sheet_{mode}.png"] = plot_sheet(rows, mode, out)
    return [name for name in PLOT_NAMES if drawn[name]]


def write_plots(tables, out):
    """The plots of TABLES into OUT, stale ones removed, and the manifest last."""
    drawn = draw_all(load_rows(tables), out)
    for name in PLOT_NAMES:
        if name not in drawn and os.path.exists(os.path.join(out, name)):
            os.remove(os.path.join(out, name))
    write_json(os.path.join(out, PLOTS_MANIFEST),
               {"tables": tables_checksums(tables), "plots": drawn})
    return drawn


def main():
    cli = command_line()
    args = cli.parse_args()
    try:
        write_plots(args.tables, args.out)
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as error:
        return input_error(cli.prog, error)
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "plot_study.py"))
