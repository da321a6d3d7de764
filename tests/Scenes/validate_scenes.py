#!/usr/bin/env python3
"""Validates every example scene against Assets/Scenes/scene.schema.json (python3-jsonschema):
Assets/Scenes/*.json and the README's example (the ```json block after "### Scene files") must
pass; each error file of tests/Scenes/errors/ that breaks a rule the schema can state must fail.
Usage: validate_scenes.py REPO_ROOT. Exit 0 when all hold, 1 otherwise (each problem printed)."""
import json
import pathlib
import re
import sys

import jsonschema

# Error files whose rule the schema states (the others are the loader's alone: syntax, duplicate
# names, quaternion length, a capsule shorter than its radius, the OBJ files, missing files).
SCHEMA_REJECTS = ["negative-radius.json", "unknown-field.json", "size-out-of-range.json", "wrong-type.json"]


def main(root: pathlib.Path) -> int:
    schema = json.loads((root / "Assets/Scenes/scene.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    problems = []
    examples = {p.name: json.loads(p.read_text()) for p in sorted((root / "Assets/Scenes").glob("*.json"))
                if p.name != "scene.schema.json"}
    readme = (root / "README.md").read_text()
    block = re.search(r"### Scene files.*?```json\n(.*?)```", readme, re.S)
    if not block:
        problems.append("README.md: no ```json example under '### Scene files'")
    else:
        examples["README.md example"] = json.loads(block.group(1))
    if len(examples) < 4:
        problems.append(f"expected the 3 shipped scenes and the README example, found {sorted(examples)}")
    for name, scene in examples.items():
        for e in validator.iter_errors(scene):
            problems.append(f"{name}: /{'/'.join(map(str, e.absolute_path))}: {e.message}")
    for name in SCHEMA_REJECTS:
        scene = json.loads((root / "tests/Scenes/errors" / name).read_text())
        if validator.is_valid(scene):
            problems.append(f"tests/Scenes/errors/{name}: the schema accepts it, the loader does not")
    for p in problems:
        print(p)
    print(f"{len(examples)} examples valid, {len(SCHEMA_REJECTS)} error files rejected" if not problems else "FAILED")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1])))
