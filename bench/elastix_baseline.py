#!/usr/bin/env python3
"""The paper's baseline, chained pair by pair like WSIStack, written as WSIStack transforms.json.

Round 1: 4-level affine Mattes-MI elastix on the whole tissue at a low level (longer side <= 2048 px).
Round 2 (per ROI): round 1 followed by a second affine MI elastix on the level-0 ROI crop, initialised
with round 1 (-t0).

Coordinates: wsi-bench-tool writes .mhd images whose physical coordinates are level-0 pixels of the
slide, so elastix's TransformParameters are level-0 maps. They map FIXED points to MOVING points:
T(x) = A (x - c) + c + t with c = CenterOfRotationPoint; with an initial transform and
HowToCombineTransforms "Compose", T(x) = T_current(T_initial(x)). WSIStack's matrices map slice i+1 into
slice i (and chained into the reference), so each pair contributes inverse(T). The composition is
checked against transformix on the first pair of every run (printed; the run aborts on a mismatch).

usage: elastix_baseline.py --stack DIR --like OURS/transforms.json --tool wsi-bench-tool
                           --params-dir bench/elastix --work DIR --out1 DIR --out2 DIR
"""
import argparse
import hashlib
import json
import os
import re
import subprocess
import sys
import time


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_inv(m):
    a, b, c = m[0][0], m[0][1], m[0][2]
    d, e, f = m[1][0], m[1][1], m[1][2]
    det = a * e - b * d
    ia, ib, id_, ie = e / det, -b / det, -d / det, a / det
    return [[ia, ib, -(ia * c + ib * f)], [id_, ie, -(id_ * c + ie * f)], [0.0, 0.0, 1.0]]


def apply(m, x, y):
    return m[0][0] * x + m[0][1] * y + m[0][2], m[1][0] * x + m[1][1] * y + m[1][2]


IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def read_params(path):
    entries = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"\s*\((\w+)\s+(.*)\)\s*$", line)
            if m:
                entries[m.group(1)] = [v.strip('"') for v in m.group(2).split()]
    return entries


def fixed_to_moving(path):
    """Level-0 fixed->moving matrix of an elastix TransformParameters file (with its initial chain)."""
    p = read_params(path)
    if p["Transform"][0] != "AffineTransform":
        raise ValueError(path + ": only AffineTransform is handled")
    a = [float(v) for v in p["TransformParameters"]]
    c = [float(v) for v in p["CenterOfRotationPoint"]]
    m = [[a[0], a[1], 0.0], [a[2], a[3], 0.0], [0.0, 0.0, 1.0]]
    m[0][2] = c[0] + a[4] - (a[0] * c[0] + a[1] * c[1])
    m[1][2] = c[1] + a[5] - (a[2] * c[0] + a[3] * c[1])
    init = p.get("InitialTransformParametersFileName", ["NoInitialTransform"])[0]
    if init != "NoInitialTransform":
        if p.get("HowToCombineTransforms", ["Compose"])[0] != "Compose":
            raise ValueError(path + ": only Compose is handled")
        m = mat_mul(m, fixed_to_moving(init))  # T_current(T_initial(x))
    return m


def run_timed(cmd, log):
    t0 = time.monotonic()
    with open(log, "w") as f:
        rc = subprocess.call(["/usr/bin/time", "-v"] + cmd, stdout=f, stderr=subprocess.STDOUT)
    seconds = time.monotonic() - t0
    rss = 0
    with open(log) as f:
        for line in f:
            if "Maximum resident set size" in line:
                rss = int(line.split(":")[1])
    return rc, seconds, rss


def elastix(fixed, moving, params, out, t0=None):
    """Returns (fixed->moving matrix or None, seconds, peak RSS kB). Cached in `out` (keyed by the
    parameter and initial-transform files' contents)."""
    os.makedirs(out, exist_ok=True)
    tp = os.path.join(out, "TransformParameters.0.txt")
    meta = os.path.join(out, "bench.json")
    with open(params, "rb") as f:
        digest = hashlib.sha1(f.read() + (open(t0, "rb").read() if t0 else b"")).hexdigest()
    if os.path.exists(meta):
        with open(meta) as f:
            m = json.load(f)
        if m.get("params_sha1") == digest:
            return fixed_to_moving(tp) if m["ok"] else None, m["seconds"], m["rss_kb"]
    cmd = ["elastix", "-f", fixed, "-m", moving, "-p", params, "-out", out, "-threads", "2"]
    if t0:
        cmd += ["-t0", t0]
    rc, seconds, rss = run_timed(cmd, os.path.join(out, "run.log"))
    ok = rc == 0 and os.path.exists(tp)
    with open(meta, "w") as f:
        json.dump({"ok": ok, "seconds": seconds, "rss_kb": rss, "rc": rc, "params_sha1": digest}, f)
    return fixed_to_moving(tp) if ok else None, seconds, rss


def check_with_transformix(tp, work):
    """Max deviation (px) between our reading of `tp` and transformix on a few points."""
    os.makedirs(work, exist_ok=True)
    pts = [(100.0, 200.0), (4000.0, 300.0), (2500.0, 7000.0), (7900.0, 7900.0)]
    with open(os.path.join(work, "points.txt"), "w") as f:
        f.write("point\n%d\n" % len(pts) + "".join("%f %f\n" % p for p in pts))
    subprocess.check_call(["transformix", "-def", os.path.join(work, "points.txt"), "-tp", tp, "-out", work],
                          stdout=subprocess.DEVNULL)
    m = fixed_to_moving(tp)
    dev = 0.0
    with open(os.path.join(work, "outputpoints.txt")) as f:
        for p, line in zip(pts, f):
            out = [float(v) for v in re.search(r"OutputPoint = \[ ([^\]]*)\]", line).group(1).split()]
            q = apply(m, *p)
            dev = max(dev, abs(q[0] - out[0]), abs(q[1] - out[1]))
    return dev


def export(tool, args, out):
    if not os.path.exists(out):
        subprocess.check_call([tool] + args + [out], stdout=subprocess.DEVNULL)


def crop_box(cx, cy, w, h):
    return [int(round(cx - w / 2)), int(round(cy - h / 2)), int(w), int(h)]


def write_transforms(path, like, whole, per_roi, status):
    slices = []
    for i, s in enumerate(like["slices"]):
        rois = [{"roi": r["name"], "regional": per_roi[k][i], "matrix": per_roi[k][i], "status": status[i],
                 "confidence": 1.0 if status[i] in ("ok", "reference") else 0.0}
                for k, r in enumerate(like["rois"])]
        slices.append({"index": i, "file": s["file"], "status": status[i], "whole_tissue": whole[i], "rois": rois})
    doc = {"format": "wsistack-transforms", "format_version": 1, "reference": like["reference"],
           "convention": "3x3 matrices map level-0 px of each slice into level-0 px of the reference slice",
           "rois": like["rois"], "slices": slices, "params": {"baseline": "elastix"}}
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)


def main():
    ap = argparse.ArgumentParser()
    for a in ("--stack", "--like", "--tool", "--params-dir", "--work", "--out1", "--out2"):
        ap.add_argument(a, required=True)
    ap.add_argument("--max-side", type=int, default=2048)
    o = ap.parse_args()
    with open(o.like) as f:
        like = json.load(f)
    if like["reference"] != 0:
        sys.exit("elastix_baseline: only reference 0 is chained here")
    files = [s["file"] for s in like["slices"]]
    n = len(files)
    low = []
    for i, f in enumerate(files):
        low.append(os.path.join(o.work, "low", "s%02d.mhd" % i))
        os.makedirs(os.path.dirname(low[i]), exist_ok=True)
        export(o.tool, ["export-level", f, str(o.max_side)], low[i])
    p1, p2 = os.path.join(o.params_dir, "affine_whole.txt"), os.path.join(o.params_dir, "affine_roi.txt")
    times = {"round1": [], "round2": [], "rss_kb": 0}
    whole, status, f1 = [IDENTITY], ["reference"], [None]
    for i in range(1, n):
        m, sec, rss = elastix(low[i - 1], low[i], p1, os.path.join(o.work, "r1", "pair%02d" % i))
        times["round1"].append(sec)
        times["rss_kb"] = max(times["rss_kb"], rss)
        status.append("ok" if m else "failed")
        f1.append(m if m else IDENTITY)
        whole.append(mat_mul(whole[i - 1], mat_inv(f1[i])))
    per_roi = []
    checked = False
    for k, roi in enumerate(like["rois"]):
        x, y, w, h = roi["box"]
        cref = (x + w / 2.0, y + h / 2.0)
        chain = [IDENTITY]
        for i in range(1, n):
            ci = apply(mat_inv(chain[i - 1]), *cref)
            fix = crop_box(ci[0], ci[1], 1.25 * w, 1.25 * h)
            cm = apply(f1[i], *ci)
            side = 1.6 * max(w, h)
            mov = crop_box(cm[0], cm[1], side, side)
            d = os.path.join(o.work, "r2", roi["name"], "pair%02d" % i)
            os.makedirs(d, exist_ok=True)
            export(o.tool, ["export-roi", files[i - 1]] + [str(v) for v in fix], os.path.join(d, "fixed.mhd"))
            export(o.tool, ["export-roi", files[i]] + [str(v) for v in mov], os.path.join(d, "moving.mhd"))
            t0 = os.path.join(o.work, "r1", "pair%02d" % i, "TransformParameters.0.txt")
            m, sec, rss = elastix(os.path.join(d, "fixed.mhd"), os.path.join(d, "moving.mhd"), p2,
                                  os.path.join(d, "elx"), t0 if status[i] == "ok" else None)
            times["round2"].append(sec)
            times["rss_kb"] = max(times["rss_kb"], rss)
            if m is None:
                m = f1[i]
            elif not checked:
                dev = check_with_transformix(os.path.join(d, "elx", "TransformParameters.0.txt"),
                                             os.path.join(d, "transformix"))
                print("elastix_baseline: transformix check, max deviation %.2g px" % dev)
                if dev > 0.01:
                    sys.exit("elastix_baseline: our reading of elastix's transform disagrees with transformix")
                checked = True
            chain.append(mat_mul(chain[i - 1], mat_inv(m)))
        per_roi.append(chain)
    write_transforms(os.path.join(o.out1, "transforms.json"), like, whole, [whole] * len(like["rois"]), status)
    write_transforms(os.path.join(o.out2, "transforms.json"), like, whole, per_roi, status)
    with open(os.path.join(o.out2, "elastix_times.json"), "w") as f:
        json.dump(times, f, indent=1)
    with open(os.path.join(o.out1, "elastix_times.json"), "w") as f:
        json.dump({"round1": times["round1"], "rss_kb": times["rss_kb"]}, f, indent=1)


if __name__ == "__main__":
    main()
