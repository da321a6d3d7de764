#!/usr/bin/env python3
"""The exercise build, end to end: the "exercise" preset configures and builds the demo on the
template folder and on the solution folder, one tree, the solution as an incremental rebuild.

  - the template builds and runs, and selects nothing: every ray of the default script misses,
    so the demo exits 1 (its expect lines fail);
  - the solution's demo selects what the reference demo selects on the default script: the same
    object (or none) for every mouse and sight ray, in the same order, and every expect holds.

Usage: check_exercise.py --source DIR --tree DIR --reference-demo EXE [--werror ON|OFF]
Exit 0: all held; 1: a check failed (printed); 2: bad usage.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, **kw)


def selections(out_dir):
    """(source, object name or None) for every ray of the run, in order."""
    rows = []
    with open(os.path.join(out_dir, "events.jsonl"), encoding="utf-8") as f:
        for line in f:
            e = json.loads(line)
            if "source" in e:
                rows.append((e["source"], e["hit"]["object"] if e.get("hit") else None))
    return rows


def student_folder(exercise, name, tree):
    """The folder the build uses: the template itself, or a copy of it with the files of
    CSC8503/Exercise/NAME over it (a reference folder holds only the files it writes)."""
    template = os.path.join(exercise, "Template")
    if name == "Template":
        return template
    folder = os.path.join(tree, "folder-" + name.lower())
    os.makedirs(folder, exist_ok=True)
    for layer in (template, os.path.join(exercise, name)):
        for f in os.listdir(layer):
            if f.endswith(".cpp"):
                shutil.copy2(os.path.join(layer, f), os.path.join(folder, f))
    return folder


def demo(exe, source, out_dir):
    script = os.path.join(source, "Assets", "Scripts", "demo.txt")
    r = run([exe, script, "--out", out_dir], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(r.stdout[-2000:])
    return r.returncode, selections(out_dir)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--tree", required=True)
    ap.add_argument("--reference-demo", required=True)
    ap.add_argument("--werror", default="OFF")
    a = ap.parse_args()
    failures = []
    folders = os.path.join(a.source, "CSC8503", "Exercise")
    exe = os.path.join(a.tree, "CSC8503", "csc8503-demo")

    rc, reference = demo(a.reference_demo, a.source, os.path.join(a.tree, "out-reference"))
    if rc != 0 or not any(obj for _, obj in reference):
        print(f"the reference demo failed (exit {rc}) or selected nothing; nothing to compare with")
        return 1

    for name in ("Template", "Solution"):
        r = run(["cmake", "-S", a.source, "--preset", "exercise", "-B", a.tree,
                 f"-DNCL_EXERCISE_DIR={student_folder(folders, name, a.tree)}", f"-DNCL_WARNINGS_AS_ERRORS={a.werror}"],
                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            print(r.stdout)
            failures.append(f"{name}: the exercise preset did not configure (exit {r.returncode})")
            break
        start = time.monotonic()
        r = run(["cmake", "--build", a.tree, "--target", "csc8503-demo"])
        print(f"{name}: exercise build of csc8503-demo took {time.monotonic() - start:.1f} s", flush=True)
        if r.returncode != 0:
            failures.append(f"{name}: the exercise build failed (exit {r.returncode})")
            break
        rc, got = demo(exe, a.source, os.path.join(a.tree, "out-" + name.lower()))
        if name == "Template":
            hits = [row for row in got if row[1] is not None]
            if rc != 1 or not got or hits:
                failures.append(f"Template: expected exit 1 and every ray a miss; got exit {rc}, "
                                f"{len(got)} rays, hits {hits}")
        else:
            if rc != 0 or got != reference:
                failures.append(f"Solution: expected exit 0 and the reference's selections\n"
                                f"  reference {reference}\n  solution  {got}")
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        print(f"OK: the template selects nothing; the solution selects what the reference does "
              f"({len(reference)} rays)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
