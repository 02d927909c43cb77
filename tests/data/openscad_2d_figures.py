#!/usr/bin/env python3
"""Writes openscad_2d_figures.tsv: OpenSCAD 2021.01's figures for a set of 2D scenes.

For each scene, OpenSCAD exports the 2D result to SVG; the figures are read from the SVG
path: the number of contours, the number of vertices, the area (the sum of the contours'
signed areas, y flipped back) and the bounding box. OpenSCAD writes 6 significant digits,
so areas and bounds are good to about 1e-6 relative. The tests (tests/io/scad_2d_test.cpp)
evaluate the same scenes and compare; they never run OpenSCAD.

Usage: python3 tests/data/openscad_2d_figures.py [/usr/bin/openscad]
"""
import os
import re
import subprocess
import sys
import tempfile

# name, scene (one line, no tabs)
SCENES = [
    ("square_minus_circle", "difference() { square(10, center = true); circle(3); }"),
    ("square_minus_circle_fn64", "difference() { square(10, center = true); circle(3, $fn = 64); }"),
    ("difference_many", "difference() { square(20); translate([5, 5]) circle(3); translate([15, 15]) circle(3); square(4, center = true); }"),
    ("offset_r_square", "offset(r = 2) square(10);"),
    ("offset_r_square_fn32", "offset(r = 2, $fn = 32) square(10);"),
    ("offset_r_square_fs", "offset(r = 3, $fa = 5, $fs = 0.5) square(10);"),
    ("offset_r_negative", "offset(r = -2) square(10);"),
    ("offset_r_negative_circle", "offset(r = -1.5, $fn = 40) circle(5, $fn = 40);"),
    ("offset_delta_square", "offset(delta = 2) square(10);"),
    ("offset_delta_negative", "offset(delta = -2) square(10);"),
    ("offset_chamfer_square", "offset(delta = 2, chamfer = true) square(10);"),
    ("offset_delta_triangle", "offset(delta = 1) polygon([[0, 0], [10, 0], [3, 8]]);"),
    ("offset_chamfer_triangle", "offset(delta = 1, chamfer = true) polygon([[0, 0], [10, 0], [3, 8]]);"),
    ("offset_r_with_hole", "offset(r = 1, $fn = 24) difference() { square(20, center = true); square(10, center = true); }"),
    ("offset_r_polygon_hole", "offset(r = 1, $fn = 24) polygon([[-10, -10], [10, -10], [10, 10], [-10, 10], [-5, -5], [5, -5], [5, 5], [-5, 5]], [[0, 1, 2, 3], [4, 5, 6, 7]]);"),
    ("offset_default", "offset() square(4);"),
    ("polygon_evenodd_overlap", "polygon([[0, 0], [10, 0], [10, 10], [0, 10], [5, 5], [15, 5], [15, 15], [5, 15]], [[0, 1, 2, 3], [4, 5, 6, 7]]);"),
    ("polygon_star", "polygon([[0, 10], [6, -8], [-9.5, 3], [9.5, 3], [-6, -8]]);"),
    ("polygon_hole", "polygon([[0, 0], [10, 0], [10, 10], [0, 10], [2, 2], [8, 2], [8, 8], [2, 8]], [[0, 1, 2, 3], [4, 5, 6, 7]]);"),
    ("touching_squares", "union() { square(5); translate([5, 0]) square(5); }"),
    ("corner_touching_squares", "union() { square(5); translate([5, 5]) square(5); }"),
    ("nested_holes", "difference() { square(30, center = true); difference() { square(20, center = true); difference() { square(10, center = true); square(4, center = true); } } }"),
    ("mirror_polygon", "mirror([1, 0]) polygon([[0, 0], [10, 0], [10, 3], [3, 3], [3, 10], [0, 10]]);"),
    ("transforms", "translate([3, -2]) rotate(30) scale([2, 0.5]) difference() { square(6, center = true); circle(2, $fn = 20); }"),
    ("mirror_difference", "mirror([1, 1]) difference() { square([10, 4]); translate([2, 2]) circle(1, $fn = 16); }"),
    ("intersection_three", "intersection() { circle(10); translate([6, 0]) circle(10); translate([3, 5]) circle(10); }"),
    ("union_circles", "union() { for (i = [0:5]) rotate(i * 60) translate([5, 0]) circle(3, $fn = 30); }"),
    ("minkowski_square_circle", "minkowski() { square(10); circle(2, $fn = 16); }"),
    ("minkowski_translated", "minkowski() { translate([5, 5]) square([10, 4]); translate([1, 0]) circle(1, $fn = 8); }"),
    ("minkowski_hole", "minkowski() { difference() { square(20, center = true); square(12, center = true); } square(2, center = true); }"),
    ("minkowski_three", "minkowski() { square(4); circle(1, $fn = 12); polygon([[0, 0], [2, 0], [0, 2]]); }"),
    ("hull_two_circles", "hull() { circle(3, $fn = 24); translate([10, 0]) circle(2, $fn = 24); }"),
    ("hull_star", "hull() polygon([[0, 10], [6, -8], [-9.5, 3], [9.5, 3], [-6, -8]]);"),
    ("hull_mirrored_squares", "hull() { square(2); mirror([1, 1]) translate([5, 1]) square(1); }"),
    ("projection_sphere", "projection() sphere(10);"),
    ("projection_rotated_cube", "projection() rotate([30, 40, 50]) cube(10, center = true);"),
    ("projection_torus", "projection() rotate_extrude_free_torus();"),
    ("projection_difference", "projection() difference() { cube(20, center = true); cylinder(r = 5, h = 30, center = true); }"),
    ("projection_cut_sphere", "projection(cut = true) translate([0, 0, 3]) sphere(10);"),
    ("projection_cut_cube_on_plane", "projection(cut = true) cube(10);"),
    ("projection_cut_cube_below", "projection(cut = true) translate([0, 0, -10]) cube(10);"),
    ("projection_cut_difference", "projection(cut = true) difference() { cube(20, center = true); cylinder(r = 5, h = 30, center = true); }"),
    ("projection_cut_rotated", "projection(cut = true) rotate([20, 30, 0]) cube(10, center = true);"),
    ("projection_cut_miss", "projection(cut = true) translate([0, 0, 5]) cube(2);"),
]

# A torus without rotate_extrude (not every implementation has it): a union of cylinders.
PRELUDE = "module rotate_extrude_free_torus() { for (i = [0:11]) rotate([0, 0, i * 30]) translate([8, 0, 0]) rotate([90, 0, 0]) cylinder(r = 2, h = 5, center = true); }\n"

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def figures(svg):
    m = re.search(r'<path d="(.*?)"', svg, re.S)
    if not m:
        return 0, 0, 0.0, [0.0, 0.0, 0.0, 0.0]
    contours, vertices, area = 0, 0, 0.0
    lo = [float("inf")] * 2
    hi = [float("-inf")] * 2
    for part in m.group(1).split("z"):
        pts = [(float(x), -float(y)) for x, y in re.findall(r"(%s),(%s)" % (NUMBER, NUMBER), part)]
        if not pts:
            continue
        contours += 1
        vertices += len(pts)
        for i, (x, y) in enumerate(pts):
            x2, y2 = pts[(i + 1) % len(pts)]
            area += 0.5 * (x * y2 - x2 * y)
            lo = [min(lo[0], x), min(lo[1], y)]
            hi = [max(hi[0], x), max(hi[1], y)]
    return contours, vertices, area, lo + hi


def main():
    openscad = sys.argv[1] if len(sys.argv) > 1 else "/usr/bin/openscad"
    here = os.path.dirname(os.path.abspath(__file__))
    version = subprocess.run([openscad, "--version"], capture_output=True, text=True)
    rows = ["# " + (version.stderr or version.stdout).strip() + "; written by openscad_2d_figures.py",
            "# name\tscene\tcontours\tvertices\tarea\txmin\tymin\txmax\tymax"]
    with tempfile.TemporaryDirectory() as tmp:
        for name, scene in SCENES:
            scad = os.path.join(tmp, name + ".scad")
            svg = os.path.join(tmp, name + ".svg")
            with open(scad, "w") as f:
                f.write(PRELUDE + scene + "\n")
            run = subprocess.run([openscad, "-o", svg, scad], capture_output=True, text=True)
            text = open(svg).read() if os.path.exists(svg) else ""
            if run.returncode != 0 and not text:
                # An empty result exports nothing: OpenSCAD says the top level object is empty.
                print(name + ": no SVG (" + run.stderr.strip().splitlines()[-1] + ")", file=sys.stderr)
            c, v, a, box = figures(text)
            rows.append("\t".join([name, scene, str(c), str(v), "%.9g" % a] + ["%.9g" % b for b in box]))
    with open(os.path.join(here, "openscad_2d_figures.tsv"), "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
