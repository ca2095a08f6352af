"""The study's comparison of node formats (docs/bvh_formats.md): for each headline row
(default AO length, headline spp, T > 0) that the study ran under more than one format, the
formats side by side: relative fetches, relative cycles with their band, the LOD frame's
regime, the exact frame's full-GPU cycles against the first format's, the bytes the timed rays
fetched, and the errors. Empty
when the study ran one format.

Reads: the study's table rows (study_tables.load_rows). Writes: nothing; make_report.py puts
the table (header FORMATS_HEADER) into summary.md and index.html."""

from report_format import cycles_band, fmt, section_html, section_markdown, with_ci
from study_tables import (DEFAULT_POLICY, at_headline_spp, default_length_rows, format_of,
                          policy_of, view_of)

FORMATS_HEADER = ["scene", "view", "mode", "T", "shadow rays", "node format",
                  "rel. fetches AO / all", "rel. cycles [band]", "rel. cycles AO", "LOD bound",
                  "exact full-GPU cycles (vs first format)",
                  "node bytes/ray exact → LOD (DRAM)", "LOD relMSE vs ref",
                  "lod_bias relMSE, mean bias"]


def comparison_key(row):
    """What the formats share: everything of the headline row but the node format."""
    return (row["scene"], view_of(row), row["mode"], row["angle"], row.get("shadow_cone") or "",
            policy_of(row), row.get("ao_length") or 0)


def formats_of(rows):
    """The node formats of the rows, in the order the table first names them."""
    seen = []
    for row in rows:
        if format_of(row) not in seen:
            seen.append(format_of(row))
    return seen


def compared_rows(rows):
    """[(key, [rows, one per format in formats_of order])] for every headline key that more than
    one format ran, in table order."""
    picked = [r for r in at_headline_spp(default_length_rows(rows)) if r["angle"] != 0]
    order = formats_of(rows)
    by_key = {}
    for row in picked:
        by_key.setdefault(comparison_key(row), []).append(row)
    out = []
    for key in sorted(by_key, key=lambda k: (k[0], k[1], k[2], k[4], k[5], k[3])):
        items = sorted(by_key[key], key=lambda r: order.index(format_of(r)))
        if len({format_of(r) for r in items}) > 1:
            out.append((key, items))
    return out


def exact_cycles_cell(row, first):
    """The exact frame's full-GPU cycles, and their ratio to the first format's."""
    cycles, base = row.get("full_gpu_cycles_exact"), first.get("full_gpu_cycles_exact")
    if cycles is None:
        return "n/a"
    if row is first or not base:
        return fmt(cycles)
    return f"{fmt(cycles)} ({fmt(cycles / base)})"


def fetches_cell(row):
    """Relative fetches: 'AO / all' where the row has AO figures, else all."""
    fetches = fmt(row["relative_node_reads"])
    if row.get("relative_node_reads_ao") is not None:
        fetches = f"{fmt(row['relative_node_reads_ao'])} / {fetches}"
    return fetches


def bytes_cell(row):
    """The timed rays' node bytes per ray, exact -> LOD, with the DRAM bytes per ray in
    parentheses; n/a for rows from before the memory columns or without timing."""
    keys = ("node_bytes_per_ray_exact", "node_bytes_per_ray_lod", "dram_bytes_per_ray_exact",
            "dram_bytes_per_ray_lod")
    values = [row.get(k) for k in keys]
    if any(v is None for v in values):
        return "n/a"
    return f"{values[0]:.0f} → {values[1]:.0f} ({values[2]:.1f} → {values[3]:.1f})"


def bias_cell(row):
    """The lod_bias render's 'relMSE, mean bias', or n/a without one."""
    if row.get("lod_bias_relmse") is None:
        return "n/a"
    return f"{fmt(row['lod_bias_relmse'])}, {fmt(row.get('lod_bias_mean_bias'))}"


def angle_cell(row):
    """The angle, with the LOD policy when it is not the paper's."""
    policy = "" if policy_of(row) == DEFAULT_POLICY else f" ({policy_of(row)})"
    return f"{row['angle']:g}{policy}"


def table_row(row, first):
    return [row["scene"], view_of(row) or "-", row["mode"], angle_cell(row),
            row.get("shadow_cone") or "-", format_of(row), fetches_cell(row), cycles_band(row),
            fmt(row.get("relative_cycles_ao")), row.get("bound_lod") or "n/a",
            exact_cycles_cell(row, first), bytes_cell(row), with_ci(row, "lod_ref_relmse"),
            bias_cell(row)]


def formats_rows(rows):
    """The table's rows: each compared key's formats, the first format first."""
    out = []
    for _, items in compared_rows(rows):
        out += [table_row(r, items[0]) for r in items]
    return out


INTRO = ("The node formats side by side (docs/bvh_formats.md): the same scene, view, mode, "
         "angle and spp under each format; relative figures are each format's LOD frame "
         "against its own exact frame, and the exact frame's full-GPU cycles are set against "
         "the first format's, so the memory a format saves shows in both.")


def formats_markdown(rows):
    return section_markdown("Node formats", INTRO, FORMATS_HEADER, formats_rows(rows))


def formats_html(rows):
    return section_html("Node formats", INTRO, FORMATS_HEADER, formats_rows(rows))
