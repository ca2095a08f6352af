#!/usr/bin/env python3
"""Documentation that cannot drift silently.

Checks, over the files git tracks:
  1. every citation of a page with a section sign and a number (`docs/NAME.md`, then the
     section sign and N or N.M) in code, scripts and docs names a page of this repository and
     a numbered heading that page has (`## N. ...`, `### N.M ...`); a page that is not in the
     repository (a citation of material outside it) is an error;
  2. every number of mutants stated in the READMEs (`N mutants`, `the N listed mutants`) is the
     length of tests/mutants.json, the one source of that number.
Prints one line per finding and exits 1 when there is any, 0 otherwise (docs/conventions.md
§3).

Reads: the files git tracks below --root (default: this repository).
Writes: nothing; the findings on stdout.
"""

import json
import re
import subprocess
import sys
from pathlib import Path

from atomic_output import checked_main
from script_cli import parser as script_parser

# File kinds whose text may cite a page.
CHECKED_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".cl", ".py", ".md", ".txt", ".cmake", ".json"}
CHECKED_NAMES = {"CMakeLists.txt"}
# The page (`page.md`, `docs/page.md`), the section sign and its number (1, 14, 4.1).
# A citation may break across a comment's lines: `page.md` at the end of one, `// §7` next.
CITATION = re.compile(r"((?:[\w.-]+/)*[\w-]+\.md)(?:\s*\n\s*(?://+|\*|#)?)?\s*§(\d+(?:\.\d+)*)")
# A numbered heading: `## 3. Title`, `### 4.2 Title`, `## 5 Title`.
HEADING = re.compile(r"^#{1,6}\s+(\d+(?:\.\d+)*)\.?\s")
MUTANT_COUNT = re.compile(r"\b(\d+)\s+(?:listed\s+)?mutants\b")
MUTANT_COUNT_FILES = ("README.md", "tests/README.md")


def tracked_files(root):
    listing = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], check=True,
                             capture_output=True).stdout.decode()
    return [Path(name) for name in listing.split("\0") if name]


def is_checked(path):
    return path.suffix in CHECKED_SUFFIXES or path.name in CHECKED_NAMES or (
        path.parts[0] == "scripts" and path.suffix == "")


def section_numbers(page):
    numbers = set()
    for line in page.read_text(encoding="utf-8").splitlines():
        match = HEADING.match(line)
        if match:
            numbers.add(match.group(1))
    return numbers


def resolve_page(root, citing, name):
    """The cited page: relative to the root, to docs/, or to the citing file's folder."""
    for candidate in (root / name, root / "docs" / name, root / citing.parent / name):
        if candidate.is_file():
            return candidate
    return None


def citation_findings(root, files):
    findings, headings = [], {}
    for path in files:
        if not is_checked(path) or not (root / path).is_file():
            continue
        text = (root / path).read_text(encoding="utf-8", errors="replace")
        for match in CITATION.finditer(text):
            name, section = match.group(1), match.group(2)
            page = resolve_page(root, path, name)
            where = f"{path}:{text.count(chr(10), 0, match.start()) + 1}"
            if page is None:
                findings.append(f"{where}: cites {name} §{section}, not a page of this repository")
                continue
            if page not in headings:
                headings[page] = section_numbers(page)
            if section not in headings[page]:
                findings.append(f"{where}: cites {name} §{section}, which "
                                f"{page.relative_to(root)} has no heading for")
    return findings


def mutant_count_findings(root):
    mutants_file = root / "tests" / "mutants.json"
    if not mutants_file.is_file():
        return []
    count = len(json.loads(mutants_file.read_text(encoding="utf-8"))["mutants"])
    findings = []
    for name in MUTANT_COUNT_FILES:
        page = root / name
        if not page.is_file():
            continue
        for line_number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
            for match in MUTANT_COUNT.finditer(line):
                if int(match.group(1)) != count:
                    findings.append(f"{name}:{line_number}: says {match.group(1)} mutants, "
                                    f"tests/mutants.json lists {count}")
    return findings


def main(argv=None):
    parser = script_parser(__doc__)
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent,
                        help="the repository to check (default: this one)")
    args = parser.parse_args(argv)
    root = args.root.resolve()
    findings = citation_findings(root, tracked_files(root)) + mutant_count_findings(root)
    for finding in findings:
        print(finding)
    if findings:
        print(f"check_docs: {len(findings)} citations or stated numbers do not resolve",
              file=sys.stderr)
        return 1
    print("check_docs: every citation resolves and every stated mutant count matches")
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "check_docs.py"))
