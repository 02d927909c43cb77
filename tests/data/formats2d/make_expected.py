#!/usr/bin/env python3
"""Regenerates expected.tsv: OpenSCAD 2021.01's figures for the drawings and heightmaps here.

Each case is a scene OpenSCAD evaluates; 2D imports are extruded by 1 so that the STL's
volume is the drawing's area. Output columns: case, volume, min x y z, max x y z, vertices
(distinct STL vertices). Run from anywhere: python3 tests/data/formats2d/make_expected.py
"""
import os, struct, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = [
    ("square_hole.dxf", 'linear_extrude(1) import("square_hole.dxf");'),
    ("layers.dxf:B", 'linear_extrude(1) import("layers.dxf", layer = "B");'),
    ("layers.dxf:origin_scale", 'linear_extrude(1) import("layers.dxf", layer = "A", origin = [5, 5], scale = 2);'),
    ("slot.dxf", 'linear_extrude(1) import("slot.dxf");'),
    ("circle.dxf:fn36", 'linear_extrude(1) import("circle.dxf", $fn = 36);'),
    ("circle.dxf:default", 'linear_extrude(1) import("circle.dxf");'),
    ("rect_circle.svg", 'linear_extrude(1) import("rect_circle.svg");'),
    ("arc_path.svg", 'linear_extrude(1) import("arc_path.svg");'),
    ("group_transform.svg", 'linear_extrude(1) import("group_transform.svg");'),
    ("stroke_line.svg", 'linear_extrude(1) import("stroke_line.svg");'),
    ("rect_circle.svg:center", 'linear_extrude(1) import("rect_circle.svg", center = true);'),
    ("ellipse.dxf", 'linear_extrude(1) import("ellipse.dxf");'),
    ("blocks.dxf", 'linear_extrude(1) import("blocks.dxf");'),
    ("open_arc.dxf", 'linear_extrude(1) import("open_arc.dxf", $fn = 24);'),
    ("curves.svg", 'linear_extrude(1) import("curves.svg");'),
    ("rounded_ellipse.svg", 'linear_extrude(1) import("rounded_ellipse.svg");'),
    ("skew_nested.svg", 'linear_extrude(1) import("skew_nested.svg");'),
    ("skew_nested.svg:dpi96", 'linear_extrude(1) import("skew_nested.svg", dpi = 96);'),
    ("ramp.dat", 'surface("ramp.dat");'),
    ("ramp.dat:center", 'surface("ramp.dat", center = true);'),
    ("ragged.dat", 'surface("ragged.dat");'),
    ("grey.png", 'surface("grey.png");'),
    ("grey.png:invert", 'surface("grey.png", invert = true);'),
]


def stl_figures(path):
    data = open(path, "rb").read()
    tris = []
    if data.startswith(b"solid"):
        verts = [tuple(map(float, l.split()[1:4])) for l in data.decode().splitlines()
                 if l.strip().startswith("vertex")]
        tris = [verts[i:i + 3] for i in range(0, len(verts), 3)]
    else:
        n = struct.unpack("<I", data[80:84])[0]
        for i in range(n):
            f = struct.unpack("<12f", data[84 + 50 * i:84 + 50 * i + 48])
            tris.append([f[3:6], f[6:9], f[9:12]])
    vol = 0.0
    for a, b, c in tris:
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
    pts = [p for t in tris for p in t]
    lo = [min(p[i] for p in pts) for i in range(3)]
    hi = [max(p[i] for p in pts) for i in range(3)]
    return vol, lo, hi, len(set(pts))


def main():
    rows = ["# case\tvolume\tminx\tminy\tminz\tmaxx\tmaxy\tmaxz\tvertices  (OpenSCAD 2021.01, make_expected.py)"]
    with tempfile.TemporaryDirectory() as tmp:
        for name, scene in CASES:
            scad = os.path.join(HERE, "_case.scad")
            open(scad, "w").write(scene + "\n")
            stl = os.path.join(tmp, "out.stl")
            subprocess.run(["openscad", "-o", stl, scad], check=True, capture_output=True)
            os.remove(scad)
            vol, lo, hi, nv = stl_figures(stl)
            rows.append("\t".join([name, "%.9g" % vol] + ["%.9g" % v for v in lo + hi] + [str(nv)]))
    open(os.path.join(HERE, "expected.tsv"), "w").write("\n".join(rows) + "\n")


if __name__ == "__main__":
    sys.exit(main())
