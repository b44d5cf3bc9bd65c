"""The real data sets of bench/realdata.py: the BIRL (ANHIR) landmark pairs, the scanners trio and the
Paknezhad pair. Each returns plain dicts for realdata_summary.py."""
import csv
import json
import math
import os
import statistics
import subprocess

import elastix_baseline as elx
import landmark_fit
import realdata_methods as rm
import realdata_residual as rr

# Paknezhad slice1/slice2 (1756 x 1024): the large longitudinal vessel below the left tissue piece,
# about 370 px left of the tear (level-0 box, x, y, w, h). See docs/benchmark.md for why.
PAK_ROI = (580, 700, 180, 200)
BIRL_ROI_SIDE = 300
SCANNERS = ["aperio", "axioscan", "nanozoomer2"]
SCANNER_PAIRS = [(0, 1), (0, 2), (1, 2)]  # (fixed, moving)
SCANNER_DS = 2.0  # the common grid: the fixed scanner's level 1; the moving one resampled to its pixel size
SCANNER_CENTRE_APERIO = (2600.0, 2620.0)  # level-0 px of aperio: the middle of the cell spot
SCANNER_ROI_SIDE = 512  # px of the common grid


def _landmarks(path):
    with open(path) as f:
        return [(float(r["X"]), float(r["Y"])) for r in csv.DictReader(f)]


def _tre(m, src, tgt, keep=None):
    out = []
    for s, t in zip(src, tgt):  # paired by row index, only where both exist
        if keep is None or keep(t):
            x, y = elx.apply(m, *s)
            out.append(math.hypot(x - t[0], y - t[1]))
    return out


def _tre_mapped(mapped, tgt, keep=None):
    """TRE of already mapped source landmarks against the targets, paired by row."""
    return [math.hypot(m[0] - t[0], m[1] - t[1]) for m, t in zip(mapped, tgt) if keep is None or keep(t)]


def _stats(v, diag):
    if not v:
        return None
    return {"n": len(v), "tre_median": statistics.median(v), "tre_mean": statistics.fmean(v),
            "rtre_median": statistics.median(v) / diag, "rtre_mean": statistics.fmean(v) / diag}


def birl(o, engines):
    base = os.path.join(o.data, "birl")
    with open(os.path.join(base, "pairs-imgs-lnds_histol.csv")) as f:
        rows = list(csv.DictReader(f))
    out = []
    for row in rows:
        fixed, moving = os.path.join(base, row["Target image"]), os.path.join(base, row["Source image"])
        tgt = _landmarks(os.path.join(base, row["Target landmarks"]))
        src = _landmarks(os.path.join(base, row["Source landmarks"]))
        counts = (len(tgt), len(src))
        n = min(counts)
        src, tgt = src[:n], tgt[:n]
        diag = float(row["Image diagonal [pixels]"])
        name = os.path.basename(fixed).replace("_HE.jpg", "").lower()
        cx, cy = statistics.fmean(p[0] for p in tgt), statistics.fmean(p[1] for p in tgt)
        roi = (int(cx - BIRL_ROI_SIDE / 2), int(cy - BIRL_ROI_SIDE / 2), BIRL_ROI_SIDE, BIRL_ROI_SIDE)
        inside = lambda p, r=roi: r[0] <= p[0] < r[0] + r[2] and r[1] <= p[1] < r[1] + r[3]  # noqa: E731
        pair = {"name": name, "fixed": fixed, "moving": moving, "roi": roi, "roi_name": "centre"}
        methods = rm.with_merged_field(o, engines, pair, rm.pair_methods(o, engines, pair))
        for fit, f in landmark_fit.FITS.items():
            methods[fit + " fit to the landmarks"] = {"matrix": f(src, tgt), "kind": "floor"}
        sel = [k for k, t in enumerate(tgt) if inside(t)]
        if len(sel) >= 3:
            methods["rigid fit to the ROI landmarks"] = {
                "matrix": landmark_fit.rigid([src[k] for k in sel], [tgt[k] for k in sel]), "kind": "floor"}
        size = [int(v) for v in row["Image size [pixels]"].strip("()").split(",")]  # (rows, cols)
        whole = (0, 0, size[1], size[0])
        for m in methods.values():
            if m.get("field"):  # no matrix: the landmarks through the merged field
                mapped = rm.map_points(m["field"], src)
                m["all"] = _stats(_tre_mapped(mapped, tgt), diag)
                m["in_roi"] = _stats(_tre_mapped(mapped, tgt, inside), diag)
                m["residual"] = None
                continue
            m["all"] = _stats(_tre(m["matrix"], src, tgt), diag) if m["matrix"] else None
            m["in_roi"] = _stats(_tre(m["matrix"], src, tgt, inside), diag) if m["matrix"] else None
            m["residual"] = rr.residual(o.tool, fixed, moving, m["matrix"], whole, 1, 64) if m["matrix"] else None
        ref = rm.judge(methods, lambda m: m["all"]["tre_median"] if m.get("all") else None)
        boards = rm.checkerboards(o, pair, methods, [("whole", whole, 1)])
        out.append({"pair": name, "fixed": fixed, "moving": moving, "landmarks_paired": n,
                    "target_landmarks": counts[0], "source_landmarks": counts[1],
                    "landmarks_in_roi": len(sel), "diagonal": diag, "roi": roi, "wrong_reference_tre": ref,
                    "methods": methods, "checkerboards": boards})
        o.log("birl %s done" % name)
    return out


def _grid(ds_x, ds_y):
    """Level-0 px of pixel q of a grid read at (ds_x, ds_y) from the origin (pixel-centre convention)."""
    return [[ds_x, 0.0, 0.5 * (ds_x - 1)], [0.0, ds_y, 0.5 * (ds_y - 1)], [0.0, 0.0, 1.0]]


def _sift_fit(o, fixed, moving, path):
    """`wsi-bench-tool similarity`, kept in `path` while the inputs and the tool are the same."""
    key = [fixed, os.path.getmtime(fixed), moving, os.path.getmtime(moving), rr.CACHE["tool_sha1"]]
    if os.path.exists(path):
        with open(path) as f:
            kept = json.load(f)
        if kept.get("key") == key:
            return kept["fit"]
    fit = json.loads(subprocess.check_output([o.tool, "similarity", fixed, moving, "2560"]))
    with open(path, "w") as f:
        json.dump({"key": key, "fit": fit}, f)
    return fit


def _export(o, slide, dsx, dsy, path):
    key = path + ".key"
    want = "%s %.8f %.8f" % (slide, dsx, dsy)
    if not (os.path.exists(path) and os.path.exists(key) and open(key).read() == want):
        subprocess.check_call([o.tool, "export-png", slide, "%.8f" % dsx, "%.8f" % dsy, path],
                              stdout=subprocess.DEVNULL)
        with open(key, "w") as f:
            f.write(want)


def _scanner_pair(o, i, j, work):
    """Calibration and the common-grid images of one scanner pair (the moving scanner resampled so that its
    pixels cover what the fixed scanner's level-1 pixels do, in x and in y)."""
    files = [os.path.join(o.data, "scanners", n + "_563479.tif") for n in SCANNERS]
    cal = _sift_fit(o, files[i], files[j], os.path.join(work, "calibration-%s-%s.json" % (SCANNERS[i], SCANNERS[j])))
    a = cal["affine"]
    sx, sy = math.hypot(a[0][0], a[1][0]), math.hypot(a[0][1], a[1][1])
    fixed = os.path.join(work, "%s.png" % SCANNERS[i])
    moving = os.path.join(work, "%s-on-%s.png" % (SCANNERS[j], SCANNERS[i]))
    _export(o, files[i], SCANNER_DS, SCANNER_DS, fixed)
    _export(o, files[j], SCANNER_DS / sx, SCANNER_DS / sy, moving)
    gf = _grid(SCANNER_DS, SCANNER_DS)
    # The ROI: the middle of the cell spot (chosen on aperio), carried into the fixed scanner by calibration.
    c0 = SCANNER_CENTRE_APERIO
    if i != 0:
        back = _sift_fit(o, files[0], files[i], os.path.join(work, "calibration-%s-%s.json" % (SCANNERS[0],
                                                                                                  SCANNERS[i])))
        c0 = elx.apply(elx.mat_inv(back["matrix"]), *c0)
    c = elx.apply(elx.mat_inv(gf), *c0)
    half = SCANNER_ROI_SIDE // 2
    roi = (int(round(c[0])) - half, int(round(c[1])) - half, SCANNER_ROI_SIDE, SCANNER_ROI_SIDE)
    # The floors: rigid / similarity / affine fits to SIFT matches between the two common-grid images.
    fit = _sift_fit(o, fixed, moving, os.path.join(work, "fit-%s-%s.json" % (SCANNERS[i], SCANNERS[j])))
    floors = {"rigid fit to SIFT matches": fit["rigid"], "similarity fit to SIFT matches": fit["matrix"],
              "affine fit to SIFT matches": fit["affine"]}
    return {"fixed": fixed, "moving": moving, "roi": roi, "calibration": cal, "pixel_scale_xy": [sx, sy],
            "floors": floors, "fit_on_common_grid": fit}


def scanners(o, engines):
    work = os.path.join(o.out, "scanners")
    os.makedirs(work, exist_ok=True)
    out = []
    for i, j in SCANNER_PAIRS:
        p = _scanner_pair(o, i, j, work)
        name = "%s-%s" % (SCANNERS[i], SCANNERS[j])
        pair = {"name": name, "fixed": p["fixed"], "moving": p["moving"], "roi": p["roi"], "roi_name": "cells"}
        methods = rm.pair_methods(o, engines, pair)
        for k, m in p["floors"].items():
            methods[k] = {"matrix": m, "kind": "floor"}
        whole = (0, 0, 100000, 100000)  # clipped to the fixed image by tile-residual
        for m in methods.values():
            if m["matrix"] is not None:
                m["residual"] = rr.residual(o.tool, p["fixed"], p["moving"], m["matrix"], whole, 1, 128)
                m["residual_roi"] = rr.residual(o.tool, p["fixed"], p["moving"], m["matrix"], p["roi"], 1, 64)
        ref = rm.judge(methods, lambda m: _residual_error(m.get("residual")))
        boards = rm.checkerboards(o, pair, methods, [("whole", (0, 0, 2560, 2560), 2), ("roi", p["roi"], 1)])
        out.append({"pair": name, "fixed": p["fixed"], "moving": p["moving"], "roi": p["roi"],
                    "calibration": p["calibration"], "pixel_scale_xy": p["pixel_scale_xy"],
                    "fit_on_common_grid": p["fit_on_common_grid"],
                    "wrong_reference_px": ref, "methods": methods,
                    "checkerboards": boards})
        o.log("scanners %s done" % name)
    return out


def _residual_error(r):
    """The residual median, or None (unmeasurable) when fewer than half of the textured tiles count."""
    if not r or not r["textured"] or r["counted"] < 0.5 * r["textured"]:
        return None
    return r["median_px"]


def paknezhad(o, engines):
    d = os.path.join(o.data, "paknezhad")
    pair = {"name": "paknezhad", "fixed": os.path.join(d, "slice1.png"), "moving": os.path.join(d, "slice2.png"),
            "roi": PAK_ROI, "roi_name": "vessel"}
    methods = rm.pair_methods(o, engines, pair)
    reg = os.path.join(d, "slice2_reg.png")
    if os.path.exists(reg):
        methods["the paper's code (slice2_reg.png)"] = {"matrix": elx.IDENTITY, "kind": "reference", "moving": reg}
    x, y, w, h = PAK_ROI
    around = (x - 200, y - 200, w + 400, h + 400)
    for m in methods.values():
        if m["matrix"] is None:
            continue
        mov = m.get("moving", pair["moving"])
        m["residual_roi"] = rr.residual(o.tool, pair["fixed"], mov, m["matrix"], PAK_ROI, 1, 48)
        m["residual_around"] = rr.residual(o.tool, pair["fixed"], mov, m["matrix"], around, 1, 64)
        m["residual"] = rr.residual(o.tool, pair["fixed"], mov, m["matrix"], (0, 0, 1756, 1024), 1, 64)
        m["lumen_dice"] = _lumen_dice(o, pair["fixed"], mov, m["matrix"])
    ref = rm.judge(methods, lambda m: _residual_error(m.get("residual_around")))
    boards = rm.checkerboards(o, pair, methods, [("roi", (x - 100, y - 100, w + 200, h + 200), 1),
                                                 ("whole", (0, 0, 1756, 1024), 2)])
    o.log("paknezhad done")
    return {"pair": "paknezhad", "roi": PAK_ROI, "around": around, "wrong_reference_px": ref,
            "methods": methods, "checkerboards": boards}


def _lumen_dice(o, fixed, moving, m):
    """`wsi-bench-tool lumen-dice`: the first number of its last line (the lines before it are the
    product's per-section segmentation notes, kept as "sections"); the error text when it fails."""
    cmd = [o.tool, "lumen-dice", fixed, moving, ",".join("%.10g" % v for r in m for v in r)] + [str(v) for v in PAK_ROI]
    try:
        lines = subprocess.check_output(cmd, stderr=subprocess.STDOUT).decode().strip().splitlines()
        return {"dice": float(lines[-1].split()[0]), "sections": lines[:-1]}
    except (subprocess.CalledProcessError, ValueError, IndexError) as e:
        return {"dice": None, "error": str(getattr(e, "output", e))[:300]}
