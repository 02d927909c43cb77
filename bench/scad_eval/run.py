#!/usr/bin/env python3
"""OpenSCAD 2021.01 and `coons` side by side, in one run, on the same machine.

1. The evaluator: the six files of ../shared/peers/scad-eval (`openscad -o NAME.echo NAME.scad`
   against `coons echo NAME.scad -o NAME.echo`; tree_100k through `-o NAME.csg` / `coons dump`).
   Whole process, RUNS runs each, alternating the two programs; median wall time and peak RSS
   (/usr/bin/time -v); the outputs compared for identity (echo byte for byte, dumps with
   upstream's normalisation: timestamps stripped, numbers to 6 significant digits).
2. End to end (--e2e): `openscad -o x.stl x.scad` against `coons export x.scad -o x.stl` on the
   corpus files (../shared/corpus/openscad, tiers 1-3) that take OpenSCAD more than
   --e2e-min seconds: every file is run once by OpenSCAD to select them, then the selected
   ones RUNS times by both.

Prints markdown tables (the ones docs/benchmarks.md keeps). Installs OpenSCAD (Debian package
`openscad`) when it is missing and the script runs as root.

Usage: bench/scad_eval/run.py [--build BUILD] [--runs N] [--e2e] [--e2e-only] [--e2e-min S]
                              [--timeout S] [--work DIR]
"""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared"
EVAL_DIR = SHARED / "peers" / "scad-eval"
CORPUS = SHARED / "corpus" / "openscad"
EVAL_FILES = ["comprehension_1m", "calls_1m", "recursion_100k", "strings_100k", "tree_100k",
              "warnings_2k"]


def ensure_openscad():
    if shutil.which("openscad"):
        return
    if os.geteuid() != 0:
        sys.exit("run.py: openscad is not installed (apt-get install openscad, as root)")
    print("installing openscad (Debian package) ...", file=sys.stderr)
    subprocess.run(["apt-get", "install", "-y", "openscad"], check=True,
                   env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"),
                   stdout=subprocess.DEVNULL)


def timed(argv, cwd, timeout):
    """One whole-process run under /usr/bin/time -v: (seconds, peak RSS bytes, exit code)."""
    stats = Path(cwd) / "time.txt"
    start = time.perf_counter()
    try:
        p = subprocess.run(["/usr/bin/time", "-v", "-o", str(stats)] + argv, cwd=cwd,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout)
        code = p.returncode
        err = p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        return timeout, 0, "timeout", ""
    secs = time.perf_counter() - start
    rss = 0
    text = stats.read_text() if stats.exists() else ""
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    if m:
        rss = int(m.group(1)) * 1024
    m = re.search(r"Exit status: (\d+)", text)
    if m:
        code = int(m.group(1))
    return secs, rss, code, err


def normalize_dump(text):
    def num(m):
        return "%.6g" % float(m.group(0))
    out = []
    # Upstream's normalisation: line breaks at the ends dropped (tests/test_cmdline_tool.py).
    for line in text.strip("\r\n").replace("\r\n", "\n").split("\n"):
        line = re.sub(r", timestamp = \d+", "", line)
        out.append(re.sub(r"(?<![A-Za-z0-9_$])(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", num, line))
    return out


def error_line(stderr):
    """The error of a failed run: its first message that is not a warning or a source line."""
    lines = [l for l in stderr.splitlines() if l.strip()]
    for l in lines:
        if not l.startswith(" ") and "warning:" not in l and "deprecated:" not in l:
            return l.replace(str(CORPUS) + "/tests/data/scad/", "")
    return lines[0] if lines else ""


def fmt_s(s):
    return "%.3f s" % s if s < 10 else "%.1f s" % s


def fmt_mb(b):
    return "%.0f MB" % (b / 1e6) if b else "–"


def bench_eval(coons, runs, work, timeout):
    rows = []
    for name in EVAL_FILES:
        src = EVAL_DIR / (name + ".scad")
        ext = ".csg" if name == "tree_100k" else ".echo"
        d = work / "eval" / name
        d.mkdir(parents=True, exist_ok=True)
        cmds = {
            "openscad": ["openscad", "-o", str(d / ("openscad" + ext)), str(src)],
            "coons": [coons, "dump" if ext == ".csg" else "echo", str(src), "-o",
                      str(d / ("coons" + ext))],
        }
        times = {"openscad": [], "coons": []}
        rss = {"openscad": 0, "coons": 0}
        codes = {"openscad": None, "coons": None}
        errs = {}
        for _ in range(runs):
            for tool in ("openscad", "coons"):
                s, r, c, e = timed(cmds[tool], d, timeout)
                times[tool].append(s)
                rss[tool] = max(rss[tool], r)
                codes[tool] = c
                errs[tool] = e
        a = (d / ("openscad" + ext))
        b = (d / ("coons" + ext))
        if not b.exists():
            same = "coons wrote nothing (exit %s: %s)" % (codes["coons"],
                                                         error_line(errs["coons"])[:160])
        elif ext == ".echo":
            same = "identical" if a.read_bytes() == b.read_bytes() else "differs"
        else:
            same = ("identical (normalised)"
                    if normalize_dump(a.read_text()) == normalize_dump(b.read_text())
                    else "differs")
        mo, mc = statistics.median(times["openscad"]), statistics.median(times["coons"])
        goal = ""
        if mo > 0.1:
            ok = mo / mc >= 10 and same.startswith("identical") and rss["coons"] <= rss["openscad"]
            goal = "met" if ok else "not met"
        else:
            goal = "– (OpenSCAD ≤ 0.1 s)"
        rows.append((name, mo, mc, rss["openscad"], rss["coons"], same, goal, codes))
        print("%s: openscad %.3f s, coons %.3f s, %s" % (name, mo, mc, same), file=sys.stderr)
    print("| file | OpenSCAD 2021.01 median | coons median | speed-up | peak RSS OpenSCAD | "
          "peak RSS coons | output | goal (≥ 10×, same output, no more memory) |")
    print("|---|---:|---:|---:|---:|---:|---|---|")
    for name, mo, mc, ro, rc, same, goal, codes in rows:
        failed = codes["coons"] not in (0, 1) or same.startswith("coons wrote nothing")
        print("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
            name, fmt_s(mo), "–" if failed else fmt_s(mc),
            "–" if failed or not mc else "%.1f×" % (mo / mc), fmt_mb(ro),
            "–" if failed else fmt_mb(rc), same, goal))


def corpus_files():
    files = []
    lines = (CORPUS / "manifest.tsv").read_text().splitlines()[1:]
    for line in lines:
        cols = line.split("\t")
        if cols[1] in ("1", "2", "3"):
            files.append(cols[0])
    return files


def bench_e2e(coons, runs, work, timeout, minimum):
    d = work / "e2e"
    d.mkdir(parents=True, exist_ok=True)
    selected = []
    files = corpus_files()
    for i, rel in enumerate(files):
        src = CORPUS / rel
        out = d / "select.stl"
        if out.exists():
            out.unlink()
        s, _, c, _ = timed(["openscad", "-o", str(out), str(src)], d, timeout)
        if c == 0 and out.exists() and s > minimum:
            selected.append((rel, s))
        print("select %d/%d %s: %s, %.2f s" % (i + 1, len(files), rel, c, s), file=sys.stderr)
    rows = []
    dropped = 0
    for rel, first in selected:
        src = CORPUS / rel
        t = {"openscad": [], "coons": []}
        codes, errs, rss = {}, {}, {"openscad": 0, "coons": 0}
        for _ in range(runs):
            for tool, argv in (("openscad", ["openscad", "-o", str(d / "o.stl"), str(src)]),
                               ("coons", [coons, "export", str(src), "-o", str(d / "c.stl")])):
                s, r, c, e = timed(argv, d, timeout)
                t[tool].append(s)
                rss[tool] = max(rss[tool], r)
                codes[tool], errs[tool] = c, e
        mo, mc = statistics.median(t["openscad"]), statistics.median(t["coons"])
        if mo <= minimum:  # the selecting run was slow by chance (a noisy machine)
            dropped += 1
            continue
        note = "" if codes["coons"] == 0 else "coons exit %s: %s" % (
            codes["coons"], error_line(errs["coons"])[:160])
        rows.append((rel, mo, mc, rss["openscad"], rss["coons"], note))
        print("e2e %s: openscad %.2f s, coons %.2f s %s" % (rel, mo, mc, note), file=sys.stderr)
    print("| file | OpenSCAD 2021.01 median | coons median | speed-up | peak RSS OpenSCAD | "
          "peak RSS coons | note |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for rel, mo, mc, ro, rc, note in rows:
        ratio = "%.1f×" % (mo / mc) if mc and not note else "–"
        print("| %s | %s | %s | %s | %s | %s | %s |" % (
            rel.replace("tests/data/scad/", ""), fmt_s(mo), fmt_s(mc) if not note else "–",
            ratio, fmt_mb(ro), fmt_mb(rc), note.replace("|", "\\|")))
    print("\n%d of %d corpus files take OpenSCAD more than %g s (median of the timed runs; %d "
          "more did once, in the selecting run)." % (len(rows), len(files), minimum, dropped))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--coons", help="the coons binary (default BUILD/apps/coons/coons)")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--e2e", action="store_true", help="also the end-to-end table")
    ap.add_argument("--e2e-only", action="store_true")
    ap.add_argument("--e2e-min", type=float, default=1.0)
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--work", default="/tmp/coons_scad_eval")
    a = ap.parse_args()
    coons = a.coons or str(Path(a.build) / "apps" / "coons" / "coons")
    if not Path(coons).exists():
        sys.exit("run.py: no coons binary at %s (build it, or pass --coons)" % coons)
    ensure_openscad()
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    ver = subprocess.run(["openscad", "--version"], capture_output=True, text=True)
    print("OpenSCAD: %s; coons: %s; %d runs each; %s, %d cores\n" % (
        (ver.stderr or ver.stdout).strip(), coons, a.runs, time.strftime("%Y-%m-%d %H:%M UTC",
                                                                         time.gmtime()),
        os.cpu_count()))
    if not a.e2e_only:
        bench_eval(coons, a.runs, work, a.timeout)
    if a.e2e or a.e2e_only:
        print()
        bench_e2e(coons, max(1, min(a.runs, 3)), work, a.timeout, a.e2e_min)


if __name__ == "__main__":
    main()
