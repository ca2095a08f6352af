#!/usr/bin/env python3
"""Reduces Google Benchmark's JSON to one stable key per speed target.

Reads:  BENCHMARKS.json, Google Benchmark's --benchmark_out JSON (scripts/bench writes
        out/bench/benchmarks.json).
Writes: SUMMARY.json (out/bench/summary.json), written whole: per target
        {"ratio", "target", "numerator", "denominator", "unit"}, the ratio oriented so that
        higher is better (null where a benchmark did not run), and "_machine" {"cpus", "date"}.
        With --readme FILE, also the Markdown table of the summary between FILE's speed-table
        markers (README_BEGIN ... README_END), written whole.
"""
import json
import os
import sys

from atomic_output import checked_main, write_json, write_text
from script_cli import input_error, parser

TIMING_TARGET = 20e6  # simulated lane instructions per second per core
BUILD_TARGET = 1e6  # BVH build triangles per second on two cores
BUILD_VS_EMBREE_TARGET = 0.75  # BVH build triangles/s over Embree's on the same triangles
FRAME_SECONDS_LIMIT = 3.0  # a 1920x1080 AO frame timed, exact and LOD, end to end
FRAME_BYTES_LIMIT = 600e6  # its peak resident memory (600 MB, decimal)
SECONDS_PER_UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
README_BEGIN = "<!-- speed table: scripts/bench_summary.py --readme README.md -->"
README_END = "<!-- end of speed table -->"


def rates(benchmarks):
    """name -> items per second (real time), for successful runs. With repetitions
    (--benchmark_repetitions=N) the median of a benchmark's repetitions, else its one run."""
    out, medians = {}, {}
    for b in benchmarks:
        if b.get("error_occurred") or "items_per_second" not in b:
            continue
        name = b["run_name"] if "run_name" in b else b["name"]
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = b["items_per_second"]
        elif name not in out:
            out[name] = b["items_per_second"]
    out.update(medians)
    return out


def find(rate_table, prefix):
    """The rate of the first benchmark whose name starts with PREFIX, or None."""
    for name, value in rate_table.items():
        if name.startswith(prefix):
            return value
    return None


def entry(numerator, denominator, target, unit):
    """One target: numerator / denominator, or a null ratio when either is missing."""
    missing = numerator is None or denominator is None or denominator == 0
    return {"ratio": None if missing else numerator / denominator, "target": target,
            "numerator": numerator, "denominator": denominator, "unit": unit}


def traversal_entries(r):
    """cpu against Embree (one thread and all) and opencl against cpu, AO, per scene."""
    summary = {}
    for scene in ("loft", "city", "courtyard"):
        for threads in ("1", "all"):
            cpu = find(r, f"Traversal/cpu/{scene}/ao/threads:{threads}")
            embree = find(r, f"Traversal/embree/{scene}/ao/threads:{threads}")
            summary[f"cpu_vs_embree_ao_{scene}_threads_{threads}"] = entry(
                cpu, embree, 0.35, "rays/s")
        opencl = find(r, f"Traversal/opencl/{scene}/ao/threads:all")
        cpu_all = find(r, f"Traversal/cpu/{scene}/ao/threads:all")
        summary[f"opencl_vs_cpu_ao_{scene}"] = entry(opencl, cpu_all, 1.0, "rays/s")
    return summary


def model_entries(r):
    """The timing model, the BVH build and the trace writer, reader and replay."""
    summary = {"timing_model_lane_instructions_per_core": entry(
        find(r, "TimingModel/loft/ao/"), TIMING_TARGET, 1.0,
        "simulated lane instructions/s/core (single-threaded model)")}
    build = find(r, "BvhBuild/bvhsim/loft")
    summary["bvh_build_triangles_per_second"] = entry(build, BUILD_TARGET, 1.0, "triangles/s")
    summary["bvh_build_vs_embree"] = entry(build, find(r, "BvhBuild/embree/loft"),
                                           BUILD_VS_EMBREE_TARGET, "triangles/s")
    summary["bvh_build_vs_embree_city"] = entry(find(r, "BvhBuild/bvhsim/city"),
                                                find(r, "BvhBuild/embree/city"),
                                                BUILD_VS_EMBREE_TARGET, "triangles/s")
    for kind in ("write", "read", "replay"):
        summary[f"trace_{kind}_instructions_per_second"] = entry(
            find(r, f"Trace/{kind}"), 1.0, None, "instructions/s")
    return summary


def frame_entries(benchmarks):
    """The 1080p AO frame timed end to end: each limit over the measured value (wall time of
    the benchmark's manual time, peak memory of its max_rss_bytes counter; with repetitions,
    their medians), so higher is better and 1 is the limit."""
    summary = {}
    for scene in ("loft", "courtyard"):
        runs = [b for b in benchmarks if not b.get("error_occurred") and
                b.get("run_name", b.get("name", "")).startswith(f"TimingFrame/{scene}/")]
        medians = [b for b in runs if b.get("aggregate_name") == "median"]
        run = (medians or [b for b in runs if b.get("run_type") != "aggregate"] or [None])[0]
        seconds = None if run is None else run["real_time"] * SECONDS_PER_UNIT[run["time_unit"]]
        peak = None if run is None else run.get("max_rss_bytes")
        summary[f"timing_frame_1080p_{scene}_seconds"] = entry(
            FRAME_SECONDS_LIMIT, seconds, 1.0, "s: limit / wall time")
        summary[f"timing_frame_1080p_{scene}_memory"] = entry(
            FRAME_BYTES_LIMIT, peak, 1.0, "bytes: limit / peak resident")
    return summary


def summarize(data):
    """The summary of one Google Benchmark JSON document."""
    r = rates(data["benchmarks"])
    summary = traversal_entries(r)
    summary.update(model_entries(r))
    summary.update(frame_entries(data["benchmarks"]))
    context = data["context"]
    summary["_machine"] = {"cpus": context.get("num_cpus", os.cpu_count() or 1),
                           "date": context.get("date")}
    return summary


def number(value):
    """A rate or ratio in three significant digits (M and k for large rates); - when missing."""
    if value is None:
        return "-"
    if abs(value) >= 1e6:
        return f"{value / 1e6:.3g} M"
    if abs(value) >= 1e4:
        return f"{value / 1e3:.3g} k"
    return f"{value:.3g}"


def speed_table(summary):
    """The summary as a Markdown table: one row per key, in the summary's order."""
    machine = summary.get("_machine", {})
    lines = [f"Measured by `scripts/bench` on {machine.get('cpus', '?')} CPUs, "
             f"{machine.get('date', '?')}.",
             "",
             "| key | numerator | denominator | unit | ratio | target | met |",
             "|---|---|---|---|---|---|---|"]
    for key, e in summary.items():
        if key.startswith("_"):
            continue
        target, ratio = e.get("target"), e.get("ratio")
        met = "-" if target is None or ratio is None else ("yes" if ratio >= target else "no")
        lines.append(f"| `{key}` | {number(e.get('numerator'))} | {number(e.get('denominator'))} "
                     f"| {e.get('unit', '')} | {number(ratio)} | {number(target)} | {met} |")
    return "\n".join(lines) + "\n"


def replace_readme_table(readme_path, table):
    """Puts TABLE between the markers of README_PATH (written whole); ValueError without them."""
    with open(readme_path, encoding="utf-8") as f:
        text = f.read()
    begin, end = text.find(README_BEGIN), text.find(README_END)
    if begin < 0 or end < begin:
        raise ValueError(f"{readme_path}: no speed table markers ({README_BEGIN} ... "
                         f"{README_END})")
    write_text(readme_path, text[:begin + len(README_BEGIN)] + "\n" + table + text[end:])


def main():
    cli = parser(__doc__)
    cli.add_argument("benchmarks", metavar="BENCHMARKS.json",
                     help="Google Benchmark's JSON output (--benchmark_out_format=json)")
    cli.add_argument("summary", metavar="SUMMARY.json", help="the summary to write")
    cli.add_argument("--readme", metavar="FILE",
                     help="also put the summary's table between FILE's speed-table markers")
    args = cli.parse_args()
    try:
        with open(args.benchmarks, encoding="utf-8") as f:
            summary = summarize(json.load(f))
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as error:
        return input_error(cli.prog, error, args.benchmarks)
    try:
        write_json(args.summary, summary)
        if args.readme:
            replace_readme_table(args.readme, speed_table(summary))
    except (OSError, ValueError) as error:
        return input_error(cli.prog, error)
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "bench_summary.py"))
