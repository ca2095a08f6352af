"""A tiny speed-against-error study, as `bvhsim sweep` and `bvhsim visits` write it, with
errors chosen so that every break-even case has a known answer.

Writes (write_study): DIR/study/ao/table.json, DIR/study/pt/table.json and
DIR/visits/tiny_ao30/why.json. No images: the scripts only link them, or leave a panel empty.

Every curve's LOD renders cost what the exact ones cost at each spp (1000 full-GPU cycles per
spp), so the LOD error at each exact point is measured, not interpolated:
  AO T=10         exact 1, 0.5, 0.25, 0.125 (spp 1, 2, 4, 8); LOD 2, 1, 0.5, 0.25: exact
                  lower throughout, < 1000
  AO T=30         exact 1 / spp; LOD 0.8, 0.6, 0.5, 0.45: crossing measured between spp 1, 2
  AO T=0          LOD = exact (no curve in the headline)
  PT T=10 exact   exact 1, 0.5 (spp 1, 2); LOD 0.5, 0.2: LOD lower throughout, and the fit's
                  bias floor is 2 x 0.2 - 0.5 < 0: no break-even
  PT T=30 deeper  exact 1, 0.5; LOD 0.45, 0.25: the fit LOD = 0.05 + 400 / C meets
                  exact = 1000 / C at C = (1000 - 400) / 0.05 = 12000
The AO rows name a lod_bias render (relMSE 0.3 at 64 spp), which neither AO curve's break-even
needs (both are measured); the PT rows name none, so their floors are fitted to the curves
(study_pareto_test.py gives a PT curve a bias render: its floor is then the measured one).
AO rows are at AO lengths 0.5, 1 (the middle: the headline's) and 2; lengths 0.5 and 2 have
T=30 at spp 4 only. The headline reads AO at spp 4 (measured, though 8 is too) and PT at spp 2
(the largest); it sorts PT T=30 deeper before PT T=10 exact (shadow cone before angle).
"""
import json
import math
import os

from script_runner import import_scripts

import_scripts()
import schema_check  # noqa: E402
import study_tables  # noqa: E402

COST_PER_SPP = 1000.0
AO_SPPS = (1, 2, 4, 8)
PT_SPPS = (1, 2)
WHY = "LOD proxies replace 40 % of the box fetches of AO rays <at T=30>"
# The measured crossing of AO T=30: the log error ratio log(exact / LOD) is log(1 / 0.8) at
# spp 1 and log(0.5 / 0.6) at spp 2, linear in log cost in between: it is 0 at this cost.
_RATIO_1, _RATIO_2 = math.log(1 / 0.8), math.log(0.5 / 0.6)
AO30_CROSSING = COST_PER_SPP * 2 ** (_RATIO_1 / (_RATIO_1 - _RATIO_2))
PT_DEEPER_CROSSING = (1000 - 400) / 0.05

# angle -> figures of the LOD run against the exact one (the headline's columns)
FIGURES = {
    0.0: {"relative_node_reads": 1.0, "relative_cycles": 1.0, "relative_cycles_min": 1.0,
          "relative_cycles_max": 1.0, "total_over_balanced_lod": 1.0},
    10.0: {"relative_node_reads": 0.8, "relative_cycles": 0.9, "relative_cycles_min": 0.85,
           "relative_cycles_max": 0.95, "total_over_balanced_lod": 1.1},
    30.0: {"relative_node_reads": 0.6, "relative_cycles": 0.8, "relative_cycles_min": 0.75,
           "relative_cycles_max": 0.85, "total_over_balanced_lod": 1.3},
}
# (mode, angle, shadow cone) -> the LOD renderer's relMSE against the reference per spp
LOD_ERRORS = {("ao", 0.0, None): (1.0, 0.5, 0.25, 0.125),
              ("ao", 10.0, None): (2.0, 1.0, 0.5, 0.25),
              ("ao", 30.0, None): (0.8, 0.6, 0.5, 0.45), ("pt", 10.0, "exact"): (0.5, 0.2),
              ("pt", 30.0, "deeper"): (0.45, 0.25)}


def run_dir(mode, angle, spp, ao_length, shadow):
    length = f"_L{ao_length:g}" if ao_length else ""
    return f"runs/tiny_{mode}{length}_S{spp}_T{angle:g}" + (f"_{shadow}" if shadow else "")


def row(mode, angle, spp, lod_error, ao_length=None, shadow=None):
    """One table row: exact error 1 / spp, LOD error LOD_ERROR, the rest fixed figures."""
    ao = mode == "ao"
    r = {"scene": "tiny", "view": "A", "mode": mode, "angle": angle, "ao_length": ao_length,
         "spp": spp, "width": 16, "height": 8, "tan_angle": math.tan(math.radians(angle)),
         "shadow_cone": shadow, "relative_node_reads_ao": 0.5 if ao else None,
         "relative_cycles_ao": 0.7 if ao else None, "relative_time": 0.9,
         "ao_miss_fraction": 0.005 if ao else None, "bound_lod": "latency",
         "flip_mean": 0.1, "relmse": 0.05, "noise_flip_mean": 0.2, "noise_relmse": 0.5,
         "reference_spp": 64 if ao else 32, "seeds": 3,
         "exact_ref_relmse": 1.0 / spp, "exact_ref_relmse_ci95": 0.02,
         "lod_ref_relmse": lod_error, "lod_ref_relmse_ci95": 0.03,
         "exact_ref_flip_mean": 0.2, "exact_ref_flip_mean_ci95": 0.01,
         "lod_ref_flip_mean": 0.25, "lod_ref_flip_mean_ci95": None,
         "exact_ref_mean_bias": 0.001, "exact_ref_mean_bias_ci95": 0.002,
         "lod_ref_mean_bias": -0.05, "lod_ref_mean_bias_ci95": 0.01,
         "lod_bias_spp": 64, "lod_bias_relmse": 0.3, "lod_bias_mean_bias": -0.04,
         "full_gpu_cycles_exact": COST_PER_SPP * spp, "full_gpu_cycles_lod": COST_PER_SPP * spp,
         "node_reads_exact": 100 * spp, "node_reads_lod": 80 * spp,
         "run_dir": run_dir(mode, angle, spp, ao_length, shadow)}
    r.update(FIGURES[angle])
    for old, new in study_tables.RENAMED_COLUMNS.items():  # as the sweep writes both names
        if new in r:
            r[old] = r[new]
    return r


def ao_rows():
    rows = []
    for angle in (0.0, 10.0, 30.0):
        errors = LOD_ERRORS[("ao", angle, None)]
        rows += [row("ao", angle, spp, e, ao_length=1.0) for spp, e in zip(AO_SPPS, errors)]
    rows += [row("ao", 30.0, 4, 0.5, ao_length=length) for length in (0.5, 2.0)]
    return rows


def pt_rows():
    rows = []
    for angle, shadow in ((10.0, "exact"), (30.0, "deeper")):
        errors = LOD_ERRORS[("pt", angle, shadow)]
        rows += [row("pt", angle, spp, e, shadow=shadow) for spp, e in zip(PT_SPPS, errors)]
    return [dict(r, **NO_BIAS_RENDER) for r in rows]


# The columns of a row whose sweep ran without --bias-spp.
NO_BIAS_RENDER = {"lod_bias_spp": None, "lod_bias_relmse": None, "lod_bias_mean_bias": None}


def write_json(path, value):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(value, f, indent=1)


def schema_row_fields():
    """SweepRow's fields in column order, from docs/schema.json: {name: JSON Schema node}."""
    schema = schema_check.load_schema()
    return schema["$defs"]["SweepRow"]["properties"]


def complete(r):
    """R with every other column of the schema as a table has it: null where it may be, else a
    zero of its type; in column order."""
    zero = {"integer": 0, "number": 0.0, "string": "", "boolean": False}
    out = {}
    for name, node in schema_row_fields().items():
        types = [option["type"] for option in node.get("anyOf", [node])]
        out[name] = r[name] if name in r else (None if "null" in types else zero[types[0]])
    return out


BASE_SETTINGS = {"mode": "ao", "width": 16, "height": 8, "spp": 1, "seed": 1,
                 "angle_degrees": 30.0, "small_angle_degrees": 3.0, "origin_offset": 1e-4}


def write_table(path, rows, mode="ao"):
    """A table.json of ROWS, completed to every column, as `bvhsim sweep` writes it."""
    write_json(path, {"backend": "cpu", "threads": 1,
                      "base_settings": dict(BASE_SETTINGS, mode=mode),
                      "columns": list(schema_row_fields()), "rows": [complete(r) for r in rows]})


def write_study(folder):
    """Writes the study into FOLDER; returns {"ao", "pt"} (the tables) and "visits"."""
    paths = {"ao": os.path.join(folder, "study", "ao", "table.json"),
             "pt": os.path.join(folder, "study", "pt", "table.json"),
             "visits": os.path.join(folder, "visits")}
    for mode, rows in (("ao", ao_rows()), ("pt", pt_rows())):
        write_table(paths[mode], rows, mode)
    write_json(os.path.join(paths["visits"], "tiny_ao30", "why.json"), {"why": WHY})
    return paths
