#!/usr/bin/env python3
"""The merged field, leave one vessel out (issue 14; docs/merged-field.md, "Measured").

For every generated stack (synth) and its registration (register --rois-from, every vessel): each
vessel in turn is left out of the merged field (`map --leave-out`), and its tissue points (the
ground truth's roi_center and roi_landmarks of every section, followed through that section's warp)
are mapped into the reference frame through the field and through the whole-tissue transform. The
to-reference TRE is the distance to the same points of the reference section. Also measured: the
field against each ROI's own transform over its box (11 x 11 points, borders included).

Leaving a ROI out of the field equals registering without it while the ROIs are registered
independently (the default: the stack-level solution off); --reregister checks that on one vessel.

--oracle replaces every ROI's transform by the least-squares rigid fit of that ROI's tissue points
onto the reference's (the tissue's own motion around the box, the ground truth's `truth-local`): it
measures the field itself, apart from how good the regional transforms are.

usage: field_loo.py --cli wsistack-cli STACK:REGISTRATION... [--reach PX] [--oracle] [--centres-only] [--json OUT]
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile


def run_map(cli, reg, section, points, extra):
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        f.write("x,y\n" + "".join(f"{x!r},{y!r}\n" for x, y in points))
        name = f.name
    try:
        out = subprocess.run([cli, "map", "--registration", reg, "--section", str(section), "--points", name] + extra,
                             check=True, capture_output=True, text=True).stdout
    finally:
        os.unlink(name)
    lines = out.strip().splitlines()
    assert lines[0] == "x,y", out
    return [tuple(map(float, l.split(","))) for l in lines[1:]]


CLEAR_PX = 100  # "clear" part of a box: this far from every other box


def box_distance(p, box):
    """Distance from point p to the box [x, y, w, h] (0 inside)."""
    x, y, w, h = box
    dx = max(x - p[0], 0, p[0] - x - w)
    dy = max(y - p[1], 0, p[1] - y - h)
    return math.hypot(dx, dy)


def tissue_points(section, vessel, centre_only=False):
    """The vessel's roi_center (the reference lumen centre's tissue, followed through the section's
    warp) and its roi_landmarks; only the former with centre_only."""
    for v in section["vessels"]:
        if v["id"] == vessel:
            return [v.get("roi_center")] + ([] if centre_only else list(v.get("roi_landmarks") or []))
    return []


def rigid_fit(src, dst):
    """3x3 rigid matrix (rows) taking the points src onto dst in the least-squares sense."""
    n = len(src)
    px, py = sum(p[0] for p in src) / n, sum(p[1] for p in src) / n
    qx, qy = sum(q[0] for q in dst) / n, sum(q[1] for q in dst) / n
    a = b = 0.0
    for (x, y), (u, v) in zip(src, dst):
        x, y, u, v = x - px, y - py, u - qx, v - qy
        a += x * u + y * v
        b += x * v - y * u
    t = math.atan2(b, a)
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, qx - c * px + s * py], [s, c, qy - s * px - c * py], [0.0, 0.0, 1.0]]


def oracle_registration(stack, reg, out):
    """A copy of the registration whose ROI matrices are the rigid fits of the ROI's tissue points."""
    truth = json.load(open(os.path.join(stack, "ground_truth.json")))
    tj = json.load(open(os.path.join(reg, "transforms.json")))
    ref = tj["reference"]
    for i, sl in enumerate(tj["slices"]):
        for r in sl["rois"]:
            r["status"] = "reference" if i == ref else "ok"
            if i == ref:
                continue
            pairs = [(p, q) for p, q in zip(tissue_points(truth["sections"][i], r["roi"]),
                                            tissue_points(truth["sections"][ref], r["roi"])) if p and q]
            if len(pairs) >= 3:
                r["matrix"] = r["regional"] = rigid_fit([p for p, _ in pairs], [q for _, q in pairs])
    os.makedirs(out, exist_ok=True)
    json.dump(tj, open(os.path.join(out, "transforms.json"), "w"))
    return out


def one_stack(cli, stack, reg, reach, centre_only=False):
    truth = json.load(open(os.path.join(stack, "ground_truth.json")))
    tj = json.load(open(os.path.join(reg, "transforms.json")))
    ref = tj["reference"]
    rois = [r["name"] for r in tj["rois"]]
    extra = (["--field-reach", str(reach)] if reach else []) 
    rows = []
    box_err = []
    for v in rois:
        ref_pts = tissue_points(truth["sections"][ref], v, centre_only)
        merged, whole = [], []
        for i in range(len(tj["slices"])):
            if i == ref:
                continue
            pts = tissue_points(truth["sections"][i], v, centre_only)
            pairs = [(p, q) for p, q in zip(pts, ref_pts) if p is not None and q is not None]
            if not pairs:
                continue
            src = [p for p, _ in pairs]
            m = run_map(cli, reg, i, src, ["--leave-out", v] + extra)
            w = run_map(cli, reg, i, src, ["--field", "whole-tissue"])
            merged += [math.dist(a, q) for a, (_, q) in zip(m, pairs)]
            whole += [math.dist(a, q) for a, (_, q) in zip(w, pairs)]
        rows.append({"stack": stack, "vessel": v, "points": len(merged),
                     "merged_mean": statistics.mean(merged), "whole_mean": statistics.mean(whole),
                     "merged_median": statistics.median(merged), "whole_median": statistics.median(whole)})
    # The field over each box against the ROI's own transform (reference points into each section).
    for r in tj["rois"]:
        x, y, w, h = r["box"]
        grid = [(x + w * a / 10, y + h * b / 10) for a in range(11) for b in range(11)]
        for i in range(len(tj["slices"])):
            if i == ref or tj["slices"][i]["rois"][rois.index(r["name"])]["status"] not in ("ok", "reference"):
                continue
            f = run_map(cli, reg, i, grid, ["--inverse"] + extra)
            o = run_map(cli, reg, i, grid, ["--inverse", "--roi", r["name"]])
            others = [q for q in tj["rois"] if q is not r and
                      tj["slices"][i]["rois"][rois.index(q["name"])]["status"] in ("ok", "reference")]
            gap = [min((box_distance(g, q["box"]) for q in others), default=math.inf) for g in grid]
            own = [k for k in range(len(grid)) if gap[k] > 0]
            clear = [k for k in range(len(grid)) if gap[k] >= CLEAR_PX]
            shared = [k for k in range(len(grid)) if gap[k] == 0]
            err = [math.dist(a, b) for a, b in zip(f, o)]
            box_err.append({"roi": r["name"], "section": i, "own_points": len(own),
                            "own_max": max((err[k] for k in own), default=None),
                            "clear_max": max((err[k] for k in clear), default=None),
                            "shared_max": max((err[k] for k in shared), default=None),
                            "centre": err[60]})
    return rows, box_err


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--reach", type=float, default=0)
    ap.add_argument("--json")
    ap.add_argument("--oracle", action="store_true")
    ap.add_argument("--centres-only", action="store_true",
                    help="score only each vessel's roi_center (its lumen centre's tissue), not its landmarks")
    ap.add_argument("pairs", nargs="+", help="STACK:REGISTRATION")
    a = ap.parse_args()
    rows, box = [], []
    scratch = tempfile.mkdtemp(prefix="field-loo-")
    for pr in a.pairs:
        stack, reg = pr.split(":")
        if a.oracle:
            reg = oracle_registration(stack, reg, os.path.join(scratch, os.path.basename(os.path.normpath(stack))))
        r, b = one_stack(a.cli, stack, reg, a.reach, a.centres_only)
        rows += r
        box += b
    print("stack vessel points merged_mean whole_mean ratio")
    for r in rows:
        print(f"{os.path.basename(r['stack'])} {r['vessel']} {r['points']} {r['merged_mean']:.2f} "
              f"{r['whole_mean']:.2f} {r['merged_mean'] / r['whole_mean']:.3f}")
    mm = statistics.mean(r["merged_mean"] for r in rows)
    wm = statistics.mean(r["whole_mean"] for r in rows)
    print(f"mean over {len(rows)} left-out vessels: merged {mm:.2f} px, whole-tissue {wm:.2f} px, "
          f"{100 * (1 - mm / wm):.1f} % lower")
    def worst(key):
        v = [b[key] for b in box if b[key] is not None]
        return (max(v) if v else float("nan")), len(v)
    print(f"field vs each ROI's own transform over its box, {len(box)} box-sections (max px, box-sections): "
          f"part in no other box {worst('own_max')}; part {CLEAR_PX} px clear of every other box "
          f"{worst('clear_max')}; box centre {worst('centre')}; where boxes overlap {worst('shared_max')}")
    if a.json:
        json.dump({"rows": rows, "box_max_px": box, "merged_mean": mm, "whole_mean": wm}, open(a.json, "w"), indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
