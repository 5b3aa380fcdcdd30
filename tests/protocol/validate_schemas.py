#!/usr/bin/env python3
"""Validates a real marops.v1 session against docs/protocol/schemas.

Runs the transcript recorder (tests/server/transcript.cpp) and checks every message it sent and received against the
schema named by the message's type (docs/protocol/schemas/<type>.json, draft 2020-12). Fails when a message does not
validate, when a message has no schema, or when a schema was never exercised.

usage: validate_schemas.py TRANSCRIPT_EXE SCHEMA_DIR
"""
import json
import pathlib
import subprocess
import sys
import tempfile

import jsonschema


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    exe, schema_dir = sys.argv[1], pathlib.Path(sys.argv[2])
    schemas = {p.stem: json.loads(p.read_text()) for p in sorted(schema_dir.glob("*.json"))}
    validators = {}
    for name, schema in schemas.items():
        jsonschema.Draft202012Validator.check_schema(schema)
        validators[name] = jsonschema.Draft202012Validator(schema)
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "transcript.jsonl"
        run = subprocess.run([exe, str(out)], capture_output=True, text=True, timeout=120)
        if run.returncode != 0:
            print(f"{exe} failed ({run.returncode}): {run.stderr}")
            return 1
        lines = out.read_text().splitlines()
    failures, used = [], set()
    for number, line in enumerate(lines, 1):
        entry = json.loads(line)
        message = entry["message"]
        kind = message.get("type")
        if kind not in validators:
            failures.append(f"line {number}: {entry['direction']} message of type {kind!r} has no schema: {line}")
            continue
        used.add(kind)
        for error in validators[kind].iter_errors(message):
            path = "/".join(str(p) for p in error.absolute_path)
            failures.append(f"line {number}: {entry['direction']} {kind}: at /{path}: {error.message}")
    unused = sorted(set(validators) - used)
    if unused:
        failures.append("schemas no message exercised: " + ", ".join(unused))
    for f in failures:
        print(f)
    print(f"{len(lines)} messages, {len(used)} of {len(validators)} schemas exercised, {len(failures)} problem(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
