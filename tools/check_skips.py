#!/usr/bin/env python3
"""Fails on any test that CTest skipped or did not run, unless the allow-list explains it.

    tools/check_skips.py JUNIT.xml [--allow tests/skip-allowlist.txt]

JUNIT.xml is what `ctest --output-junit FILE` writes (CTest 3.21 and later). A test counts as
skipped when its <testcase> has status="notrun" or status="disabled", or a <skipped> child:
that covers GTEST_SKIP (gtest_discover_tests marks "[  SKIPPED ]" with SKIP_REGULAR_EXPRESSION),
SKIP_RETURN_CODE, SKIP_REGULAR_EXPRESSION, DISABLED tests and tests CTest could not start.

The allow-list has one test per line: the exact CTest name, whitespace, then why it may skip.
Blank lines and lines starting with '#' are ignored. A name without a reason is an error, as is
a name listed twice.

Exit codes: 0 no unexplained skip; 1 at least one (each is named on stderr); 2 bad usage, an
unreadable or malformed JUnit file or allow-list.
"""
import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

SKIPPED_STATUSES = {"notrun", "disabled"}
DEFAULT_ALLOW = Path(__file__).resolve().parent.parent / "tests" / "skip-allowlist.txt"


class InputError(Exception):
    pass


def read_allowlist(path):
    """Returns {test name: reason}; raises InputError naming the file and line on a bad entry."""
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError as e:
        raise InputError(f"{path}: cannot read the allow-list: {e.strerror}")
    allowed = {}
    for number, line in enumerate(lines, start=1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        parts = text.split(None, 1)
        name = parts[0]
        reason = parts[1].strip() if len(parts) > 1 else ""
        if not reason:
            raise InputError(f"{path}:{number}: '{name}' has no reason; write why it may skip after the name")
        if name in allowed:
            raise InputError(f"{path}:{number}: '{name}' is listed twice")
        allowed[name] = reason
    return allowed


def read_results(path):
    """Returns (all test names, {skipped name: why}) from CTest's JUnit file."""
    try:
        root = ET.parse(path).getroot()
    except OSError as e:
        raise InputError(f"{path}: cannot read the JUnit file: {e.strerror}")
    except ET.ParseError as e:
        raise InputError(f"{path}: not a JUnit XML file: {e}")
    cases = list(root.iter("testcase"))
    if root.tag not in ("testsuite", "testsuites"):
        raise InputError(f"{path}: not a JUnit XML file: root element <{root.tag}>")
    names, skipped = [], {}
    for case in cases:
        name = case.get("name")
        if name is None:
            raise InputError(f"{path}: a <testcase> without a name")
        names.append(name)
        status = case.get("status", "")
        marker = case.find("skipped")
        if status in SKIPPED_STATUSES or marker is not None:
            why = (marker.get("message") if marker is not None else None) or status or "skipped"
            said = skip_reason(case.findtext("system-out") or "")
            skipped[name] = f"{why}: {said}" if said else why
    return names, skipped


def skip_reason(output):
    """The reason the test printed: GTEST_SKIP's message, or the NCL_TEST_SKIPPED line."""
    lines = output.splitlines()
    for i, line in enumerate(lines):
        if line.endswith(": Skipped") and i + 1 < len(lines) and lines[i + 1].strip():
            return lines[i + 1].strip()
        if line.startswith("NCL_TEST_SKIPPED"):
            return line.strip()
    return ""


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("junit", help="the file written by ctest --output-junit")
    parser.add_argument("--allow", default=str(DEFAULT_ALLOW), help="allow-list (default: %(default)s)")
    args = parser.parse_args(argv)
    try:
        allowed = read_allowlist(args.allow)
        names, skipped = read_results(args.junit)
    except InputError as e:
        print(f"check_skips: {e}", file=sys.stderr)
        return 2
    if not names:
        print(f"check_skips: {args.junit}: no tests at all", file=sys.stderr)
        return 1
    unexplained = sorted(n for n in skipped if n not in allowed)
    explained = sorted(n for n in skipped if n in allowed)
    for name in explained:
        print(f"check_skips: allowed skip: {name} ({allowed[name]})")
    if unexplained:
        for name in unexplained:
            print(f"check_skips: {name}: skipped or not run ({skipped[name]}) and not in {args.allow}",
                  file=sys.stderr)
        print(f"check_skips: FAILED: {len(unexplained)} of {len(names)} tests skipped without a reason "
              f"on the allow-list", file=sys.stderr)
        return 1
    print(f"check_skips: {len(names)} tests, {len(skipped)} skipped, all on the allow-list" if skipped
          else f"check_skips: {len(names)} tests, none skipped")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
