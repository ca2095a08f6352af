"""Reading the `bvhsim sweep` tables (table.json) the plots and the report use: row selection,
the equal-cost curves and their break-even cost. No simulator logic.

A module of scripts/plot_study.py and scripts/make_report.py, no command line of its own.
Reads:  the table.json files given to load_rows, each checked against the SweepTable shape of
        docs/schema.json (the columns, their units and meanings are registered there).
Writes: nothing.
"""
import hashlib
import json
import math
import os

import schema_check

# A run whose slowest resident slot takes this much longer than a balanced one is dominated by
# its tail of waves (total_over_balanced_lod, when the timing model reports it).
TAIL_DOMINATED = 1.25


def load_table(path):
    """The rows of one table.json; ValueError naming PATH when it is not a sweep table."""
    with open(path, encoding="utf-8") as f:
        try:
            table = json.load(f)
        except ValueError as error:
            raise ValueError(f"{path}: not JSON ({error})") from None
    rows = table.get("rows") if isinstance(table, dict) else None
    if not isinstance(rows, list) or not all(isinstance(row, dict) for row in rows):
        raise ValueError(f"{path}: not a `bvhsim sweep` table (no list of rows)")
    found = schema_check.check_document(schema_check.load_schema(), "table.json", table)
    if found:
        more = f" (and {len(found) - 1} more)" if len(found) > 1 else ""
        raise ValueError(f"{path}: not a `bvhsim sweep` table of this version: {found[0]}{more}")
    return rows


# plot_study.py's record of what it drew (in its --out folder): the tables' checksums and the
# pictures drawn from them, so that the report links only pictures of the tables it is given.
PLOTS_MANIFEST = "plots.json"


def tables_checksums(table_paths):
    """The sha256 of each table file, in the order given."""
    sums = []
    for path in table_paths:
        with open(path, "rb") as f:
            sums.append(hashlib.sha256(f.read()).hexdigest())
    return sums


def load_rows(table_paths):
    """All rows of the given table.json files; each row gains `table_dir` (its folder)."""
    rows = []
    for path in table_paths:
        for row in load_table(path):
            row = dict(row)
            row["table_dir"] = os.path.dirname(os.path.abspath(path))
            rows.append(row)
    return rows


def view_of(row):
    """The row's view name ('' before views existed)."""
    view = row.get("view")
    if isinstance(view, dict):
        return view.get("name") or ""
    return view or ""


def series_key(row):
    """What one curve shares: scene, view, mode, AO length, shadow cone."""
    return (row["scene"], view_of(row), row["mode"], row.get("ao_length") or 0,
            row.get("shadow_cone") or "")


def group(rows, *keys):
    """{(values of keys): [rows sorted by angle, then spp]}."""
    out = {}
    for row in rows:
        out.setdefault(tuple(row.get(k) for k in keys), []).append(row)
    for value in out.values():
        value.sort(key=lambda r: (r["angle"], r["ao_length"] or 0, r["spp"]))
    return out


def headline_spp(items):
    """The spp the headline reads: 4 when measured (the renderers' default), else the largest."""
    spps = sorted({r["spp"] for r in items})
    return 4 if 4 in spps else spps[-1]


def at_headline_spp(rows):
    """Per curve (series_key), the rows at its headline spp: one row per angle."""
    by_series = {}
    for row in rows:
        by_series.setdefault(series_key(row), []).append(row)
    keep = []
    for items in by_series.values():
        spp = headline_spp(items)
        keep += [r for r in items if r["spp"] == spp]
    return keep


def default_length_rows(rows):
    """AO rows at the middle AO length of their scene (the Fig. 6 cut), and every pt row."""
    keep = []
    for (scene, mode), items in group(rows, "scene", "mode").items():
        if mode != "ao":
            keep += items
            continue
        lengths = sorted({r["ao_length"] for r in items})
        middle = lengths[len(lengths) // 2]
        keep += [r for r in items if r["ao_length"] == middle]
    return keep


def run_path(row, name):
    """The path of file NAME of the row's run folder."""
    return os.path.join(row["table_dir"], row["run_dir"], name)


def cost_key(rows):
    """The cost axis: modeled cycles on the full GPU when every row has them (the renders' GPU
    is sized to each frame's work, so its own cycles do not grow with spp), else node fetches."""
    if all(r.get("full_gpu_cycles_exact") is not None and r.get("full_gpu_cycles_lod") is not None
           for r in rows):
        return "full_gpu_cycles"
    return "fetches"


def curve_points(items, cost, run, metric):
    """[(cost, error, ci95)] of RUN (exact or lod) of one curve's rows."""
    return [(r[f"{cost}_{run}"], r[f"{run}_ref_{metric}"], r.get(f"{run}_ref_{metric}_ci95"))
            for r in items]


def curves(rows, metric="relmse"):
    """{(series_key, angle): {"exact": [(cost, error, ci95)], "lod": [...], "cost":
    "full_gpu_cycles" or "fetches", "spp": [...]}}, points sorted by spp, from the rows that
    carry errors against a reference."""
    with_ref = [r for r in rows if r.get(f"exact_ref_{metric}") is not None]
    out = {}
    for row in with_ref:
        out.setdefault((series_key(row), row["angle"]), []).append(row)
    result = {}
    for key, items in out.items():
        items.sort(key=lambda r: r["spp"])
        cost = cost_key(items)
        result[key] = {
            "cost": cost,
            "spp": [r["spp"] for r in items],
            "exact": curve_points(items, cost, "exact", metric),
            "lod": curve_points(items, cost, "lod", metric),
        }
    return result


def _log_interp(points, x):
    """log-log interpolation of y at x on (x, y) points sorted by x; None outside their range."""
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        if x0 <= x <= x1 and x0 > 0 and x1 > 0 and y0 > 0 and y1 > 0:
            if x1 == x0:
                return y0
            f = (math.log(x) - math.log(x0)) / (math.log(x1) - math.log(x0))
            return math.exp(math.log(y0) + f * (math.log(y1) - math.log(y0)))
    return None


def _fit(exact, lod):
    """Monte Carlo model: exact error = a / C; LOD error = b + d / C (b: the bias that more samples
    do not remove). Returns the cost where they cross, or None when the LOD error has no
    positive floor or the exact curve is never below it."""
    a = math.exp(sum(math.log(e * c) for c, e in exact) / len(exact))
    xs = [1.0 / c for c, _ in lod]
    ys = [e for _, e in lod]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    d = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else 0.0
    b = my - d * mx
    if b <= 0 or a <= d:
        return None
    return (a - d) / b


def break_even(curve):
    """The cost beyond which the exact renderer's error is below the LOD renderer's.
    {"cost": C or None, "how": "measured" | "extrapolated" | "exact lower throughout" |
    "lod lower throughout" (no crossing measured, and the fit finds no positive LOD bias floor) |
    "none" (fewer than two points)}."""
    exact = [(c, e) for c, e, _ in curve["exact"] if c and e and e > 0]
    lod = [(c, e) for c, e, _ in curve["lod"] if c and e and e > 0]
    if len(exact) < 2 or len(lod) < 2:
        return {"cost": None, "how": "none"}
    exact.sort()
    lod.sort()
    # Where both curves are measured: the sign of log(exact) - log(lod) at the exact points.
    diffs = []
    for c, e in exact:
        lod_error = _log_interp(lod, c)
        if lod_error is not None:
            diffs.append((c, math.log(e) - math.log(lod_error)))
    if diffs and diffs[0][1] < 0:
        return {"cost": diffs[0][0], "how": "exact lower throughout"}
    for (c0, d0), (c1, d1) in zip(diffs, diffs[1:]):
        if d0 >= 0 > d1:
            f = d0 / (d0 - d1)
            cost = math.exp(math.log(c0) + f * (math.log(c1) - math.log(c0)))
            return {"cost": cost, "how": "measured"}
    crossing = _fit(exact, lod)
    if crossing is None:
        return {"cost": None, "how": "lod lower throughout"}
    return {"cost": crossing, "how": "extrapolated"}


def break_even_by_row(rows, metric="relmse"):
    """{(series_key, angle): break_even result} for every curve of the rows."""
    return {key: break_even(curve) for key, curve in curves(rows, metric).items()}


def tail_dominated(row):
    value = row.get("total_over_balanced_lod")
    return value is not None and value > TAIL_DOMINATED
