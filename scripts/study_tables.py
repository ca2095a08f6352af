"""Reading the `bvhsim sweep` tables (table.json) the plots and the report use. No simulator logic."""
import json
import os


def load_rows(table_paths):
    """All rows of the given table.json files; each row gains `table_dir` (its folder)."""
    rows = []
    for path in table_paths:
        with open(path) as f:
            table = json.load(f)
        for row in table["rows"]:
            row = dict(row)
            row["table_dir"] = os.path.dirname(os.path.abspath(path))
            rows.append(row)
    return rows


def group(rows, *keys):
    """{(values of keys): [rows sorted by angle]}."""
    out = {}
    for row in rows:
        out.setdefault(tuple(row[k] for k in keys), []).append(row)
    for value in out.values():
        value.sort(key=lambda r: (r["angle"], r["ao_length"] or 0))
    return out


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
    return os.path.join(row["table_dir"], row["run_dir"], name)
