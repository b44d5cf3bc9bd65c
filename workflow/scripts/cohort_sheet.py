"""The cohort sheet: one TSV row per stack, read by the Snakefile and the cohort report.

Columns (a header line names them; '#' lines and blank lines are ignored):
  stack      id of the stack: letters, digits, '.', '_', '-' (used in paths and SLURM job names)
  slides     a folder of slides, or slide files separated by ';' (paths relative to the sheet's folder)
  rois       'x,y,w,h[,name];...' in level-0 px of the reference slice, 'generated' (the boxes a
             'wsistack-cli synth' stack suggests, --rois-from), or 'suggest' (the best boxes
             'wsistack-cli suggest' finds on the reference slide; config suggest_max)
  reference  optional: 0-based index of the reference slice
  params     optional: a registration parameter file (JSON, as register writes params.json)

Problems with the sheet as a whole (unreadable, missing columns, duplicate or bad ids) stop the
workflow before anything runs. Problems of one row (an empty slides cell, a bad reference) become
that stack's failure: its register job reports them and the other stacks go on.
"""

import csv
import json
import os
import re
import shutil
from dataclasses import dataclass, field

REQUIRED = ("stack", "slides", "rois")
OPTIONAL = ("reference", "params")
STACK_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")
SLIDE_EXTENSIONS = {".svs", ".tif", ".tiff", ".ndpi", ".vms", ".vmu", ".mrxs", ".scn", ".bif", ".svslide", ".png",
                    ".jpg", ".jpeg", ".bmp"}


def _natural_key(name):
    return [(0, int(t), "") if t.isdigit() else (1, 0, t) for t in re.split(r"(\d+)", name.lower()) if t]


class SheetError(Exception):
    """The sheet cannot be used at all (every problem listed in the message)."""


@dataclass
class StackRow:
    stack: str
    slides: list  # absolute paths: one folder or the files in order
    rois: str  # the cell as written
    reference: str = ""
    params: str = ""  # absolute path or ''
    problems: list = field(default_factory=list)  # row-level problems: this stack fails with them

    def roi_specs(self):
        """The ROI boxes as --roi values, or [] for 'generated' and 'suggest'."""
        if self.rois in ("generated", "suggest"):
            return []
        return [r.strip() for r in self.rois.split(";") if r.strip()]

    def roi_names(self):
        """ROI names as the CLI will call them (synth stacks: from ground_truth.json when present)."""
        if self.rois == "generated":
            truth = os.path.join(self.slides[0], "ground_truth.json") if self.slides else ""
            try:
                with open(truth) as f:
                    return [v["id"] for v in json.load(f)["vessels"]]
            except (OSError, ValueError, KeyError, TypeError):
                return []
        names = []
        for k, spec in enumerate(self.roi_specs(), start=1):
            parts = spec.split(",")
            names.append(parts[4] if len(parts) == 5 else f"roi{k}")
        return names

    def reference_slide(self):
        """The reference slide's path as 'wsistack-cli register' orders the stack: the files in the
        sheet's order, or a folder's slides in natural order (core/io/Stack.cpp: its extensions, no
        hidden or .part files, case-insensitive, digit runs as numbers). '' when there is none."""
        files = self.slides
        if len(files) == 1 and os.path.isdir(files[0]):
            try:
                names = [n for n in os.listdir(files[0]) if not n.startswith(".") and
                         os.path.splitext(n)[1].lower() in SLIDE_EXTENSIONS and
                         os.path.isfile(os.path.join(files[0], n))]
            except OSError:
                return ""
            files = [os.path.join(files[0], n) for n in sorted(names, key=lambda n: (_natural_key(n), n))]
        index = int(self.reference) if self.reference.isdigit() else 0
        return files[index] if index < len(files) else ""

    def register_args(self):
        """The arguments of 'wsistack-cli register' for this stack (without --out)."""
        args = ["--stack", *self.slides]
        if self.rois == "generated":
            args += ["--rois-from", self.slides[0] if self.slides else ""]
        for spec in self.roi_specs():
            args += ["--roi", spec]
        if self.reference:
            args += ["--reference", self.reference]
        if self.params:
            args += ["--params", self.params]
        return args


def _row_problems(cells):
    problems = []
    if not cells["slides"]:
        problems.append("the slides cell is empty")
    rois = cells["rois"]
    if not rois:
        problems.append("the rois cell is empty (give x,y,w,h[,name];..., 'generated' or 'suggest')")
    if cells["reference"] and not cells["reference"].isdigit():
        problems.append(f"reference '{cells['reference']}' is not a 0-based slice index")
    if rois == "generated" and ";" in cells["slides"]:
        problems.append("rois 'generated' needs the slides as one generated stack's folder")
    return problems


def _resolve(base, path):
    return path if os.path.isabs(path) else os.path.normpath(os.path.join(base, path))


def _make_row(cells, base):
    slides = [_resolve(base, p.strip()) for p in cells["slides"].split(";") if p.strip()]
    params = _resolve(base, cells["params"]) if cells["params"] else ""
    return StackRow(cells["stack"], slides, cells["rois"], cells["reference"], params, _row_problems(cells))


def read_sheet(path):
    """Reads and checks the sheet; returns {stack id: StackRow} in the sheet's order."""
    try:
        with open(path, newline="") as f:
            lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    except OSError as e:
        raise SheetError(f"{path}: cannot read the cohort sheet: {e.strerror}") from e
    if not lines:
        raise SheetError(f"{path}: the cohort sheet is empty (a header line and one row per stack)")
    reader = csv.DictReader(lines, delimiter="\t")
    header = [h.strip() for h in reader.fieldnames or []]
    problems = [f"missing column '{c}'" for c in REQUIRED if c not in header]
    problems += [f"unknown column '{c}'" for c in header if c and c not in REQUIRED + OPTIONAL]
    rows, base = {}, os.path.dirname(os.path.abspath(path))
    for n, raw in enumerate(reader, start=2):
        if problems and any(p.startswith("missing") for p in problems):
            break
        cells = {c: (raw.get(c) or "").strip() for c in REQUIRED + OPTIONAL}
        sid = cells["stack"]
        if not STACK_ID.match(sid):
            problems.append(f"row {n}: stack id '{sid}' must be letters, digits, '.', '_' or '-'")
        elif sid in rows:
            problems.append(f"row {n}: stack id '{sid}' appears twice")
        else:
            rows[sid] = _make_row(cells, base)
    if not rows and not problems:
        problems.append("no stack rows under the header")
    if problems:
        raise SheetError(f"{path}: " + "; ".join(problems))
    return rows


def find_cli(configured=None):
    """The wsistack-cli to run: --config cli=PATH, else the one on PATH."""
    if configured:
        path = shutil.which(configured) or configured
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            raise SheetError(f"cli={configured}: not an executable file")
        return os.path.abspath(path)
    found = shutil.which("wsistack-cli")
    if not found:
        raise SheetError("wsistack-cli is not on PATH: put it there or give --config cli=PATH")
    return os.path.abspath(found)
