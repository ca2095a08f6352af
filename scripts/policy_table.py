#!/usr/bin/env python3
"""Reads the table.json of `bvhsim sweep` runs and writes to stdout, per LOD acceptance policy and
angle, their AO rows: relative AO fetches, relative cycles, the lod_bias render's relMSE and mean
bias (docs/lod_policies.md). Rows without `lod_policy` (tables written before policies) read as
`paper`.

Usage: scripts/policy_table.py TABLE.json [TABLE.json ...]
"""
import json
import sys


def fmt(value, digits=3):
    return "-" if value is None else f"{value:.{digits}f}"


def main(paths):
    if not paths:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    print(f"{'scene':<10} {'view':<8} {'T':>4} {'spp':>4} {'policy':<20} {'rel.AO fetches':>14} "
          f"{'rel.cycles':>10} {'bias relMSE':>11} {'mean bias':>9}")
    for path in paths:
        with open(path, encoding="utf-8") as table:
            rows = json.load(table)["rows"]
        for row in rows:
            if row.get("mode") != "ao":
                continue
            policy = row.get("lod_policy", "paper")
            view = str(row.get("view"))
            print(f"{row['scene']:<10} {view:<8} {row['angle']:>4g} {row['spp']:>4} "
                  f"{policy:<20} {fmt(row.get('relative_fetches_ao')):>14} "
                  f"{fmt(row.get('relative_cycles')):>10} {fmt(row.get('lod_bias_relmse')):>11} "
                  f"{fmt(row.get('lod_bias_mean_bias')):>9}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
