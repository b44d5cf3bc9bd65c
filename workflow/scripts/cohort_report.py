#!/usr/bin/python3
"""The cohort report: DIR/cohort/summary.csv (one row per stack and ROI) and DIR/cohort/report.html.

The Snakefile writes it at the end of every run (onsuccess and onerror); by hand:
  workflow/scripts/cohort_report.py --sheet cohort.tsv --out DIR [--flag-dice 0.5] [--flag-confidence 0.05]

A stack's status comes from its stages in order: a stage is done when its output exists; else its
job's usage file says it failed (with the CLI's error) or it was cut off while running (killed,
cancelled: SLURM's note when there is one); else it has not run.
"""

import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cohort_html  # noqa: E402
import cohort_results as res  # noqa: E402
import cohort_sheet  # noqa: E402

COLUMNS = ["stack", "roi", "status", "stage", "error", "pairs", "flagged_pairs", "failed_pairs", "dice_mean",
           "dice_std", "volume_um3", "length_um", "centreline_um", "mean_radius_um", "tortuosity", "branch_points",
           "stack_seconds", "stack_peak_rss_mb"]


def _mtime(path):
    try:
        return os.path.getmtime(path)
    except OSError:
        return None


def stack_state(out, stack, stages):
    """(status, failed stage, error, usage records): status ok | failed | not run | incomplete.
    The summary makes a finished stack with failed pairs (an unreadable section) 'partial'."""
    folder = os.path.join(out, "stacks", stack)
    records, upstream = [], None
    for stage in stages:
        output = os.path.join(folder, res.STAGE_OUTPUTS[stage])
        record = res.usage(folder, stage)
        stale = record is not None and upstream is not None and _mtime(os.path.join(
            folder, "logs", f"{stage}.usage.json")) < upstream
        if _mtime(output) is not None:
            records.append(record or {})
            upstream = _mtime(output)
            continue
        if stale:
            record = None
        note = res.slurm_note(out, stage, stack)  # cancelled, timed out, killed: SLURM says why
        if record is None and not note:
            return ("not run" if stage == stages[0] else "incomplete"), stage, "", records
        records.append(record or {})
        if record and record.get("status") == "failed":
            return "failed", stage, record.get("error", ""), records
        return "failed", stage, note or "the job stopped before it finished (killed or cancelled)", records
    return "ok", "", "", records


def flag_reasons(record, dice, limits):
    """Why a pair (of one ROI) deserves a look: the registration's own flags, a low regional
    confidence, a low Dice of its lumen masks. [] when none."""
    reasons = []
    if record:
        if record["status"] not in ("ok", ""):
            reasons.append(f"registration {record['status']}")
        if record["low_whole"]:
            reasons.append("low whole-tissue confidence")
        if record["regional_status"] not in ("ok", "skipped", ""):
            reasons.append(f"regional {record['regional_status']}")
        elif record["confidence"] is not None and record["confidence"] < limits["flag_confidence"]:
            reasons.append(f"regional confidence {record['confidence']:.2f} < {limits['flag_confidence']:g}")
    if dice is not None and dice < limits["flag_dice"]:
        reasons.append(f"Dice {dice:.3f} < {limits['flag_dice']:g}")
    return reasons


def roi_pairs(records, roi):
    """One ROI's pair records, with the pairs that failed for every ROI."""
    return {**records.get("*", {}), **records.get(roi, {})}


def _flagged(roi, records, dice, limits):
    """[(a, b, reasons)] of one ROI's flagged pairs."""
    mine, pair_dice = roi_pairs(records, roi), dice.get(roi, {}).get("pairs", {})
    found = []
    for p in sorted(set(mine) | set(pair_dice)):
        reasons = flag_reasons(mine.get(p), pair_dice.get(p), limits)
        if reasons:
            found.append((p[0], p[1], reasons))
    return found


def stack_rows(out, row, stages, limits):
    """The summary rows of one stack (one per ROI) and its details for the HTML page."""
    status, stage, error, usages = stack_state(out, row.stack, stages)
    folder = os.path.join(out, "stacks", row.stack)
    reg, lumen = os.path.join(folder, "register"), os.path.join(folder, "lumen")
    rois = [name for name, _ in res.registered_rois(reg)] or row.roi_names() or [""]
    records, dice = res.pair_records(reg), res.dice_pairs(lumen)
    vessels, analysis = res.vessels(os.path.join(folder, "mesh")), res.analysis(os.path.join(folder, "analyse"))
    seconds = sum(u.get("seconds", 0) for u in usages)
    rss = max((u.get("peak_rss_kb", 0) for u in usages), default=0) / 1024
    rows, details = [], {"stack": row.stack, "status": status, "stage": stage, "error": error, "rois": []}
    for roi in rois:
        flagged, pairs = _flagged(roi, records, dice, limits), roi_pairs(records, roi)
        failed = [f"sections {a + 1}-{b + 1}: {r['message']}" for (a, b), r in sorted(pairs.items())
                  if r["status"] == "failed"]
        roi_status, roi_error = ("partial", failed[0]) if status == "ok" and failed else (status, error)
        d, v, m = dice.get(roi, {}), vessels.get(roi, {}), _measured(analysis.get(roi, {}))
        rows.append({
            "stack": row.stack, "roi": roi, "status": roi_status, "stage": stage, "error": roi_error,
            "pairs": len(pairs) if pairs else "",
            "flagged_pairs": len(flagged) if pairs or roi in dice else "",
            "failed_pairs": len(failed) if pairs else "",
            "dice_mean": _num(d.get("mean")), "dice_std": _num(d.get("std")),
            "volume_um3": v.get("volume_um3", ""), "length_um": v.get("length_um", ""),
            "centreline_um": m.get("length", ""), "mean_radius_um": m.get("mean_radius", ""),
            "tortuosity": m.get("tortuosity", ""), "branch_points": m.get("branch_points", ""),
            "stack_seconds": f"{seconds:.1f}" if rss else "", "stack_peak_rss_mb": f"{rss:.0f}" if rss else ""})
        details["rois"].append({"roi": roi, "flagged": flagged, "dice": d, "vessel": v,
                                "analysis": analysis.get(roi, {})})
        if roi_status == "partial":
            details["status"], details["error"] = "partial", roi_error
    return rows, details


def _measured(row):
    """An analyse CSV row's figures, only when that ROI was measured (status ok)."""
    return row if row.get("status") == "ok" else {}


def _num(x):
    return "" if x is None or x != x else f"{x:.4f}"  # None and NaN (no defined pair) are empty


def write_csv(path, rows):
    tmp = path + ".part"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def write_report(sheet, out, stages=None, config=None):
    """Writes DIR/cohort/summary.csv and report.html; returns their paths."""
    stages, config = stages or res.STAGES, config or {}
    limits = {"flag_dice": float(config.get("flag_dice", 0.5)),
              "flag_confidence": float(config.get("flag_confidence", 0.05))}
    rows = cohort_sheet.read_sheet(sheet)
    cohort = os.path.join(out, "cohort")
    os.makedirs(cohort, exist_ok=True)
    summary, details = [], []
    for row in rows.values():
        r, d = stack_rows(out, row, stages, limits)
        summary += r
        details.append(d)
    csv_path, html_path = os.path.join(cohort, "summary.csv"), os.path.join(cohort, "report.html")
    write_csv(csv_path, summary)
    cohort_html.write_html(html_path, out, sheet, summary, details, limits)
    return csv_path, html_path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sheet", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--flag-dice", type=float, default=0.5)
    ap.add_argument("--flag-confidence", type=float, default=0.05)
    a = ap.parse_args()
    try:
        limits = {"flag_dice": a.flag_dice, "flag_confidence": a.flag_confidence}
        paths = write_report(a.sheet, a.out, res.STAGES, limits)
    except cohort_sheet.SheetError as e:
        sys.exit(f"cohort_report: {e}")
    print("\n".join(paths))


if __name__ == "__main__":
    main()
