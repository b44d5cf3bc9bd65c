#!/usr/bin/env python3
"""Were the wrong pairs of generated stacks flagged? (issue 18 item 4; docs/benchmark.md, "The tissue check")

    python3 bench/flag_check.py [--sweep 3,3.5,4,5] GROUP:REG [GROUP:REG ...]

REG: a `wsistack-cli register --masks` output folder (report.json and evaluation.json); GROUP: a name
to pool registrations by (e.g. bench, multistain). Per ROI and consecutive pair:
- wrong: the pair TRE at the ROI centre, or on the tissue landmarks around it, is more than 2 px above
  the true rigid transforms' own (evaluate's pairs_worse_than_truth / tissue_pairs_worse_than_truth);
- deformed: not wrong, but the truth's own tissue pair TRE is above 3 x its median (folds,
  compressions in the box: no rigid transform follows the tissue, a flag there is due);
- flagged: the ROI's regional status is not ok (the box check, the tissue check, ...).
--sweep re-reads the tissue check at other thresholds from its recorded shift_px (the other flags kept).
"""
import argparse
import json
import os
import statistics


def rows_of(reg):
    ev = json.load(open(os.path.join(reg, "evaluation.json")))
    report = json.load(open(os.path.join(reg, "report.json")))
    # evaluate's pair i is sections i and i + 1, whatever the reference; the report lists pairs in
    # the order they were registered.
    by_section = {min(p["fixed"], p["moving"]): p for p in report["pairs"]}
    for v in ev["vessels"]:
        ours, truth = v["variants"]["regional"], v["variants"]["truth"]
        for i in range(len(ours["pair_tre_px"])):
            pair = by_section.get(i)
            roi = next((r for r in pair["rois"] if r["roi"] == v["vessel"]), None) if pair else None
            values = [ours["pair_tre_px"][i], truth["pair_tre_px"][i], (ours.get("tissue_pair_tre_px") or [None] * (i + 1))[i],
                      (truth.get("tissue_pair_tre_px") or [None] * (i + 1))[i]]
            if roi is None or "regional" not in roi or None in values:
                continue  # a failed pair, or ground truth without tissue landmarks
            issues = [l["issue"] for l in roi["regional"]["levels"] if l["issue"] != "none"]
            flagged = roi["regional"]["status"] != "ok"
            yield {
                "id": f"{reg} {v['vessel']} slice {pair['moving'] + 1} onto {pair['fixed'] + 1}",
                "centre": values[0], "truth_centre": values[1], "tissue": values[2], "truth_tissue": values[3],
                "flagged": flagged,
                # flagged for something else than the tissue check (kept when --sweep re-reads it)
                "other_flag": flagged and not (issues and all(x == "tissue-moves" for x in issues)),
                "shift": roi.get("tissue_check", {}).get("shift_px"),
            }


def tally(rows, flagged):
    med = statistics.median(r["truth_tissue"] for r in rows)
    wrong = [r for r in rows if r["centre"] - r["truth_centre"] > 2 or r["tissue"] - r["truth_tissue"] > 2]
    good = [r for r in rows if r not in wrong]
    deformed = [r for r in good if r["truth_tissue"] > 3 * med]
    neither = [r for r in good if r not in deformed]
    out = {"wrong": (sum(map(flagged, wrong)), len(wrong)), "good": (sum(map(flagged, good)), len(good)),
           "deformed": (sum(map(flagged, deformed)), len(deformed)),
           "neither": (sum(map(flagged, neither)), len(neither))}
    for key in ("centre", "tissue"):
        m = statistics.median(r[key] for r in rows)
        big = [r for r in rows if r[key] > 3 * m]
        out[f"{key} TRE > 3 x median"] = (sum(map(flagged, big)), len(big))
    return out, [r["id"] for r in wrong if not flagged(r)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", metavar="GROUP:REG")
    ap.add_argument("--sweep", default="", help="tissueCheck.flagShiftPx values to re-read, e.g. 3,4,5")
    args = ap.parse_args()
    groups = {}
    for run in args.runs:
        group, reg = run.split(":", 1)
        groups.setdefault(group, []).extend(rows_of(reg))
    groups["all"] = [r for g in list(groups.values()) for r in g]
    for name, rows in groups.items():
        counts, missed = tally(rows, lambda r: r["flagged"])
        print(f"{name}: " + "; ".join(f"{k} flagged {a} of {b}" for k, (a, b) in counts.items()))
        for m in missed:
            print(f"  wrong, not flagged: {m}")
        for t in [float(x) for x in args.sweep.split(",") if x]:
            c, _ = tally(rows, lambda r: r["other_flag"] or (r["shift"] is not None and r["shift"] > t))
            print(f"  at {t:g} px: " + "; ".join(f"{k} {a}/{b}" for k, (a, b) in c.items()))


if __name__ == "__main__":
    main()
