#!/usr/bin/env python3
"""Grader.PageOpensInBrowser: grade pages from the Grader.* runs in a real browser (Debian's
chromium, headless, networking off as tests/report/check_report.py sets it), read back against
the run's grade.json:
  - no script error in the browser's log and no <script> element (the page has no script);
  - only the elements the page writes (so no text became markup: the grader of a solution whose
    sanitizer report prints std::allocator<float> must show it as text);
  - the title names the student folder; a summary row, a nav link and one <section> per section
    of grade.json, failing sections first; one row per check with its title and status, and for
    each check that did not pass its case list (case, cast, at, expected, got, function, note)
    with the JSON's text to the character (the escaping round trip).
The same checks on copies of one page broken three ways (markup unescaped, a section gone, a
script error) must fail, so they can.
Usage: check_grade_page.py OUT WORK NAME...   (OUT/NAME/grade.html and grade.json)
Exit 0 pass, 1 fail.
"""
import html.parser
import json
import os
import pathlib
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "report"))
from check_report import chromium, fail  # noqa: E402

# The elements GradePage.cpp writes.
ALLOWED = {"html", "head", "meta", "title", "style", "body", "header", "nav", "h1", "h2", "h3", "p", "code", "a",
           "section", "div", "table", "thead", "tbody", "tr", "th", "td", "dl", "dt", "dd", "details", "summary",
           "pre", "span", "figure", "img", "figcaption", "b", "i"}
VOID = {"meta", "img", "br", "input", "link", "hr"}
CASE_FIELDS = ["case", "cast", "object", "expected", "got", "function", "note"]


class Node:
    def __init__(self, tag, attrs, parent):
        self.tag, self.attrs, self.parent, self.children = tag, attrs, parent, []

    def text(self):
        return "".join(c if isinstance(c, str) else c.text() for c in self.children)

    def walk(self):
        yield self
        for c in self.children:
            if isinstance(c, Node):
                yield from c.walk()

    def classes(self):
        return self.attrs.get("class", "").split()


class Tree(html.parser.HTMLParser):
    """The dumped DOM as a tree; text with character references resolved."""

    def __init__(self, dom):
        super().__init__(convert_charrefs=True)
        self.root = self.at = Node("#document", {}, None)
        self.feed(dom)
        self.close()

    def handle_starttag(self, tag, attrs):
        node = Node(tag, dict(attrs), self.at)
        self.at.children.append(node)
        if tag not in VOID:
            self.at = node

    def handle_endtag(self, tag):
        n = self.at
        while n is not None and n.tag != tag:
            n = n.parent
        if n is not None and n.parent is not None:
            self.at = n.parent

    def handle_data(self, data):
        self.at.children.append(data)


def problems(page, grade, work, name):
    """What is wrong with PAGE (a grade.html) read back in chromium, against GRADE (its grade.json)."""
    dom, log = chromium(["--window-size=1280,900", "--enable-logging=stderr", "--v=0", "--dump-dom",
                         pathlib.Path(page).as_uri()], os.path.join(work, "profile-" + name), with_log=True)
    found = []
    errors = [l for l in log.splitlines() if ":CONSOLE" in l and ("Uncaught" in l or "rror" in l)]
    if errors:
        found.append("script errors: %s" % errors[:3])
    nodes = list(Tree(dom).root.walk())[1:]
    odd = sorted({n.tag for n in nodes} - ALLOWED)
    if odd:
        found.append("elements the page does not write (text became markup?): %s" % odd)
    by_id = {}
    for n in nodes:
        if "id" in n.attrs:
            by_id.setdefault(n.attrs["id"], []).append(n)
    titles = [n for n in nodes if n.tag == "title"]
    if not titles or titles[0].text() != "Grade: " + grade["student"]:
        found.append("title %r, expected it to name %s" % (titles[0].text() if titles else None, grade["student"]))

    sections = grade["sections"]
    rows = [n for n in nodes if n.tag == "tr" and "section" in n.classes()]
    want = [(s["title"], s["passed"] == s["total"]) for s in sections]
    got = [([c for c in r.children if isinstance(c, Node)] or [Node("td", {}, r)])[0].text() for r in rows]
    got = [(t, "ok" in r.classes()) for t, r in zip(got, rows)]
    if got != want:
        found.append("summary rows (title, passed) %s, grade.json %s" % (got, want))
    links = [n.attrs.get("href") for n in nodes if n.tag == "a" and n.parent and n.parent.tag == "nav"]
    for s in sections:
        if "#section-" + s["id"] not in links:
            found.append("no nav link to section %s" % s["id"])
    order = [n.attrs["id"][len("section-"):] for n in nodes if n.tag == "section" and n.attrs.get("id", "").startswith("section-")]
    failing = [s["id"] for s in sections if s["passed"] != s["total"]]
    passing = [s["id"] for s in sections if s["passed"] == s["total"]]
    if order != failing + passing:
        found.append("sections on the page %s, expected the failing %s then the passing %s" % (order, failing, passing))

    for s in sections:
        for c in s["checks"]:
            key = "check-%s-%s" % (s["id"], c["id"])
            row = by_id.get(key, [])
            if len(row) != 1:
                found.append("%d rows for %s" % (len(row), key))
                continue
            cells = [x for x in row[0].children if isinstance(x, Node) and x.tag == "td"]
            ok = c["status"] == "passed"
            if len(cells) != 3 or cells[0].text() != c["title"] or cells[1].text() != c["status"] or \
                    ("ok" if ok else "bad") not in row[0].classes():
                found.append("%s reads %s, grade.json says %r %s" % (key, [x.text() for x in cells], c["title"], c["status"]))
                continue
            if ok:
                continue
            dds = [n.text() for n in cells[2].walk() if n.tag == "dd"]
            expect = [c[f] for f in CASE_FIELDS if c.get(f)]
            if dds != expect:
                found.append("%s's case list %s, grade.json %s" % (key, dds, expect))
    return found


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    out, work, names = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for name in names:
        page = os.path.join(out, name, "grade.html")
        with open(os.path.join(out, name, "grade.json"), encoding="utf-8") as f:
            grade = json.load(f)
        found = problems(page, grade, work, name)
        if found:
            fail("%s:\n  %s" % (page, "\n  ".join(found)))
        checks = sum(len(s["checks"]) for s in grade["sections"])
        print("ok: %s reads back: %d sections, %d checks, no script error, no stray markup" % (page, len(grade["sections"]), checks))

    # The checks can fail: copies of the first page broken three ways.
    name = names[0]
    with open(os.path.join(out, name, "grade.html"), encoding="utf-8") as f:
        text = f.read()
    with open(os.path.join(out, name, "grade.json"), encoding="utf-8") as f:
        grade = json.load(f)
    first = grade["sections"][0]["id"]
    broken = {
        "unescaped": text.replace("&lt;", "<").replace("&gt;", ">").replace("&#39;", "'"),
        "section-gone": text.replace('<section id="section-%s"' % first, '<section id="gone"', 1),
        "script-error": text.replace("<body>", "<body><script>noSuchFunction();</script>", 1),
    }
    for how, copy in broken.items():
        page = os.path.join(work, "grade-%s.html" % how)
        with open(page, "w", encoding="utf-8") as f:
            f.write(copy)
        found = problems(page, grade, work, how)
        if not found:
            fail("a copy of %s's page with %s passes: the check cannot fail as it is" % (name, how))
        print("ok: the copy with %s fails: %s" % (how, found[0][:160]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
