"""The landmark-free alignment error of bench/realdata.py (docs/benchmark.md, "Real data").

The moving image is warped by the result into the fixed image's box; both are read at one downsample
(the level measured) and split into square tiles. `wsi-bench-tool tile-residual` measures each tile's
remaining shift by phase correlation (OpenCV phaseCorrelate, Hanning window), refined to sub-pixel by
ECC (findTransformECC, translation; phase correlation alone is biased towards whole pixels). A tile
counts when both tiles have texture (grey std >= MIN_STD), the moving slide covers all of it,
the correlation peak is clear (response >= MIN_RESPONSE), ECC converged with correlation >= MIN_ECC and
stayed within MAX_REFINE px of the phase-correlation peak. The error is the median of |shift| over the
counted tiles, in px of the level measured. A tile only sees shifts up to about a quarter of its side, so
a gross misalignment shows as few counted tiles ("counted / textured"), not as a large median: read the
two together.

validate() checks the measure on an image against itself under known maps (translations and a
rotation): the per-tile shift must match the map's displacement at the tile centre, and unrelated tiles
must not pass the gates.
"""
import hashlib
import json
import math
import os
import statistics
import subprocess

import elastix_baseline as elx

MIN_STD = 6.0        # grey levels, both tiles
MIN_COVER = 1.0      # the moving slide covers the whole tile (tile-residual prints 1 or 0)
MIN_RESPONSE = 0.15  # phaseCorrelate peak response; unrelated tiles stay below (validate() measures it)
MIN_ECC = 0.5        # ECC correlation coefficient after refinement
MAX_REFINE = 2.0     # px at the level measured between the refined shift and the phase-correlation peak


CACHE = {"dir": None, "tool_sha1": ""}  # set by bench/realdata.py: raw measurements kept between runs


def measure(tool, fixed, moving, m, box, ds, tile):
    cmd = [tool, "tile-residual", fixed, moving, ",".join("%.10g" % v for r in m for v in r)] + \
        [str(int(v)) for v in box] + ["%g" % ds, str(tile)]
    path = None
    if CACHE["dir"]:
        key = hashlib.sha1(("\0".join(cmd[1:]) + CACHE["tool_sha1"]).encode()).hexdigest()
        path = os.path.join(CACHE["dir"], key + ".json")
        if os.path.exists(path):
            with open(path) as f:
                return json.load(f)
    out = json.loads(subprocess.check_output(cmd))
    if path:
        os.makedirs(CACHE["dir"], exist_ok=True)
        with open(path + ".part", "w") as f:
            json.dump(out, f)
        os.replace(path + ".part", path)
    return out


def textured(t):
    return t["std_fixed"] >= MIN_STD and t["std_moving"] >= MIN_STD and t["covered"] >= MIN_COVER


def counted(t):
    return (textured(t) and t["response"] >= MIN_RESPONSE and t["ecc"] >= MIN_ECC
            and math.hypot(t["dx"] - t["pc_dx"], t["dy"] - t["pc_dy"]) <= MAX_REFINE)


def summarize(res):
    tex = [t for t in res["tiles"] if textured(t)]
    ok = [t for t in tex if counted(t)]
    d = [math.hypot(t["dx"], t["dy"]) for t in ok]
    return {"downsample": res["downsample"], "tile": res["tile"], "box": res["box"], "textured": len(tex),
            "counted": len(ok), "median_px": statistics.median(d) if d else None,
            "mean_px": statistics.fmean(d) if d else None,
            "median_level0_px": statistics.median(d) * res["downsample"] if d else None}


def residual(tool, fixed, moving, m, box, ds, tile):
    return summarize(measure(tool, fixed, moving, m, box, ds, tile))


def _expected_shift(k, x, y, ds):
    """Displacement (px at ds) of the fixed content at level-0 (x, y) in MOVING warped by K when MOVING is
    the fixed image itself: warped(p) = I(K^-1 p), so the content at q = K^-1 p shows up at p."""
    # Content at level-0 point p of the fixed image appears at K p in the warped image.
    qx, qy = elx.apply(k, x, y)
    return (qx - x) / ds, (qy - y) / ds


def _about(cx, cy, deg, tx=0.0, ty=0.0):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, cx - c * cx + s * cy + tx], [s, c, cy - s * cx - c * cy + ty], [0.0, 0.0, 1.0]]


def validate(tool, image, box, ds, tile, log=print):
    """Known maps applied to `image` against itself; returns a report, raises SystemExit when the
    measure does not recover them (median per-tile error > 0.25 px, or < 80 % of textured tiles counted)."""
    x, y, w, h = box
    cx, cy = x + w / 2.0, y + h / 2.0
    cases = [("shift (1.5, -0.75) px", _about(cx, cy, 0.0, 1.5 * ds, -0.75 * ds)),
             ("shift (6.3, 4.2) px", _about(cx, cy, 0.0, 6.3 * ds, 4.2 * ds)),
             ("rotation 1° about the box centre", _about(cx, cy, 1.0)),
             ("rotation -0.5° + shift (2, 1) px", _about(cx, cy, -0.5, 2.0 * ds, 1.0 * ds))]
    report = {"image": image, "box": list(box), "downsample": ds, "tile": tile, "cases": []}
    for name, k in cases:
        res = measure(tool, image, image, k, box, ds, tile)
        tex = [t for t in res["tiles"] if textured(t)]
        ok = [t for t in tex if counted(t)]
        err, mag_true, mag_meas = [], [], []
        for t in ok:
            ex, ey = _expected_shift(k, t["x"], t["y"], ds)
            err.append(math.hypot(t["dx"] - ex, t["dy"] - ey))
            mag_true.append(math.hypot(ex, ey))
            mag_meas.append(math.hypot(t["dx"], t["dy"]))
        case = {"case": name, "textured": len(tex), "counted": len(ok),
                "median_error_px": statistics.median(err) if err else None,
                "true_median_px": statistics.median(mag_true) if ok else None,
                "measured_median_px": statistics.median(mag_meas) if ok else None}
        report["cases"].append(case)
        log("  residual check %-34s counted %3d/%3d, true median %.2f px, measured %.2f px, per-tile error %.3f px"
            % (name, len(ok), len(tex), case["true_median_px"] or 0, case["measured_median_px"] or 0,
               case["median_error_px"] or -1))
        if not ok or case["median_error_px"] > 0.25 or len(ok) < 0.8 * len(tex):
            raise SystemExit("realdata: the landmark-free residual does not recover a known map (%s)" % name)
    # Unrelated tiles (a shift of 1.5 tiles): how often does noise pass the response gate?
    far = _about(cx, cy, 0.0, 1.5 * tile * ds + 0.37 * ds, 1.5 * tile * ds)
    null = [t for t in measure(tool, image, image, far, box, ds, tile)["tiles"] if textured(t)]
    resp = sorted(t["response"] for t in null)
    report["null"] = {"textured": len(null), "passing_gate": sum(1 for r in resp if r >= MIN_RESPONSE),
                      "response_p95": resp[int(0.95 * (len(resp) - 1))] if resp else None}
    report["null"]["counted"] = sum(1 for t in null if counted(t))
    if report["null"]["counted"] > 0.05 * max(1, len(null)):
        raise SystemExit("realdata: more than 5 %% of unrelated tiles pass the residual's gates (%d of %d)"
                         % (report["null"]["counted"], len(null)))
    log("  residual check unrelated tiles: %d of %d pass the response gate %.2f (95th percentile response %.3f), "
        "%d pass all gates" % (report["null"]["passing_gate"], len(null), MIN_RESPONSE,
                               report["null"]["response_p95"] or 0, report["null"]["counted"]))
    return report
