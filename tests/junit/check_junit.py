#!/usr/bin/env python3
"""JUnit XML against the common JUnit schema (tests/junit/junit.xsd), with xmllint (libxml2-utils).

  check_junit.py --validate FILE...       validates each file (.ci/run: CTest's own JUnit output)
  check_junit.py DEMO SOURCE_ROOT WORK    JUnit.DemoOutput: runs the demo on
        tests/report/report-run.txt with --junit, validates the file, and checks what CI readers
        (Jenkins, GitLab) read from it: one testcase per expect line, named
        "report-run.txt:LINE: expect ...", in script order; a <failure> with the demo's message
        for exactly the lines the demo reported failed; the failed image check's pictures
        attached as [[ATTACHMENT|path]] to files that exist; counts and times that add up.
        A copy with a <failure> moved after its <system-out> must fail validation (so it can).
Exit 0 pass, 1 fail, 2 bad usage.
"""
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "junit.xsd")


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def validate(path):
    """xmllint's verdict: (ok, its message)."""
    if not shutil.which("xmllint"):
        fail("xmllint is not installed (libxml2-utils; tools/quickstart.sh installs it)")
    r = subprocess.run(["xmllint", "--noout", "--schema", SCHEMA, path], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT)
    return r.returncode == 0, r.stdout.decode(errors="replace").strip()


def demo_output(demo, src, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "out")
    script = os.path.join(src, "tests", "report", "report-run.txt")
    run = subprocess.run([demo, script, "--out", out, "--junit", "results/junit.xml"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
    stderr = run.stderr.decode()
    print(run.stdout.decode() + stderr)
    if run.returncode != 1:
        fail("demo exited %d, expected 1 (two expect lines fail on purpose)" % run.returncode)
    path = os.path.join(out, "results", "junit.xml")
    ok, message = validate(path)
    if not ok:
        fail("the demo's JUnit file does not validate: " + message)
    print("ok: " + message)

    lines = open(script, encoding="utf-8").read().split("\n")
    expects = [(i + 1, l.split("#")[0].strip()) for i, l in enumerate(lines) if l.split("#")[0].split()[:1] == ["expect"]]
    failed = dict((int(n), m) for n, m in re.findall(r"report-run\.txt:(\d+):\d+: expectation failed: (.*)", stderr))
    root = ET.parse(path).getroot()
    suites = root.findall("testsuite")
    if root.tag != "testsuites" or len(suites) != 1 or suites[0].get("name") != "report-run.txt":
        fail("expected one testsuite named report-run.txt")
    suite = suites[0]
    cases = suite.findall("testcase")
    names = [c.get("name") for c in cases]
    want = ["report-run.txt:%d: %s" % (n, text) for n, text in expects]
    if names != want:
        fail("testcases %s, expected %s" % (names, want))
    if suite.get("tests") != str(len(expects)) or suite.get("failures") != str(len(failed)) or suite.get("errors") != "0":
        fail("suite counts tests=%s failures=%s, expected %d and %d"
             % (suite.get("tests"), suite.get("failures"), len(expects), len(failed)))
    total = 0.0
    for (n, _), case in zip(expects, cases):
        total += float(case.get("time"))
        failures = case.findall("failure")
        if (n in failed) != bool(failures):
            fail("line %d: failure element %s, the demo said %s" % (n, bool(failures), n in failed))
        if failures and failures[0].get("message") != failed[n]:
            fail("line %d: message %r, the demo printed %r" % (n, failures[0].get("message"), failed[n]))
        for out_text in case.findall("system-out"):
            for attached in re.findall(r"\[\[ATTACHMENT\|([^\]]+)\]\]", out_text.text or ""):
                if not os.path.isfile(attached):
                    fail("line %d attaches %s, which does not exist" % (n, attached))
    attachments = re.findall(r"\[\[ATTACHMENT\|([^\]]+)\]\]", open(path, encoding="utf-8").read())
    if sorted(os.path.basename(a) for a in attachments) != sorted(
            # report-run.txt's failing check (line 17) is its second `expect image` of
            # default-scene.png, so its pictures take the second stem: default-scene-2.
            ["default-scene-2.actual.png", "default-scene-2.expected.png", "default-scene-2.diff.png"]):
        fail("attachments %s, expected the failed image check's three pictures" % attachments)
    if total > float(suite.get("time")) + 1e-6:
        fail("testcase times add up to %.6f, more than the suite's %s" % (total, suite.get("time")))

    # The schema is strict enough to fail: <failure> after <system-out> is out of its order.
    broken = os.path.join(work, "broken.xml")
    text = open(path, encoding="utf-8").read()
    m = re.search(r"(<failure[^>]*>.*?</failure>)(\s*)(<system-out>.*?</system-out>)", text, re.S)
    if not m:
        fail("no failure with an attachment to reorder")
    with open(broken, "w", encoding="utf-8") as f:
        f.write(text[:m.start()] + m.group(3) + m.group(2) + m.group(1) + text[m.end():])
    if validate(broken)[0]:
        fail("a reordered file still validates: the schema check cannot fail")
    print("ok: %d testcases, %d failures with the demo's messages, %d attachments that exist; "
          "a reordered copy is rejected" % (len(cases), len(failed), len(attachments)))
    return 0


def main():
    args = sys.argv[1:]
    if len(args) >= 2 and args[0] == "--validate":
        bad = 0
        for path in args[1:]:
            ok, message = validate(path)
            print(message)
            bad += not ok
        return 1 if bad else 0
    if len(args) == 3:
        return demo_output(*args)
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main())
