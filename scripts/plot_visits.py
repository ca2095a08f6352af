#!/usr/bin/env python3
"""Pictures and an HTML page of a `bvhsim visits` report (visits.json) only.

  depth.png       fetches by BVH depth, box and triangle stacked, exact beside LOD, and the
                  fetches the extension saves at each depth
  fetches.png     fetches per ray (log scale), one line per ray outcome, exact and LOD
  ratio.png       the LOD size-test ratio |d| / (2|c| tan T + 2w) of every child the LOD test
                  examined (accepted below 1)
  index.html      the why line, the totals and the tables, linking the pictures

Every file is written to NAME.partial and renamed, so a failed run leaves no half file.

Usage: plot_visits.py DIR/visits.json --out DIR
"""
import argparse
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RUNS = ("exact", "lod")
OUTCOMES = ("hit_both", "miss_both", "miss_to_hit", "hit_to_miss", "unpaired")
# No timestamp or version in the PNGs: the same report gives the same bytes.
PNG_METADATA = {"Software": None}


def save(fig, out, name):
    path = os.path.join(out, name)
    with open(path + ".partial", "wb") as f:
        fig.savefig(f, format="png", dpi=100, metadata=PNG_METADATA)
    plt.close(fig)
    os.replace(path + ".partial", path)


def runs_of(report):
    return [r for r in RUNS if r in report]


def plot_depth(report, out):
    runs = runs_of(report)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4))
    width = 0.8 / len(runs)
    for k, run in enumerate(runs):
        rows = report[run]["by_depth"]
        x = [row["depth"] + (k - (len(runs) - 1) / 2) * width for row in rows]
        box = [row["box_fetches"] for row in rows]
        inside = [row["origin_inside_fetches"] for row in rows]
        tri = [row["tri_fetches"] for row in rows]
        axes[0].bar(x, inside, width, label=f"{run}: box, holds origin", color=f"C{2 * k}")
        axes[0].bar(x, [b - i for b, i in zip(box, inside)], width, bottom=inside,
                    label=f"{run}: box, origin outside", color=f"C{2 * k}", alpha=0.55)
        axes[0].bar(x, tri, width, bottom=box, label=f"{run}: triangle", color=f"C{2 * k + 1}")
    axes[0].set_title("node fetches by BVH depth")
    axes[0].set_xlabel("depth (root = 0)")
    axes[0].legend(fontsize=7)
    if "lod" in report and "box_fetches_saved" in report["lod"]["by_depth"][0]:
        rows = report["lod"]["by_depth"]
        depth = [row["depth"] for row in rows]
        box_saved = [row["box_fetches_saved"] for row in rows]
        tri_saved = [row["tri_fetches_saved"] for row in rows]
        axes[1].bar(depth, box_saved, 0.8, label="box fetches saved")
        axes[1].bar(depth, tri_saved, 0.8, bottom=box_saved, label="triangle fetches saved")
        proxies = [row["proxies"] for row in rows]
        twin = axes[1].twinx()
        twin.plot(depth, proxies, "k.-", label="accepted proxies")
        twin.set_ylabel("accepted proxies")
        axes[1].legend(fontsize=7, loc="upper left")
    axes[1].set_title("fetches saved by the extension, by depth")
    axes[1].set_xlabel("depth (root = 0)")
    fig.tight_layout()
    save(fig, out, "depth.png")


def plot_fetch_histogram(report, out):
    fig, ax = plt.subplots(figsize=(8, 4))
    for k, run in enumerate(runs_of(report)):
        for j, outcome in enumerate(OUTCOMES):
            pairs = report[run]["by_outcome"][outcome]["fetch_histogram"]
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
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in headers)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(fmt(c))}</td>" for c in row) + "</tr>"
                   for row in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def fmt(value):
    if isinstance(value, float):
        return f"{value:.4g}"
    return "" if value is None else str(value)


def run_tables(name, run):
    parts = [f"<h2>{name}</h2>"]
    t = run["totals"]
    parts.append(table(list(t.keys()), [list(t.values())]))
    rays = run["rays"]
    parts.append("<h3>rays by type</h3>")
    parts.append(table(["type", "count", "miss fraction", "miss fetch share", "changed",
                        "mean fetches", "p50", "p90", "p99", "max"],
                       [[k, v["count"], v["miss_fraction"], v["miss_fetch_share"],
                         (v["changed_outcome"] or {}).get("count"),
                         v["fetches_per_ray"]["mean"], v["fetches_per_ray"]["p50"],
                         v["fetches_per_ray"]["p90"], v["fetches_per_ray"]["p99"],
                         v["fetches_per_ray"]["max"]] for k, v in rays["by_ray_type"].items()]))
    parts.append("<h3>by outcome</h3>")
    keys = ["rays", "ray_fraction", "box_fetches", "tri_fetches", "proxies", "fetch_share",
            "box_fetches_saved", "tri_fetches_saved", "saving_share"]
    parts.append(table(["outcome"] + keys,
                       [[o] + [v.get(k) for k in keys] for o, v in run["by_outcome"].items()]))
    parts.append("<h3>by depth</h3>")
    keys = ["depth", "box_fetches", "tri_fetches", "origin_inside_fetches", "proxies",
            "box_fetches_saved", "tri_fetches_saved"]
    parts.append(table(keys, [[row.get(k) for k in keys] for row in run["by_depth"]]))
    for group in ("by_ray_type", "by_bounce"):
        keys = ["rays", "box_fetches", "tri_fetches", "proxies", "miss_fraction",
                "box_fetches_saved", "tri_fetches_saved"]
        parts.append(f"<h3>{group.replace('_', ' ')}</h3>")
        parts.append(table([group[3:]] + keys,
                           [[k] + [v.get(x) for x in keys] for k, v in run[group].items()]))
    acc = run["accepted"]
    parts.append(f"<h3>accepted proxies ({acc['count']})</h3>")
    stats = ["count", "mean", "min", "p10", "p50", "p90", "p99", "max"]
    parts.append(table(["quantity"] + stats,
                       [[q] + [acc[q].get(s) for s in stats]
                        for q in ("depth", "diagonal", "distance", "ratio", "parent_ratio",
                                  "triangles")]))
    parts.append("<h3>hot nodes</h3>")
    keys = ["node", "kind", "depth", "box_diagonal", "triangles", "fetches", "fetch_share"]
    parts.append(table(keys, [[n.get(k) for k in keys] for n in run["hot_nodes"]]))
    return "\n".join(parts)


def write_html(report, out):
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
    path = os.path.join(out, "index.html")
    with open(path + ".partial", "w", encoding="utf-8") as f:
        f.write("\n".join(parts))
    os.replace(path + ".partial", path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", help="visits.json written by bvhsim visits --out")
    parser.add_argument("--out", required=True, help="folder for the pictures and index.html")
    args = parser.parse_args()
    try:
        with open(args.report, encoding="utf-8") as f:
            report = json.load(f)
        if not runs_of(report):
            raise ValueError("no exact or lod run in the report")
    except (OSError, ValueError) as error:
        print(f"plot_visits.py: {args.report}: {error}", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    plot_depth(report, args.out)
    plot_fetch_histogram(report, args.out)
    plot_ratio(report, args.out)
    write_html(report, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
