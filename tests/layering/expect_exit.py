#!/usr/bin/env python3
"""expect_exit.py CODE REGEX [REGEX...] -- COMMAND [ARG...]

Runs COMMAND, prints its output (stdout and stderr together), and exits 0 only when COMMAND
exited with CODE and every REGEX (Python re, multiline) is found in its output. Otherwise it
prints a line starting "expect_exit: FAIL" (tests/layering/CMakeLists.txt makes that line fail
the test even where PASS_REGULAR_EXPRESSION matched) and exits 1.
"""
import re
import subprocess
import sys


def main(argv):
    if "--" not in argv or argv.index("--") < 2 or argv.index("--") == len(argv) - 1:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        return 2
    split = argv.index("--")
    code, patterns, command = int(argv[0]), argv[1:split], argv[split + 1:]
    try:
        run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, errors="replace")
    except OSError as e:
        print(f"expect_exit: FAIL: cannot run {command[0]}: {e.strerror}")
        return 1
    sys.stdout.write(run.stdout)
    failures = [] if run.returncode == code else [f"exit {run.returncode}, expected {code}"]
    failures += [f"no match for pattern {i + 1}" for i, p in enumerate(patterns)
                 if not re.search(p, run.stdout, re.M)]
    for failure in failures:
        print(f"expect_exit: FAIL: {failure}")
    if not failures:
        print(f"expect_exit: OK (exit {code}, {len(patterns)} patterns found)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
