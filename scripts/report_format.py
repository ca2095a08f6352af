"""The report's cells and tables: numbers as text, markdown and HTML tables. Shared by
scripts/make_report.py and the study's section modules (study_*.py), no command line of its
own.

Reads:  nothing.
Writes: nothing.
"""
import html


def fmt(value, digits=3):
    """A table cell: n/a, yes/no, fixed or (below 0.01, from 1e5 on) exponent notation."""
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if value != 0 and (abs(value) < 1e-2 or abs(value) >= 1e5):
            return f"{value:.{digits - 1}e}"
        return f"{value:.{digits}f}"
    return str(value)


def with_ci(row, key, digits=3):
    """ROW[KEY] with its 95 % interval (KEY_ci95) when the row has one."""
    value, ci = row.get(key), row.get(key + "_ci95")
    if value is None:
        return "n/a"
    return fmt(value, digits) + (f" ± {fmt(ci, 2)}" if ci is not None else "")


def cycles_band(row):
    """The relative cycles with their [min–max] band over the sensitivity parameters."""
    text = fmt(row.get("relative_cycles"))
    low, high = row.get("relative_cycles_min"), row.get("relative_cycles_max")
    if low is not None and high is not None:
        text += f" [{fmt(low)}–{fmt(high)}]"
    return text


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def paragraph(text):
    """TEXT as one line (the source wraps it)."""
    return " ".join(text.split())


def html_table(header, rows):
    parts = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>"]
    for row in rows:
        parts.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>")
    return "".join(parts) + "</table>"


def section_markdown(title, intro, header, table):
    """summary.md's section TITLE (lines): heading, INTRO and the table; none without rows."""
    if not table:
        return []
    return [f"## {title}", "", intro, "", markdown_table(header, table), ""]


def section_html(title, intro, header, table):
    """index.html's section TITLE (parts): heading, INTRO and the table; none without rows."""
    if not table:
        return []
    return [f"<h2>{title}</h2><p>{intro}</p>" + html_table(header, table)]
