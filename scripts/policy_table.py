#!/usr/bin/env python3
"""Prints every LOD acceptance policy's AO rows of `bvhsim sweep` tables side by side.

Reads:  TABLE.json, the table.json of `bvhsim sweep` runs (docs/lod_policies.md); rows without
        `lod_policy` (tables written before policies) read as `paper`.
Writes: to stdout, per AO row: scene, view, T, spp, policy, relative AO fetches, relative
        cycles, the lod_bias render's relMSE and mean bias.
"""
import json
import sys

from atomic_output import checked_main
from script_cli import input_error, parser
from study_tables import with_new_names

PROG = "policy_table.py"
HEADER = (f"{'scene':<10} {'view':<8} {'T':>4} {'spp':>4} {'policy':<20} {'rel.AO fetches':>14} "
          f"{'rel.cycles':>10} {'bias relMSE':>11} {'mean bias':>9}")


def fmt(value, digits=3):
    return "-" if value is None else f"{value:.{digits}f}"


def row_line(row):
    policy = row.get("lod_policy", "paper")
    view = str(row.get("view"))
    return (f"{row['scene']:<10} {view:<8} {row['angle']:>4g} {row['spp']:>4} "
            f"{policy:<20} {fmt(row.get('relative_node_reads_ao')):>14} "
            f"{fmt(row.get('relative_cycles')):>10} {fmt(row.get('lod_bias_relmse')):>11} "
            f"{fmt(row.get('lod_bias_mean_bias')):>9}")


def main():
    cli = parser(__doc__)
    cli.add_argument("tables", nargs="+", metavar="TABLE.json", help="sweep tables")
    args = cli.parse_args()
    lines = [HEADER]
    for path in args.tables:
        try:
            with open(path, encoding="utf-8") as table:
                rows = json.load(table)["rows"]
            lines += [row_line(with_new_names(row)) for row in rows if row.get("mode") == "ao"]
        except (OSError, ValueError, KeyError, TypeError) as error:
            return input_error(PROG, error, path)
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, PROG))
