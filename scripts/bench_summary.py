#!/usr/bin/env python3
"""Reduces Google Benchmark's JSON to out/bench/summary.json: one stable key per speed target,
each {"ratio", "target", "numerator", "denominator", "unit"}, ratio oriented so
that higher is better. Reads JSON only."""
import json
import os
import sys

TIMING_TARGET = 20e6  # simulated lane instructions per second per core
BUILD_TARGET = 1e6    # BVH build triangles per second on two cores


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


def main(benchmarks_path, summary_path):
    with open(benchmarks_path) as f:
        data = json.load(f)
    r = rates(data["benchmarks"])
    cores = data["context"].get("num_cpus", os.cpu_count() or 1)
    summary = {}
    for scene in ("loft", "city"):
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
    summary["bvh_build_vs_embree"] = entry(build, find(r, "BvhBuild/embree/loft"), None, "triangles/s")
    for kind in ("write", "read", "replay"):
        summary[f"trace_{kind}_instructions_per_second"] = entry(find(r, f"Trace/{kind}"), 1.0, None, "instructions/s")
    summary["_machine"] = {"cpus": cores, "date": data["context"].get("date")}
    tmp = summary_path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    os.replace(tmp, summary_path)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
