"""Runs for the real-data benchmark (bench/realdata.py): ours through wsistack-cli (restartable, keyed by
the CLI binary's content), elastix in one or two rounds, the status and flags of a result."""
import hashlib
import json
import os
import subprocess
import time

import elastix_baseline as elx


def file_sha1(path):
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


class Engine:
    """One build of wsistack-cli under a name ("ours", "old", "new", ...)."""

    def __init__(self, spec):
        name, _, path = spec.rpartition("=")
        self.name = name or "ours"
        self.cli = os.path.abspath(path)
        if not os.access(self.cli, os.X_OK):
            raise SystemExit("realdata: --cli %s: not an executable" % path)
        self.sha1 = file_sha1(self.cli)


def m9(m):
    return ",".join("%.10g" % v for row in m for v in row)


def register(engine, files, out, extra):
    """`wsistack-cli register` once; kept while the CLI binary and the arguments are the same.
    Returns (transforms.json, report.json, wall seconds of the CLI process)."""
    stamp = os.path.join(out, "bench-run.json")
    key = {"cli_sha1": engine.sha1, "files": files, "args": extra}
    done = os.path.exists(os.path.join(out, "transforms.json")) and os.path.exists(stamp)
    if done:
        with open(stamp) as f:
            old = json.load(f)
        done = {k: old.get(k) for k in key} == key
    if not done:
        t0 = time.monotonic()
        rc = subprocess.call([engine.cli, "register", "--stack"] + files + extra + ["--out", out, "--force", "-q"],
                             stdout=subprocess.DEVNULL)
        if rc not in (0, 4):
            raise SystemExit("realdata: %s register failed (%d) for %s" % (engine.name, rc, out))
        with open(stamp, "w") as f:
            json.dump(dict(key, wall_seconds=time.monotonic() - t0, cli=engine.cli), f, indent=1)
    with open(os.path.join(out, "transforms.json")) as f:
        t = json.load(f)
    with open(os.path.join(out, "report.json")) as f:
        r = json.load(f)
    with open(stamp) as f:
        wall = json.load(f)["wall_seconds"]
    return t, r, wall


def _flag_list(d):
    f = d.get("flags")
    if isinstance(f, list):
        return [str(x) for x in f]
    if isinstance(f, dict):
        return [k for k, v in f.items() if v]
    return []


def pair_status(report, roi=True):
    """What report.json says about its first pair, tolerant of keys the engine adds or drops:
    pair status, whole-tissue status/confidence, the regional status/confidence of the first ROI,
    low_whole_confidence and any `flags` / `confidence` the pair or its stages carry."""
    p = (report.get("pairs") or [{}])[0]
    w = p.get("whole_tissue", {})
    s = {"status": p.get("status"), "whole_status": w.get("status"), "whole_confidence": w.get("confidence"),
         "whole_angle_deg": w.get("angle_deg"), "low_whole_confidence": p.get("low_whole_confidence"),
         "confidence": p.get("confidence"), "flags": _flag_list(p) + ["whole:" + x for x in _flag_list(w)]}
    for key in ("whole_path", "path", "score"):
        if key in w:
            s["whole_" + key.replace("whole_", "")] = w[key]
    rois = p.get("rois") or []
    if roi and rois and "regional" in rois[0]:
        r = rois[0]["regional"]
        s["regional_status"] = r.get("status")
        s["regional_confidence"] = r.get("confidence")
        s["flags"] += ["regional:" + x for x in _flag_list(r)]
        issues = sorted({lv.get("issue") for lv in r.get("levels", []) if lv.get("issue") not in (None, "", "none")})
        s["regional_issues"] = issues
    s["flagged"] = is_flagged(s)
    return s


def is_flagged(s):
    """Did the engine warn about this result? Any status other than ok, a low-confidence mark or a flag."""
    bad = lambda v: v not in (None, "ok", "reference")  # noqa: E731
    return bool(bad(s.get("status")) or bad(s.get("whole_status")) or bad(s.get("regional_status"))
                or s.get("low_whole_confidence") or s.get("flags"))


def elastix_rounds(tool, params_dir, fixed, moving, roi, work):
    """Elastix like bench/elastix_baseline.py on one pair: round 1 on the whole image (longer side <= 2048),
    round 2 on the level-0 ROI crop initialised with round 1. Returns {"elastix-1": moving->fixed matrix or
    None, "elastix-2": ..., "seconds": {...}}."""
    os.makedirs(work, exist_ok=True)
    f, m = os.path.join(work, "fixed.mhd"), os.path.join(work, "moving.mhd")
    elx.export(tool, ["export-level", fixed, "2048"], f)
    elx.export(tool, ["export-level", moving, "2048"], m)
    f1, s1, _ = elx.elastix(f, m, os.path.join(params_dir, "affine_whole.txt"), os.path.join(work, "r1"))
    out = {"elastix-1": elx.mat_inv(f1) if f1 else None, "elastix-2": None, "seconds": {"round1": s1}}
    if not f1:
        return out
    x, y, w, h = roi
    c = (x + w / 2.0, y + h / 2.0)
    cm = elx.apply(f1, *c)
    side = 1.6 * max(w, h)
    rf, rm = os.path.join(work, "roi-fixed.mhd"), os.path.join(work, "roi-moving.mhd")
    elx.export(tool, ["export-roi", fixed] + [str(v) for v in elx.crop_box(c[0], c[1], 1.25 * w, 1.25 * h)], rf)
    elx.export(tool, ["export-roi", moving] + [str(v) for v in elx.crop_box(cm[0], cm[1], side, side)], rm)
    f2, s2, _ = elx.elastix(rf, rm, os.path.join(params_dir, "affine_roi.txt"), os.path.join(work, "r2"),
                            os.path.join(work, "r1", "TransformParameters.0.txt"))
    out["elastix-2"] = elx.mat_inv(f2) if f2 else None
    out["seconds"]["round2"] = s2
    return out
