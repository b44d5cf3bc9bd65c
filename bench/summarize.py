#!/usr/bin/env python3
"""Collects bench/run.sh's results into summary.md, summary.csv and summary.json.

usage: summarize.py --results DIR --seeds 1 2 3 [--preset NAME]
Reads DIR/seedN/<run>/evaluation.json, report.json, elastix_times.json and DIR/seedN/<run>.time.txt.
"""
import argparse
import csv
import json
import os
import platform
import statistics
import time

# (column, run folder, evaluation variant); the variant falls back to whole-tissue when a run did not
# change the transforms (evaluate then omits the regional/fine variant).
METHODS = [
    ("none", "ours-whole", "none"),
    ("whole-tissue", "ours-whole", "whole-tissue"),
    ("+regional", "ours-regional", "regional"),
    ("+fine", "ours-fine", "fine"),
    ("truth", "ours-whole", "truth"),
    ("elastix-1", "elastix-1", "whole-tissue"),
    ("elastix-2", "elastix-2", "regional"),
]
RUNS = ["ours-whole", "ours-regional", "ours-fine", "elastix-1", "elastix-2"]


def load(path):
    with open(path) as f:
        return json.load(f)


def median(v):
    return statistics.median(v) if v else float("nan")


def mean_std(v):
    if not v:
        return float("nan"), float("nan")
    return statistics.fmean(v), (statistics.pstdev(v) if len(v) > 1 else 0.0)


def variant(vessel, name):
    vs = vessel["variants"]
    if name in vs:
        return vs[name]
    if name in ("regional", "fine"):  # unchanged transforms: the stage equals its input
        return vs.get("regional", vs["whole-tissue"]) if name == "fine" else vs["whole-tissue"]
    raise KeyError(name)


def collect_accuracy(results, seeds):
    rows = []  # one per seed and vessel: {method: {"dice": [...], "pair_tre": [...], "tre": [...]}}
    for s in seeds:
        paths = {r: os.path.join(results, "seed%s" % s, r, "evaluation.json") for r in RUNS}
        evals = {r: load(p) for r, p in paths.items() if os.path.exists(p)}  # SKIP_FINE leaves one out
        for k, v in enumerate(evals["ours-whole"]["vessels"]):
            row = {"seed": s, "roi": v["roi"], "vessel": v["vessel"], "m": {}}
            for col, run, var in METHODS:
                if run not in evals:  # not run: an empty column (n/a)
                    row["m"][col] = {"dice": [], "pair_tre": [], "tre": [], "lumen_error": [], "lumen_error_local": [],
                                     "tissue_pair_tre": [], "tilt": None}
                    continue
                sc = variant(evals[run]["vessels"][k], var)
                row["m"][col] = {k: [x for x in v if x is not None]  # null: no lumen in either mask of the pair
                                 for k, v in (("dice", sc["pair_dice"]), ("pair_tre", sc["pair_tre_px"]),
                                              ("tre", sc["tre_px"][1:]),
                                              ("lumen_error", sc.get("lumen_error_px", [])[1:]),
                                              ("lumen_error_local", (sc.get("lumen_error_local_px") or [])[1:]),
                                              ("tissue_pair_tre", sc.get("tissue_pair_tre_px") or []))}
                row["m"][col]["tilt"] = sc.get("tilt_deg")
            rows.append(row)
    return rows


def rss_mb(path):
    try:
        with open(path) as f:
            for line in f:
                if "Maximum resident set size" in line:
                    return int(line.split(":")[1]) / 1024.0
    except FileNotFoundError:
        pass
    return float("nan")


def cpu_seconds(path):
    """User + system CPU seconds from a /usr/bin/time -v report (robust to other load on the machine)."""
    total = 0.0
    try:
        with open(path) as f:
            for line in f:
                if "User time (seconds)" in line or "System time (seconds)" in line:
                    total += float(line.split(":")[1])
    except FileNotFoundError:
        return float("nan")
    return total


def elastix_cpu(work):
    total = 0.0
    for root, _, files in os.walk(work):
        if "run.log" in files and os.path.basename(root) != "low":
            total += cpu_seconds(os.path.join(root, "run.log"))
    return total


def collect_times(results, seeds):
    t = {k: [] for k in ("prepare", "whole", "regional", "regional_per_roi", "fine", "ours_pwr", "ours_wall",
                         "ours_whole_wall", "ours_fine_wall", "elx1", "elx2_round2", "elx2_total")}
    rss = {r: [] for r in RUNS[:3] + ["elastix (per process)"]}
    for s in seeds:
        d = os.path.join(results, "seed%s" % s)
        for p in load(os.path.join(d, "ours-regional", "report.json"))["pairs"]:
            reg = [r["regional"]["seconds"] for r in p["rois"] if "regional" in r]
            t["prepare"].append(p["prepare_seconds"])
            t["whole"].append(p["whole_tissue"]["seconds"])
            t["regional"].append(sum(reg))
            t["regional_per_roi"] += reg
            t["ours_pwr"].append(p["prepare_seconds"] + p["whole_tissue"]["seconds"] + sum(reg))
        for run, key in (("ours-regional", "ours_wall"), ("ours-whole", "ours_whole_wall"), ("ours-fine", "ours_fine_wall")):
            if not os.path.exists(os.path.join(d, run, "report.json")):
                continue  # SKIP_FINE
            rep = load(os.path.join(d, run, "report.json"))
            t[key] += [rep["seconds"] / len(rep["pairs"])] * len(rep["pairs"])
        if os.path.exists(os.path.join(d, "ours-fine", "report.json")):
            for p in load(os.path.join(d, "ours-fine", "report.json"))["pairs"]:
                t["fine"].append(sum(r["fine"]["seconds"] for r in p["rois"] if "fine" in r))
        e = load(os.path.join(d, "elastix-2", "elastix_times.json"))
        n = len(e["round1"])
        nroi = len(e["round2"]) // max(1, n)
        t["elx1"] += e["round1"]
        for i in range(n):
            r2 = sum(e["round2"][k * n + i] for k in range(nroi))
            t["elx2_round2"].append(r2)
            t["elx2_total"].append(e["round1"][i] + r2)
        for r in RUNS[:3]:
            rss[r].append(rss_mb(os.path.join(d, r + ".time.txt")))
        npairs = len(e["round1"])
        t.setdefault("cpu_ours_regional", []).append(cpu_seconds(os.path.join(d, "ours-regional.time.txt")) / npairs)
        t.setdefault("cpu_ours_whole", []).append(cpu_seconds(os.path.join(d, "ours-whole.time.txt")) / npairs)
        suffix = os.path.basename(os.path.abspath(results))[len("results"):]  # "" or "-rot15"
        work = os.path.join(os.path.dirname(os.path.abspath(results)), "elastix-work" + suffix, "seed%s" % s)
        t.setdefault("cpu_elastix_2", []).append(elastix_cpu(work) / npairs)
        rss["elastix (per process)"].append(e["rss_kb"] / 1024.0)
    return t, rss


def fmt_ms(v):
    m, s = mean_std(v)
    return "%.3f ± %.3f" % (m, s)


def accuracy_table(rows):
    cols = [c for c, _, _ in METHODS]
    head = "| vessel | " + " | ".join("Dice " + c for c in cols) + " | +regional / ceiling | elastix-2 / ceiling |"
    head += " pair TRE median px (whole / +regional / +fine / elastix-1 / elastix-2) | to-ref TRE median px (same) |"
    lines = [head, "|" + "---|" * (len(cols) + 5)]
    groups = [("seed %s %s" % (r["seed"], r["roi"]), [r]) for r in rows] + [("**overall**", rows)]
    out = []
    for name, rs in groups:
        pooled = {c: {k: sum((r["m"][c][k] for r in rs), []) for k in ("dice", "pair_tre", "tre")} for c in cols}
        ceil = statistics.fmean(pooled["truth"]["dice"])
        ratio = {c: (statistics.fmean(pooled[c]["dice"]) / ceil if pooled[c]["dice"] else float("nan")) for c in cols}
        tre_cols = ["whole-tissue", "+regional", "+fine", "elastix-1", "elastix-2"]
        pt = " / ".join("%.2f" % median(pooled[c]["pair_tre"]) for c in tre_cols)
        rt = " / ".join("%.1f" % median(pooled[c]["tre"]) for c in tre_cols)
        lines.append("| %s | %s | %.3f | %.3f | %s | %s |" % (name, " | ".join(fmt_ms(pooled[c]["dice"]) for c in cols),
                                                            ratio["+regional"], ratio["elastix-2"], pt, rt))
        out.append({"vessel": name.strip("*"), "dice": {c: mean_std(pooled[c]["dice"]) for c in cols},
                    "ratio_to_ceiling": ratio, "pair_tre_median_px": {c: median(pooled[c]["pair_tre"]) for c in cols},
                    "tre_median_px": {c: median(pooled[c]["tre"]) for c in cols}})
    return lines, out


def percentile(v, q):
    v = sorted(v)
    return v[int(q * (len(v) - 1) + 0.5)] if v else float("nan")  # as Evaluation.cpp's lround


def geometry_table(rows):
    """Issue 17: the lumen centres against the true rigid transforms' (centreline error, every
    section but the reference) and each vessel's tilt against the truth's."""
    cols = ["whole-tissue", "+regional", "+fine", "elastix-1", "elastix-2"]
    lines = ["| method | lumen centre error median px | p95 px | against the tissue's own motion: median px | p95 px "
             "| tilt error median ° | max ° | vessels | tissue pair TRE median px | p95 px |", "|---" * 10 + "|"]
    out = {}
    for c in cols:
        err = sum((r["m"][c]["lumen_error"] for r in rows), [])
        tilt = [abs(r["m"][c]["tilt"] - r["m"]["truth"]["tilt"]) for r in rows
                if r["m"][c]["tilt"] is not None and r["m"]["truth"]["tilt"] is not None]
        # The tissue landmarks around the ROI (ground truth's roi_landmarks; empty for older stacks).
        tissue = sum((r["m"][c]["tissue_pair_tre"] for r in rows), [])
        local = sum((r["m"][c]["lumen_error_local"] for r in rows), [])
        if not err and not tilt and not tissue and not local:  # not run (SKIP_FINE): no row of NaNs
            continue
        out[c] = {"lumen_error_median_px": median(err), "lumen_error_p95_px": percentile(err, 0.95),
                  "tilt_error_median_deg": median(tilt), "tilt_error_max_deg": max(tilt) if tilt else float("nan"),
                  "tissue_pair_tre_median_px": median(tissue), "tissue_pair_tre_p95_px": percentile(tissue, 0.95),
                  "lumen_error_local_median_px": median(local), "lumen_error_local_p95_px": percentile(local, 0.95)}
        lines.append("| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %d | %.2f | %.2f |" % (
            c, out[c]["lumen_error_median_px"], out[c]["lumen_error_p95_px"], out[c]["lumen_error_local_median_px"],
            out[c]["lumen_error_local_p95_px"], out[c]["tilt_error_median_deg"], out[c]["tilt_error_max_deg"], len(tilt),
            out[c]["tissue_pair_tre_median_px"], out[c]["tissue_pair_tre_p95_px"]))
    return lines, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--results", required=True)
    ap.add_argument("--seeds", nargs="+", required=True)
    ap.add_argument("--preset", default="bench", help="the synth preset (and SYNTH_PARAMS file) of the stacks")
    o = ap.parse_args()
    rows = collect_accuracy(o.results, o.seeds)
    times, rss = collect_times(o.results, o.seeds)
    acc_lines, acc = accuracy_table(rows)
    geo_lines, geo = geometry_table(rows)
    med = {k: median(v) for k, v in times.items()}
    per_vessel = acc[:-1]
    overall = acc[-1]
    targets = {
        "regional_dice_ge_0.95_ceiling": overall["ratio_to_ceiling"]["+regional"] >= 0.95,
        "no_vessel_below_0.85_ceiling": min(v["ratio_to_ceiling"]["+regional"] for v in per_vessel) >= 0.85,
        "ahead_of_elastix_2": overall["dice"]["+regional"][0] > overall["dice"]["elastix-2"][0],
        "pair_tre_median_le_2px": overall["pair_tre_median_px"]["+regional"] <= 2.0,
        "lumen_centre_error_median_le_2px_p95_le_6px": geo["+regional"]["lumen_error_median_px"] <= 2.0 and
                                                       geo["+regional"]["lumen_error_p95_px"] <= 6.0,
        "tilt_within_2deg_median": geo["+regional"]["tilt_error_median_deg"] <= 2.0,
        "pwr_le_1.5s_per_pair_wall": med["ours_wall"] <= 1.5,
        "ge_5x_faster_than_elastix_2": med["elx2_total"] / med["ours_wall"] >= 5.0,
    }
    md = ["# WSIStack benchmark", "",
          "%s, %s, %d cores (shared machine), seeds %s, synth preset %s%s." %
          (time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), platform.node(), os.cpu_count(), " ".join(o.seeds),
           o.preset, " (12 sections of 8192², 3 vessels)" if o.preset == "bench" else ""),
          "", "## Accuracy (Dice of consecutive lumen masks, mean ± std over pairs; TRE of the ROI centre)", ""]
    md += acc_lines
    md += ["", "## Geometry (lumen centres against the true rigid transforms'; tilt against the truth's)", ""]
    md += geo_lines
    md += ["", "## Time per slice pair (median over %d pairs, seconds)" % len(times["prepare"]), "",
           "| stage | median s |", "|---|---|"]
    labels = [("prepare (preprocessing, both slides)", "prepare"), ("whole-tissue", "whole"),
              ("regional (all ROIs)", "regional"), ("regional per ROI", "regional_per_roi"),
              ("fine (all ROIs)", "fine"), ("ours: prepare + whole + regional, stage times summed", "ours_pwr"),
              ("ours whole-tissue only: wall time per pair", "ours_whole_wall"),
              ("**ours +regional: wall time per pair** (ROIs run concurrently)", "ours_wall"),
              ("ours +regional+fine: wall time per pair", "ours_fine_wall"),
              ("elastix round 1 (whole tissue)", "elx1"), ("elastix round 2 (all ROIs)", "elx2_round2"),
              ("**elastix 2 rounds total**", "elx2_total")]
    md += ["| %s | %.3f |" % (l, med[k]) for l, k in labels]
    md += ["", "CPU seconds (user + system) per pair, median over seeds — robust to other load on the machine: "
           "ours whole-only %.2f, ours +regional %.2f, elastix 2 rounds %.2f (ratio %.1f×)." %
           (med["cpu_ours_whole"], med["cpu_ours_regional"], med["cpu_elastix_2"],
            med["cpu_elastix_2"] / med["cpu_ours_regional"])]
    md += ["", "Speed ratio elastix-2 / ours +regional (wall per pair): **%.1f×**" % (med["elx2_total"] / med["ours_wall"]),
           "", "Per-ROI stage times are wall times of ROIs registered concurrently on the 2 cores, so their sum"
           " exceeds the pair's wall time. Elastix runs one process at a time with -threads 2; its time excludes"
           " the image export (wsi-bench-tool).",
           "", "## Peak RSS (MB, max over seeds)", "", "| run | peak RSS MB |", "|---|---|"]
    md += ["| %s | %.0f |" % (r, max(v)) for r, v in rss.items()]
    md += ["", "## Targets", ""] + ["- %s: %s" % (k, "met" if v else "MISSED") for k, v in targets.items()]
    with open(os.path.join(o.results, "summary.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(o.results, "summary.json"), "w") as f:
        json.dump({"accuracy": acc, "geometry": geo, "time_median_s": med, "peak_rss_mb": {r: max(v) for r, v in rss.items()},
                   "targets": targets}, f, indent=1)
    with open(os.path.join(o.results, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["vessel", "method", "dice_mean", "dice_std", "ratio_to_ceiling", "pair_tre_median_px",
                    "tre_median_px"])
        for v in acc:
            for c, _, _ in METHODS:
                w.writerow([v["vessel"], c, "%.4f" % v["dice"][c][0], "%.4f" % v["dice"][c][1],
                            "%.4f" % v["ratio_to_ceiling"][c], "%.3f" % v["pair_tre_median_px"][c],
                            "%.3f" % v["tre_median_px"][c]])
    print("\n".join(md))


if __name__ == "__main__":
    main()
