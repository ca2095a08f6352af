"""Where the study's wall time goes: the phases of its sweeps (`bvhsim sweep` writes
phases.json beside each table, render/phase_clock.h) and the steps of scripts/study around them
(its --steps file), as table rows for the report (make_report.py). Wall times vary from run to
run and machine to machine; they never enter a figure of the tables.

Reads:  phases.json beside each sweep's table.json, and scripts/study's steps.json.
Writes: nothing (make_report.py writes the report).
"""
import json
import os

# Each sweep phase's key, as phases.json spells it, and its name in the report. The last three
# run inside the phases above them, so they are not added to the total.
SWEEP_PHASES = [("scene_and_bvh", "scene and BVH"), ("references", "references"),
                ("exact_renders", "exact renders (and noise floor)"),
                ("lod_bias", "LOD bias renders"), ("lod_renders", "LOD renders"),
                ("reports", "run reports (errors, images, FLIP)")]
INNER_PHASES = [("timing_model", "of which: timing model"),
                ("sensitivity", "of which: sensitivity band"),
                ("flip", "of which: FLIP")]
# scripts/study's own steps (its --steps JSON), besides the sweeps themselves, and the report's
# plots (timed by study_report.py as it draws them; the rest of the report step is the pages).
STUDY_STEPS = [("ao_sweep", "the AO sweep, whole"),
               ("pt_sweep", "the path-tracing sweep, whole"), ("visits", "node-visit reports"),
               ("plots", "plots (the report's)")]


def load_phases(tables, steps_path):
    """{key: seconds}: the sweeps' phases summed over TABLES' phases.json files (those that
    exist) and the steps of STEPS_PATH (when given); {} when there are none."""
    phases = {}
    for table in tables:
        path = os.path.join(os.path.dirname(os.path.abspath(table)), "phases.json")
        if os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                for key, seconds in json.load(f).items():
                    phases[key] = phases.get(key, 0.0) + float(seconds)
    if steps_path:
        with open(steps_path, encoding="utf-8") as f:
            for key, seconds in json.load(f).items():
                phases[key] = phases.get(key, 0.0) + float(seconds)
    return phases


def phase_rows(phases, runtime):
    """[(phase, seconds, share of the study's wall time)] in the study's order."""
    def row(key, name):
        seconds = phases[key]
        share = f"{100 * seconds / runtime:.0f} %" if runtime else "n/a"
        return (name, f"{seconds:.1f}", share)
    names = SWEEP_PHASES + INNER_PHASES + STUDY_STEPS
    return [row(key, name) for key, name in names if key in phases]


PHASE_HEADER = ("phase", "wall s", "of the study")
