#!/usr/bin/env python3
"""Prints each example instruction beside bvhsim's answer.

Reads:  VECTORS.jsonl, one instruction per line (e.g. isa_model/examples/vectors.jsonl), and
        ANSWERS.jsonl, bvhsim's answer line for each (`bvhsim isa --in VECTORS.jsonl
        --decode`), line by line.
Writes: to stdout, per instruction: its number and comment, the result words, the approx
        words when any is set, and the decoded operands.
"""
import json
import sys

from atomic_output import checked_main
from script_cli import input_error, parser


def describe(number, vector, answer):
    """The lines printed for one instruction."""
    lines = [f"{number}. {vector.get('comment', '')}",
             f"   result {' '.join(answer['result'])}"]
    if any(word != "0x00000000" for word in answer["approx"]):
        lines.append(f"   approx {' '.join(answer['approx'])}")
    lines.append(f"   decoded {json.dumps(answer['decoded'])}")
    return lines


def main():
    cli = parser(__doc__)
    cli.add_argument("vectors", metavar="VECTORS.jsonl", help="the instructions, one per line")
    cli.add_argument("answers", metavar="ANSWERS.jsonl",
                     help="bvhsim isa --decode's answers to them, one per line")
    args = cli.parse_args()
    number = 0
    try:
        with open(args.vectors, encoding="utf-8") as vectors, \
                open(args.answers, encoding="utf-8") as answers:
            for number, (vector_line, answer_line) in enumerate(zip(vectors, answers), start=1):
                vector, answer = json.loads(vector_line), json.loads(answer_line)
                print("\n".join(describe(number, vector, answer)))
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as error:
        context = f"instruction {number}" if number else ""
        return input_error(cli.prog, error, context)
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "print_isa_examples.py"))
