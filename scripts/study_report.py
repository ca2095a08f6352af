#!/usr/bin/env python3
"""The study's report folder, written whole: the plots (scripts/plot_study.py), the node-visit
runs and the report pages (scripts/make_report.py), all from the tables given and nothing else.

  study_report.py TABLE.json [TABLE.json ...] --out DIR [--visits DIR] [--runtime S]
                  [--preset NAME] [--steps STEPS.json]

Reads:  the TABLE.json files (`bvhsim sweep --out`) and the phases.json beside each, the runs'
        images they name, --steps (scripts/study's steps and their wall times), and with
        --visits the `bvhsim visits --out` runs in DIR (one per subfolder), copied in.
Writes: DIR as a temporary folder beside it (.NAME.partial-PID): DIR/plots/, DIR/visits/ and
        the report's files (summary.md, headline.md, index.html, rows.json), renamed over DIR
        once every file is complete and summary.md is printed; a failure (a full disk, a closed
        stdout, an interrupt) leaves the previous DIR as it was and no temporary folder. An
        existing DIR is replaced only when it is empty or an earlier report (summary.md or
        index.html in it). Called by scripts/study.
"""
import os
import shutil
import sys
import time

import make_report
import plot_study
from atomic_output import checked_main, flush_stdout, staged_directory
from script_cli import input_error, parser

REPORT_MARKERS = ("summary.md", "index.html")


def command_line():
    cli = parser(__doc__)
    cli.add_argument("tables", nargs="+", metavar="TABLE.json",
                     help="`bvhsim sweep` tables (table.json), one or more")
    cli.add_argument("--out", required=True, metavar="DIR", help="the report folder")
    make_report.add_report_arguments(cli)
    return cli


def build(args, staged):
    """Every file of the report into STAGED; returns summary.md's text."""
    plots = os.path.join(staged, "plots")
    started = time.monotonic()
    plot_study.write_plots(args.tables, plots)
    timed = {"plots": time.monotonic() - started}
    visits = None
    if args.visits and os.path.isdir(args.visits):
        visits = os.path.join(staged, "visits")
        shutil.copytree(args.visits, visits)
    files, rows = make_report.report_files(args.tables, plots, staged, args.runtime,
                                           args.preset, visits, args.steps, timed)
    make_report.write_report(files, rows, staged)
    return files["summary.md"]


def main():
    cli = command_line()
    args = cli.parse_args()
    try:
        with staged_directory(args.out, REPORT_MARKERS) as staged:
            print(build(args, staged))
            flush_stdout()  # checked before the swap: no report behind a failed stdout
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as error:
        return input_error(cli.prog, error)
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "study_report.py"))
