#!/usr/bin/python3
"""One stage of one stack, as a workflow job runs it (the rules in workflow/rules/ call this):

  cohort_stage.py STAGE --cli CLI --dir DIR/stacks/<stack> --log LOG --usage USAGE.json --threads N
                  [stage options] [-- arguments passed on to wsistack-cli]

It runs the stage's wsistack-cli commands through cohort_jobs.Job (log, peak RSS, seconds) and
writes the stage's output file (cohort_results.STAGE_OUTPUTS) last. A failure exits 1 with the
CLI's message on stderr. A plain script run by a 'shell:' rule, not a 'run:' block: Snakemake 7
starts a whole new Snakemake process for every local 'run:' job (seconds per job).
"""

import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cohort_jobs  # noqa: E402
import cohort_results as res  # noqa: E402


def output(a, stage):
    return os.path.join(a.dir, res.STAGE_OUTPUTS[stage])


def suggested_rois(job, a):
    """--roi arguments for the boxes 'wsistack-cli suggest' finds on the reference slide (best first,
    at most a.suggest_max; lines x,y,w,h,name,score). None found fails the stack."""
    if not a.suggest:
        job.fail("rois 'suggest': the stack has no reference slide")
    lines = job.run(a.cli, ["suggest", a.suggest, "--max", str(a.suggest_max), "-q", *a.suggest_option]).splitlines()
    boxes = [",".join(line.split(",")[:5]) for line in lines if line.count(",") == 5]
    if not boxes:
        job.fail(f"rois 'suggest': wsistack-cli suggest found no vessel on {a.suggest}")
    return [arg for box in boxes for arg in ("--roi", box)]


def register(job, a, extra):
    if a.problem:
        job.fail("cohort sheet: " + "; ".join(a.problem))
    if a.suggest is not None:
        extra = extra + suggested_rois(job, a)
    out = os.path.dirname(output(a, "register"))
    # Exit 4: finished, some pairs failed (e.g. an unreadable section): a result, in the report.
    job.run(a.cli, ["register", *extra, "--out", out, "--force", "-q"], ok_codes=(0, 4))


def lumen(job, a, extra):
    reg = os.path.dirname(output(a, "register"))
    job.run(a.cli, ["lumen", "--registration", reg, "--out", os.path.dirname(output(a, "lumen")), "--force", "-q",
                    *extra])


def mesh_figures(stdout):
    """'ROI v1: T triangles, P points; volume V um^3 (...), length L um, area A um^2' -> fields."""
    m = re.search(r"(\d+) triangles, (\d+) points; volume (\S+) um\^3.*length (\S+) um, area (\S+) um\^2", stdout)
    return list(m.groups()) if m else [""] * 5


def mesh(job, a, extra):
    """Each ROI's surface (STL) and figures (vessels.tsv). A ROI with no lumen in any section has no
    surface: that is a result written in vessels.tsv, not a failure of the stack."""
    lumen_dir, out = os.path.dirname(output(a, "lumen")), os.path.dirname(output(a, "mesh"))
    rows = ["roi\tstatus\ttriangles\tpoints\tvolume_um3\tlength_um\tarea_um2\tfile"]
    for roi in res.lumen_rois(lumen_dir):
        stl = os.path.join(out, f"{roi}.stl")
        args = ["mesh", "--masks", lumen_dir, "--roi", roi, "--out", stl, "--force", "-q", *extra]
        try:
            figures, status = mesh_figures(job.run(a.cli, args)), "ok"
        except cohort_jobs.StageFailed as e:
            if "nothing to mesh" not in str(e):
                raise
            figures, status, stl = [""] * 5, "no lumen", ""
        rows.append("\t".join([roi, status, *figures, stl]))
    return "\n".join(rows) + "\n"


def analyse(job, a, extra):
    """Vessel morphometry of every ROI's lumen masks (wsistack-cli analyse: analyse/vessels.json,
    .csv, -centreline.csv). Exit 1 with the CSV written means no ROI could be measured (e.g. a lumen
    in one section only): a result, each ROI's status is in the CSV. Without the CSV it failed."""
    lumen_dir, out = os.path.dirname(output(a, "lumen")), os.path.dirname(output(a, "analyse"))
    result, table = os.path.join(out, "vessels.json"), os.path.join(out, "vessels.csv")
    for path in (result, table):
        if os.path.exists(path):
            os.remove(path)
    stdout = job.run(a.cli, ["analyse", "--masks", lumen_dir, "--out", result, "--force", "-q", *extra],
                     ok_codes=(0, 1))
    if not os.path.isfile(table):
        with open(job.log) as f:
            job.fail("analyse: " + cohort_jobs.error_line(f.read()))
    return "\n".join(line for line in stdout.splitlines() if line.strip()) + "\n"


PER_ROI_EXPORTS = {"roi-stack", "masks"}


def export(job, a, extra):
    """One 'wsistack-cli export' per kind of a.kinds (per ROI for roi-stack and masks)."""
    reg, lumen_dir = os.path.dirname(output(a, "register")), os.path.dirname(output(a, "lumen"))
    rois = res.lumen_rois(lumen_dir)
    written = []
    for kind in [k for k in a.kinds.split(",") if k]:
        base = ["export", "--registration", reg, "--what", kind, "--out", os.path.dirname(output(a, "export")),
                "--force", "-q"]
        if kind == "dice":
            base += [arg for roi in rois for arg in ("--masks", os.path.join(lumen_dir, roi))]
        for roi in rois if kind in PER_ROI_EXPORTS else [None]:
            args = base + (["--roi", roi] if roi else [])
            if kind == "masks":
                args += ["--masks", os.path.join(lumen_dir, roi)]
            written += [line for line in job.run(a.cli, args + extra).splitlines() if line.strip()]
    return "\n".join(written) + "\n"


def thumb_downsample(box, side):
    d = 1
    while max(box[2], box[3]) / d > side:
        d *= 2
    return d


def thumbs(job, a, extra):
    """Each ROI's registered stack at <= a.side px (the report's alignment check of flagged pairs)."""
    reg, out = os.path.dirname(output(a, "register")), os.path.dirname(output(a, "thumbs"))
    lines = ["roi\tdownsample\tfile"]
    for roi, box in res.registered_rois(reg):
        d = thumb_downsample(box, a.side)
        job.run(a.cli, ["export", "--registration", reg, "--what", "roi-stack", "--roi", roi, "--downsample", str(d),
                        "--out", out, "--force", "-q"])
        lines.append(f"{roi}\t{d}\troi-{roi}.tif")
    return "\n".join(lines) + "\n"


STAGES = {"register": register, "lumen": lumen, "mesh": mesh, "analyse": analyse, "export": export,
          "thumbs": thumbs}


def parse(argv):
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    own = argv[:argv.index("--")] if "--" in argv else argv
    ap = argparse.ArgumentParser(description="one stage of one stack of the cohort workflow")
    ap.add_argument("stage", choices=sorted(STAGES))
    ap.add_argument("--cli", required=True)
    ap.add_argument("--dir", required=True, help="the stack's folder, DIR/stacks/<stack>")
    ap.add_argument("--log", required=True)
    ap.add_argument("--usage", required=True)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--problem", action="append", default=[], help="a cohort sheet problem of this row")
    ap.add_argument("--suggest", help="register: rois 'suggest' on this reference slide")
    ap.add_argument("--suggest-max", type=int, default=3)
    ap.add_argument("--suggest-option", action="append", default=[], help="register: an option of suggest")
    ap.add_argument("--kinds", default="roi-stack", help="export: comma-separated --what kinds")
    ap.add_argument("--side", type=int, default=256, help="thumbs: longer side in px")
    return ap.parse_args(own), extra


def main(argv):
    a, extra = parse(argv)
    os.makedirs(os.path.dirname(output(a, a.stage)), exist_ok=True)
    job = cohort_jobs.Job(a.stage, a.log, a.usage, a.threads)
    try:
        text = STAGES[a.stage](job, a, extra)
    except cohort_jobs.StageFailed as e:
        print(f"{e}", file=sys.stderr)
        return 1
    if text is not None:
        cohort_jobs.write_atomic(output(a, a.stage), text)
    job.done()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
