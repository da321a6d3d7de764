#!/usr/bin/env python3
"""The grader graded (tests/Grader/CMakeLists.txt builds a grader per solution).

  check_grades.py grade GRADER NAME OUT SOURCE_ROOT   Grader.NAME: runs GRADER --out OUT/NAME and
        checks its exit code and which checks fail against EXPECTED[NAME] (exactly those, no more,
        no fewer); for the solutions that loop, crash, throw or allocate, the status and the
        function named, and that the grade still finished in time; validates grade.xml against
        tests/junit/junit.xsd (xmllint) and that it holds one testcase per check.
  check_grades.py table OUT SOURCE_ROOT               Grader.EveryCheckFails: prints, for every
        check, the solutions that give it a wrong answer (a crash or a time limit does not count),
        and fails when a check is failed so by none but the template.
Exit 0 pass, 1 fail, 2 bad usage.
"""
import json
import os
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

# Set by tests/Grader/CMakeLists.txt when the whole build uses -fsanitize (the asan preset).
SANITIZED_BUILD = os.environ.get("NCL_GRADER_SANITIZED_BUILD") == "1"

FURTHER = ["layers/*", "sight/*", "debug/*"]
BEYOND_LISTING_BUGS = ["beyond/first-hit-copy", "beyond/inside-sphere", "beyond/box-leeway",
                       "beyond/plane-distance", "beyond/plane-behind", "beyond/triangle-behind"]

# Each solution: the checks that must fail ("section/check", "section/*" for all of a section's),
# the exit code, and for the runaway ones {check: (status, function)}. Why each fails is derived
# from its patch (solutions/NAME.patch) and the geometry of the cases (CSC8503/Grader/*Sections.cpp).
EXPECTED = {
    # Every function returns false: every check fails (each holds a case that must hit), except the
    # provided mouse ray's.
    "template": {"fail": ["dispatch/*", "sphere/*", "aabb/*", "obb/*", "world/*", "plane/*", "triangle/*"]
                 + FURTHER + ["beyond/*"], "exit": 1},
    "solution": {"fail": [], "exit": 0},
    # The tutorial as printed: every required section passes; its known bugs fail in "beyond";
    # its Further Work is the template's.
    "listings": {"fail": BEYOND_LISTING_BUGS + FURTHER, "exit": 0},
    # Closest mode keeps the first hit: the two world checks with the nearest object not first.
    "first-hit": {"fail": ["world/closest", "world/mixed"], "exit": 1},
    # The ray rotated by the orientation instead of its inverse: every rotated box (not the
    # symmetric 90-degree plank of dispatch/obb; world/mixed's ball is nearer than its plank).
    "obb-wrong-way": {"fail": ["obb/rotated", "obb/inverse", "obb/tilted"], "exit": 1},
    # A sphere behind the origin hits at distance 0 (the clamp): sphere/behind, and world/mixed's
    # second ray, cast from beyond its ball, takes the ball behind it as the nearest.
    "no-behind-check": {"fail": ["sphere/behind", "world/mixed"], "exit": 1},
    # From inside the distance is negative: only beyond/inside-sphere starts inside a sphere (an
    # optional section: the exit code stays 0).
    "inside-sphere-missing": {"fail": ["beyond/inside-sphere"], "exit": 0},
    # The far face of every axis: every box hit from outside gets the wrong distance.
    "slab-sign": {"fail": ["dispatch/aabb", "dispatch/obb", "aabb/faces", "aabb/oblique", "aabb/parallel",
                           "aabb/behind", "aabb/outside", "aabb/inside", "aabb/grazing", "aabb/box",
                           "obb/unrotated", "obb/rotated", "obb/inverse", "obb/tilted", "obb/inside",
                           "world/mixed", "beyond/box-leeway"], "exit": 1},
    # The origin at the camera: every mouse ray, not the matrices or Unproject.
    "mouse-camera-position": {"fail": ["mouse/centre", "mouse/pixels", "mouse/near-plane"], "exit": 1},
    # Only objects NOT in the mask: every layer check.
    "layer-inverted": {"fail": ["layers/*"], "exit": 0},
    "sight-row": {"fail": ["sight/rotated"], "exit": 0},
    "debug-swapped": {"fail": ["debug/*"], "exit": 0},
    # The rotations in the wrong order: the inverse view and everything built on it.
    "view-order": {"fail": ["mouse/inverse-view", "mouse/unproject", "mouse/centre", "mouse/pixels",
                            "mouse/near-plane"], "exit": 1},
    "projection-sign": {"fail": ["mouse/inverse-projection", "mouse/unproject", "mouse/centre", "mouse/pixels",
                                 "mouse/near-plane"], "exit": 1},
    # t of the wrong sign: every crossing ahead is put behind (plane/parallel's first ray too).
    "plane-sign": {"fail": ["plane/front", "plane/back", "plane/tilted", "plane/parallel", "beyond/plane-distance",
                            "beyond/plane-behind"], "exit": 0},
    "triangle-edge": {"fail": ["triangle/*", "beyond/triangle-behind"], "exit": 0},
    # radius - d instead of sqrt(r^2 - d^2): every hit off the centre line (world/mixed's ball is 0.2 off).
    "sphere-no-sqrt": {"fail": ["sphere/hit", "sphere/beside", "sphere/pose", "world/mixed"], "exit": 1},
    "sphere-tangent-misses": {"fail": ["sphere/grazing"], "exit": 1},
    # No Sphere case: every object that is a sphere is never hit (the direct sphere tests pass).
    "dispatch-missing-sphere": {"fail": ["dispatch/sphere", "dispatch/no-volume", "world/*", "layers/*",
                                         "beyond/first-hit-copy"], "exit": 1},
    # A box behind within 1 unit (the -1 start of the best t hides those further behind).
    "box-no-behind-check": {"fail": ["aabb/behind", "world/behind"], "exit": 1},
    "world-stops-at-no-volume": {"fail": ["world/no-volume"], "exit": 1},
    "world-copies-on-miss": {"fail": ["world/miss", "layers/empty"], "exit": 1},
    "sight-no-position": {"fail": ["sight/*"], "exit": 0},
    # Graded with the sanitizers: every call of RayAABBIntersection is stopped by AddressSanitizer
    # (the direct RayBoxIntersection check and the sphere-only checks pass).
    "overflow": {"fail": ["dispatch/aabb", "aabb/faces", "aabb/oblique", "aabb/parallel", "aabb/behind", "aabb/outside",
                          "aabb/inside", "aabb/grazing", "world/mixed", "world/behind", "world/miss", "beyond/box-leeway"],
                 "exit": 1,
                 "status": {"aabb/faces": ("crashed", "RayAABBIntersection")},
                 "sanitizer": ("aabb/faces", "AddressSanitizer: heap-buffer-overflow", "sizes.data()[3]")},
    # Runaway code: the section it runs in fails (its first check using the function stops it),
    # every other section is graded as usual.
    "loop-forever": {"fail": ["dispatch/*", "sphere/*", "world/closest", "world/mixed", "world/no-volume",
                              "world/behind", "world/miss", "layers/*", "beyond/first-hit-copy",
                              "beyond/inside-sphere", "beyond/box-leeway", "beyond/plane-distance",
                              "beyond/plane-behind", "beyond/triangle-behind"],
                     "exit": 1,
                     "status": {"dispatch/sphere": ("timed out", "RaySphereIntersection (called from RayIntersection)"),
                                "sphere/hit": ("timed out", "RaySphereIntersection"),
                                "world/closest": ("timed out", "RaySphereIntersection (called from GameWorld::Raycast)"),
                                "beyond/first-hit-copy": ("timed out",
                                                          "RaySphereIntersection (called from GameWorld::Raycast)")}},
    # A crash fails its check; the section goes on with the next check in a new process.
    "crash": {"fail": ["dispatch/obb", "obb/*", "world/mixed"], "exit": 1,
              "status": {"dispatch/obb": ("crashed", "RayOBBIntersection (called from RayIntersection)"),
                         "obb/unrotated": ("crashed", "RayOBBIntersection")}},
    "throws": {"fail": ["plane/*", "beyond/plane-distance", "beyond/plane-behind"], "exit": 0,
               "status": {"plane/front": ("crashed", "RayPlaneIntersection")}},
    "allocates": {"fail": ["triangle/*", "beyond/triangle-behind"], "exit": 0,
                  "status": {"triangle/inside": ("out of memory", "RayTriangleIntersection")}},
}
RUNAWAY_SECONDS = 30  # the whole grade of a runaway solution: a few sections' limits, not more


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def expand(patterns, all_checks):
    out = set()
    for p in patterns:
        if p.endswith("/*"):
            match = [c for c in all_checks if c.startswith(p[:-1])]
            if not match:
                fail("no checks match %s" % p)
            out.update(match)
        else:
            if p not in all_checks:
                fail("no check %s" % p)
            out.add(p)
    return out


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def checks_of(grade):
    return {s["id"] + "/" + c["id"]: c for s in grade["sections"] for c in s["checks"]}


def validate_junit(path, src, grade):
    schema = os.path.join(src, "tests", "junit", "junit.xsd")
    r = subprocess.run(["xmllint", "--noout", "--schema", schema, path], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT)
    if r.returncode != 0:
        fail("grade.xml does not validate: " + r.stdout.decode(errors="replace"))
    root = ET.parse(path).getroot()
    cases = [(s.get("name").split(":")[0], c.get("name").split(":")[0]) for s in root.findall("testsuite")
             for c in s.findall("testcase")]
    want = [(s["id"], c["id"]) for s in grade["sections"] for c in s["checks"]]
    if cases != want:
        fail("grade.xml's testcases are not one per check, grouped by section")
    failed = sum(1 for s in root.findall("testsuite") for c in s.findall("testcase")
                 if c.find("failure") is not None or c.find("error") is not None or c.find("skipped") is not None)
    bad = sum(1 for c in checks_of(grade).values() if c["status"] != "passed")
    if failed != bad:
        fail("grade.xml marks %d testcases failed, the JSON %d" % (failed, bad))
    print("ok: grade.xml validates against junit.xsd, %d testcases, %d not passed" % (len(cases), failed))


def grade(exe, name, out, src):
    if name not in EXPECTED:
        fail("no expectations for %s: add them to EXPECTED" % name)
    want = EXPECTED[name]
    folder = os.path.join(out, name)
    t0 = time.monotonic()
    # NCL_GRADER_ARGS: more grader options (tests/Grader/CMakeLists.txt gives a sanitized solution
    # longer limits: each crash restarts its section's child and symbolizes a report).
    extra = os.environ.get("NCL_GRADER_ARGS", "").split()
    r = subprocess.run([exe, "--out", folder] + extra, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=110)
    seconds = time.monotonic() - t0
    print(r.stdout.decode(errors="replace") + r.stderr.decode(errors="replace"))
    g = load(os.path.join(folder, "grade.json"))
    checks = checks_of(g)
    ids = [s["id"] for s in g["sections"]]
    every = ["dispatch", "sphere", "aabb", "obb", "world", "mouse", "plane", "triangle", "layers", "sight", "debug",
             "beyond"]
    if ids != every:
        fail("sections %s, expected every section listed: %s" % (ids, every))
    failing = {k for k, c in checks.items() if c["status"] != "passed"}
    expected = expand(want["fail"], checks)
    if failing != expected:
        fail("%s: failing checks\n  unexpected: %s\n  missing:    %s"
             % (name, sorted(failing - expected), sorted(expected - failing)))
    if r.returncode != want["exit"]:
        fail("%s: exit code %d, expected %d" % (name, r.returncode, want["exit"]))
    for k, (status, function) in want.get("status", {}).items():
        c = checks[k]
        got_function = c.get("function")
        if SANITIZED_BUILD and status == "crashed" and c["status"] == status and got_function in function:
            # A grader built with the sanitizers (the asan preset): UBSan or ASan stops a crash
            # before its signal, so the check names the function it called, not the innermost.
            got_function = function
        if c["status"] != status or got_function != function:
            fail("%s: %s is %s in %s, expected %s in %s" % (name, k, c["status"], c.get("function"), status, function))
        if c.get("function") not in r.stdout.decode(errors="replace"):
            fail("%s: the printed grade does not name %s" % (name, c.get("function")))
    if "sanitizer" in want:
        k, headline, text = want["sanitizer"]
        path = os.path.join(g["student"], "CollisionDetection.cpp")
        line = [i + 1 for i, l in enumerate(open(path, encoding="utf-8")) if text in l][0]
        where = "%s at CollisionDetection.cpp:%d" % (headline, line)
        if not checks[k]["got"].startswith(where):
            fail("%s: %s says %r, expected it to start with %r" % (name, k, checks[k]["got"], where))
    if "status" in want and seconds > RUNAWAY_SECONDS:
        fail("%s: the grade took %.1f s, more than %d s" % (name, seconds, RUNAWAY_SECONDS))
    for k in failing:
        c = checks[k]
        if not c.get("got") and c["status"] != "not run":
            fail("%s: %s fails without saying what came back" % (name, k))
    validate_junit(os.path.join(folder, "grade.xml"), src, g)
    print("ok: %s fails exactly %d checks as expected, exit %d, %.2f s" % (name, len(failing), r.returncode, seconds))
    return 0


def table(out, src):
    names = sorted(n for n in os.listdir(out) if os.path.isfile(os.path.join(out, n, "grade.json")))
    if "solution" not in names:
        fail("no solution grade in %s" % out)
    grades = {n: checks_of(load(os.path.join(out, n, "grade.json"))) for n in names}
    wrong = [n for n in names if n != "solution"]
    missing = [n for n in EXPECTED if n not in names]
    if missing:
        fail("no grade for %s (run the Grader.* tests first)" % missing)
    width = max(len(k) for k in grades["solution"])
    print("%-*s  failed by" % (width, "check"))
    never = []
    for k in grades["solution"]:
        # A wrong answer, not a crash or a time limit: the check itself must be able to fail.
        by = [n for n in wrong if grades[n][k]["status"] == "failed"]
        named = [n for n in by if n != "template"]
        print("%-*s  %s" % (width, k, ", ".join(named) + (" (and the template)" if "template" in by else "")
                            if by else "NONE"))
        if not named:
            never.append(k)
    if never:
        fail("checks that no wrong solution answers wrongly: %s" % never)
    print("ok: each of the %d checks gives a wrong answer on at least one wrong solution besides the template"
          % len(grades["solution"]))
    return 0


def main():
    a = sys.argv[1:]
    if len(a) == 5 and a[0] == "grade":
        return grade(*a[1:])
    if len(a) == 3 and a[0] == "table":
        return table(*a[1:])
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main())
