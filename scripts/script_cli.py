"""The scripts' command lines: argparse, with each error as one line on stderr and exit status
2, as bvhsim itself does (a usage error: "PROG: error: MESSAGE (see --help)"; an input error:
"PROG: MESSAGE").

Reads and writes nothing.
"""
import argparse
import json
import sys

USAGE_ERROR = 2  # bvhsim's exit status for a bad command line or bad input


class OneLineErrorParser(argparse.ArgumentParser):
    """argparse's parser with a one-line usage error: no usage block, --help has it."""

    def error(self, message):
        self.exit(USAGE_ERROR, f"{self.prog}: error: {one_line(message)} (see --help)\n")


def parser(doc):
    """The parser of a script whose module docstring is DOC (shown whole by --help). Options
    are spelt out, as bvhsim's are: an abbreviation could change meaning when one is added."""
    return OneLineErrorParser(description=doc, allow_abbrev=False,
                              formatter_class=argparse.RawDescriptionHelpFormatter)


def one_line(text):
    """TEXT with every run of white space, newlines included, as one space."""
    return " ".join(str(text).split())


def describe(error):
    """A one-line description of an input error (a file that cannot be read, bad JSON, a
    missing key)."""
    if isinstance(error, OSError) and error.filename:
        return f"{error.filename}: {error.strerror or one_line(error)}"
    if isinstance(error, json.JSONDecodeError):
        return f"not JSON ({error.msg} at line {error.lineno} column {error.colno})"
    if isinstance(error, KeyError):
        return f"missing key {error}"
    return one_line(error)


def input_error(prog, error, context=""):
    """Prints ERROR as "PROG: [CONTEXT: ]DESCRIPTION" on stderr (CONTEXT: the input, named
    once); returns the exit status."""
    text = describe(error)
    if context and not text.startswith(f"{context}: "):
        text = f"{context}: {text}"
    print(f"{prog}: {text}", file=sys.stderr)
    return USAGE_ERROR
