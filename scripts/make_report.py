#!/usr/bin/env python3
"""The study report from `bvhsim sweep` tables and the plots of scripts/plot_study.py.

The headline reads each curve at its headline spp (4 when measured); errors are against the
converged reference (mean over seeds, +- the 95 % interval); the break-even is the modeled
cost beyond which the exact renderer's relMSE falls below the LOD renderer's.

Reads:  the TABLE.json files (`bvhsim sweep --out`), --plots/plots.json (scripts/plot_study.py's
        record of the pictures it drew from which tables: the page links only pictures drawn
        from the tables given here, never one an earlier run left), phases.json beside each
        table (where the sweep's wall time went) and --steps (scripts/study's own steps),
        and, with --visits,
        DIR/*/why.json of `bvhsim visits --out` runs.
Writes: into --out, each file whole: summary.md (the headline table and how to read it),
        headline.md (the headline in 14 columns), index.html (the headline, plots, image
        sheets and every run) and rows.json (every table row); prints summary.md.
"""
import html
import json
import os
import sys

from atomic_output import checked_main, write_json, write_text
from report_format import cycles_band, fmt, html_table, markdown_table, paragraph, with_ci
from script_cli import input_error, parser
from study_bounces import bounces_html, bounces_markdown
from study_pareto import pareto_html, pareto_markdown
from study_formats import angle_cell, bias_cell, fetches_cell, formats_html, formats_markdown
from study_phases import PHASE_HEADER, load_phases, phase_rows
from study_tables import (DEFAULT_POLICY, PLOTS_MANIFEST, at_headline_spp, break_even_by_row,
                          default_length_rows, format_of, load_rows, policy_of, run_path,
                          series_key, tables_checksums, tail_dominated, view_of)


def floor_text(even):
    """Which LOD floor the break-even's extrapolation used, and its figures."""
    if even.get("floor") == "fitted":
        return f"fitted {fmt(even['floor_value'])}"
    if even.get("floor") == "measured":
        spp, error = even["bias"]
        return (f"measured {fmt(even['floor_value'])} = lod_bias relMSE {fmt(error)} at {spp} spp"
                f" less its noise {fmt(even['noise'])}")
    return "none"


def even_text(even, row):
    """The break-even cell: the cost, in exact spp too, how it was found and the LOD floor the
    extrapolation used (measured, fitted or none)."""
    if even is not None and even["how"] == "lod lower throughout":
        if even.get("floor") == "measured":
            return ("not reached: LOD lower at every measured cost, the lod_bias render is within"
                    f" its noise (floor: {floor_text(even)})")
        return "not reached: LOD lower at every measured cost, no bias floor in the fit " \
               "(floor: none)"
    if even is None or even["cost"] is None:
        return "n/a"
    cost = even["cost"]
    per_spp = None
    if row.get("full_gpu_cycles_exact") and row.get("spp"):
        per_spp = row["full_gpu_cycles_exact"] / row["spp"]
    spp = f" (~{cost / per_spp:.3g} exact spp)" if per_spp else ""
    if even["how"] == "exact lower throughout":
        return f"< {fmt(cost)}{spp}: exact lower at every measured cost (floor: none)"
    if even["how"] == "measured":
        return f"{fmt(cost)}{spp}, measured (floor: none, the curves cross)"
    return f"{fmt(cost)}{spp}, {even['how']} (floor: {floor_text(even)})"


HEADER = ["scene", "view", "mode", "T (deg)", "LOD policy", "tan T", "shadow rays", "spp",
          "rel. fetches AO", "rel. fetches all", "rel. cycles [band]", "rel. cycles AO",
          "tail-dominated", "AO rays missing", "exact relMSE vs ref", "LOD relMSE vs ref",
          "exact FLIP vs ref", "LOD FLIP vs ref", "exact mean bias", "LOD mean bias",
          "lod_bias relMSE (spp)", "lod_bias mean bias", "break-even cost (full-GPU cycles)"]


def scene_cell(r):
    """The scene, with its node format when that is not radv (a study of several formats)."""
    return r["scene"] if format_of(r) == "radv" else f"{r['scene']} ({format_of(r)})"


def headline_picks(rows):
    """The LOD rows of the headline (default AO length, headline spp, T > 0) in table order, each
    with its curve's break-even."""
    evens = break_even_by_row(rows)
    picked = [r for r in at_headline_spp(default_length_rows(rows)) if r["angle"] != 0]
    picked.sort(key=lambda r: (r["scene"], view_of(r), r["mode"], r.get("shadow_cone") or "",
                               policy_of(r) != DEFAULT_POLICY, policy_of(r), r["angle"]))
    return [(r, evens.get((series_key(r), r["angle"]))) for r in picked]


def headline_row(r, even):
    """One row of HEADER."""
    bias = "n/a"
    if r.get("lod_bias_relmse") is not None:
        bias = f"{fmt(r['lod_bias_relmse'])} ({r['lod_bias_spp']})"
    return [scene_cell(r), view_of(r) or "-", r["mode"], f"{r['angle']:g}", policy_of(r),
            fmt(r.get("tan_angle")),
            r.get("shadow_cone") or "-", str(r["spp"]), fmt(r.get("relative_node_reads_ao")),
            fmt(r["relative_node_reads"]), cycles_band(r), fmt(r.get("relative_cycles_ao")),
            "yes" if tail_dominated(r) else "no", fmt(r.get("ao_miss_fraction")),
            with_ci(r, "exact_ref_relmse"), with_ci(r, "lod_ref_relmse"),
            with_ci(r, "exact_ref_flip_mean"), with_ci(r, "lod_ref_flip_mean"),
            with_ci(r, "exact_ref_mean_bias"), with_ci(r, "lod_ref_mean_bias"), bias,
            fmt(r.get("lod_bias_mean_bias")), even_text(even, r)]


def headline_rows(rows):
    return [headline_row(r, even) for r, even in headline_picks(rows)]


COMPACT_HEADER = ["scene", "view", "mode", "T", "shadow rays", "rel. fetches AO / all",
                  "rel. cycles [band]", "rel. cycles AO", "LOD bound", "AO rays missing",
                  "relMSE vs ref exact / LOD", "LOD mean bias", "lod_bias relMSE, mean bias",
                  "break-even (full-GPU cycles)"]


def compact_row(r, even):
    """One row of COMPACT_HEADER: every figure as in headline_row."""
    return [scene_cell(r), view_of(r) or "-", r["mode"], angle_cell(r),
            r.get("shadow_cone") or "-", fetches_cell(r),
            cycles_band(r) + (" (tail)" if tail_dominated(r) else ""),
            fmt(r.get("relative_cycles_ao")), r.get("bound_lod") or "n/a",
            fmt(r.get("ao_miss_fraction")),
            f"{with_ci(r, 'exact_ref_relmse')} / {with_ci(r, 'lod_ref_relmse')}",
            with_ci(r, "lod_ref_mean_bias"), bias_cell(r), even_text(even, r)]


def compact_rows(rows):
    """The headline in 14 columns (for the top README)."""
    return [compact_row(r, even) for r, even in headline_picks(rows)]


def settings_line(rows):
    """Per mode, in table order: the image size, the spps, the reference spp and the seeds."""
    modes = {}
    for r in rows:
        ref = f", reference {r['reference_spp']} spp" if r.get("reference_spp") else ""
        seeds = f", {r['seeds']} seeds" if r.get("seeds") else ""
        spps = sorted({x["spp"] for x in rows if x["mode"] == r["mode"]})
        modes.setdefault(r["mode"], f"{r['mode'].upper()} {r['width']}x{r['height']} pixels, "
                                    f"spp {','.join(map(str, spps))}{ref}{seeds}")
    return "; ".join(modes.values())


EXPLANATION = [paragraph(text) for text in (
    """Relative fetches = (box + triangle + proxy range fetches) LOD / exact, for AO rays alone
    and for every ray type; relative cycles = the timing model's modeled cycles LOD / exact,
    every ray type (in brackets the band over its sensitivity parameters, when run with
    --sensitivity), and AO rays alone; tail-dominated = the LOD run's slowest slot takes over
    1.25x a balanced one (total_over_balanced_lod).""",
    """Errors are against a converged reference: the exact renderer at many samples under its
    own seed. relMSE (eps 0.01) on linear values; mean FLIP is HDR-FLIP for path tracing and
    LDR-FLIP for AO; mean bias = mean luminance / the reference's - 1. ± is the 95 % interval
    over the seeds. lod_bias is the LOD renderer at many samples against the reference: the
    bias that more samples do not remove.""",
    """Break-even: the modeled cost (cycles on the full GPU: the frame's cycles x its scaled CUs
    / 72) beyond which the exact renderer's relMSE is below the LOD renderer's at equal cost
    (measured where the curves cross; extrapolated when they do not cross within the measured
    spps, with error = a / spp for exact and floor + d / spp for LOD, each renderer's cost a
    line in spp). The cell names the LOD floor used: measured = the lod_bias render's relMSE
    less its own noise (d / its spp, the curve fitted through that render), fitted = fitted to
    the LOD curve when there is no bias render, none = no extrapolation.""")]

PLOTS = [("convergence.png", "relMSE against modeled cost, exact dashed, LOD solid (equal-cost)"),
         ("pareto.png", "Pareto fronts: error against cost of every LOD configuration and exact"),
         ("speed_error.png", "LOD against exact under the same random numbers, noise floor dashed"),
         ("angle.png", "cost against spread angle (paper Fig. 6)"),
         ("ao_length.png", "AO cost against ray length (paper Fig. 7)")]


def load_whys(visits_dir):
    """The why lines of `bvhsim visits --out` runs: [(run name, why.json, its index.html)]."""
    whys = []
    if not visits_dir or not os.path.isdir(visits_dir):
        return whys
    for name in sorted(os.listdir(visits_dir)):
        path = os.path.join(visits_dir, name, "why.json")
        if os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                whys.append((name, json.load(f), os.path.join(visits_dir, name, "index.html")))
    return whys


def summary_markdown(rows, runtime, preset, whys, phases=None):
    """summary.md: the settings, how to read the table, the headline, the why lines."""
    scenes = ", ".join(sorted({r["scene"] for r in rows}))
    text = ["# bvhsim study: speed against error", "",
            f"Preset {preset}. Scene(s): {scenes}. {settings_line(rows)}.", ""]
    text += EXPLANATION + ["", markdown_table(HEADER, headline_rows(rows)), ""]
    text += formats_markdown(rows)
    text += bounces_markdown(rows)
    text += pareto_markdown(rows)
    if whys:
        text += ["Why the extension saves what it saves (`bvhsim visits`, computed from its "
                 "numbers):", ""]
        text += [f"- {why['why']}" for _, why, _ in whys] + [""]
    if runtime:
        text.append(f"Study wall time: {runtime:.0f} s.")
    if phases:
        text += ["", "Where the study's wall time went (this run; the machine's load moves "
                 "it):", "", markdown_table(PHASE_HEADER, phase_rows(phases, runtime)), ""]
    text.append("Full report: index.html (convergence plot: plots/convergence.png; Pareto "
                "fronts: plots/pareto.png).")
    return "\n".join(text) + "\n"


def img(path, out, width=None, title=""):
    """A linked thumbnail of PATH, relative to the page's folder OUT."""
    rel = html.escape(os.path.relpath(path, out))
    style = f' width="{width}"' if width else ""
    return f'<a href="{rel}"><img src="{rel}"{style} title="{html.escape(title)}"></a>'


STYLE = ("body{font-family:sans-serif;max-width:1500px;margin:1em auto;padding:0 1em}\n"
         "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;"
         "padding:2px 6px;text-align:right}th{background:#eee}img{margin:2px}"
         ".row{display:flex;flex-wrap:wrap;gap:6px}figure{margin:0}"
         "figcaption{font-size:12px;color:#444}")


def html_headline(rows, out, runtime, preset, whys, phases=None):
    """The page up to the headline table and the why links."""
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>bvhsim study</title><style>",
             STYLE + "</style></head><body>",
             "<h1>Speed against error of the BVH LOD extension</h1>",
             f"<p>Preset {html.escape(preset)}. {html.escape(settings_line(rows))}.</p>"]
    parts += [f"<p>{html.escape(line)}</p>" for line in EXPLANATION]
    if runtime:
        parts.append(f"<p>Study wall time: {runtime:.0f} s.</p>")
    if phases:
        parts.append("<h2>Where the time went</h2>" +
                     html_table(PHASE_HEADER, phase_rows(phases, runtime)))
    parts.append("<h2>Headline</h2>" + html_table(HEADER, headline_rows(rows)))
    parts += formats_html(rows)
    parts += bounces_html(rows)
    parts += pareto_html(rows)
    if whys:
        parts.append("<h2>Why (node-visit reports)</h2><ul>")
        for _, why, page in whys:
            link = html.escape(os.path.relpath(page, out))
            parts.append(f"<li><a href='{link}'>{html.escape(why['why'])}</a></li>")
        parts.append("</ul>")
    return parts


def drawn_plots(plots, tables):
    """The pictures in PLOTS that plot_study.py drew from TABLES (its plots.json says so, and
    they exist); none when its manifest is missing or names other tables."""
    try:
        with open(os.path.join(plots, PLOTS_MANIFEST), encoding="utf-8") as f:
            manifest = json.load(f)
    except (OSError, ValueError):
        return set()
    if not isinstance(manifest, dict) or manifest.get("tables") != tables_checksums(tables):
        return set()
    return {name for name in manifest.get("plots", [])
            if isinstance(name, str) and os.path.isfile(os.path.join(plots, name))}


def html_plots(plots, drawn, out):
    """The plots and the image sheets of DRAWN (names in PLOTS)."""
    parts = ["<h2>Plots</h2><div class='row'>"]
    for name, caption in PLOTS:
        path = os.path.join(plots, name)
        if name in drawn:
            figure = f"{img(path, out, 720)}<figcaption>{caption}</figcaption>"
            parts.append(f"<figure>{figure}</figure>")
    parts.append("</div><h2>Image sheets</h2>")
    for mode in ("ao", "pt"):
        path = os.path.join(plots, f"sheet_{mode}.png")
        if f"sheet_{mode}.png" in drawn:
            parts.append(f"<h3>{mode.upper()}</h3>{img(path, out, 1250)}")
    return parts


RUNS_HEADER = ("<h2>Every run</h2><table><tr><th>run</th><th>exact</th><th>LOD</th>"
               "<th>reference</th><th>difference</th><th>box fetches exact / LOD</th>"
               "<th>rel. fetches</th><th>LOD relMSE vs ref</th><th>exact relMSE vs ref</th></tr>")


def html_run_row(r, out):
    """One run: its images, heatmaps and figures, linking its stats.json."""
    link = html.escape(os.path.relpath(run_path(r, "stats.json"), out))
    heatmaps = img(run_path(r, "heatmap_box_exact.png"), out, 120) + img(
        run_path(r, "heatmap_box_lod.png"), out, 120)
    cells = [f"<a href='{link}'>{html.escape(r['run_dir'])}</a>",
             img(run_path(r, "exact.png"), out, 160), img(run_path(r, "lod.png"), out, 160),
             img(run_path(r, "reference.png"), out, 160),
             img(run_path(r, "difference.png"), out, 160), heatmaps,
             fmt(r["relative_node_reads"]), with_ci(r, "lod_ref_relmse"),
             with_ci(r, "exact_ref_relmse")]
    return "<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>"


def index_html(rows, plots, out, runtime, preset, whys, drawn, phases=None):
    """index.html: the headline, the plots (DRAWN of them), the image sheets and every run."""
    parts = html_headline(rows, out, runtime, preset, whys, phases) + html_plots(plots, drawn,
                                                                                 out)
    parts.append(RUNS_HEADER)
    order = sorted(rows, key=lambda r: (r["scene"], r["mode"], r["ao_length"] or 0, r["spp"],
                                        r["angle"]))
    parts += [html_run_row(r, out) for r in order]
    parts.append("</table></body></html>")
    return "\n".join(parts)


def add_report_arguments(cli):
    """The options that say what a report names beside its tables (this script's and
    scripts/study_report.py's)."""
    cli.add_argument("--runtime", type=float, default=0.0, metavar="SECONDS",
                     help="the study's wall time, printed when given")
    cli.add_argument("--preset", default="default", metavar="NAME",
                     help="the study preset named in the report (default: default)")
    cli.add_argument("--visits", metavar="DIR",
                     help="a folder of `bvhsim visits --out` runs, one per subfolder")
    cli.add_argument("--steps", metavar="STEPS.json",
                     help="scripts/study's own steps ({name: wall seconds}), for the phase table")


def command_line():
    cli = parser(__doc__)
    cli.add_argument("tables", nargs="+", metavar="TABLE.json",
                     help="`bvhsim sweep` tables (table.json), one or more")
    cli.add_argument("--plots", required=True, metavar="DIR",
                     help="the folder of scripts/plot_study.py's plots (linked, not read)")
    cli.add_argument("--out", required=True, metavar="DIR", help="the folder for the report")
    add_report_arguments(cli)
    return cli


def report_files(tables, plots, out, runtime, preset, visits, steps=None, timed=None):
    """{file name: text} of the report of TABLES in OUT, and rows.json's rows. TIMED: wall
    times of the report's own work ({"plots": s}), beside the study's phases."""
    rows = load_rows(tables)
    whys = load_whys(visits)
    phases = {**load_phases(tables, steps), **(timed or {})}
    files = {"summary.md": summary_markdown(rows, runtime, preset, whys, phases),
             "headline.md": markdown_table(COMPACT_HEADER, compact_rows(rows)) + "\n",
             "index.html": index_html(rows, plots, out, runtime, preset, whys,
                                      drawn_plots(plots, tables), phases)}
    return files, rows


def write_report(files, rows, out):
    """The report's files into OUT, each whole."""
    os.makedirs(out, exist_ok=True)
    for name, text in files.items():
        write_text(os.path.join(out, name), text)
    write_json(os.path.join(out, "rows.json"), rows, indent=1, newline=False)


def main():
    cli = command_line()
    args = cli.parse_args()
    try:
        files, rows = report_files(args.tables, args.plots, args.out, args.runtime, args.preset,
                                   args.visits, args.steps)
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as error:
        return input_error(cli.prog, error)
    try:
        write_report(files, rows, args.out)
    except OSError as error:
        return input_error(cli.prog, error)
    print(files["summary.md"])
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "make_report.py"))
