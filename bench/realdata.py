#!/usr/bin/env python3
"""The real-data benchmark (docs/benchmark.md, "Real data"); usually run through bench/realdata.sh.

Every real set in the data folder: the BIRL (ANHIR) landmark pairs (TRE, rTRE and the least-squares
floors), the scanners trio and the Paknezhad pair (landmark-free tile residual, checkerboards, lumen
Dice), each with ours (whole-tissue, whole + regional) for every --cli given and elastix (1 and 2
rounds) in the same run. Restartable: finished registrations are kept while the CLI binary and the
arguments are the same, elastix results while its parameter files are.

usage: realdata.py --tool wsi-bench-tool --data ../shared/data --out DIR [--cli [NAME=]wsistack-cli]...
                   [--params-dir bench/elastix] [--only birl,scanners,paknezhad]
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import landmark_fit  # noqa: E402
import realdata_residual as rr  # noqa: E402
import realdata_runs as runs  # noqa: E402
import realdata_sets as sets  # noqa: E402
import realdata_summary as summary  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SETS = ("birl", "scanners", "paknezhad")


def log(msg):
    print("realdata: " + msg, file=sys.stderr, flush=True)


def validate_residual(o):
    """The landmark-free measure on known maps, at the levels and tile sizes the benchmark uses."""
    cases = [(os.path.join(o.data, "paknezhad", "slice1.png"), (380, 500, 580, 600), 1, 48),
             (os.path.join(o.data, "paknezhad", "slice1.png"), (0, 0, 1756, 1024), 1, 64),
             (os.path.join(o.data, "birl", "rat-kidney_", "scale-5pc", "Rat-Kidney_HE.jpg"), (0, 0, 1164, 787), 1, 64),
             (os.path.join(o.data, "scanners", "aperio_563479.tif"), (1600, 1600, 2048, 2048), 2, 128)]
    out = []
    for image, box, ds, tile in cases:
        if os.path.exists(image):
            out.append(rr.validate(o.tool, image, box, ds, tile, log=log))
    return out


def previous_sets(path, engines, only):
    """With --only, the other sets of the previous summary.json are kept (when it used the same engines)."""
    if set(only) == set(SETS) or not os.path.exists(path):
        return {}
    with open(path) as f:
        old = json.load(f)
    if [(e["name"], e["sha1"]) for e in old.get("engines", [])] != [(e.name, e.sha1) for e in engines]:
        return {}
    kept = {s: old[s] for s in SETS if s not in only and s in old}
    if kept:
        log("kept from the previous run: " + ", ".join(kept))
    return kept


def git_describe():
    try:
        return subprocess.check_output(["git", "-C", HERE, "describe", "--always", "--dirty"], text=True).strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", action="append", metavar="[NAME=]PATH",
                    help="a wsistack-cli build (repeatable: each one's results under its name; default 'ours')")
    ap.add_argument("--tool", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--params-dir", default=os.path.join(HERE, "elastix"))
    ap.add_argument("--only", default=",".join(SETS), help="comma-separated subset of " + ", ".join(SETS))
    o = ap.parse_args()
    o.tool, o.out, o.data = os.path.abspath(o.tool), os.path.abspath(o.out), os.path.abspath(o.data)
    o.log = log
    engines = [runs.Engine(s) for s in (o.cli or [os.path.join(HERE, "..", "build", "bench", "app", "wsistack-cli")])]
    if len({e.name for e in engines}) != len(engines):
        sys.exit("realdata: give each --cli its own NAME=")
    only = [s for s in o.only.split(",") if s]
    for s in only:
        if s not in SETS:
            sys.exit("realdata: --only: unknown set %r" % s)
        if not os.path.isdir(os.path.join(o.data, s)):
            sys.exit("realdata: %s: no such folder" % os.path.join(o.data, s))
    os.makedirs(o.out, exist_ok=True)
    rr.CACHE.update(dir=os.path.join(o.out, "residual-cache"), tool_sha1=runs.file_sha1(o.tool))
    t0 = time.monotonic()
    landmark_fit.self_check()
    res = previous_sets(os.path.join(o.out, "summary.json"), engines, only)
    res["validation"] = validate_residual(o)
    res["engines"] = [{"name": e.name, "cli": e.cli, "sha1": e.sha1} for e in engines]
    for s in only:
        res[s] = getattr(sets, s)(o, engines)
    res["header"] = ("%s, %s (%d cores, shared machine), bench scripts at %s; engines: %s; elastix %s "
                     "(bench/elastix/*.txt). Total %.0f s." %
                     (time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), platform.node(), os.cpu_count(),
                      git_describe(), ", ".join("%s = %s (sha1 %s)" % (e.name, e.cli, e.sha1[:10]) for e in engines),
                      elastix_version(), time.monotonic() - t0))
    with open(os.path.join(o.out, "summary.json"), "w") as f:
        json.dump(res, f, indent=1)
    print("\n".join(summary.write(res, os.path.join(o.out, "summary.md"))))


def elastix_version():
    try:
        return subprocess.check_output(["elastix", "--version"], text=True).strip().split()[-1]
    except (OSError, subprocess.CalledProcessError, IndexError):
        return "?"


if __name__ == "__main__":
    main()
