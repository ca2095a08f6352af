"""The study's cycles per bounce (docs/study.md): for each path-tracing headline row (headline
spp, T > 0), the LOD frame's cycles over the exact frame's for each bounce's dispatches (bounce
b: its camera or continuation rays and their shadow rays), from the sweep rows'
relative_cycles_bounce* columns. The paper reports that "as the ray traverses deeper the
improvement is more significant (about 2x)"; this table is the model's answer to it. Empty when
the study ran no timed path tracing.

Reads: the study's table rows (study_tables.load_rows). Writes: nothing; make_report.py puts
the table (header BOUNCES_HEADER) into summary.md and index.html."""

from report_format import fmt, section_html, section_markdown
from study_formats import angle_cell
from study_tables import at_headline_spp, format_of, view_of

BOUNCE_COLUMNS = ["relative_cycles_bounce0", "relative_cycles_bounce1",
                  "relative_cycles_bounce2", "relative_cycles_bounce3",
                  "relative_cycles_bounce4plus"]
BOUNCES_HEADER = ["scene", "view", "T", "shadow rays", "node format", "rel. cycles (frame)",
                  "bounce 0", "bounce 1", "bounce 2", "bounce 3", "bounce 4+",
                  "deepest / frame saving"]


def saving_ratio(row):
    """How many times the frame's saving (1 - relative cycles) the deepest timed bounce's is:
    the paper's "about 2x" (deeper segments against the whole frame) as a ratio of savings;
    None where the frame saves nothing."""
    known = [row.get(c) for c in BOUNCE_COLUMNS if row.get(c) is not None]
    frame = row.get("relative_cycles")
    if not known or frame is None or frame >= 1.0:
        return None
    return (1.0 - known[-1]) / (1.0 - frame)


def bounce_rows(rows):
    """The table's rows: timed path-tracing rows at their headline spp, T > 0, in table order."""
    picked = [r for r in at_headline_spp([r for r in rows if r["mode"] == "pt"])
              if r["angle"] != 0 and r.get("relative_cycles_bounce0") is not None]
    picked.sort(key=lambda r: (r["scene"], view_of(r), format_of(r), r.get("shadow_cone") or "",
                               r["angle"]))
    return [[r["scene"], view_of(r) or "-", angle_cell(r), r.get("shadow_cone") or "-",
             format_of(r), fmt(r.get("relative_cycles"))] +
            [fmt(r.get(c)) for c in BOUNCE_COLUMNS] + [fmt(saving_ratio(r))] for r in picked]


INTRO = ("Path tracing's relative cycles per bounce (LOD / exact cycles of each bounce's "
         "dispatches: its rays and their shadow rays, on the frame's warm caches). The last "
         "column divides the deepest timed bounce's saving by the frame's, to set beside the "
         "paper's \"as the ray traverses deeper ... the improvement is more significant "
         "(about 2x)\" (its section 5, Table 1).")


def bounces_markdown(rows):
    return section_markdown("Cycles per bounce", INTRO, BOUNCES_HEADER, bounce_rows(rows))


def bounces_html(rows):
    return section_html("Cycles per bounce", INTRO, BOUNCES_HEADER, bounce_rows(rows))
