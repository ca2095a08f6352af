#!/usr/bin/env python3
"""Prints each example instruction beside bvhsim's answer (reads JSON lines only)."""
import json
import sys


def main(vectors_path: str, answers_path: str) -> None:
    with open(vectors_path) as vectors, open(answers_path) as answers:
        for number, (vector_line, answer_line) in enumerate(zip(vectors, answers), start=1):
            vector, answer = json.loads(vector_line), json.loads(answer_line)
            print(f"{number}. {vector.get('comment', '')}")
            print(f"   result {' '.join(answer['result'])}")
            if any(word != "0x00000000" for word in answer["approx"]):
                print(f"   approx {' '.join(answer['approx'])}")
            print(f"   decoded {json.dumps(answer['decoded'])}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
