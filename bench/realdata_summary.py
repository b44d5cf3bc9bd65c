"""summary.md of bench/realdata.py: tables ready for docs/benchmark.md."""


def _f(v, fmt="%.1f"):
    return "–" if v is None else fmt % v


def _status(m):
    s = m.get("status")
    if not s:
        return ""
    parts = [str(s.get("status"))]
    if s.get("whole_confidence") is not None:
        parts.append("whole %s conf %.3f" % (s.get("whole_status"), s["whole_confidence"]))
    if s.get("low_whole_confidence"):
        parts.append("low-whole-confidence")
    if s.get("regional_status"):
        parts.append("regional %s" % s["regional_status"] + (" conf %.2f" % s["regional_confidence"]
                                                               if s.get("regional_confidence") is not None else ""))
    if s.get("regional_issues"):
        parts.append("levels: " + ",".join(s["regional_issues"]))
    if s.get("confidence") is not None:
        parts.append("confidence %.3f" % s["confidence"])
    if s.get("flags"):
        parts.append("flags: " + ",".join(s["flags"]))
    return "; ".join(parts)


def _judged(m):
    if "wrong" not in m:
        return "", ""
    flagged = m.get("status", {}).get("flagged", False)
    return ("**wrong**" if m["wrong"] else "good"), ("yes" if flagged else "no")


def _res(r):
    if not r:
        return "–"
    return "%s (%d/%d)" % (_f(r["median_px"], "%.2f"), r["counted"], r["textured"])


def _secs(m):
    return _f(m.get("seconds"), "%.2f")


def birl_tables(birl):
    md = []
    for p in birl:
        md += ["", "**%s** (%s ← %s): %d landmark pairs (%d target, %d source), %d in the ROI %s; image diagonal "
               "%.1f px. Wrong = TRE median > 3 × %s px (the median of the methods better than none)." %
               (p["pair"], p["fixed"].split("/")[-1], p["moving"].split("/")[-1], p["landmarks_paired"],
                p["target_landmarks"], p["source_landmarks"], p["landmarks_in_roi"], list(p["roi"]), p["diagonal"],
                _f(p["wrong_reference_tre"])), "",
               "| method | TRE median | TRE mean | rTRE median | rTRE mean | TRE median in ROI | rTRE median in ROI "
               "| s | status / flags | judged | flagged |",
               "|---|---|---|---|---|---|---|---|---|---|---|"]
        for k, m in p["methods"].items():
            a, r = m.get("all") or {}, m.get("in_roi") or {}
            judged, flagged = _judged(m)
            md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                k, _f(a.get("tre_median")), _f(a.get("tre_mean")), _f(a.get("rtre_median"), "%.4f"),
                _f(a.get("rtre_mean"), "%.4f"), _f(r.get("tre_median")), _f(r.get("rtre_median"), "%.4f"),
                _secs(m), _status(m), judged, flagged))
    return md


def scanner_tables(scanners):
    md = []
    for p in scanners:
        sx, sy = p["pixel_scale_xy"]
        md += ["", "**%s** (fixed ← moving; the moving scanner's pixels are %.4f × %.4f of the fixed one's, "
               "calibrated by SIFT; residual at the fixed scanner's level 1; ROI %s). Wrong = whole-overlap "
               "residual > 3 × %s px or fewer than half the textured tiles counted." %
               (p["pair"], sx, sy, list(p["roi"]), _f(p["wrong_reference_px"], "%.2f")), "",
               "| method | residual px, whole overlap (tiles 128) | residual px, ROI (tiles 64) | s | status / flags "
               "| judged | flagged |", "|---|---|---|---|---|---|---|"]
        for k, m in p["methods"].items():
            judged, flagged = _judged(m)
            md.append("| %s | %s | %s | %s | %s | %s | %s |" % (k, _res(m.get("residual")), _res(m.get("residual_roi")),
                                                                _secs(m), _status(m), judged, flagged))
    return md


def pak_table(p):
    md = ["", "ROI %s; around = %s. Wrong = residual around the ROI > 3 × %s px or fewer than half the textured "
          "tiles counted." % (list(p["roi"]), list(p["around"]), _f(p["wrong_reference_px"], "%.2f")), "",
          "| method | lumen Dice | residual px, ROI (tiles 48) | around the ROI (tiles 64) | whole (tiles 64) | s "
          "| status / flags | judged | flagged |", "|---|---|---|---|---|---|---|---|---|"]
    for k, m in p["methods"].items():
        judged, flagged = _judged(m)
        ld = m.get("lumen_dice") or {}
        dice = _f(ld.get("dice"), "%.3f") if ld.get("dice") is not None else "error: " + ld.get("error", "?")[:60]
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            k, dice, _res(m.get("residual_roi")), _res(m.get("residual_around")), _res(m.get("residual")), _secs(m),
            _status(m), judged, flagged))
    return md


def _pairs(res):
    pairs = [("birl " + p["pair"], p) for p in res.get("birl", [])]
    pairs += [("scanners " + p["pair"], p) for p in res.get("scanners", [])]
    if res.get("paknezhad"):
        pairs.append(("paknezhad", res["paknezhad"]))
    return pairs


def flag_table(res):
    """Per method of ours: how many results were judged wrong, how many of those were flagged, and how many
    good results were flagged (elastix reports no confidence)."""
    rows = {}
    for pname, p in _pairs(res):
        for k, m in p["methods"].items():
            if "wrong" not in m or m["kind"] != "ours":
                continue
            r = rows.setdefault(k, {"wrong": [], "wrong_flagged": 0, "good": 0, "good_flagged": 0})
            f = m.get("status", {}).get("flagged", False)
            if m["wrong"]:
                r["wrong"].append(pname)
                r["wrong_flagged"] += f
            else:
                r["good"] += 1
                r["good_flagged"] += f
    md = ["", "| method | wrong results | of them flagged | good results | of them flagged | wrong pairs |",
          "|---|---|---|---|---|---|"]
    for k, r in rows.items():
        md.append("| %s | %d | %d | %d | %d | %s |" % (k, len(r["wrong"]), r["wrong_flagged"], r["good"],
                                                     r["good_flagged"], ", ".join(r["wrong"]) or "–"))
    return md


def time_table(res):
    """Seconds per pair: ours = report.json "seconds" (the whole registration call); elastix = the elastix
    processes alone (round 2 includes round 1)."""
    pairs = _pairs(res)
    names = []
    for _, p in pairs:
        names += [k for k, m in p["methods"].items() if m.get("seconds") is not None and k not in names]
    md = ["", "| pair | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    cols = {k: [] for k in names}
    for pname, p in pairs:
        row = []
        for k in names:
            v = p["methods"].get(k, {}).get("seconds")
            row.append(_f(v, "%.2f"))
            if v is not None:
                cols[k].append(v)
        md.append("| %s | %s |" % (pname, " | ".join(row)))
    med = [_f(sorted(v)[len(v) // 2] if len(v) % 2 else 0.5 * sum(sorted(v)[len(v) // 2 - 1:len(v) // 2 + 1]),
              "%.2f") if v else "–" for v in cols.values()]
    md.append("| **median** | %s |" % " | ".join(med))
    return md


def validation_table(v):
    md = ["", "| image, box, level | map applied | tiles counted / textured | true median px | measured median px "
          "| median per-tile error px |", "|---|---|---|---|---|---|"]
    for r in v:
        where = "%s %s ds %g tile %d" % (r["image"].split("/")[-1], r["box"], r["downsample"], r["tile"])
        for c in r["cases"]:
            md.append("| %s | %s | %d / %d | %.2f | %.2f | %.3f |" % (where, c["case"], c["counted"], c["textured"],
                                                                    c["true_median_px"], c["measured_median_px"],
                                                                    c["median_error_px"]))
        n = r["null"]
        md.append("| %s | unrelated tiles (shift 1.5 tiles) | %d / %d counted (%d pass the response gate alone) "
                  "| – | – | – |" % (where, n["counted"], n["textured"], n["passing_gate"]))
    return md


def write(res, path_md):
    md = ["# Real-data benchmark", "", res["header"], "", "## BIRL (ANHIR) pairs, 5 % scale"]
    md += birl_tables(res.get("birl", []))
    md += ["", "## Scanners trio (one cytology slide on three scanners)"] + scanner_tables(res.get("scanners", []))
    if res.get("paknezhad"):
        md += ["", "## Paknezhad slice2 → slice1"] + pak_table(res["paknezhad"])
    md += ["", "## Were the wrong results flagged?"] + flag_table(res)
    md += ["", "## Seconds per pair"] + time_table(res)
    md += ["", "## Landmark-free residual: self-check on known maps"] + validation_table(res.get("validation", []))
    with open(path_md, "w") as f:
        f.write("\n".join(md) + "\n")
    return md
