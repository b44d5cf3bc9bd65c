"""Reads what the workflow left in one stack's folder (DIR/stacks/<stack>/): the CLI's own files
(register/transforms.json and report.csv, lumen/dice.json, mesh/vessels.tsv) and the jobs' usage
files. Missing files are not errors here: a stack that failed or has not run has fewer of them.
"""

import csv
import json
import os
import re

# The stages of a stack in order, and the file each one writes last (relative to the stack's
# folder): it exists only when the stage finished. The Snakefile's rules and the report use these.
STAGES = ["register", "lumen", "mesh", "analyse", "export", "thumbs"]
STAGE_OUTPUTS = {
    "register": "register/transforms.json",
    "lumen": "lumen/dice.csv",
    "mesh": "mesh/vessels.tsv",
    "analyse": "analyse/files.txt",
    "export": "export/files.txt",
    "thumbs": "thumbs/thumbs.txt",
}


def _load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def registered_rois(reg_dir):
    """[(name, [x, y, w, h])] of a registration folder's transforms.json."""
    doc = _load_json(os.path.join(reg_dir, "transforms.json")) or {}
    return [(r["name"], r["box"]) for r in doc.get("rois", [])]


def lumen_rois(lumen_dir):
    """ROI names that have a mask folder in a 'wsistack-cli lumen --out' folder, in dice.json order."""
    doc = _load_json(os.path.join(lumen_dir, "dice.json")) or {}
    names = [r["roi"] for r in doc.get("rois", [])]
    return [n for n in names if os.path.isfile(os.path.join(lumen_dir, n, "masks.json"))]


def pair_records(reg_dir):
    """{roi: {(a, b): record}} from report.json; a < b are 0-based section indices; a record has
    the pair's status and message, low_whole_confidence, and the ROI's regional status and
    confidence. A pair that failed before any ROI (an unreadable section) is under roi '*'."""
    doc = _load_json(os.path.join(reg_dir, "report.json")) or {}
    out = {}
    for p in doc.get("pairs", []):
        key = tuple(sorted((int(p["fixed"]), int(p["moving"]))))
        pair = {"status": p.get("status", ""), "message": p.get("message", ""),
                "low_whole": bool(p.get("low_whole_confidence"))}
        for r in p.get("rois", []) or [{"roi": "*"}]:
            regional = r.get("regional", {})
            out.setdefault(r["roi"], {})[key] = dict(pair, regional_status=regional.get("status", ""),
                                                     confidence=regional.get("confidence"))
    return out


def dice_pairs(lumen_dir):
    """{roi: {"pairs": {(a, b): dice or None}, "mean": m, "std": s}}; a, b 0-based."""
    doc = _load_json(os.path.join(lumen_dir, "dice.json")) or {}
    out = {}
    for r in doc.get("rois", []):
        pairs = {(p["a"] - 1, p["b"] - 1): p.get("dice") for p in r.get("pairs", [])}
        out[r["roi"]] = {"pairs": pairs, "mean": r.get("mean"), "std": r.get("std")}
    return out


def vessels(mesh_dir):
    """{roi: row of vessels.tsv}."""
    try:
        with open(os.path.join(mesh_dir, "vessels.tsv"), newline="") as f:
            return {r["roi"]: r for r in csv.DictReader(f, delimiter="\t")}
    except (OSError, KeyError):
        return {}


def analysis(analyse_dir):
    """{roi: row of the 'wsistack-cli analyse' CSV (status, length, tortuosity, mean_radius, ...)}."""
    try:
        with open(os.path.join(analyse_dir, "vessels.csv"), newline="") as f:
            return {r["roi"]: r for r in csv.DictReader(f)}
    except (OSError, KeyError):
        return {}


def usage(stack_dir, stage):
    """The usage record a stage's job wrote (status, error, seconds, peak_rss_kb), or None."""
    return _load_json(os.path.join(stack_dir, "logs", f"{stage}.usage.json"))


def slurm_note(out_dir, stage, stack):
    """What SLURM wrote about the stage's last job of this stack (e.g. 'CANCELLED'), or ''."""
    logs = os.path.join(out_dir, "logs", "slurm")
    try:
        names = sorted(n for n in os.listdir(logs) if n.startswith(f"{stage}-{stack}-"))
    except OSError:
        return ""
    if not names:
        return ""
    newest = max(names, key=lambda n: os.path.getmtime(os.path.join(logs, n)))
    with open(os.path.join(logs, newest), errors="replace") as f:
        text = f.read()
    # slurmstepd: error: *** JOB 5 ON node CANCELLED AT 2026-12-17T16:20:00 *** (or DUE TO TIME LIMIT)
    m = re.search(r"\*\*\* (JOB .*?) \*\*\*", text) or re.search(r".*oom.kill.*", text, re.IGNORECASE)
    return f"SLURM: {m.group(1) if m.lastindex else m.group(0).strip()}" if m else ""
