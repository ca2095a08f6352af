#!/usr/bin/env python3
"""The study report from `bvhsim sweep` tables and the plots: index.html and summary.md.

Usage: make_report.py TABLE.json [TABLE.json ...] --plots DIR --out DIR [--runtime SECONDS]
                      [--preset NAME] [--visits DIR]
The headline reads each curve at its headline spp (4 when measured); errors are against the
converged reference (mean over seeds, +- the 95 % interval); the break-even is the modeled
cost beyond which the exact renderer's relMSE falls below the LOD renderer's.
"""
import argparse
import html
import json
import os

from study_tables import (at_headline_spp, break_even_by_row, default_length_rows, load_rows, run_path,
                          series_key, tail_dominated, view_of)


def fmt(value, digits=3):
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if value != 0 and (abs(value) < 1e-2 or abs(value) >= 1e5):
            return f"{value:.{digits - 1}e}"
        return f"{value:.{digits}f}"
    return str(value)


def with_ci(row, key, digits=3):
    value, ci = row.get(key), row.get(key + "_ci95")
    if value is None:
        return "n/a"
    return fmt(value, digits) + (f" ± {fmt(ci, 2)}" if ci is not None else "")


def cycles_band(row):
    text = fmt(row.get("relative_cycles"))
    low, high = row.get("relative_cycles_min"), row.get("relative_cycles_max")
    if low is not None and high is not None:
        text += f" [{fmt(low)}–{fmt(high)}]"
    return text


def even_text(even, row):
    if even is not None and even["how"] == "lod lower throughout":
        return "not reached: LOD lower at every measured cost, no bias floor in the fit"
    if even is None or even["cost"] is None:
        return "n/a"
    cost = even["cost"]
    per_spp = None
    if row.get("full_gpu_cycles_exact") and row.get("spp"):
        per_spp = row["full_gpu_cycles_exact"] / row["spp"]
    spp = f" (~{cost / per_spp:.3g} exact spp)" if per_spp else ""
    if even["how"] == "exact lower throughout":
        return f"< {fmt(cost)}{spp}: exact lower at every measured cost"
    return f"{fmt(cost)}{spp}, {even['how']}"


HEADER = ["scene", "view", "mode", "T (deg)", "tan T", "shadow rays", "spp", "rel. fetches AO", "rel. fetches all",
          "rel. cycles [band]", "rel. cycles AO", "tail-dominated", "AO rays missing", "exact relMSE vs ref", "LOD relMSE vs ref",
          "exact FLIP vs ref", "LOD FLIP vs ref", "exact mean bias", "LOD mean bias", "lod_bias relMSE (spp)",
          "lod_bias mean bias", "break-even cost (full-GPU cycles)"]


def headline_picks(rows):
    """The LOD rows of the headline (default AO length, headline spp, T > 0) in table order, each
    with its curve's break-even."""
    evens = break_even_by_row(rows)
    picked = [r for r in at_headline_spp(default_length_rows(rows)) if r["angle"] != 0]
    picked.sort(key=lambda r: (r["scene"], view_of(r), r["mode"], r.get("shadow_cone") or "", r["angle"]))
    return [(r, evens.get((series_key(r), r["angle"]))) for r in picked]


def headline_rows(rows):
    out = []
    for r, even in headline_picks(rows):
        bias = "n/a" if r.get("lod_bias_relmse") is None else f"{fmt(r['lod_bias_relmse'])} ({r['lod_bias_spp']})"
        out.append([r["scene"], view_of(r) or "-", r["mode"], f"{r['angle']:g}", fmt(r.get("tan_angle")),
                    r.get("shadow_cone") or "-", str(r["spp"]), fmt(r.get("relative_fetches_ao")),
                    fmt(r["relative_fetches"]), cycles_band(r), fmt(r.get("relative_cycles_ao")),
                    "yes" if tail_dominated(r) else "no",
                    fmt(r.get("ao_miss_fraction")), with_ci(r, "exact_ref_relmse"), with_ci(r, "lod_ref_relmse"),
                    with_ci(r, "exact_ref_flip_mean"), with_ci(r, "lod_ref_flip_mean"),
                    with_ci(r, "exact_ref_mean_bias"), with_ci(r, "lod_ref_mean_bias"), bias,
                    fmt(r.get("lod_bias_mean_bias")), even_text(even, r)])
    return out


COMPACT_HEADER = ["scene", "view", "mode", "T", "shadow rays", "rel. fetches AO / all", "rel. cycles [band]",
                  "rel. cycles AO", "LOD bound", "AO rays missing", "relMSE vs ref exact / LOD",
                  "LOD mean bias", "lod_bias relMSE, mean bias", "break-even (full-GPU cycles)"]


def compact_rows(rows):
    """The headline in 14 columns (for the top README): every figure as in headline_rows."""
    out = []
    for r, even in headline_picks(rows):
        fetches = fmt(r["relative_fetches"])
        if r.get("relative_fetches_ao") is not None:
            fetches = f"{fmt(r['relative_fetches_ao'])} / {fetches}"
        bias = "n/a"
        if r.get("lod_bias_relmse") is not None:
            bias = f"{fmt(r['lod_bias_relmse'])}, {fmt(r.get('lod_bias_mean_bias'))}"
        out.append([r["scene"], view_of(r) or "-", r["mode"], f"{r['angle']:g}", r.get("shadow_cone") or "-",
                    fetches, cycles_band(r) + (" (tail)" if tail_dominated(r) else ""),
                    fmt(r.get("relative_cycles_ao")), r.get("bound_lod") or "n/a", fmt(r.get("ao_miss_fraction")),
                    f"{with_ci(r, 'exact_ref_relmse')} / {with_ci(r, 'lod_ref_relmse')}",
                    with_ci(r, "lod_ref_mean_bias"), bias, even_text(even, r)])
    return out


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def settings_line(rows):
    modes = {}
    for r in rows:
        ref = f", reference {r['reference_spp']} spp" if r.get("reference_spp") else ""
        seeds = f", {r['seeds']} seeds" if r.get("seeds") else ""
        spps = sorted({x["spp"] for x in rows if x["mode"] == r["mode"]})
        modes.setdefault(r["mode"], f"{r['mode'].upper()} {r['width']}x{r['height']} pixels, "
                                    f"spp {','.join(map(str, spps))}{ref}{seeds}")
    return "; ".join(modes.values())


EXPLANATION = [
    "Relative fetches = (box + triangle + proxy range fetches) LOD / exact, for AO rays alone and for every ray "
    "type; relative cycles = the timing model's modeled cycles LOD / exact, every ray type (in brackets the band "
    "over its sensitivity parameters, when run with --sensitivity), and AO rays alone; tail-dominated = the LOD run's slowest slot takes over "
    "1.25x a balanced one (total_over_balanced_lod).",
    "Errors are against a converged reference: the exact renderer at many samples under its own seed. relMSE "
    "(eps 0.01) on linear values; mean FLIP is HDR-FLIP for path tracing and LDR-FLIP for AO; mean bias = mean "
    "luminance / the reference's - 1. ± is the 95 % interval over the seeds. lod_bias is the LOD renderer at "
    "many samples against the reference: the bias that more samples do not remove.",
    "Break-even: the modeled cost (cycles on the full GPU: the frame's cycles x its scaled CUs / 72) beyond "
    "which the exact renderer's relMSE is below the LOD renderer's at equal cost (measured where the curves cross; extrapolated with error = a / cost for exact and bias + d / cost for "
    "LOD when they do not cross within the measured spps).",
]


def load_whys(visits_dir):
    """The why lines of `bvhsim visits --out` runs: [(run name, why.json, its index.html)]."""
    whys = []
    if not visits_dir or not os.path.isdir(visits_dir):
        return whys
    for name in sorted(os.listdir(visits_dir)):
        path = os.path.join(visits_dir, name, "why.json")
        if os.path.isfile(path):
            with open(path) as f:
                whys.append((name, json.load(f), os.path.join(visits_dir, name, "index.html")))
    return whys


def write_markdown(rows, out, runtime, preset, whys):
    text = ["# bvhsim study: speed against error", "",
            f"Preset {preset}. Scene(s): {', '.join(sorted({r['scene'] for r in rows}))}. {settings_line(rows)}.", ""]
    text += EXPLANATION + ["", markdown_table(HEADER, headline_rows(rows)), ""]
    if whys:
        text += ["Why the extension saves what it saves (`bvhsim visits`, computed from its numbers):", ""]
        text += [f"- {why['why']}" for _, why, _ in whys] + [""]
    if runtime:
        text.append(f"Study wall time: {runtime:.0f} s.")
    text.append("Full report: index.html (convergence plot: plots/convergence.png).")
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(text) + "\n")
    with open(os.path.join(out, "headline.md"), "w") as f:
        f.write(markdown_table(COMPACT_HEADER, compact_rows(rows)) + "\n")


def img(path, out, width=None, title=""):
    rel = os.path.relpath(path, out)
    style = f' width="{width}"' if width else ""
    return f'<a href="{html.escape(rel)}"><img src="{html.escape(rel)}"{style} title="{html.escape(title)}"></a>'


def html_table(header, rows):
    parts = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>"]
    for row in rows:
        parts.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>")
    return "".join(parts) + "</table>"


def write_html(rows, plots, out, runtime, preset, whys):
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>bvhsim study</title><style>",
             "body{font-family:sans-serif;max-width:1500px;margin:1em auto;padding:0 1em}",
             "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:2px 6px;"
             "text-align:right}th{background:#eee}img{margin:2px}.row{display:flex;flex-wrap:wrap;gap:6px}"
             "figure{margin:0}figcaption{font-size:12px;color:#444}</style></head><body>",
             "<h1>Speed against error of the BVH LOD extension</h1>",
             f"<p>Preset {html.escape(preset)}. {html.escape(settings_line(rows))}.</p>"]
    parts += [f"<p>{html.escape(line)}</p>" for line in EXPLANATION]
    if runtime:
        parts.append(f"<p>Study wall time: {runtime:.0f} s.</p>")
    parts.append("<h2>Headline</h2>" + html_table(HEADER, headline_rows(rows)))
    if whys:
        parts.append("<h2>Why (node-visit reports)</h2><ul>")
        for _, why, page in whys:
            link = html.escape(os.path.relpath(page, out))
            parts.append(f"<li><a href='{link}'>{html.escape(why['why'])}</a></li>")
        parts.append("</ul>")
    parts.append("<h2>Plots</h2><div class='row'>")
    for name, caption in [("convergence.png", "relMSE against modeled cost, exact dashed, LOD solid (equal-cost)"),
                          ("speed_error.png", "LOD against exact under the same random numbers, noise floor dashed"),
                          ("angle.png", "cost against spread angle (paper Fig. 6)"),
                          ("ao_length.png", "AO cost against ray length (paper Fig. 7)")]:
        path = os.path.join(plots, name)
        if os.path.exists(path):
            parts.append(f"<figure>{img(path, out, 720)}<figcaption>{caption}</figcaption></figure>")
    parts.append("</div><h2>Image sheets</h2>")
    for mode in ("ao", "pt"):
        path = os.path.join(plots, f"sheet_{mode}.png")
        if os.path.exists(path):
            parts.append(f"<h3>{mode.upper()}</h3>{img(path, out, 1250)}")
    parts.append("<h2>Every run</h2><table><tr><th>run</th><th>exact</th><th>LOD</th><th>reference</th>"
                 "<th>difference</th><th>box fetches exact / LOD</th><th>rel. fetches</th>"
                 "<th>LOD relMSE vs ref</th><th>exact relMSE vs ref</th></tr>")
    for r in sorted(rows, key=lambda r: (r["scene"], r["mode"], r["ao_length"] or 0, r["spp"], r["angle"])):
        cells = [html.escape(r["run_dir"]), img(run_path(r, "exact.png"), out, 160),
                 img(run_path(r, "lod.png"), out, 160), img(run_path(r, "reference.png"), out, 160),
                 img(run_path(r, "difference.png"), out, 160),
                 img(run_path(r, "heatmap_box_exact.png"), out, 120) + img(run_path(r, "heatmap_box_lod.png"), out, 120),
                 fmt(r["relative_fetches"]), with_ci(r, "lod_ref_relmse"), with_ci(r, "exact_ref_relmse")]
        link = os.path.relpath(run_path(r, "stats.json"), out)
        cells[0] = f"<a href='{html.escape(link)}'>{cells[0]}</a>"
        parts.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    parts.append("</table></body></html>")
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write("\n".join(parts))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tables", nargs="+")
    parser.add_argument("--plots", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--runtime", type=float, default=0.0)
    parser.add_argument("--preset", default="default")
    parser.add_argument("--visits", help="a folder of `bvhsim visits --out` runs, one per subfolder")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = load_rows(args.tables)
    whys = load_whys(args.visits)
    write_markdown(rows, args.out, args.runtime, args.preset, whys)
    write_html(rows, args.plots, args.out, args.runtime, args.preset, whys)
    with open(os.path.join(args.out, "rows.json"), "w") as f:
        json.dump(rows, f, indent=1)
    with open(os.path.join(args.out, "summary.md")) as f:
        print(f.read())


if __name__ == "__main__":
    main()
