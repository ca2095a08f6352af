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


# The sweep columns whose names call counts of instructions and reads "fetches", and the
# correctly named column `bvhsim sweep` writes beside each (docs/cli.md §2; the old ones are
# deprecated in docs/schema.json). Tables written before the new names carry only the old.
RENAMED_COLUMNS = {
    "box_fetches_exact": "box_instructions_exact",
    "tri_fetches_exact": "tri_instructions_exact",
    "fetches_exact": "node_reads_exact",
    "box_fetches_lod": "box_instructions_lod",
    "tri_fetches_lod": "tri_instructions_lod",
    "range_fetches_lod": "range_reads_lod",
    "fetches_lod": "node_reads_lod",
    "relative_fetches": "relative_node_reads",
    "fetches_ao_exact": "node_reads_ao_exact",
    "fetches_ao_lod": "node_reads_ao_lod",
    "relative_fetches_ao": "relative_node_reads_ao",
}


def with_new_names(row):
    """ROW (a copy) with every renamed column under its new name, read from the old one where
    the table predates it."""
    row = dict(row)
    for old, new in RENAMED_COLUMNS.items():
        if new not in row and old in row:
            row[new] = row[old]
    return row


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
    return [with_new_names(row) for row in rows]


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


def format_of(row):
    """The row's node formats ('radv' before formats existed)."""
    return row.get("bvh_format") or "radv"


# The LOD policy of rows that name none (tables from before `bvhsim sweep --policies`): the
# paper's acceptance rule, the default of `--lod-policy`.
DEFAULT_POLICY = "paper"


def policy_of(row):
    """The row's LOD policy: its `lod_policy` column (the policy's canonical name with its
    parameters, e.g. `coverage:miss=pass`), `paper` when the row has none."""
    return row.get("lod_policy") or DEFAULT_POLICY


def series_key(row):
    """What one curve shares: scene, view, mode, AO length, shadow cone, then the node formats
    when they or the policy are not the defaults, then the LOD policy when it is not `paper`
    (so that the keys of today's tables stay as they were)."""
    key = (row["scene"], view_of(row), row["mode"], row.get("ao_length") or 0,
           row.get("shadow_cone") or "")
    if format_of(row) != "radv" or policy_of(row) != DEFAULT_POLICY:
        key += (format_of(row),)
    if policy_of(row) != DEFAULT_POLICY:
        key += (policy_of(row),)
    return key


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
    is sized to each frame's work, so its own cycles do not grow with spp), else node reads."""
    if all(r.get("full_gpu_cycles_exact") is not None and r.get("full_gpu_cycles_lod") is not None
           for r in rows):
        return "full_gpu_cycles"
    return "node_reads"


def curve_points(items, cost, run, metric):
    """[(cost, error, ci95)] of RUN (exact or lod) of one curve's rows."""
    return [(r[f"{cost}_{run}"], r[f"{run}_ref_{metric}"], r.get(f"{run}_ref_{metric}_ci95"))
            for r in items]


def curves(rows, metric="relmse"):
    """{(series_key, angle): {"exact": [(cost, error, ci95)], "lod": [...], "cost":
    "full_gpu_cycles" or "node_reads", "spp": [...], "bias": (spp, error) of the lod_bias render
    or None}}, points sorted by spp, from the rows that carry errors against a reference."""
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
            "bias": bias_point(items, metric),
        }
    return result


def bias_point(items, metric):
    """(spp, error) of the curve's lod_bias render (the LOD renderer at many samples against
    the reference; every row of the curve names the same render), None without one."""
    for r in items:
        if r.get(f"lod_bias_{metric}") is not None and r.get("lod_bias_spp"):
            return (r["lod_bias_spp"], r[f"lod_bias_{metric}"])
    return None


def _log_interp(points, x):
    """log-log interpolation of y at x on (x, y) points sorted by x; None outside their range."""
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        if x0 <= x <= x1 and x0 > 0 and x1 > 0 and y0 > 0 and y1 > 0:
            if x1 == x0:
                return y0
            f = (math.log(x) - math.log(x0)) / (math.log(x1) - math.log(x0))
            return math.exp(math.log(y0) + f * (math.log(y1) - math.log(y0)))
    return None


# A floor at or below this share of the LOD curve's largest error is no floor: rounding in the
# fit, not a bias.
NO_FLOOR = 1e-9


def _line(xs, ys):
    """The least-squares line y = p + q x: (p, q); q = 0 when the xs are all equal."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    q = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else 0.0
    return my - q * mx, q


def _cost_line(points):
    """(c0, c1): a renderer's cost c0 + c1 x spp, fitted on its [(spp, cost, error)] (a frame
    has fixed costs, so cost is not spp times a constant); proportional when the fit does not
    rise with spp."""
    c0, c1 = _line([s for s, _, _ in points], [c for _, c, _ in points])
    if c1 > 0:
        return c0, c1
    return 0.0, sum(c / s for s, c, _ in points) / len(points)


def _floor(lod, bias):
    """The LOD model error = floor + beta / spp: {"floor": "measured" | "fitted", "value",
    "beta"} (with "noise": beta / its spp, the noise the bias render still holds, when
    measured). BIAS (spp, error) is the lod_bias render: the curve is fitted through it, and
    the floor is its error less that noise; without it both are fitted to the curve."""
    if bias is None:
        value, beta = _line([1.0 / s for s, _, _ in lod], [e for _, _, e in lod])
        return {"floor": "fitted", "value": value, "beta": beta}
    spp, error = bias
    us = [1.0 / s - 1.0 / spp for s, _, _ in lod]
    vs = [e - error for _, _, e in lod]
    suu = sum(u * u for u in us)
    beta = sum(u * v for u, v in zip(us, vs)) / suu if suu > 0 else 0.0
    return {"floor": "measured", "value": error - beta / spp, "beta": beta,
            "noise": beta / spp}


def _crossing(exact, lod, floor, start):
    """The cost from START (the last cost where the measured curves have LOD lower) where the
    exact model error (alpha / spp) falls to the LOD model's (FLOOR); each renderer's spp at a
    cost from its cost line. None when the model never crosses."""
    alpha = math.exp(sum(math.log(e * s) for s, _, e in exact) / len(exact))
    (e0, e1), (l0, l1) = _cost_line(exact), _cost_line(lod)

    def lod_lower(cost):  # log(exact error) - log(LOD error) at COST
        s_exact, s_lod = max((cost - e0) / e1, 1e-300), max((cost - l0) / l1, 1e-300)
        lod_error = floor["value"] + floor["beta"] / s_lod
        return math.inf if lod_error <= 0 else math.log(alpha / s_exact) - math.log(lod_error)

    low = start
    if lod_lower(low) <= 0:
        return low  # the model crosses at once: just beyond that cost
    high = 2 * low
    for _ in range(200):
        if lod_lower(high) <= 0:
            break
        low, high = high, 2 * high
    else:
        return None
    for _ in range(100):  # bisection in log cost
        middle = math.sqrt(low * high)
        low, high = (middle, high) if lod_lower(middle) > 0 else (low, middle)
    return high


def break_even(curve):
    """The cost beyond which the exact renderer's error is below the LOD renderer's.
    {"cost": C or None, "how": "measured" | "extrapolated" | "exact lower throughout" |
    "lod lower throughout" (no crossing measured, and the model finds no positive LOD floor) |
    "none" (fewer than two points), "floor": "measured" | "fitted" | "none" (the LOD floor
    the extrapolation used: the lod_bias render's error less its noise, one fitted to the
    curve, or none when no extrapolation was made), "floor_value", and with a measured floor
    "bias" ((spp, error) of the lod_bias render) and "noise"}.
    The extrapolation models error = alpha / spp for exact and floor + beta / spp for LOD,
    each renderer's cost a straight line in spp (docs/study.md §2)."""
    points = {run: sorted((s, c, e) for s, (c, e, _) in zip(curve["spp"], curve[run])
                          if c and e and e > 0) for run in ("exact", "lod")}
    exact, lod = points["exact"], points["lod"]
    result = {"cost": None, "how": "none", "floor": "none", "floor_value": None}
    if len(exact) < 2 or len(lod) < 2:
        return result
    measured, lod_lower_to = _measured_break_even(sorted((c, e) for _, c, e in exact),
                                                  sorted((c, e) for _, c, e in lod))
    if measured is not None:
        return dict(result, **measured)
    floor = _floor(lod, curve.get("bias"))
    result.update(floor=floor["floor"], floor_value=floor["value"])
    if floor["floor"] == "measured":
        result.update(bias=curve["bias"], noise=floor["noise"])
    crossing = None
    if floor["value"] > NO_FLOOR * max(e for _, _, e in lod):
        crossing = _crossing(exact, lod, floor, lod_lower_to)
    if crossing is None:
        return dict(result, how="lod lower throughout")
    return dict(result, cost=crossing, how="extrapolated")


def _measured_break_even(exact, lod):
    """({"cost", "how"} where the measured curves say it, else None; the last exact cost at
    which the measured LOD error is lower (the first exact cost when none is measured)), from
    (cost, error) points sorted by cost: exact lower at its first point, or a crossing
    between two."""
    # Where both curves are measured: the sign of log(exact) - log(lod) at the exact points.
    diffs = []
    for c, e in exact:
        lod_error = _log_interp(lod, c)
        if lod_error is not None:
            diffs.append((c, math.log(e) - math.log(lod_error)))
    if diffs and diffs[0][1] < 0:
        return {"cost": diffs[0][0], "how": "exact lower throughout"}, None
    for (c0, d0), (c1, d1) in zip(diffs, diffs[1:]):
        if d0 >= 0 > d1:
            f = d0 / (d0 - d1)
            cost = math.exp(math.log(c0) + f * (math.log(c1) - math.log(c0)))
            return {"cost": cost, "how": "measured"}, None
    return None, diffs[-1][0] if diffs else exact[0][0]


def break_even_by_row(rows, metric="relmse"):
    """{(series_key, angle): break_even result} for every curve of the rows."""
    return {key: break_even(curve) for key, curve in curves(rows, metric).items()}


def tail_dominated(row):
    value = row.get("total_over_balanced_lod")
    return value is not None and value > TAIL_DOMINATED
