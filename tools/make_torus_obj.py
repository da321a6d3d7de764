#!/usr/bin/env python3
"""Writes Assets/Meshes/torus.obj: a torus about the local Y axis (ring radius 2, tube radius
0.7), 48 segments around the ring and 24 around the tube, counter-clockwise faces seen from
outside. The default world's mesh object; a ray through the hole misses it, which no box or
sphere volume could show. Deterministic: the same bytes every run."""
import math
import pathlib
import sys

RING, TUBE = 2.0, 0.7
SEGMENTS, SIDES = 48, 24


def main(path):
    lines = ["# Torus: ring radius %g, tube radius %g, %d x %d quads (tools/make_torus_obj.py)"
             % (RING, TUBE, SEGMENTS, SIDES)]
    for i in range(SEGMENTS):
        u = 2.0 * math.pi * i / SEGMENTS
        for j in range(SIDES):
            v = 2.0 * math.pi * j / SIDES
            r = RING + TUBE * math.cos(v)
            lines.append("v %.6f %.6f %.6f" % (r * math.cos(u), TUBE * math.sin(v), -r * math.sin(u)))
    for i in range(SEGMENTS):
        for j in range(SIDES):
            a = i * SIDES + j + 1
            b = ((i + 1) % SEGMENTS) * SIDES + j + 1
            c = ((i + 1) % SEGMENTS) * SIDES + (j + 1) % SIDES + 1
            d = i * SIDES + (j + 1) % SIDES + 1
            lines.append("f %d %d %d" % (a, b, c))
            lines.append("f %d %d %d" % (a, c, d))
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "Assets/Meshes/torus.obj")
