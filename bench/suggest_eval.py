#!/usr/bin/env python3
"""Vessel suggestion against generated ground truth (issue 13; docs/vessel-analysis.md, "Measured").

For every section of every generated stack given (synth), runs `wsistack-cli suggest SECTION
--truth STACK --json …` and pools what it reports: recall of the true lumens of radius >= 10 px
(and of those with content: plasma and red cells over half the lumen), precision of the
suggestions, the time per slide (median, wall clock of the whole command). A stack's sections
carry its stain protocols in turn, so a multistain stack scores every stain.

usage: suggest_eval.py --cli wsistack-cli STACK... [--sections all|first] [--json OUT] [--params FILE]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def sections(stack, which):
    truth = json.load(open(os.path.join(stack, "ground_truth.json")))
    secs = truth["sections"] if which == "all" else truth["sections"][:1]
    return [(s["index"], os.path.join(stack, s["file"]), s.get("stain", {}).get("protocol", "?")) for s in secs]


def suggest(cli, slide, stack, params):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "s.json")
        cmd = [cli, "suggest", slide, "--truth", stack, "--json", out, "-q"] + (["--params", params] if params else [])
        t0 = time.monotonic()
        subprocess.run(cmd, check=True, capture_output=True, text=True)
        return json.load(open(out)), time.monotonic() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", required=True)
    ap.add_argument("stacks", nargs="+")
    ap.add_argument("--sections", choices=["all", "first"], default="all")
    ap.add_argument("--params")
    ap.add_argument("--json")
    a = ap.parse_args()
    rows, total = [], {"sought": 0, "found": 0, "sought_with_content": 0, "found_with_content": 0,
                       "suggestions": 0, "suggestions_right": 0}
    seconds = []
    for stack in a.stacks:
        for index, slide, stain in sections(stack, a.sections):
            j, s = suggest(a.cli, slide, stack, a.params)
            t = j["truth"]
            seconds.append(s)
            for k in total:
                total[k] += t[k]
            missed = [f"{l['id']} r{l['radius_px']:.0f} c{l['content_fraction']:.2f}" for l in t["lumens"]
                      if l["sought"] and not l["found_by"]]
            wrong = [f"{x['name']} {x['score']:.2f}" for x, ok in zip(j["suggestions"], t["right"]) if not ok]
            rows.append({"stack": stack, "section": index + 1, "stain": stain, "seconds": s, **{k: t[k] for k in total},
                         "missed": missed, "wrong": wrong,
                         "suggestions": [{**x, "right": ok} for x, ok in zip(j["suggestions"], t["right"])]})
            print(f"{os.path.basename(stack.rstrip('/'))} s{index + 1} {stain:9s} found {t['found']}/{t['sought']} "
                  f"(content {t['found_with_content']}/{t['sought_with_content']}), right "
                  f"{t['suggestions_right']}/{t['suggestions']}, {s:.2f} s"
                  + (f"; missed {', '.join(missed)}" if missed else "") + (f"; wrong {', '.join(wrong)}" if wrong else ""))
    ratio = lambda a, b: a / b if b else float("nan")
    summary = {"slides": len(rows), "recall": ratio(total["found"], total["sought"]),
               "recall_with_content": ratio(total["found_with_content"], total["sought_with_content"]),
               "precision": ratio(total["suggestions_right"], total["suggestions"]),
               "median_seconds": statistics.median(seconds), **total}
    print(f"{summary['slides']} slides: recall {summary['recall']:.3f} ({total['found']}/{total['sought']}), with "
          f"content {summary['recall_with_content']:.3f} ({total['found_with_content']}/{total['sought_with_content']}), "
          f"precision {summary['precision']:.3f} ({total['suggestions_right']}/{total['suggestions']}), "
          f"median {summary['median_seconds']:.2f} s per slide")
    if a.json:
        json.dump({"summary": summary, "slides": rows}, open(a.json, "w"), indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
