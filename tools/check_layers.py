#!/usr/bin/env python3
"""Layering check: which engine folder may include which (CI runs it; tests/layering/).

Tiers, each a folder:
    Maths      CSC8503Common/Maths/       may include nothing else
    Collision  CSC8503Common/Collision/   Maths
    Input      CSC8503Common/Input/       Maths
    Debug      CSC8503Common/Debug/       Maths
    World      CSC8503Common/World/       Maths, Collision
    Plugins    Plugins/                   Maths, Collision, World, Input, Debug
    CSC8503    CSC8503/ (the app)         everything
A tier may always include itself. A source file directly in CSC8503Common/, or in a folder of
it that is no tier, is an error. tests/ and tools/ are not checked.

Modules: a module is the folder a file is in (CSC8503/Game, Plugins/OpenGLRendering/Scene, ...).
The module graph (an edge per module that includes from another) must have no cycle, even
inside one tier, and must keep the module rules in MODULE_RULES below.

Units: a unit is the files of one folder that share a name up to the extension (OutputFolder.h
and OutputFolder.cpp; Vector3.h and Vector3.inl). The unit graph (an edge per unit with a file
that includes a file of another) must have no cycle either, inside a module as across modules,
except within a group of ALLOWED_UNIT_CYCLES below.

Randomness: no source file under CSC8503Common/, Plugins/, CSC8503/, tests/ or tools/ may name a
std::*_distribution outside a comment (the layering test writes its failing fixture at
configure time): the standard fixes std::mt19937's numbers but not any distribution's, so they
differ between standard libraries; CSC8503Common/Maths/Sampler.h draws the same everywhere.

Includes: only quoted includes count. "X" is looked up first relative to the including file,
then as a path suffix ("Maths/Vector3.h" or "Vector3.h") of the project's source files under
CSC8503Common/, Plugins/ and CSC8503/; one that matches several files is an error, one that
matches none is a system or third-party header and is ignored, as are <...> includes and
includes inside // or /* */ comments. Files scanned: .h .hpp .cpp .c .inl.

Usage: check_layers.py [--root DIR] [--markdown | --check-readme FILE]
Exit 0: clean (or markdown printed); 1: violations, cycles or a stale layout document; 2: bad usage or
an unreadable tree.
"""
import argparse
import difflib
import os
import posixpath
import re
import sys
from collections import defaultdict, deque

ROOTS = ("CSC8503Common", "Plugins", "CSC8503")
RANDOM_ROOTS = ROOTS + ("tests", "tools")       # where the distribution rule looks
SOURCE_EXTENSIONS = (".h", ".hpp", ".cpp", ".c", ".inl")
ENGINE_TIERS = ("Maths", "Collision", "World", "Input", "Debug")  # folders of CSC8503Common
EVERYTHING = ("Maths", "Collision", "World", "Input", "Debug", "Plugins")
# tier -> (folder, the other tiers it may include)
TIERS = {
    "CSC8503": ("CSC8503/", EVERYTHING),
    "Plugins": ("Plugins/", ("Maths", "Collision", "World", "Input", "Debug")),
    "World": ("CSC8503Common/World/", ("Maths", "Collision")),
    "Collision": ("CSC8503Common/Collision/", ("Maths",)),
    "Input": ("CSC8503Common/Input/", ("Maths",)),
    "Debug": ("CSC8503Common/Debug/", ("Maths",)),
    "Maths": ("CSC8503Common/Maths/", ()),
}
ROWS = (("CSC8503",), ("Plugins",), ("World",), ("Collision", "Input", "Debug"), ("Maths",))
ARROWS = "arrows point Maths <- Collision <- World <- Plugins <- CSC8503"
# Module rules: (user, used, why): user must not include from used. A name stands for that
# module and every module in its subfolders; a rule never applies to a module inside `used`.
MODULE_RULES = (
    ("Plugins/FileIO", "Plugins/OpenGLRendering", "FileIO is GL-free"),
    ("Plugins/Video", "Plugins/OpenGLRendering", "Video is GL-free"),
    ("Plugins/OpenGLRendering", "Plugins/OpenGLRendering/Scene",
     "Scene builds on OpenGLRendering"),
)
# Unit cycles allowed: (units, why): a cycle whose units are all in one group is not reported.
ALLOWED_UNIT_CYCLES = (
    ({"CSC8503Common/Maths/Matrix3", "CSC8503Common/Maths/Matrix4", "CSC8503Common/Maths/Quaternion"},
     "each converts from the others, with the tutorial's constructors; the headers only "
     "forward-declare, the sources include"),
)
MARK_BEGIN, MARK_END = "<!-- layering:begin -->", "<!-- layering:end -->"

# Comments become blanks (newlines kept, so line numbers hold); string literals are skipped
# whole so a "//" inside one is no comment; raw strings are blanked (an #include in one is text).
TOKEN = re.compile(r'''(?P<comment>//[^\n]*|/\*.*?(?:\*/|\Z))
    | (?P<raw>\b(?:u8|u|U|L)?R"(?P<delim>[^()\\\s"]{0,16})\(.*?\)(?P=delim)")
    | "(?:\\.|[^"\\\n])*"? | '(?:\\.|[^'\\\n])*'?''', re.S | re.X)
INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*"([^"\n]+)"', re.M)
DISTRIBUTION = re.compile(r"\bstd\s*::\s*(\w+_distribution)\b")


class TreeError(Exception):
    """The tree can't be read (exit 2)."""


def strip_comments(text):
    def blank(m):
        if m.group("comment") is None and m.group("raw") is None:
            return m.group(0)
        return re.sub(r"[^\n]", " ", m.group(0))
    return TOKEN.sub(blank, text)


def tier_of(path):
    parts = path.split("/")
    if parts[0] != "CSC8503Common":
        return parts[0]
    return parts[1] if len(parts) > 2 and parts[1] in ENGINE_TIERS else None


def module_tier(module):
    return tier_of(module + "/x")


def show(module):
    """Display name: CSC8503Common/Maths is just Maths."""
    head, _, rest = module.partition("/")
    return rest if head == "CSC8503Common" and module_tier(module) else module


def within(module, name):
    return module == name or module.startswith(name + "/")


def read_tree(root):
    """{path relative to root: text} of the source files under RANDOM_ROOTS."""
    if not os.path.isdir(root):
        raise TreeError(f"{root}: not a directory")
    files = {}
    for top in (t for t in RANDOM_ROOTS if os.path.isdir(os.path.join(root, t))):
        for folder, dirs, names in os.walk(os.path.join(root, top), onerror=unreadable):
            dirs[:] = sorted(d for d in dirs if not d.startswith("."))
            for name in sorted(n for n in names if n.endswith(SOURCE_EXTENSIONS)):
                path = os.path.join(folder, name)
                try:
                    with open(path, encoding="utf-8", errors="replace") as f:
                        files[os.path.relpath(path, root).replace(os.sep, "/")] = f.read()
                except OSError as e:
                    raise TreeError(f"{path}: {e.strerror}") from e
    if not any(f.split("/", 1)[0] in ROOTS for f in files):
        raise TreeError(f"{root}: no source files under {', '.join(ROOTS)}")
    return files


def unreadable(e):
    raise TreeError(f"{e.filename}: {e.strerror}")


def resolve(path, include, files, by_name):
    """The project files an include can mean: [] (not ours), [one], or several (ambiguous)."""
    here = posixpath.normpath(posixpath.join(posixpath.dirname(path), include))
    if here in files:
        return [here]
    parts = [p for p in posixpath.normpath(include).split("/") if p not in ("", ".", "..")]
    if not parts:
        return []
    return [f for f in by_name.get(parts[-1], ()) if f.split("/")[-len(parts):] == parts]


def unit_of(path):
    """The unit a file belongs to: its path without the extension."""
    return posixpath.splitext(path)[0]


def analyse(files):
    """Returns (modules {module: [files, lines]}, edges {a: {b: [file:line]}}, unit_edges
    {unit: {unit: [file:line]}}, errors)."""
    by_name = defaultdict(list)
    for f in files:
        by_name[f.rsplit("/", 1)[-1]].append(f)
    modules = defaultdict(lambda: [0, 0])
    edges = defaultdict(lambda: defaultdict(list))
    unit_edges = defaultdict(lambda: defaultdict(list))
    errors = []
    for path in sorted(files):
        text, module, tier = files[path], posixpath.dirname(path), tier_of(path)
        modules[module][0] += 1
        modules[module][1] += text.count("\n") + (0 if text.endswith("\n") or not text else 1)
        if tier is None:
            errors.append(f"{path}:1: file is in no tier folder (CSC8503Common/"
                          f"{{{','.join(ENGINE_TIERS)}}}/)")
        stripped = strip_comments(text)
        for m in INCLUDE.finditer(stripped):
            where = f"{path}:{stripped.count(chr(10), 0, m.start()) + 1}"
            include, hits = m.group(1), resolve(path, m.group(1), files, by_name)
            if len(hits) > 1:
                errors.append(f'{where}: "{include}" is ambiguous: matches {" and ".join(hits)}')
                continue
            if not hits:
                continue
            if unit_of(hits[0]) != unit_of(path):
                unit_edges[unit_of(path)][unit_of(hits[0])].append(where)
            used = posixpath.dirname(hits[0])
            if used != module:
                edges[module][used].append(where)
            used_tier = tier_of(hits[0])
            if tier and used_tier and used_tier != tier and used_tier not in TIERS[tier][1]:
                errors.append(f'{where}: tier {tier} includes "{include}" from tier '
                              f'{used_tier} ({ARROWS})')
            for user, banned, why in MODULE_RULES:
                if within(module, user) and within(used, banned) and not within(module, banned):
                    errors.append(f'{where}: module {show(module)} includes "{include}" from '
                                  f'module {show(used)} ({why})')
    return modules, edges, unit_edges, errors


def random_violations(files):
    """'path:line: ...' for each std::*_distribution named outside a comment."""
    found = []
    for path in sorted(files):
        stripped = strip_comments(files[path])
        for m in DISTRIBUTION.finditer(stripped):
            found.append(f"{path}:{stripped.count(chr(10), 0, m.start()) + 1}: std::{m.group(1)}: "
                         "its numbers differ between standard libraries; draw through "
                         "CSC8503Common/Maths/Sampler.h")
    return found


def find_cycles(modules, edges):
    """The shortest cycle through each node (module or unit) that is on one, each cycle once."""
    cycles = set()
    for start in sorted(modules):
        came_from, queue = {start: None}, deque([start])
        while queue:
            node = queue.popleft()
            for nxt in sorted(edges.get(node, ())):
                if nxt == start:
                    path = [node]
                    while came_from[path[-1]] is not None:
                        path.append(came_from[path[-1]])
                    path.reverse()
                    turn = path.index(min(path))
                    cycles.add(tuple(path[turn:] + path[:turn]))
                    queue.clear()
                    break
                if nxt not in came_from:
                    came_from[nxt] = node
                    queue.append(nxt)
    return sorted(cycles)


def order(modules):
    rank = {t: i for i, t in enumerate(TIERS)}
    return sorted(modules, key=lambda m: (rank.get(module_tier(m), len(rank)), m))


def graph_lines(modules, edges):
    lines = []
    for m in order(modules):
        deps = ", ".join(show(d) for d in order(edges.get(m, {}))) or "(none)"
        lines.append(f"{show(m)} ({modules[m][0]} files, {modules[m][1]} lines) -> {deps}")
    return lines


def wrap(name, deps, width=76):
    """'name -> a, b, c' folded under the first dependency when it gets long."""
    if not deps:
        return [name]
    lines, line = [], name + " -> "
    for i, dep in enumerate(deps):
        piece = dep + ("," if i < len(deps) - 1 else "")
        if i and len(line) + len(piece) > width:
            lines.append(line.rstrip())
            line = " " * (len(name) + 4)
        line += piece + " "
    return lines + [line.rstrip()]


def box(title, body, height):
    body = body + [""] * (height - len(body))
    width = max([len(title) + 3] + [len(b) for b in body])
    return (["+-- " + title + " " + "-" * (width - len(title) - 2) + "+"]
            + ["| " + b.ljust(width) + " |" for b in body] + ["+" + "-" * (width + 2) + "+"])


def markdown(modules, edges):
    # File counts, not line counts: the README must not go stale with every edit of a body.
    tier_files = defaultdict(int)
    for m, (n, _lines) in modules.items():
        tier_files[module_tier(m)] += n
    out = ["| Tier | Folder | May include | Files |", "|---|---|---|--:|"]
    for tier, (folder, allowed) in TIERS.items():
        may = "everything" if allowed == EVERYTHING else ", ".join(allowed) or "nothing"
        out.append(f"| {tier} | `{folder}` | {may} | {tier_files[tier]} |")
    if None in tier_files:
        out.append(f"| (no tier) | `CSC8503Common/` | - | {tier_files[None]} |")
    rows = []  # each tier row of the picture: its boxes side by side, centred
    for tiers in list(ROWS) + ([(None,)] if None in tier_files else []):
        bodies = []
        for tier in tiers:
            body = []
            for m in (m for m in order(modules) if module_tier(m) == tier):
                body += wrap(show(m), [show(d) for d in order(edges.get(m, {}))])
            bodies.append(body or ["(no files)"])
        boxes = [box(t or "no tier", b, max(map(len, bodies))) for t, b in zip(tiers, bodies)]
        rows.append(["  ".join(parts) for parts in zip(*boxes)])
    width = max(len(row[0]) for row in rows)
    picture = []
    for row in rows:
        if picture:
            picture += [" " * (width // 2) + "|", " " * (width // 2) + "v"]
        picture += [" " * ((width - len(row[0])) // 2) + line for line in row]
    return "\n".join(out + ["", "Modules, arrows from user to used:", "", "```text"]
                     + picture + ["```"]) + "\n"


def check_readme(readme, expected):
    try:
        with open(readme, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        print(f"{readme}: {e.strerror}", file=sys.stderr)
        return 2
    begin, end = text.find(MARK_BEGIN), text.find(MARK_END)
    if begin < 0 or end < begin:
        print(f"{readme}: no {MARK_BEGIN} ... {MARK_END} section; put the output of "
              "tools/check_layers.py --markdown between those two lines")
        return 1
    actual, want = text[begin + len(MARK_BEGIN):end], "\n" + expected
    if actual == want:
        print(f"{readme}: layering section is up to date")
        return 0
    print(f"{readme}: layering section differs from tools/check_layers.py --markdown:")
    sys.stdout.writelines(difflib.unified_diff(
        actual.splitlines(True), want.splitlines(True), f"{readme} (between the markers)",
        "check_layers.py --markdown"))
    return 1


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))), help="repository root (default: this script's parent)")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--markdown", action="store_true", help="print the layout table and picture (docs/layout.md)")
    mode.add_argument("--check-readme", metavar="FILE",
                      help=f"fail unless FILE's {MARK_BEGIN} section is the --markdown output")
    args = parser.parse_args(argv)
    try:
        tree = read_tree(args.root)
    except TreeError as e:
        print(f"check_layers: {e}", file=sys.stderr)
        return 2
    modules, edges, unit_edges, errors = analyse(
        {f: text for f, text in tree.items() if f.split("/", 1)[0] in ROOTS})
    if args.markdown:
        sys.stdout.write(markdown(modules, edges))
        return 0
    if args.check_readme:
        return check_readme(args.check_readme, markdown(modules, edges))
    print("\n".join(graph_lines(modules, edges)))
    errors += random_violations(tree)
    for error in errors:
        print(error)
    units = {unit_of(f) for f in tree if f.split("/", 1)[0] in ROOTS}
    cycles = find_cycles(modules, edges)
    unit_cycles = [c for c in find_cycles(units, unit_edges)
                   if not any(set(c) <= group for group, _why in ALLOWED_UNIT_CYCLES)]
    for kind, found, graph, name in (("cycle", cycles, edges, show),
                                     ("unit cycle", unit_cycles, unit_edges, str)):
        for cycle in found:
            hops = zip(cycle, cycle[1:] + cycle[:1])
            via = " ".join(sorted(graph[a][b])[0] for a, b in hops)
            print(f"{kind}: {' -> '.join(name(m) for m in cycle + cycle[:1])} (via {via})")
    if errors or cycles or unit_cycles:
        print(f"layering: FAILED ({len(errors)} violations, {len(cycles)} cycles, "
              f"{len(unit_cycles)} unit cycles)")
        return 1
    print(f"layering: OK ({len(modules)} modules, {sum(map(len, edges.values()))} edges; "
          f"{len(units)} units, {sum(map(len, unit_edges.values()))} unit edges)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
