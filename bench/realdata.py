#!/usr/bin/env python3
"""Real-data checks (docs/benchmark.md, "Real data"): no ground truth, so landmark-free measures for
the Paknezhad pair and landmark TRE / rTRE for the BIRL (ANHIR) pairs.

usage: realdata.py --cli wsistack-cli --tool wsi-bench-tool --data /work/shared/data --out DIR
                   [--params-dir bench/elastix]
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import elastix_baseline as elx  # noqa: E402

# Paknezhad slice1/slice2 (1756 x 1024): the large longitudinal vessel below the left tissue piece,
# about 370 px left of the tear (level-0 box, x, y, w, h). See docs/benchmark.md for why.
PAK_ROI = (580, 700, 180, 200)


def register(cli, files, out, extra):
    if not os.path.exists(os.path.join(out, "transforms.json")):
        subprocess.check_call([cli, "register", "--stack"] + files + extra + ["--out", out, "--force", "-q"],
                              stdout=subprocess.DEVNULL)
    t = json.load(open(os.path.join(out, "transforms.json")))
    r = json.load(open(os.path.join(out, "report.json")))
    return t, r


def m9(m):
    return ",".join("%.10g" % v for row in m for v in row)


def paknezhad(o, res):
    d = os.path.join(o.data, "paknezhad")
    files = [os.path.join(d, "slice1.png"), os.path.join(d, "slice2.png")]
    box = ",".join(str(v) for v in PAK_ROI)
    out = {}
    tw, _ = register(o.cli, files, os.path.join(o.out, "pak-whole"), ["--roi", box + ",vessel", "--whole-only"])
    tr, rr = register(o.cli, files, os.path.join(o.out, "pak-regional"), ["--roi", box + ",vessel"])
    variants = {"none": elx.IDENTITY, "whole-tissue": tw["slices"][1]["whole_tissue"],
                "regional": tr["slices"][1]["rois"][0]["regional"]}
    big = (PAK_ROI[0] - 100, PAK_ROI[1] - 100, PAK_ROI[2] + 200, PAK_ROI[3] + 200)
    for name, m in variants.items():
        dice = subprocess.check_output([o.tool, "lumen-dice", files[0], files[1], m9(m)] + [str(v) for v in PAK_ROI])
        png = os.path.join(o.out, "pak-checkerboard-%s.png" % name)
        subprocess.check_call([o.tool, "overlay", files[0], files[1], m9(m)] + [str(v) for v in big] + [png])
        out[name] = {"lumen_dice": float(dice.split()[0]), "checkerboard": png, "matrix": m}
    out["roi"] = PAK_ROI
    out["regional_levels"] = rr["pairs"][0]["rois"][0]["regional"]
    res["paknezhad"] = out


def landmarks(path):
    with open(path) as f:
        return [(float(r["X"]), float(r["Y"])) for r in csv.DictReader(f)]


def tre(m, src, tgt, keep=None):
    v = []
    for k, (s, t) in enumerate(zip(src, tgt)):  # pair by index only where both exist
        if keep is None or keep(t):
            x, y = elx.apply(m, *s)
            v.append(math.hypot(x - t[0], y - t[1]))
    return v


def stats(v, diag):
    if not v:
        return {}
    return {"n": len(v), "tre_median": statistics.median(v), "tre_mean": statistics.fmean(v),
            "rtre_median": statistics.median(v) / diag, "rtre_mean": statistics.fmean(v) / diag}


def elastix_pair(o, fixed, moving, work):
    os.makedirs(work, exist_ok=True)
    f, m = os.path.join(work, "fixed.mhd"), os.path.join(work, "moving.mhd")
    elx.export(o.tool, ["export-level", fixed, "2048"], f)
    elx.export(o.tool, ["export-level", moving, "2048"], m)
    mat, sec, _ = elx.elastix(f, m, os.path.join(o.params_dir, "affine_whole.txt"), os.path.join(work, "elx"))
    return (elx.mat_inv(mat) if mat else None), sec


def birl(o, res):
    base = os.path.join(o.data, "birl")
    out = []
    with open(os.path.join(base, "pairs-imgs-lnds_histol.csv")) as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        tgt_img, src_img = os.path.join(base, row["Target image"]), os.path.join(base, row["Source image"])
        tgt, src = landmarks(os.path.join(base, row["Target landmarks"])), landmarks(
            os.path.join(base, row["Source landmarks"]))
        diag = float(row["Image diagonal [pixels]"])
        name = os.path.basename(tgt_img).replace("_HE.jpg", "")
        n = min(len(tgt), len(src))
        cx, cy = statistics.fmean(p[0] for p in tgt[:n]), statistics.fmean(p[1] for p in tgt[:n])
        side = 300
        roi = (int(cx - side / 2), int(cy - side / 2), side, side)
        inside = lambda p, r=roi: r[0] <= p[0] < r[0] + r[2] and r[1] <= p[1] < r[1] + r[3]  # noqa: E731
        box = ",".join(str(v) for v in roi) + ",centre"
        files = [tgt_img, src_img]
        tw, rw = register(o.cli, files, os.path.join(o.out, name + "-whole"), ["--roi", box, "--whole-only"])
        tr, rr = register(o.cli, files, os.path.join(o.out, name + "-regional"), ["--roi", box])
        variants = {"none": elx.IDENTITY, "whole-tissue": tw["slices"][1]["whole_tissue"],
                    "regional": tr["slices"][1]["rois"][0]["regional"]}
        e, esec = elastix_pair(o, tgt_img, src_img, os.path.join(o.out, name + "-elastix"))
        if e:
            variants["elastix-1"] = e
        entry = {"pair": name, "landmarks_paired": n, "target_landmarks": len(tgt), "source_landmarks": len(src),
                 "diagonal": diag, "roi": roi, "whole_status": rw["pairs"][0]["whole_tissue"]["status"],
                 "whole_angle_deg": rw["pairs"][0]["whole_tissue"]["angle_deg"],
                 "regional_status": rr["pairs"][0]["rois"][0]["regional"]["status"], "elastix_seconds": esec,
                 "all": {}, "in_roi": {}}
        for k, m in variants.items():
            entry["all"][k] = stats(tre(m, src, tgt), diag)
            entry["in_roi"][k] = stats(tre(m, src, tgt, inside), diag)
        out.append(entry)
    res["birl"] = out


def main():
    ap = argparse.ArgumentParser()
    for a in ("--cli", "--tool", "--data", "--out"):
        ap.add_argument(a, required=True)
    ap.add_argument("--params-dir", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "elastix"))
    o = ap.parse_args()
    os.makedirs(o.out, exist_ok=True)
    res = {}
    paknezhad(o, res)
    birl(o, res)
    with open(os.path.join(o.out, "realdata.json"), "w") as f:
        json.dump(res, f, indent=1)
    p = res["paknezhad"]
    print("Paknezhad ROI %s: lumen Dice none %.3f, whole %.3f, regional %.3f" %
          (p["roi"], p["none"]["lumen_dice"], p["whole-tissue"]["lumen_dice"], p["regional"]["lumen_dice"]))
    for e in res["birl"]:
        print("%s (%d landmark pairs, whole %s %.1f°, regional %s):" %
              (e["pair"], e["landmarks_paired"], e["whole_status"], e["whole_angle_deg"], e["regional_status"]))
        for scope in ("all", "in_roi"):
            for k, s in e[scope].items():
                if s:
                    print("  %-7s %-13s n=%2d TRE median %7.2f px mean %7.2f  rTRE median %.4f" %
                          (scope, k, s["n"], s["tre_median"], s["tre_mean"], s["rtre_median"]))


if __name__ == "__main__":
    main()
