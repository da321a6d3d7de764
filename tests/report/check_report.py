#!/usr/bin/env python3
"""Report.OpensInBrowser: the demo's --report page in a real browser (Debian's chromium, headless).

Runs the demo on tests/report/report-run.txt with --report and --video, then opens report.html in
chromium with networking off (every host resolves nowhere, every proxy is a closed port):
  - the DOM after load (--dump-dom) has a figure.capture with its <img> for every screenshot and
    pick map the script takes, a tr.expect for every expect line (pass or fail as the demo said),
    a tr.ray for every line of events.jsonl, every in-page link resolving, every image loaded
    (the page counts them on load into <body data-images / data-images-broken>), no horizontal
    overflow at a phone's width (390 px) nor at 1280 px;
  - the page makes no network request: chromium's net log (--log-net-log) shows no request of
    the page (network isolation key file://) for anything but file: and data: URLs. The same
    check run on a copy of the page with one external image added must fail (so it can);
  - a screenshot at 1280 px is written (report.png in the work folder).
Usage: check_report.py DEMO SOURCE_ROOT WORK_DIR     Exit 0 pass, 1 fail.
"""
import html.parser
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-default-apps", "--disable-extensions", "--mute-audio",
    "--disable-dev-shm-usage",   # containers often give /dev/shm 64 MB: use /tmp instead
    # Networking off for the page: no name resolves, and any proxy connection is refused.
    "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=http://127.0.0.1:9",
    "--virtual-time-budget=10000",
]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


class Dom(html.parser.HTMLParser):
    """Elements with their attributes, in document order, and each one's enclosing figures."""

    def __init__(self):
        super().__init__()
        self.elements = []   # (tag, attrs dict, id of the enclosing figure.capture or None)
        self.figure = None
        self.depth = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "figure" and "capture" in a.get("class", "").split():
            self.figure = a.get("data-name")
        self.elements.append((tag, a, self.figure))
        if tag not in ("img", "input", "meta", "br", "link"):
            self.depth.append(tag)

    def handle_endtag(self, tag):
        if tag == "figure":
            self.figure = None
        if self.depth and self.depth[-1] == tag:
            self.depth.pop()

    def with_class(self, tag, cls):
        return [a for t, a, _ in self.elements if t == tag and cls in a.get("class", "").split()]


def chromium(args, profile, with_log=False):
    """Chromium's stdout for ARGS in a fresh PROFILE; with_log: (stdout, its log on stderr)."""
    shutil.rmtree(profile, ignore_errors=True)
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        fail("chromium is not installed (tools/quickstart.sh installs it)")
    r = subprocess.run([exe, "--user-data-dir=" + profile] + CHROMIUM_FLAGS + args,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=180)
    if r.returncode != 0:
        fail("chromium exited %d: %s" % (r.returncode, r.stderr.decode(errors="replace")[-2000:]))
    out = r.stdout.decode("utf-8", errors="replace")
    return (out, r.stderr.decode("utf-8", errors="replace")) if with_log else out


def page_requests(net_log):
    """URLs the page (not the browser's own services) asked the network stack for."""
    with open(net_log, encoding="utf-8") as f:
        text = f.read()
    # A net log cut off by the exit lacks its closing brackets.
    try:
        log = json.loads(text)
    except json.JSONDecodeError:
        log = json.loads(text.rstrip().rstrip(",") + "]}")
    names = {v: k for k, v in log["constants"]["logEventTypes"].items()}
    urls = []
    for e in log.get("events", []):
        p = e.get("params", {})
        if names.get(e.get("type")) == "URL_REQUEST_START_JOB" and "file://" in p.get("network_isolation_key", ""):
            urls.append(p.get("url", ""))
    return urls


def external(urls):
    return [u for u in urls if not (u.startswith("file:") or u.startswith("data:"))]


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    demo, src, work = sys.argv[1:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "out")
    script = os.path.join(src, "tests", "report", "report-run.txt")
    run = subprocess.run([demo, script, "--out", out, "--report", "--video", "run.mp4"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
    stdout, stderr = run.stdout.decode(), run.stderr.decode()
    print(stdout + stderr)
    if run.returncode != 1:
        fail("demo exited %d, expected 1 (two expect lines fail on purpose)" % run.returncode)
    report = os.path.join(out, "report.html")
    if "report: " + report not in stdout:
        fail("the demo did not print the report's path last")

    # What the page must show, from the script and the event log (not from the page).
    lines = open(script, encoding="utf-8").read().split("\n")
    commands = [(i + 1, l.split("#")[0].split()) for i, l in enumerate(lines)]
    captures = [w[1] for _, w in commands if w and w[0] in ("screenshot", "pickmap")]
    expects = [n for n, w in commands if w and w[0] == "expect"]
    failed = {int(m) for m in re.findall(r"report-run\.txt:(\d+):\d+: expectation failed", stderr)}
    with open(os.path.join(out, "events.jsonl"), encoding="utf-8") as f:
        rays = sum(1 for l in f if l.strip())
    if not captures or len(expects) < 4 or len(failed) != 2 or rays < 1:
        fail("the script does not exercise the page: %d pictures, %d expects, %d failed, %d rays"
             % (len(captures), len(expects), len(failed), rays))

    net_log = os.path.join(work, "net.json")
    dumped = chromium(["--window-size=1280,900", "--log-net-log=" + net_log, "--dump-dom",
                       pathlib.Path(report).as_uri()], os.path.join(work, "profile"))
    dom = Dom()
    dom.feed(dumped)
    body = [a for t, a, _ in dom.elements if t == "body"]
    if not body:
        fail("no <body> in the dumped DOM")
    body = body[0]

    figures = dom.with_class("figure", "capture")
    names = [f.get("data-name") for f in figures]
    if names != captures:
        fail("film strip %s, script takes %s" % (names, captures))
    for name in captures:
        imgs = [a for t, a, fig in dom.elements if t == "img" and fig == name]
        if not imgs or imgs[0].get("src") != name:
            fail("figure %s has no <img src=%s>" % (name, name))
    rows = dom.with_class("tr", "expect")
    got = [(int(r["id"].split("-")[-1]), "fail" in r["class"].split()) for r in rows]
    want = [(n, n in failed) for n in expects]
    if got != want:
        fail("expect rows (line, failed) %s, expected %s" % (got, want))
    if len(dom.with_class("tr", "ray")) != rays:
        fail("%d ray rows, events.jsonl has %d rays" % (len(dom.with_class("tr", "ray")), rays))
    images = [a for t, a, _ in dom.elements if t == "img"]
    if body.get("data-images") != str(len(images)) or body.get("data-images-broken") != "0":
        fail("images: page counted %s, %s broken; the DOM has %d"
             % (body.get("data-images"), body.get("data-images-broken"), len(images)))
    if body.get("data-overflow-x") != "false":
        fail("the page is wider than a 1280 px window")
    ids = {a["id"] for _, a, _ in dom.elements if "id" in a}
    for _, a, _ in dom.elements:
        for attr in ("href", "src"):
            v = a.get(attr)
            if v is None:
                continue
            if v.startswith("#"):
                if v[1:] not in ids:
                    fail("link %s has no target" % v)
            elif re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:|^//", v):
                fail("%s=%s is not a relative reference" % (attr, v))
    if not [a for t, a, _ in dom.elements if t == "video" and a.get("src") == "run.mp4"]:
        fail("the video is not embedded")

    requests = page_requests(net_log)
    if external(requests):
        fail("the page asked the network for %s" % external(requests))

    # The check above can fail: the same page with one external image is caught.
    bad = os.path.join(out, "report-with-external-image.html")
    with open(report, encoding="utf-8") as f:
        text = f.read()
    with open(bad, "w", encoding="utf-8") as f:
        f.write(text.replace("<body>", '<body><img src="http://192.0.2.1/tracker.png">', 1))
    bad_log = os.path.join(work, "net-bad.json")
    chromium(["--log-net-log=" + bad_log, "--dump-dom", pathlib.Path(bad).as_uri()], os.path.join(work, "profile-bad"))
    if "http://192.0.2.1/tracker.png" not in external(page_requests(bad_log)):
        fail("the network check did not catch an external image (it cannot fail as it is)")
    os.remove(bad)

    phone = Dom()
    phone.feed(chromium(["--window-size=390,844", "--dump-dom", pathlib.Path(report).as_uri()], os.path.join(work, "profile")))
    phone_body = [a for t, a, _ in phone.elements if t == "body"][0]
    if phone_body.get("data-overflow-x") != "false":
        fail("the page is wider than a 390 px phone screen")

    shot = os.path.join(work, "report.png")
    chromium(["--window-size=1280,2400", "--screenshot=" + shot, pathlib.Path(report).as_uri()], os.path.join(work, "profile"))
    if not os.path.exists(shot) or os.path.getsize(shot) < 10000:
        fail("no screenshot of the page")
    print("ok: %d pictures, %d expect rows (%d failed), %d ray rows, %d images loaded, no network request, "
          "fits 390 px and 1280 px; screenshot %s" % (len(figures), len(rows), len(failed), rays, len(images), shot))
    return 0


if __name__ == "__main__":
    sys.exit(main())
