#!/usr/bin/env python3
"""The study report from `bvhsim sweep` tables and the plots: index.html and summary.md.

Usage: make_report.py TABLE.json [TABLE.json ...] --plots DIR --out DIR [--runtime SECONDS]
"""
import argparse
import datetime
import html
import json
import os

from study_tables import default_length_rows, load_rows, run_path


def fmt(value, digits=3):
    if value is None:
        return "n/a"
    if isinstance(value, float):
        return f"{value:.{digits}g}" if abs(value) < 1e-2 and value != 0 else f"{value:.{digits}f}"
    return str(value)


HEADER = ["scene", "mode", "T (deg)", "AO length", "rel. fetches", "rel. cycles", "rel. wave cycles", "rel. time", "mean FLIP", "relMSE",
          "noise FLIP", "noise relMSE", "proxies", "range fetches"]


def headline_rows(rows):
    out = []
    for r in sorted(default_length_rows(rows), key=lambda r: (r["scene"], r["mode"], r["angle"])):
        out.append([r["scene"], r["mode"], f"{r['angle']:g}", fmt(r["ao_length"]), fmt(r["relative_fetches"]),
                    fmt(r.get("relative_cycles")), fmt(r.get("relative_wave_cycles")),
                    fmt(r["relative_time"]), fmt(r["flip_mean"]), fmt(r["relmse"]), fmt(r["noise_flip_mean"]),
                    fmt(r["noise_relmse"]), str(r["proxies_lod"]), str(r["range_fetches_lod"])])
    return out


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def settings_line(rows):
    modes = {}
    for r in rows:
        modes.setdefault(r["mode"], f"{r['mode'].upper()} {r['width']}x{r['height']} pixels, {r['spp']} spp")
    return ("; ".join(modes.values()) + ". The LOD render uses the same random numbers as the exact one; the noise "
            "floor is the exact render against the exact render with another seed")


def write_markdown(rows, out, runtime):
    text = ["# bvhsim study: speed against error", "",
            f"Scene(s): {', '.join(sorted({r['scene'] for r in rows}))}. {settings_line(rows)}.",
            "Relative fetches = (box + triangle + proxy range fetches) LOD / exact, all ray types; relative cycles = "
            "the timing model's cycles (isa_model/timing, RDNA2-like defaults) of every traced batch's instruction "
            "streams, LOD / exact (the critical path: the last wave to finish); relative wave cycles = the modeled "
            "wave lifetimes summed, LOD / exact (the occupancy the waves cost); relative time = traversal wall time LOD / exact on this machine (noisy; fetches "
            "and modeled cycles are the stable measures).",
            "Errors are of the LOD image against the exact image; compare them with the noise floor.", "",
            markdown_table(HEADER, headline_rows(rows)), ""]
    if runtime:
        text.append(f"Study wall time: {runtime:.0f} s.")
    text.append(f"Generated {datetime.datetime.now().isoformat(timespec='seconds')}; full report: index.html.")
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(text) + "\n")


def img(path, out, width=None, title=""):
    rel = os.path.relpath(path, out)
    style = f' width="{width}"' if width else ""
    return f'<a href="{html.escape(rel)}"><img src="{html.escape(rel)}"{style} title="{html.escape(title)}"></a>'


def write_html(rows, plots, out, runtime):
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>bvhsim study</title><style>",
             "body{font-family:sans-serif;max-width:1300px;margin:1em auto;padding:0 1em}",
             "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;"
             "text-align:right}th{background:#eee}img{margin:2px}.row{display:flex;flex-wrap:wrap;gap:6px}"
             "figure{margin:0}figcaption{font-size:12px;color:#444}</style></head><body>",
             "<h1>Speed against error of the BVH LOD extension</h1>",
             f"<p>{html.escape(settings_line(rows))}. Relative fetches count box, triangle and proxy-range node "
             "fetches of every ray type. Time is traversal wall time on this machine (noisy).</p>"]
    if runtime:
        parts.append(f"<p>Study wall time: {runtime:.0f} s.</p>")
    parts.append("<h2>Headline</h2><table><tr>" + "".join(f"<th>{h}</th>" for h in HEADER) + "</tr>")
    for row in headline_rows(rows):
        parts.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>")
    parts.append("</table>")
    parts.append("<h2>Plots</h2><div class='row'>")
    for name, caption in [("speed_error.png", "error against cost, noise floor dashed"),
                          ("angle.png", "cost against spread angle (paper Fig. 6)"),
                          ("ao_length.png", "AO cost against ray length (paper Fig. 7)")]:
        path = os.path.join(plots, name)
        if os.path.exists(path):
            parts.append(f"<figure>{img(path, out, 620)}<figcaption>{caption}</figcaption></figure>")
    parts.append("</div><h2>Image sheets</h2>")
    for mode in ("ao", "pt"):
        path = os.path.join(plots, f"sheet_{mode}.png")
        if os.path.exists(path):
            parts.append(f"<h3>{mode.upper()}</h3>{img(path, out, 1250)}")
    parts.append("<h2>Every run</h2><table><tr><th>run</th><th>exact</th><th>LOD</th><th>difference</th>"
                 "<th>box fetches exact / LOD</th><th>rel. fetches</th><th>FLIP</th><th>relMSE</th></tr>")
    for r in sorted(rows, key=lambda r: (r["scene"], r["mode"], r["ao_length"] or 0, r["angle"])):
        cells = [html.escape(r["run_dir"]), img(run_path(r, "exact.png"), out, 160),
                 img(run_path(r, "lod.png"), out, 160), img(run_path(r, "difference.png"), out, 160),
                 img(run_path(r, "heatmap_box_exact.png"), out, 120) + img(run_path(r, "heatmap_box_lod.png"), out, 120),
                 fmt(r["relative_fetches"]), fmt(r["flip_mean"]), fmt(r["relmse"])]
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
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = load_rows(args.tables)
    write_markdown(rows, args.out, args.runtime)
    write_html(rows, args.plots, args.out, args.runtime)
    with open(os.path.join(args.out, "rows.json"), "w") as f:
        json.dump(rows, f, indent=1)
    print(open(os.path.join(args.out, "summary.md")).read())


if __name__ == "__main__":
    main()
