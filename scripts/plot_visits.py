#!/usr/bin/env python3
"""Pictures and an HTML page of a `bvhsim visits` report (visits.json) only.

  depth.png       fetches by BVH depth, box and triangle stacked, exact beside LOD, and the
                  fetches the extension saves at each depth
  fetches.png     fetches per ray (log scale), one line per ray outcome, exact and LOD
  ratio.png       the LOD size-test ratio |d| / (2|c| tan T + 2w) of every child the LOD test
                  examined (accepted below 1)
  index.html      the why line, the totals and the tables, linking the pictures

Reads:  visits.json, written by `bvhsim visits --out DIR` (docs/visits.md), which runs this
        script as `plot_visits.py DIR/visits.json --out DIR`.
Writes: the files above into --out, each to NAME.partial and renamed, so a failed run leaves
        no half file. The same report gives the same bytes (no timestamp or version in the
        PNGs). Matplotlib's non-interactive Agg backend: no display needed.
"""
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from atomic_output import atomic_open, checked_main, write_text  # noqa: E402
from script_cli import input_error, parser  # noqa: E402

RUNS = ("exact", "lod")
OUTCOMES = ("hit_both", "miss_both", "miss_to_hit", "hit_to_miss", "unpaired")
# No timestamp or version in the PNGs: the same report gives the same bytes.
PNG_METADATA = {"Software": None}


def save(fig, out, name):
    """Writes FIG as OUT/NAME (PNG) whole and closes it."""
    with atomic_open(os.path.join(out, name), "wb") as f:
        fig.savefig(f, format="png", dpi=100, metadata=PNG_METADATA)
    plt.close(fig)


def runs_of(report):
    """The runs the report holds, exact before lod."""
    return [r for r in RUNS if r in report]


def draw_fetches_by_depth(ax, report):
    """Box fetches (holding the origin or not) and triangle fetches by depth, run beside run."""
    runs = runs_of(report)
    width = 0.8 / len(runs)
    for k, run in enumerate(runs):
        rows = report[run]["by_depth"]
        x = [row["depth"] + (k - (len(runs) - 1) / 2) * width for row in rows]
        box = [row["box_instructions"] for row in rows]
        inside = [row["origin_inside_instructions"] for row in rows]
        tri = [row["tri_instructions"] for row in rows]
        ax.bar(x, inside, width, label=f"{run}: box, holds origin", color=f"C{2 * k}")
        ax.bar(x, [b - i for b, i in zip(box, inside)], width, bottom=inside,
               label=f"{run}: box, origin outside", color=f"C{2 * k}", alpha=0.55)
        ax.bar(x, tri, width, bottom=box, label=f"{run}: triangle", color=f"C{2 * k + 1}")
    ax.set_title("node fetches by BVH depth")
    ax.set_xlabel("depth (root = 0)")
    ax.legend(fontsize=7)


def draw_savings_by_depth(ax, report):
    """The fetches the extension saves by depth, and the accepted proxies (when the report
    has a lod run beside an exact one)."""
    if "lod" in report and "box_instructions_saved" in report["lod"]["by_depth"][0]:
        rows = report["lod"]["by_depth"]
        depth = [row["depth"] for row in rows]
        box_saved = [row["box_instructions_saved"] for row in rows]
        tri_saved = [row["tri_instructions_saved"] for row in rows]
        ax.bar(depth, box_saved, 0.8, label="box fetches saved")
        ax.bar(depth, tri_saved, 0.8, bottom=box_saved, label="triangle fetches saved")
        proxies = [row["proxies"] for row in rows]
        twin = ax.twinx()
        twin.plot(depth, proxies, "k.-", label="accepted proxies")
        twin.set_ylabel("accepted proxies")
        ax.legend(fontsize=7, loc="upper left")
    ax.set_title("fetches saved by the extension, by depth")
    ax.set_xlabel("depth (root = 0)")


def plot_depth(report, out):
    """depth.png: fetches by depth, and what the extension saves there."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4))
    draw_fetches_by_depth(axes[0], report)
    draw_savings_by_depth(axes[1], report)
    fig.tight_layout()
    save(fig, out, "depth.png")


def plot_fetch_histogram(report, out):
    """fetches.png: rays by fetches per ray, a line per run and outcome."""
    fig, ax = plt.subplots(figsize=(8, 4))
    for k, run in enumerate(runs_of(report)):
        for j, outcome in enumerate(OUTCOMES):
            pairs = report[run]["by_outcome"][outcome]["instruction_histogram"]
            if not pairs:
                continue
            style = "-" if run == "lod" else "--"
            ax.step([p[0] for p in pairs], [p[1] for p in pairs], style, where="mid",
                    color=f"C{j}", label=f"{run}: {outcome}")
    ax.set_yscale("log")
    ax.set_xlabel("node fetches per ray")
    ax.set_ylabel("rays")
    ax.set_title("fetches per ray by outcome")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, out, "fetches.png")


def plot_ratio(report, out):
    """ratio.png: the LOD size-test ratio of every child the LOD test examined."""
    fig, ax = plt.subplots(figsize=(8, 4))
    run = report.get("lod")
    if run is not None:
        hist = run["accepted"]["candidate_ratio_histogram"]
        edges, counts = hist["edges"], hist["counts"]
        ax.stairs(counts, edges, fill=True, alpha=0.6, label="examined children")
        ax.axvline(1.0, color="k", linestyle=":", label="acceptance threshold")
        ax.set_xscale("log")
        ax.legend(fontsize=8)
    ax.set_xlabel("|d| / (2|c| tan T + 2w)")
    ax.set_ylabel("children")
    ax.set_title("LOD size-test ratio (accepted below 1)")
    fig.tight_layout()
    save(fig, out, "ratio.png")


def table(headers, rows):
    """An HTML table, each cell through fmt."""
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in headers)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(fmt(c))}</td>" for c in row) + "</tr>"
                   for row in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def fmt(value):
    """A cell: 4 significant digits for a float, empty for null."""
    if isinstance(value, float):
        return f"{value:.4g}"
    return "" if value is None else str(value)


def ray_type_table(rays):
    """Rays by type: count, misses, changed outcomes and the fetches per ray."""
    rows = []
    for k, v in rays["by_ray_type"].items():
        per_ray = v["instructions_per_ray"]
        rows.append([k, v["count"], v["miss_fraction"], v["miss_instruction_share"],
                     (v["changed_outcome"] or {}).get("count"), per_ray["mean"], per_ray["p50"],
                     per_ray["p90"], per_ray["p99"], per_ray["max"]])
    return table(["type", "count", "miss fraction", "miss fetch share", "changed",
                  "mean fetches", "p50", "p90", "p99", "max"], rows)


def keyed_table(first, items, keys):
    """A table of {name: {key: value}}: the name under FIRST, then KEYS."""
    return table([first] + keys, [[k] + [v.get(x) for x in keys] for k, v in items])


OUTCOME_KEYS = ["rays", "ray_fraction", "box_instructions", "tri_instructions", "proxies",
                "instruction_share", "box_instructions_saved", "tri_instructions_saved",
                "saving_share"]
DEPTH_KEYS = ["depth", "box_instructions", "tri_instructions", "origin_inside_instructions",
              "proxies", "lod_tests", "proxy_passes", "coverage_reads", "box_instructions_saved",
              "tri_instructions_saved"]
GROUP_KEYS = ["rays", "box_instructions", "tri_instructions", "proxies", "miss_fraction",
              "box_instructions_saved", "tri_instructions_saved"]
ACCEPTED_STATS = ["count", "mean", "min", "p10", "p50", "p90", "p99", "max"]
ACCEPTED_QUANTITIES = ("depth", "diagonal", "distance", "ratio", "parent_ratio", "triangles")
HOT_NODE_KEYS = ["node", "kind", "depth", "box_diagonal", "triangles", "instructions",
                 "instruction_share"]


def run_tables(name, run):
    """The tables of one run (exact or lod)."""
    t = {k: v for k, v in run["totals"].items() if "fetch" not in k}  # not the deprecated names
    parts = [f"<h2>{name}</h2>", table(list(t.keys()), [list(t.values())]),
             "<h3>rays by type</h3>", ray_type_table(run["rays"]),
             "<h3>by outcome</h3>", keyed_table("outcome", run["by_outcome"].items(), OUTCOME_KEYS),
             "<h3>by depth</h3>",
             table(DEPTH_KEYS, [[row.get(k) for k in DEPTH_KEYS] for row in run["by_depth"]])]
    for group in ("by_ray_type", "by_bounce"):
        parts.append(f"<h3>{group.replace('_', ' ')}</h3>")
        parts.append(keyed_table(group[3:], run[group].items(), GROUP_KEYS))
    acc = run["accepted"]
    parts.append(f"<h3>accepted proxies ({acc['count']})</h3>")
    parts.append(table(["quantity"] + ACCEPTED_STATS,
                       [[q] + [acc[q].get(s) for s in ACCEPTED_STATS]
                        for q in ACCEPTED_QUANTITIES]))
    parts.append("<h3>hot nodes</h3>")
    parts.append(table(HOT_NODE_KEYS, [[n.get(k) for k in HOT_NODE_KEYS]
                                       for n in run["hot_nodes"]]))
    return "\n".join(parts)


def write_html(report, out):
    """index.html: the why line, the source, the pictures and every run's tables."""
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>bvhsim visits</title>",
             "<style>body{font-family:sans-serif;max-width:1200px}table{border-collapse:"
             "collapse;margin:6px 0}td,th{border:1px solid #bbb;padding:2px 6px;"
             "text-align:right}</style></head><body>",
             "<h1>Node-visit statistics</h1>",
             f"<p><b>Why:</b> {html.escape(report.get('why', ''))}</p>",
             f"<pre>{html.escape(json.dumps(report.get('source', {}), indent=1))}</pre>",
             "<p><img src='depth.png' alt='fetches by depth'><br>"
             "<img src='fetches.png' alt='fetches per ray'> "
             "<img src='ratio.png' alt='size-test ratio'></p>"]
    for run in runs_of(report):
        parts.append(run_tables(run, report[run]))
    parts.append("</body></html>\n")
    write_text(os.path.join(out, "index.html"), "\n".join(parts))


def read_report(path):
    """The visits.json at PATH; ValueError when it holds neither an exact nor a lod run."""
    with open(path, encoding="utf-8") as f:
        report = json.load(f)
    if not isinstance(report, dict) or not runs_of(report):
        raise ValueError("no exact or lod run in the report")
    return report


def write_all(report, out):
    """The pictures, then the page."""
    os.makedirs(out, exist_ok=True)
    plot_depth(report, out)
    plot_fetch_histogram(report, out)
    plot_ratio(report, out)
    write_html(report, out)


def main():
    cli = parser(__doc__)
    cli.add_argument("report", metavar="visits.json",
                     help="visits.json written by bvhsim visits --out")
    cli.add_argument("--out", required=True, metavar="DIR",
                     help="folder for the pictures and index.html")
    args = cli.parse_args()
    try:
        report = read_report(args.report)
    except (OSError, ValueError) as error:
        return input_error(cli.prog, error, args.report)
    try:
        write_all(report, args.out)
    except OSError as error:
        return input_error(cli.prog, error)
    except (ValueError, KeyError, TypeError, AttributeError, IndexError) as error:
        return input_error(cli.prog, error, args.report)  # a report without what it needs
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "plot_visits.py"))
