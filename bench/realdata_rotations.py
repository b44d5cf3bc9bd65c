#!/usr/bin/env python3
"""Real stain pairs turned and cropped: is the whole-tissue stage robust to the rotations and the
frame-filling tissue of real stacks stained in turn?

Each BIRL pair in ../shared/data/birl (H&E <- an IHC stain, 5 % scale) is made again with its moving
image turned by each --angles value about its centre (the corners filled with the glass colour) and
both images cropped to their central --keep fraction (1: the whole slide with its tissue outline;
0.7: tissue that fills the frame, no outline). Its landmarks go through the same map
(`wsi-bench-tool rotate-crop`). Every variant is registered by each --cli (`register --whole-only`,
one ROI: the central quarter) and by elastix one round (bench/elastix/affine_whole.txt, as in
bench/realdata.py), and scored by the landmarks' median TRE. A result is **wrong** above 3 x the
median TRE of the affine map fitted to the variant's own landmarks (the floor of any affine method;
landmarks outside either turned or cropped image are left out);
**flagged** when the engine says so (bench/realdata_runs.is_flagged).

usage: realdata_rotations.py --cli [NAME=]PATH ... --tool wsi-bench-tool --data ../shared/data --out DIR
                             [--angles -25,-10,0,10,25,60,120,180] [--keep 1,0.7] [--no-elastix]
"""
import argparse
import csv
import json
import math
import os
import statistics
import struct
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import elastix_baseline as elx  # noqa: E402
import landmark_fit  # noqa: E402
import realdata_runs as runs  # noqa: E402
from realdata_sets import _landmarks as landmarks  # noqa: E402


def variant(tool, image, angle, keep, out):
    """The turned, cropped image and the map original px -> its px."""
    line = subprocess.run([tool, "rotate-crop", image, str(angle), str(keep), out], check=True,
                          capture_output=True, text=True).stdout.strip()
    v = [float(x) for x in line.split(",")]
    return [v[0:3], v[3:6], v[6:9]]


def png_size(path):
    with open(path, "rb") as f:
        return struct.unpack(">II", f.read(24)[16:24])


def median_tre(m, src, tgt):
    if m is None:
        return None
    return statistics.median(math.hypot(*(a - b for a, b in zip(elx.apply(m, *s), t))) for s, t in zip(src, tgt))


def score(o, engines, tool, d, fixed, moving, src, tgt):
    """Each engine's and elastix-1's landmark TRE median on one variant, with the engine's flags."""
    w, h = png_size(fixed)
    roi = (w // 4, h // 4, w // 2, h // 2)
    methods = {}
    for e in engines:
        t, r, wall = runs.register(e, [fixed, moving], os.path.join(d, e.name),
                                   ["--whole-only", "--roi", "%d,%d,%d,%d,centre" % roi])
        s = runs.pair_status(r, roi=False)
        methods[e.name] = {"tre_median": median_tre(t["slices"][1]["whole_tissue"], src, tgt),
                           "flagged": s["flagged"], "path": s.get("whole_path"),
                           "confidence": s.get("whole_confidence"), "seconds": wall}
    if not o.no_elastix:
        ex = runs.elastix_rounds(tool, o.params_dir, fixed, moving, roi, os.path.join(d, "elastix"))
        methods["elastix-1"] = {"tre_median": median_tre(ex["elastix-1"], src, tgt), "flagged": None,
                                "seconds": ex["seconds"]["round1"]}
    return methods


def variant_row(o, engines, tool, base, pair, keep, angle):
    """One turned and cropped variant of a BIRL pair, registered and scored; None when fewer than 3
    landmark pairs stay inside both images."""
    name = os.path.basename(pair["Target image"]).split("_")[0].lower()
    tgt0 = landmarks(os.path.join(base, pair["Target landmarks"]))
    src0 = landmarks(os.path.join(base, pair["Source landmarks"]))
    n = min(len(tgt0), len(src0))  # paired by row, only where both exist
    d = os.path.join(o.out, "%s-keep%g-turn%g" % (name, keep, angle))
    os.makedirs(d, exist_ok=True)
    fixed, moving = os.path.join(d, "fixed.png"), os.path.join(d, "moving.png")
    mf = variant(tool, os.path.join(base, pair["Target image"]), 0, keep, fixed)
    mm = variant(tool, os.path.join(base, pair["Source image"]), angle, keep, moving)
    tgt = [elx.apply(mf, *q) for q in tgt0[:n]]
    src = [elx.apply(mm, *q) for q in src0[:n]]
    # Landmark pairs whose point left either turned or cropped image are not scored.
    (w, h), (wm, hm) = png_size(fixed), png_size(moving)
    keepers = [i for i in range(n) if 0 <= tgt[i][0] < w and 0 <= tgt[i][1] < h
               and 0 <= src[i][0] < wm and 0 <= src[i][1] < hm]
    tgt, src = [tgt[i] for i in keepers], [src[i] for i in keepers]
    if len(keepers) < 3:
        print("rotations: %s keep %g turn %+g: fewer than 3 landmarks left, skipped" % (name, keep, angle))
        return None
    row = {"pair": name, "keep": keep, "angle": angle, "affine_floor": median_tre(landmark_fit.affine(src, tgt), src, tgt),
           "landmarks": len(keepers), "methods": score(o, engines, tool, d, fixed, moving, src, tgt)}
    print("rotations: %s keep %g turn %+g: %s" % (name, keep, angle, ", ".join(
        "%s %s" % (k, "fail" if m["tre_median"] is None else "%.1f px" % m["tre_median"])
        for k, m in row["methods"].items())), flush=True)
    return row


def tables(rows):
    """The per-variant table and the per-method tally (markdown lines); marks each result `wrong`."""
    names = list(rows[0]["methods"]) if rows else []
    lines = ["| pair | keep | turn | landmarks | affine fit | " + " | ".join(names) + " |",
             "|---" * (5 + len(names)) + "|"]
    tally = {k: {"wrong": 0, "wrong_flagged": 0, "good": 0, "good_flagged": 0} for k in names}
    for r in rows:
        cells = []
        for k in names:
            m = r["methods"][k]
            wrong = m["tre_median"] is None or m["tre_median"] > 3 * r["affine_floor"]
            m["wrong"] = wrong
            c = tally[k]
            c["wrong" if wrong else "good"] += 1
            c[("wrong" if wrong else "good") + "_flagged"] += bool(m["flagged"])
            cells.append(("fail" if m["tre_median"] is None else "%.1f" % m["tre_median"]) +
                         (" **wrong**" if wrong else "") + (" (flagged)" if m["flagged"] else ""))
        lines.append("| %s | %g | %+g° | %d | %.1f | %s |" % (r["pair"], r["keep"], r["angle"], r["landmarks"],
                                                               r["affine_floor"], " | ".join(cells)))
    lines += ["", "| method | variants | wrong | of them flagged | good | of them flagged | TRE median over the variants |",
              "|---|---|---|---|---|---|---|"]
    for k in names:
        v = [r["methods"][k]["tre_median"] for r in rows if r["methods"][k]["tre_median"] is not None]
        c = tally[k]
        lines.append("| %s | %d | %d | %s | %d | %s | %s |" % (
            k, len(rows), c["wrong"], c["wrong_flagged"] if k != "elastix-1" else "–", c["good"],
            c["good_flagged"] if k != "elastix-1" else "–", "%.1f px" % statistics.median(v) if v else "–"))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", action="append", metavar="[NAME=]PATH", required=True)
    ap.add_argument("--tool", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--params-dir", default=os.path.join(HERE, "elastix"))
    ap.add_argument("--angles", default="-25,-10,0,10,25,60,120,180")
    ap.add_argument("--keep", default="1,0.7")
    ap.add_argument("--no-elastix", action="store_true")
    o = ap.parse_args()
    o.out = os.path.abspath(o.out)
    engines = [runs.Engine(s) for s in o.cli]
    tool = os.path.abspath(o.tool)
    base = os.path.join(os.path.abspath(o.data), "birl")
    with open(os.path.join(base, "pairs-imgs-lnds_histol.csv")) as f:
        pairs = list(csv.DictReader(f))
    t0 = time.monotonic()
    rows = []
    for p in pairs:
        for keep in (float(k) for k in o.keep.split(",")):
            for angle in (float(a) for a in o.angles.split(",")):
                row = variant_row(o, engines, tool, base, p, keep, angle)
                if row:
                    rows.append(row)
    lines = tables(rows)
    lines.append("\n%s, %.0f s; engines: %s." % (time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                                               time.monotonic() - t0,
                                               ", ".join("%s = %s" % (e.name, e.cli) for e in engines)))
    with open(os.path.join(o.out, "rotations.json"), "w") as f:
        json.dump(rows, f, indent=1)
    with open(os.path.join(o.out, "rotations.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
