#!/usr/bin/env python3
"""Writes openscad_hull_minkowski.tsv: the volume and bounding box OpenSCAD 2021.01
(/usr/bin/openscad) computes for each scene below (hull, minkowski, resize, render), read
from the ASCII STL it exports (6 significant digits). The tests (tests/io/scad_hull_minkowski_test.cpp)
compare Coons' results with these figures; they never run OpenSCAD.

    python3 tests/data/openscad_hull_minkowski.py   # from the repository root
"""
import os
import subprocess
import sys
import tempfile

CASES = [
    ("hull_cube_sphere", "hull() { cube(10); translate([20, 0, 0]) sphere(5, $fn = 20); }"),
    ("hull_cylinder_cube",
     "hull() { cylinder(h = 5, r = 3, $fn = 24); translate([10, 10, 10]) cube(2, center = true); }"),
    ("hull_of_a_union", "hull() union() { cube([10, 1, 1]); cube([1, 10, 1]); cube([1, 1, 10]); }"),
    ("minkowski_rounded_box", "minkowski() { cube([10, 10, 2]); sphere(2, $fn = 16); }"),
    ("minkowski_box_cylinder",
     "minkowski() { cube([10, 20, 5], center = true); cylinder(r = 2, h = 1, $fn = 20); }"),
    ("minkowski_three_convex",
     "minkowski() { cube(4); sphere(1, $fn = 12); rotate([0, 0, 45]) cube([1, 1, 3]); }"),
    ("minkowski_l_shape_sphere",
     "minkowski() { difference() { cube(10); translate([5, 5, -1]) cube(12); } sphere(1, $fn = 12); }"),
    ("minkowski_l_shape_cube",
     "minkowski() { union() { cube([20, 10, 10]); cube([10, 20, 10]); } cube(2, center = true); }"),
    ("resize_sphere_auto", "resize([20, 0, 0], auto = true) sphere(5, $fn = 24);"),
    ("resize_cube", "resize([10, 20, 30]) cube(1);"),
    ("resize_cylinder_partial_auto",
     "resize([0, 0, 10], auto = [true, false, true]) cylinder(h = 5, r = 2, $fn = 16);"),
    ("resize_auto_takes_the_largest_size", "resize([5, 4, 0], auto = true) cube([10, 1, 1]);"),
    ("resize_of_a_union", "resize([30, 0, 0], auto = [false, true, false]) { cube(5); translate([8, 0, 0]) cube(2); }"),
    ("render_difference", "render() difference() { cube(5); sphere(3, $fn = 16); }"),
]


def stl_figures(path):
    tris, tri = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "vertex":
                tri.append(tuple(float(x) for x in w[1:4]))
                if len(tri) == 3:
                    tris.append(tri)
                    tri = []
    vol = 0.0
    lo, hi = [float("inf")] * 3, [float("-inf")] * 3
    for a, b, c in tris:
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
        for p in (a, b, c):
            for i in range(3):
                lo[i], hi[i] = min(lo[i], p[i]), max(hi[i], p[i])
    return vol, lo, hi


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    rows = ["# name\tscene\tvolume\tminx\tminy\tminz\tmaxx\tmaxy\tmaxz  (OpenSCAD 2021.01, "
            "written by openscad_hull_minkowski.py)"]
    with tempfile.TemporaryDirectory() as tmp:
        for name, scene in CASES:
            src, out = os.path.join(tmp, name + ".scad"), os.path.join(tmp, name + ".stl")
            with open(src, "w") as f:
                f.write(scene + "\n")
            subprocess.run(["/usr/bin/openscad", "-o", out, src], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            vol, lo, hi = stl_figures(out)
            rows.append("\t".join([name, scene, repr(vol)] + [repr(v) for v in lo + hi]))
            print(name, vol, lo, hi, file=sys.stderr)
    with open(os.path.join(here, "openscad_hull_minkowski.tsv"), "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
