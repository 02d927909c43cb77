#!/usr/bin/env python3
"""minkowski() and hull() against OpenSCAD 2021.01: every .scad of ../shared/corpus/openscad
and ../shared/peers that uses minkowski or hull, bench/minkowski/cases/*.scad and
examples/rounded_box.scad, exported to STL by
/usr/bin/openscad and by `coons export`, one after the other in this session. Times are the
child processes' CPU seconds (user + system; the machine is shared). Prints a markdown table.

    python3 bench/minkowski/bench_minkowski.py [--coons build/apps/coons/coons] [--timeout 300]
"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHARED = os.path.join(os.path.dirname(ROOT), "shared")


def cpu_run(cmd, timeout):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout)
        ok = r.returncode == 0
    except subprocess.TimeoutExpired:
        ok = None
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return ok, cpu


def scenes():
    out = []
    for base in (os.path.join(SHARED, "corpus", "openscad"), os.path.join(SHARED, "peers")):
        for d, _, files in os.walk(base):
            for f in sorted(files):
                if f.endswith(".scad"):
                    p = os.path.join(d, f)
                    with open(p, errors="replace") as fh:
                        text = fh.read()
                        if "minkowski" in text or "hull" in text:
                            out.append(p)
    out.sort()
    cases = os.path.join(ROOT, "bench", "minkowski", "cases")
    out += [os.path.join(cases, f) for f in sorted(os.listdir(cases)) if f.endswith(".scad")]
    out.append(os.path.join(ROOT, "examples", "rounded_box.scad"))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--coons", default=os.path.join(ROOT, "build", "apps", "coons", "coons"))
    ap.add_argument("--timeout", type=float, default=300)
    args = ap.parse_args()
    print("| file | OpenSCAD (CPU s) | Coons (CPU s) | OpenSCAD / Coons |")
    print("|---|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for p in scenes():
            name = os.path.relpath(p, SHARED) if p.startswith(SHARED) else os.path.relpath(p, ROOT)
            ok_o, t_o = cpu_run(["/usr/bin/openscad", "-o", os.path.join(tmp, "o.stl"), p],
                                args.timeout)
            ok_c, t_c = cpu_run([args.coons, "export", p, "-o", os.path.join(tmp, "c.stl")],
                                args.timeout)
            def cell(ok, t):
                if ok is None:
                    return "timeout (>%g)" % args.timeout
                return ("%.2f" % t) + ("" if ok else " (failed)")
            ratio = "%.1f" % (t_o / t_c) if ok_o and ok_c and t_c > 0 else "-"
            print("| %s | %s | %s | %s |" % (name, cell(ok_o, t_o), cell(ok_c, t_c), ratio))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
