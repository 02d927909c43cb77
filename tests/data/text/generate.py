#!/usr/bin/env python3
"""Regenerates tests/data/text/openscad_text.tsv: what OpenSCAD 2021.01 makes of text().

Each case is one OpenSCAD statement (a top-level text(...)). OpenSCAD exports it to SVG
(6 significant digits), and this script reads the outlines back and records, per case:
outline count, vertex count, bounding box and area (the sum of the outlines' signed areas:
OpenSCAD's result is Clipper's union, outer outlines counter-clockwise and holes clockwise).

Run from anywhere:  python3 tests/data/text/generate.py   (needs /usr/bin/openscad and the
Debian fonts fonts-liberation2; the tests only read the committed .tsv).
"""
import os
import re
import subprocess
import sys
import tempfile

# name, statement. Names are the test's keys; statements are passed to Coons verbatim. Names
# starting with "union_" need the 2D booleans.
CASES = [
    ("hello", 'text("Hello");'),
    ("center", 'text("Coons", size = 5, halign = "center", valign = "center");'),
    ("right_top", 'text("Ag", size = 20, halign = "right", valign = "top");'),
    ("bottom_spacing", 'text("xyz", valign = "bottom", spacing = 1.5);'),
    ("bold", 'text("Bold", font = "Liberation Sans:style=Bold");'),
    ("serif_italic", 'text("Serif", size = 7, font = "Liberation Serif:style=Italic");'),
    ("fn64", 'text("Wave", $fn = 64);'),
    ("fs_fa", 'text("12.5", size = 3, $fs = 0.5, $fa = 5);'),
    ("kerning", 'text("AVAWTo");'),
    ("accents", 'text("\u00c4\u00e9\u00f1\u00fc");'),
    ("ttb", 'text("ABC", direction = "ttb");'),
    ("rtl", 'text("abc", direction = "rtl", halign = "right");'),
    ("hebrew", 'text("\u05e9\u05dc\u05d5\u05dd");'),
    ("small", 'text("small", size = 0.5);'),
    ("mono", 'text("mono 0", font = "Liberation Mono");'),
    ("empty", 'text("");'),
    ("ttb_center", 'text("ttb center", direction = "ttb", halign = "center", valign = "center");'),
    ("btt", 'text("abc", direction = "btt");'),
    ("rtl_center_top", 'text("rtl center", direction = "rtl", halign = "center", valign = "top");'),
    ("negative_size", 'text("neg", size = -4);'),
    ("sentence", 'text("Quick brown fox, 0123456789!?", size = 3.3);'),
    ("serif_bold_italic",
     'text("BoldItalic", font = "Liberation Serif:style=Bold Italic", halign = "right", '
     'valign = "bottom");'),
    ("fn7_spacing", 'text("spaced", spacing = 0.9, $fn = 7);'),
    ("big", 'text("big", size = 100);'),
    ("cyrillic", 'text("\u041f\u0440\u0438\u0432\u0435\u0442 \u043c\u0438\u0440");'),
    ("greek", 'text("\u03b1\u03b2\u03b3 \u03a9\u03bc\u03ad\u03b3\u03b1", size = 8);'),
    ("serif_ligatures", 'text("ffi ffl", font = "Liberation Serif");'),
    # Overlapping glyphs: OpenSCAD's union differs from the even-odd reading of the outlines
    # (the test checks these once the 2D booleans are there).
    ("union_overlap", 'text("OO", spacing = 0.6);'),
    ("union_overlaps", 'text("OOOO", spacing = 0.3);'),
    # Glyphs whose own contours overlap (read by the non-zero rule).
    ("union_mono_bold_symbols",
     'text("%&$#@{}[]", font = "Liberation Mono:style=Bold", $fa = 1, $fs = 0.1);'),
    ("union_dollars", 'text("$$$", font = "Liberation Mono:style=Bold");'),
    # Near Clipper's grid (2^-16): its cleaning decides the vertex count.
    ("union_tiny", 'text("tiny", size = 0.01);'),
]

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def outlines_of_svg(svg):
    outlines = []
    for d in re.findall(r'<path d="([^"]*)"', svg):
        for sub in re.split(r"z", d):
            nums = [float(x) for x in re.findall(NUMBER, sub)]
            if len(nums) < 6:
                continue
            # SVG's y axis points down: OpenSCAD writes -y.
            outlines.append([(nums[i], -nums[i + 1]) for i in range(0, len(nums), 2)])
    return outlines


def signed_area(o):
    return 0.5 * sum(o[i][0] * o[(i + 1) % len(o)][1] - o[(i + 1) % len(o)][0] * o[i][1]
                     for i in range(len(o)))


def run(statement, folder):
    scad = os.path.join(folder, "case.scad")
    svg = os.path.join(folder, "case.svg")
    with open(scad, "w", encoding="utf-8") as f:
        f.write(statement + "\n")
    if os.path.exists(svg):
        os.remove(svg)
    subprocess.run(["/usr/bin/openscad", "-o", svg, scad], check=False,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if not os.path.exists(svg):
        return []  # an empty 2D result writes no file
    with open(svg, encoding="utf-8") as f:
        return outlines_of_svg(f.read())


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "openscad_text.tsv")
    rows = ["# Written by tests/data/text/generate.py from OpenSCAD 2021.01 SVG exports "
            "(6 significant digits).",
            "# name\toutlines\tvertices\tmin_x\tmin_y\tmax_x\tmax_y\tarea\tstatement"]
    with tempfile.TemporaryDirectory() as folder:
        for name, statement in CASES:
            outlines = run(statement, folder)
            n = sum(len(o) for o in outlines)
            if outlines:
                xs = [p[0] for o in outlines for p in o]
                ys = [p[1] for o in outlines for p in o]
                box = (min(xs), min(ys), max(xs), max(ys))
            else:
                box = (0.0, 0.0, 0.0, 0.0)
            area = sum(signed_area(o) for o in outlines)
            rows.append("\t".join([name, str(len(outlines)), str(n)] +
                                  ["%.6g" % v for v in box] + ["%.6g" % area, statement]))
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(rows) + "\n")
    print("wrote", out, file=sys.stderr)


if __name__ == "__main__":
    main()
