"""The Pareto front of error against modeled cost (docs/study.md §3): per scene, view, mode, AO
length and node format (a panel), one point per LOD configuration the study ran (LOD policy x
spread angle x shadow cone) and one for the exact renderer; which points another beats on
both cost and error, and the cheapest point within each error budget. No simulator logic.

A module of scripts/plot_study.py and scripts/make_report.py, no command line of its own.
Reads:  nothing (the rows of study_tables.load_rows).
Writes: nothing.
"""
import html
import math

from report_format import fmt, html_table, markdown_table, paragraph, with_ci
from study_tables import DEFAULT_POLICY, format_of, headline_spp, policy_of, view_of

# The cost axes: a point's figure, LOD / exact (the exact renderer is 1 on both).
COSTS = {"cycles": "modeled full-GPU cycles, LOD / exact",
         "fetches": "node fetches of AO rays (PT: of every ray), LOD / exact"}
# The error axes: the lod_bias render against the converged reference (the error more samples
# do not remove) and the images at the panel's headline spp (4 when measured).
ERRORS = {"bias_relmse": "relMSE of the lod_bias render",
          "bias_flip": "FLIP of the lod_bias render", "relmse": "relMSE at the headline spp"}
# The fronts: (cost, error) pairs, each point dominated or not on each; the plot draws the
# first three, the table lists all four.
FRONTS = [("cycles", "bias_relmse"), ("cycles", "relmse"), ("fetches", "bias_relmse"),
          ("cycles", "bias_flip")]
# The error budgets: these multiples of the exact point's error on each axis.
BUDGET_FACTORS = (1.0, 1.25, 1.5, 2.0, 4.0)
EXACT = "exact"


def panel_key(row):
    """What the points of one front share: scene, view, mode, AO length, node formats."""
    return (row["scene"], view_of(row), row["mode"], row.get("ao_length") or 0, format_of(row))


def panel_title(key):
    """'loft room AO L=1.61' (and the formats when they are not radv's)."""
    scene, view, mode, length, formats = key
    text = f"{scene}{' ' + view if view else ''} {mode.upper()}"
    text += f" L={length:.3g}" if length else ""
    return text + (f" {formats}" if formats != "radv" else "")


def point_label(policy, angle, shadow):
    """policy@T, with a shadow cone other than exact: 'paper@30 deeper'."""
    text = f"{policy}@{angle:g}"
    return text + (f" {shadow}" if shadow and shadow != "exact" else "")


def lod_point(row):
    """The LOD point of ROW (the row at its panel's headline spp)."""
    policy, shadow = policy_of(row), row.get("shadow_cone") or ""
    fetches = row.get("relative_node_reads_ao")
    return {"label": point_label(policy, row["angle"], shadow), "policy": policy,
            "angle": row["angle"], "shadow_cone": shadow, "exact": False,
            "cycles": row.get("relative_cycles"), "cycles_min": row.get("relative_cycles_min"),
            "cycles_max": row.get("relative_cycles_max"),
            "fetches": fetches if fetches is not None else row.get("relative_node_reads"),
            "bias_relmse": row.get("lod_bias_relmse"), "bias_flip": row.get("lod_bias_flip_mean"),
            "relmse": row.get("lod_ref_relmse"), "relmse_ci95": row.get("lod_ref_relmse_ci95"),
            "bias_estimated": False}


def exact_noise_at(rows, spp):
    """The relMSE an exact render at SPP would measure: alpha / SPP, alpha the geometric mean of
    relMSE x spp over the exact renders of ROWS (the Monte Carlo noise of an unbiased renderer
    falls as 1 / spp); None without exact errors against the reference."""
    products = {r["spp"]: r["exact_ref_relmse"] * r["spp"] for r in rows
                if r.get("exact_ref_relmse") and r["exact_ref_relmse"] > 0}
    if not products or not spp:
        return None
    return math.exp(sum(math.log(p) for p in products.values()) / len(products)) / spp


def exact_point(rows, at_spp):
    """The exact renderer's point: cost 1 on both axes, its error at the headline spp (AT_SPP,
    the rows at that spp) and, on the bias axis, the noise an exact render at the bias spp
    would hold (estimated from its 1 / spp curve: it has no bias render)."""
    first = at_spp[0]
    bias_spp = next((r["lod_bias_spp"] for r in rows if r.get("lod_bias_spp")), None)
    return {"label": EXACT, "policy": EXACT, "angle": None, "shadow_cone": "", "exact": True,
            "cycles": 1.0, "cycles_min": None, "cycles_max": None, "fetches": 1.0,
            "bias_relmse": exact_noise_at(rows, bias_spp), "bias_flip": None,
            "relmse": first.get("exact_ref_relmse"),
            "relmse_ci95": first.get("exact_ref_relmse_ci95"), "bias_estimated": True}


def panel_points(rows):
    """[exact point, LOD points in (policy, shadow cone, angle) order] of one panel's ROWS, each
    LOD configuration read at the panel's headline spp (one without it is left out)."""
    spp = headline_spp(rows)
    at_spp = [r for r in rows if r["spp"] == spp]
    lod = sorted(at_spp, key=lambda r: (policy_of(r) != DEFAULT_POLICY, policy_of(r),
                                         r.get("shadow_cone") or "", r["angle"]))
    points = [exact_point(rows, at_spp)] + [lod_point(r) for r in lod]
    for p in points:
        p["spp"] = spp
        p["bias_spp"] = next((r["lod_bias_spp"] for r in rows if r.get("lod_bias_spp")), None)
    return points


def dominated_flags(pairs):
    """For each (cost, error) pair, whether another pair is no worse on both and better on one
    (equal pairs do not dominate each other); None for a None pair (not on this front)."""
    flags = []
    for i, p in enumerate(pairs):
        if p is None:
            flags.append(None)
            continue
        flags.append(any(q is not None and j != i and q[0] <= p[0] and q[1] <= p[1] and q != p
                         for j, q in enumerate(pairs)))
    return flags


def front_pairs(points, cost, error):
    """(cost, error) of each point, None where the point has no figure on either axis."""
    return [(p[cost], p[error]) if p[cost] is not None and p[error] is not None else None
            for p in points]


def mark_dominated(points):
    """Each point gains "dominated": {(cost, error): True, False or None} over FRONTS."""
    for p in points:
        p["dominated"] = {}
    for cost, error in FRONTS:
        for p, flag in zip(points, dominated_flags(front_pairs(points, cost, error))):
            p["dominated"][(cost, error)] = flag
    return points


def cheapest_within(points, cost, error, budget):
    """The point of least COST whose ERROR is at most BUDGET (at equal cost the lower error,
    then the first); None when no point is within it."""
    within = [p for p in points if p[cost] is not None and p[error] is not None
              and p[error] <= budget]
    return min(within, key=lambda p: (p[cost], p[error]), default=None)


def budgets(points, cost="cycles", errors=("bias_relmse", "relmse")):
    """[(factor, {error: (budget, cheapest point or None)})] for each of BUDGET_FACTORS: the
    budget is the factor times the exact point's error on that axis."""
    exact = points[0]
    out = []
    for factor in BUDGET_FACTORS:
        answers = {}
        for error in errors:
            if exact[error] is None:
                answers[error] = (None, None)
                continue
            budget = factor * exact[error]
            answers[error] = (budget, cheapest_within(points, cost, error, budget))
        out.append((factor, answers))
    return out


def series(points):
    """{(policy, shadow cone): [LOD points by angle]}: the lines of a panel, one per policy
    (and shadow cone), in the panel's order."""
    lines = {}
    for p in points:
        if not p["exact"]:
            lines.setdefault((p["policy"], p["shadow_cone"]), []).append(p)
    for items in lines.values():
        items.sort(key=lambda p: p["angle"])
    return lines


def fronts(rows):
    """{panel key: points with "dominated"} of the rows with errors against a reference, in
    panel order; a panel with no LOD point is left out."""
    panels = {}
    for r in rows:
        if r.get("exact_ref_relmse") is not None or r.get("lod_bias_relmse") is not None:
            panels.setdefault(panel_key(r), []).append(r)
    out = {}
    for key in sorted(panels):
        points = panel_points(panels[key])
        if len(points) > 1:
            out[key] = mark_dominated(points)
    return out


# The report's tables (make_report.py): every point, then the cheapest point per budget.
SHORT = {"cycles": "cycles", "fetches": "fetches", "bias_relmse": "bias relMSE",
         "bias_flip": "bias FLIP", "relmse": "relMSE"}
POINTS_HEADER = (["panel", "point", "policy", "T (deg)", "shadow rays", "rel. cycles [band]",
                  "rel. fetches AO (PT: all)", "lod_bias relMSE (spp)", "lod_bias FLIP",
                  "relMSE ± 95 % (spp)"] +
                 [f"dominated ({SHORT[c]}, {SHORT[e]})" for c, e in FRONTS])
BUDGET_ERRORS = ("bias_relmse", "relmse")
BUDGET_HEADER = (["panel", "budget"] +
                 [h for e in BUDGET_ERRORS for h in (f"{SHORT[e]} at most",
                                                     f"cheapest for {SHORT[e]} (rel. cycles)")])
EXPLANATION = paragraph(f"""One point per LOD configuration the study ran (label policy@T, with
    the shadow cone for path tracing; rows without a lod_policy column are the paper's rule)
    and one for the exact renderer, per scene, view, mode (AO length, node formats), drawn in
    pareto.png. Costs are LOD / exact: the modeled full-GPU cycles (in
    brackets the band over the timing model's sensitivity parameters) and the node fetches of
    the AO rays (path tracing: of every ray). Errors are against the converged reference: the
    lod_bias render's relMSE and FLIP, and the relMSE at the headline spp with its 95 %
    interval over the seeds. The exact renderer has no bias render: its bias relMSE (est.) is
    the noise an exact render at that spp would hold, a / spp from its measured relMSE x spp,
    and it has no FLIP figure. A point is dominated on a front (cost, error) when another
    point is no worse on both and better on one (on the means; equal points do not dominate
    each other). Budgets: {', '.join(f'{f:g}' for f in BUDGET_FACTORS)} times the exact
    point's error on each axis; the cheapest point in modeled cycles within each (the exact
    renderer is within every budget of its relMSE, so that column always has an answer).""")


def cycles_band_of(p):
    text = fmt(p["cycles"])
    if p["cycles_min"] is not None and p["cycles_max"] is not None:
        text += f" [{fmt(p['cycles_min'])}–{fmt(p['cycles_max'])}]"
    return text


def point_cells(key, p):
    """One line of POINTS_HEADER."""
    bias = fmt(p["bias_relmse"])
    if p["bias_relmse"] is not None:
        bias = (f"~{bias} ({p['bias_spp']}, est.)" if p["bias_estimated"]
                else f"{bias} ({p['bias_spp']})")
    flags = [fmt(p["dominated"][front]) for front in FRONTS]
    return [panel_title(key), p["label"], p["policy"],
            "-" if p["angle"] is None else f"{p['angle']:g}", p["shadow_cone"] or "-",
            cycles_band_of(p), fmt(p["fetches"]), bias, fmt(p["bias_flip"]),
            f"{with_ci(p, 'relmse')} ({p['spp']})"] + flags


def budget_cells(key, factor, answers):
    """One line of BUDGET_HEADER."""
    cells = [panel_title(key), f"{factor:g} x exact"]
    for error in BUDGET_ERRORS:
        budget, best = answers[error]
        cells.append(fmt(budget))
        cells.append("n/a" if budget is None else "none within" if best is None
                     else f"{best['label']} ({fmt(best['cycles'])})")
    return cells


def report_tables(rows):
    """(points table rows, budget table rows) of every front of ROWS; ([], []) without one."""
    points, within = [], []
    for key, items in fronts(rows).items():
        points += [point_cells(key, p) for p in items]
        within += [budget_cells(key, factor, answers)
                   for factor, answers in budgets(items, "cycles", BUDGET_ERRORS)]
    return points, within


def pareto_markdown(rows):
    """summary.md's Pareto section (lines); none without a front."""
    points, within = report_tables(rows)
    if not points:
        return []
    return ["## Pareto front: error against modeled cost", "", EXPLANATION, "",
            markdown_table(POINTS_HEADER, points), "",
            "The cheapest point within each error budget (x the exact renderer's error):", "",
            markdown_table(BUDGET_HEADER, within), ""]


def pareto_html(rows):
    """index.html's Pareto section (parts); none without a front."""
    points, within = report_tables(rows)
    if not points:
        return []
    return ["<h2>Pareto front: error against modeled cost</h2>",
            f"<p>{html.escape(EXPLANATION)}</p>",
            html_table(POINTS_HEADER, points),
            "<p>The cheapest point within each error budget (x the exact renderer's "
            "error):</p>",
            html_table(BUDGET_HEADER, within)]
