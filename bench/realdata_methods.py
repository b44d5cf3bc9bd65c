"""The registration methods of the real-data benchmark on one pair (bench/realdata.py): identity, every
engine's whole-tissue and whole + regional result, elastix 1 and 2 rounds; checkerboards of each."""
import os
import re
import subprocess

import elastix_baseline as elx
import realdata_runs as runs


def slug(name):
    return re.sub(r"[^A-Za-z0-9.]+", "-", name).strip("-").lower()


def pair_methods(o, engines, pair):
    """pair: {"name", "fixed", "moving", "roi" (x, y, w, h in fixed level-0 px), "roi_name"}.
    Returns an ordered dict name -> {"matrix" (moving -> fixed, or None when the method failed), "kind",
    "status" (what the method reported), "seconds", ...}."""
    files = [pair["fixed"], pair["moving"]]
    box = ",".join(str(int(v)) for v in pair["roi"]) + "," + pair.get("roi_name", "roi")
    methods = {"none": {"matrix": elx.IDENTITY, "kind": "none"}}
    for e in engines:
        base = os.path.join(o.out, e.name, pair["name"])
        tw, rw, ww = runs.register(e, files, base + "-whole", ["--roi", box, "--whole-only"])
        tr, rr, wr = runs.register(e, files, base + "-regional", ["--roi", box])
        methods[e.name + " whole"] = {"matrix": tw["slices"][1]["whole_tissue"], "kind": "ours", "engine": e.name,
                                      "status": runs.pair_status(rw, roi=False), "seconds": rw.get("seconds"),
                                      "wall_seconds": ww}
        roi = tr["slices"][1]["rois"][0]
        methods[e.name + " whole+regional"] = {"matrix": roi["regional"], "kind": "ours",
                                               "engine": e.name, "status": runs.pair_status(rr),
                                               "seconds": rr.get("seconds"), "wall_seconds": wr}
        if roi.get("matrix") not in (None, roi["regional"]):  # the fine stage ran (register --fine) and moved it
            methods[e.name + " whole+regional+fine"] = {"matrix": roi["matrix"], "kind": "ours", "engine": e.name,
                                                        "status": runs.pair_status(rr), "seconds": rr.get("seconds"),
                                                        "wall_seconds": wr}
    ex = runs.elastix_rounds(o.tool, o.params_dir, pair["fixed"], pair["moving"], pair["roi"],
                             os.path.join(o.out, "elastix", pair["name"]))
    s1 = ex["seconds"]["round1"]
    s2 = s1 + ex["seconds"].get("round2", 0.0)
    for k, sec in (("elastix-1", s1), ("elastix-2", s2)):
        ok = ex[k] is not None
        methods[k] = {"matrix": ex[k], "kind": "elastix", "seconds": sec,
                      "status": {"status": "ok" if ok else "failed", "flagged": not ok, "flags": []}}
    return methods


def with_merged_field(o, engines, pair, methods):
    """The methods with, after each engine's whole+regional rows, a "whole+merged field" row: every point
    through the merged field of the regional registration (`wsistack-cli map`: the ROI's transform over
    its box, the whole-tissue transform far from it, docs/merged-field.md). It has no matrix; its
    "field" names the registration, and map_points() maps points through it."""
    out = {}
    for k, m in methods.items():
        out[k] = m
        e = next((e for e in engines if k in (e.name + " whole+regional", e.name + " whole+regional+fine")), None)
        last = e and (e.name + " whole+regional+fine" not in methods or k.endswith("+fine"))
        if e and last:
            reg = methods[e.name + " whole+regional"]
            out[e.name + " whole+merged field"] = {
                "matrix": None, "kind": "ours", "engine": e.name, "status": reg["status"],
                "seconds": reg.get("seconds"), "wall_seconds": reg.get("wall_seconds"),
                "field": {"registration": os.path.join(o.out, e.name, pair["name"] + "-regional"), "cli": e.cli}}
    return out


def map_points(field, points, section=1):
    """Points of `section` mapped into the reference frame by `wsistack-cli map` through the merged field."""
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        f.write("x,y\n" + "".join("%r,%r\n" % (x, y) for x, y in points))
        name = f.name
    try:
        out = subprocess.run([field["cli"], "map", "--registration", field["registration"], "--section", str(section),
                              "--points", name], check=True, capture_output=True, text=True).stdout.split()
    finally:
        os.unlink(name)
    assert out[0] == "x,y" and len(out) == len(points) + 1, out[:3]
    return [tuple(float(v) for v in line.split(",")) for line in out[1:]]


def checkerboards(o, pair, methods, boxes):
    """boxes: [(tag, (x, y, w, h), downsample)]; writes checkerboards/<pair>-<method>-<tag>.png (skipped when
    the same matrix was drawn before). Returns {method: {tag: path}}."""
    d = os.path.join(o.out, "checkerboards")
    os.makedirs(d, exist_ok=True)
    out = {}
    for name, m in methods.items():
        if m.get("matrix") is None:
            continue
        moving = m.get("moving", pair["moving"])
        for tag, box, ds in boxes:
            png = os.path.join(d, "%s-%s-%s.png" % (pair["name"], slug(name), tag))
            key = runs.m9(m["matrix"]) + " %s %g %s" % (box, ds, moving)
            if not (os.path.exists(png) and os.path.exists(png + ".key") and open(png + ".key").read() == key):
                subprocess.check_call([o.tool, "overlay", pair["fixed"], moving, runs.m9(m["matrix"])]
                                      + [str(int(v)) for v in box] + [png, "%g" % ds])
                with open(png + ".key", "w") as f:
                    f.write(key)
            out.setdefault(name, {})[tag] = os.path.relpath(png, o.out)
    return out


def judge(methods, error_of):
    """Marks every registration method `wrong` when its error exceeds 3x the median error of the good
    methods (those better than no registration); error_of(method) -> px or None (unmeasurable = wrong).
    Returns the reference error (or None when no method beats `none`)."""
    inf = float("inf")
    err = {k: error_of(m) for k, m in methods.items()}
    err = {k: (inf if v is None else v) for k, v in err.items()}
    none = err.get("none", inf)
    regs = [k for k, m in methods.items() if m["kind"] in ("ours", "elastix")]
    good = sorted(err[k] for k in regs if err[k] < none)
    if not good:
        return None
    n = len(good)
    ref = good[n // 2] if n % 2 else 0.5 * (good[n // 2 - 1] + good[n // 2])
    for k in regs:
        methods[k]["wrong"] = err[k] > 3.0 * ref
    return ref
