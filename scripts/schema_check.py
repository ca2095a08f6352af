#!/usr/bin/env python3
"""Checks bvhsim's output files against docs/schema.json, the JSON Schema that `bvhsim schema`
writes (every field with its unit and meaning, docs/conventions.md §4). The report scripts call
check_document() on what they read; from the command line it checks files by name.

Reads:  the schema (--schema, by default docs/schema.json of this checkout) and each FILE.
Writes: nothing; prints "FILE conforms to SHAPE", or one line per violation on stderr and exits
        with status 1.
"""
import json
import pathlib
import sys

from atomic_output import checked_main
from script_cli import input_error, parser

SCHEMA = pathlib.Path(__file__).resolve().parent.parent / "docs" / "schema.json"
JSON_TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
    "null": lambda v: v is None,
}


def load_schema(path=SCHEMA):
    """The schema file as a dict."""
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def resolve(schema, node):
    """NODE with its $ref followed (only local #/$defs/NAME references occur)."""
    while "$ref" in node:
        node = schema["$defs"][node["$ref"].rsplit("/", 1)[1]]
    return node


def violations(schema, node, value, path):
    """The violations of VALUE against schema NODE, each "PATH: what is wrong"."""
    node = resolve(schema, node)
    if "anyOf" in node:
        options = [violations(schema, option, value, path) for option in node["anyOf"]]
        return [] if any(not found for found in options) else options[0]
    types = node.get("type")
    if types is not None:
        names = types if isinstance(types, list) else [types]
        if not any(JSON_TYPES[name](value) for name in names):
            got = next(name for name in ("null", "boolean", "integer", "number", "string",
                                         "array", "object") if JSON_TYPES[name](value))
            return [f"{path}: expected {' or '.join(names)}, got {got}"]
    if isinstance(value, dict):
        return object_violations(schema, node, value, path)
    if isinstance(value, list) and "items" in node:
        return [v for i, item in enumerate(value)
                for v in violations(schema, node["items"], item, f"{path}[{i}]")]
    return []


def object_violations(schema, node, value, path):
    """The violations of the object VALUE: unknown and missing fields, then each field's."""
    found = []
    properties = node.get("properties", {})
    extra = node.get("additionalProperties", True)
    prefix = f"{path}." if path else ""
    for key, item in value.items():
        if key in properties:
            found += violations(schema, properties[key], item, prefix + key)
        elif extra is False:
            found.append(f"{prefix}{key}: not a field of {node.get('description', 'this object')}")
        elif isinstance(extra, dict):
            found += violations(schema, extra, item, prefix + key)
    found += [f"{prefix}{key}: missing" for key in node.get("required", []) if key not in value]
    return found


def check_document(schema, name, value):
    """The violations of VALUE read from a file called NAME (stats.json, timing.json, ...);
    ValueError when the schema describes no file of that name."""
    documents = schema["documents"]
    if name not in documents:
        raise ValueError(f"the schema describes no file named {name} ({', '.join(documents)})")
    return violations(schema, documents[name], value, "")


def main():
    cli = parser(__doc__)
    cli.add_argument("files", nargs="+", metavar="FILE",
                     help="an output file: stats.json, timing.json or table.json")
    cli.add_argument("--schema", type=pathlib.Path, default=SCHEMA, metavar="SCHEMA",
                     help="the schema file (default: docs/schema.json)")
    args = cli.parse_args()
    try:
        schema = load_schema(args.schema)
    except (OSError, ValueError) as error:
        return input_error(cli.prog, error, str(args.schema))
    status = 0
    for file in args.files:
        try:
            with open(file, encoding="utf-8") as f:
                value = json.load(f)
            found = check_document(schema, pathlib.Path(file).name, value)
        except (OSError, ValueError) as error:
            return input_error(cli.prog, error, file)
        for violation in found:
            print(f"{file}: {violation}", file=sys.stderr)
        if found:
            status = 1
        else:
            shape = schema["documents"][pathlib.Path(file).name]["$ref"].rsplit("/", 1)[1]
            print(f"{file} conforms to {shape}")
    return status


if __name__ == "__main__":
    sys.exit(checked_main(main, "schema_check.py"))
