#!/usr/bin/env python3
"""Reduces Google Benchmark's JSON to out/bench/summary.json: one stable key per speed target,
each {"ratio", "target", "numerator", "denominator", "unit"}, ratio oriented so
that higher is better. Reads JSON only.

With --readme FILE, the Markdown table of the summary (speed_table) also replaces the lines
between README_BEGIN and README_END in FILE (written to a temporary file, then renamed)."""
import json
import os
import sys

TIMING_TARGET = 20e6  # simulated lane instructions per second per core
BUILD_TARGET = 1e6    # BVH build triangles per second on two cores
BUILD_VS_EMBREE_TARGET = 0.75  # BVH build triangles/s over Embree's scene build on the same triangles


def rates(benchmarks):
    """name -> items per second (real time), for successful runs."""
    out = {}
    for b in benchmarks:
        if b.get("error_occurred") or "items_per_second" not in b:
            continue
        out[b["run_name"] if "run_name" in b else b["name"]] = b["items_per_second"]
    return out


def find(rate_table, prefix):
    for name, value in rate_table.items():
        if name.startswith(prefix):
            return value
    return None


def entry(numerator, denominator, target, unit):
    if numerator is None or denominator is None or denominator == 0:
        return {"ratio": None, "target": target, "numerator": numerator, "denominator": denominator, "unit": unit}
    return {"ratio": numerator / denominator, "target": target, "numerator": numerator,
            "denominator": denominator, "unit": unit}


README_BEGIN = "<!-- speed table: scripts/bench_summary.py --readme README.md -->"
README_END = "<!-- end of speed table -->"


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
    lines = [f"Measured by `scripts/bench` on {machine.get('cpus', '?')} CPUs, {machine.get('date', '?')}.",
             "",
             "| key | numerator | denominator | unit | ratio | target | met |",
             "|---|---|---|---|---|---|---|"]
    for key, e in summary.items():
        if key.startswith("_"):
            continue
        target = e.get("target")
        ratio = e.get("ratio")
        met = "-" if target is None or ratio is None else ("yes" if ratio >= target else "no")
        lines.append(f"| `{key}` | {number(e.get('numerator'))} | {number(e.get('denominator'))} | "
                     f"{e.get('unit', '')} | {number(ratio)} | {number(target)} | {met} |")
    return "\n".join(lines) + "\n"


def replace_readme_table(readme_path, table):
    """Puts `table` between the markers of readme_path; raises ValueError without them."""
    with open(readme_path) as f:
        text = f.read()
    begin = text.find(README_BEGIN)
    end = text.find(README_END)
    if begin < 0 or end < begin:
        raise ValueError(f"{readme_path}: no speed table markers ({README_BEGIN} ... {README_END})")
    text = text[:begin + len(README_BEGIN)] + "\n" + table + text[end:]
    tmp = readme_path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, readme_path)


def main(benchmarks_path, summary_path, readme_path=None):
    with open(benchmarks_path) as f:
        data = json.load(f)
    r = rates(data["benchmarks"])
    cores = data["context"].get("num_cpus", os.cpu_count() or 1)
    summary = {}
    for scene in ("loft", "city", "courtyard"):
        for threads in ("1", "all"):
            cpu = find(r, f"Traversal/cpu/{scene}/ao/threads:{threads}")
            embree = find(r, f"Traversal/embree/{scene}/ao/threads:{threads}")
            summary[f"cpu_vs_embree_ao_{scene}_threads_{threads}"] = entry(cpu, embree, 0.35, "rays/s")
        opencl = find(r, f"Traversal/opencl/{scene}/ao/threads:all")
        cpu_all = find(r, f"Traversal/cpu/{scene}/ao/threads:all")
        summary[f"opencl_vs_cpu_ao_{scene}"] = entry(opencl, cpu_all, 1.0, "rays/s")
    timing = find(r, "TimingModel/")
    summary["timing_model_lane_instructions_per_core"] = entry(
        timing, TIMING_TARGET, 1.0,
        "simulated lane instructions/s/core (single-threaded model)")
    build = find(r, "BvhBuild/bvhsim/loft")
    summary["bvh_build_triangles_per_second"] = entry(build, BUILD_TARGET, 1.0, "triangles/s")
    summary["bvh_build_vs_embree"] = entry(build, find(r, "BvhBuild/embree/loft"), BUILD_VS_EMBREE_TARGET,
                                           "triangles/s")
    summary["bvh_build_vs_embree_city"] = entry(find(r, "BvhBuild/bvhsim/city"), find(r, "BvhBuild/embree/city"),
                                                BUILD_VS_EMBREE_TARGET, "triangles/s")
    for kind in ("write", "read", "replay"):
        summary[f"trace_{kind}_instructions_per_second"] = entry(find(r, f"Trace/{kind}"), 1.0, None, "instructions/s")
    summary["_machine"] = {"cpus": cores, "date": data["context"].get("date")}
    tmp = summary_path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    os.replace(tmp, summary_path)
    if readme_path:
        replace_readme_table(readme_path, speed_table(summary))


if __name__ == "__main__":
    args = sys.argv[1:]
    readme = None
    if "--readme" in args:
        at = args.index("--readme")
        if at + 1 >= len(args):
            sys.exit("bench_summary.py: --readme needs a file")
        readme = args[at + 1]
        del args[at:at + 2]
    if len(args) != 2:
        sys.exit("usage: bench_summary.py BENCHMARKS_JSON SUMMARY_JSON [--readme FILE]")
    try:
        main(args[0], args[1], readme)
    except (OSError, ValueError, KeyError) as error:
        sys.exit(f"bench_summary.py: {error}")
