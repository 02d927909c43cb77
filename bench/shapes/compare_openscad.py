#!/usr/bin/env python3
"""bench_shapes' 2D scenes beside OpenSCAD 2021.01 in one session, on the same machine.

OpenSCAD: `openscad -o NAME.svg NAME.scad`, the whole process (start-up, evaluation, SVG
export), RUNS runs, median wall time; its figures (contours, vertices, area) read from the SVG
as tests/data/openscad_2d_figures.py reads them. Coons: `bench_shapes --only NAME --repeats
RUNS`, in-process ParseScene + csg::EvaluateShape (Coons has no 2D export yet), median.
Prints a markdown table: the ratio is OpenSCAD's time over Coons'.

Usage: bench/shapes/compare_openscad.py [--build BUILD] [--runs N] [--openscad PATH]
"""
import argparse
import importlib.util
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def load_figures():
    spec = importlib.util.spec_from_file_location(
        "figures", ROOT / "tests" / "data" / "openscad_2d_figures.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.figures


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--openscad", default="/usr/bin/openscad")
    args = ap.parse_args()
    figures = load_figures()
    bench = str(Path(args.build) / "bench" / "shapes" / "bench_shapes")
    scenes = [l.split("\t", 1) for l in
              subprocess.run([bench, "--list"], capture_output=True, text=True,
                             check=True).stdout.splitlines()]
    print("| scene | OpenSCAD s | Coons ms | ratio | OpenSCAD contours / vertices / area "
          "| Coons contours / vertices / area |")
    print("| --- | ---: | ---: | ---: | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp:
        for name, text in scenes:
            scad, svg = Path(tmp) / (name + ".scad"), Path(tmp) / (name + ".svg")
            scad.write_text(text + "\n")
            times = []
            for _ in range(args.runs):
                t0 = time.monotonic()
                subprocess.run([args.openscad, "-o", str(svg), str(scad)], capture_output=True)
                times.append(time.monotonic() - t0)
            c, v, a, _ = figures(svg.read_text() if svg.exists() else "")
            out = subprocess.run([bench, "--only", name, "--repeats", str(args.runs)],
                                 capture_output=True, text=True).stdout.splitlines()[-1].split("\t")
            theirs = statistics.median(times)
            if out[1] == "unsupported":
                print(f"| {name} | {theirs:.2f} | unsupported | | {c} / {v} / {a:.6g} | |")
                continue
            ms = float(out[1])
            print(f"| {name} | {theirs:.2f} | {ms:.1f} | {1000 * theirs / ms:.0f}x "
                  f"| {c} / {v} / {a:.6g} | {out[3]} / {out[4]} / {float(out[5]):.6g} |")


if __name__ == "__main__":
    main()
