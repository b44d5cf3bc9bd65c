"""The cohort report page (DIR/cohort/report.html): a static page with its pictures in
DIR/cohort/img/. Sections: the summary table (every stack, a failed one with its error), the Dice
distribution per stack (inline SVG), the flagged pairs with their alignment check, the vessels.
A few lines of script only check, in the browser, that every picture loaded (body data-images).
"""

import glob
import html
import math
import os
import time

import cohort_figures as fig

CSS = """
body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#222;max-width:1200px}
h1{font-size:22px}h2{font-size:18px;margin-top:28px;border-bottom:1px solid #ccc}
table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 7px;text-align:right;white-space:nowrap}
td.t,th.t{text-align:left}.ok{color:#16702e}.failed{color:#b00020;font-weight:bold}.other{color:#8a6d00}
th{white-space:normal}.err{color:#b00020;text-align:left;min-width:220px;max-width:320px;font-size:12px;
white-space:normal;overflow-wrap:anywhere}
.pairs{display:flex;flex-wrap:wrap;gap:16px}.pair{border:1px solid #ddd;padding:8px}
.pair img{width:200px;height:auto;image-rendering:pixelated;margin-right:4px}
.vessel{display:inline-block;margin:0 18px 14px 0;vertical-align:top}.small{font-size:12px;color:#555}
"""

CHECK_IMAGES = """
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var ok = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  document.body.setAttribute('data-images', ok + '/' + imgs.length);
});
"""


def esc(x):
    return html.escape(str(x))


def _status_class(status):
    return {"ok": "ok", "failed": "failed"}.get(status, "other")


def summary_table(rows):
    head = ["stack", "ROI", "status", "pairs", "flagged", "failed", "Dice mean ± std", "volume µm³", "length µm",
            "mean radius µm", "seconds", "peak RSS MB", "error"]
    out = ["<table id='summary'><tr>" + "".join(f"<th class='t'>{h}</th>" for h in head) + "</tr>"]
    for r in rows:
        dice = f"{float(r['dice_mean']):.3f} ± {float(r['dice_std']):.3f}" if r["dice_mean"] else ""
        status = r["status"] + (f" ({r['stage']})" if r["stage"] else "")
        cells = [f"<td class='t'>{esc(r['stack'])}</td>", f"<td class='t'>{esc(r['roi'])}</td>",
                 f"<td class='t {_status_class(r['status'])}'>{esc(status)}</td>"]
        cells += [f"<td>{esc(r[k])}</td>" for k in ("pairs", "flagged_pairs", "failed_pairs")]
        cells += [f"<td>{esc(dice)}</td>", f"<td>{esc(_short(r['volume_um3']))}</td>",
                  f"<td>{esc(_short(r['length_um']))}</td>", f"<td>{esc(_short(r['mean_radius_um']))}</td>",
                  f"<td>{esc(r['stack_seconds'])}</td>",
                  f"<td>{esc(r['stack_peak_rss_mb'])}</td>", f"<td class='err'>{esc(r['error'])}</td>"]
        out.append(f"<tr data-stack='{esc(r['stack'])}'>" + "".join(cells) + "</tr>")
    return "\n".join(out + ["</table>"])


def _short(x):
    """A figure for the page: thousands separated, at most 4 significant digits below 1000."""
    try:
        v = float(x)
    except ValueError:
        return x
    return f"{v:,.0f}" if abs(v) >= 1000 else f"{v:.4g}"


COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"]


def _axis_low(details):
    """The Dice axis starts a little below the lowest pair (in steps of 0.1), at 0 at most."""
    values = [v for d in details for r in d["rois"] for v in r["dice"].get("pairs", {}).values() if v is not None]
    return max(0.0, math.floor((min(values, default=0.0) - 0.02) * 10) / 10)


def _stack_marks(d, y, x):
    """A stack's dots (one per pair, colour per ROI) and its mean ± std bar, as SVG elements."""
    parts, values = [], []
    for j, r in enumerate(d["rois"]):
        for (a, b), v in sorted(r["dice"].get("pairs", {}).items()):
            if v is None:
                continue
            values.append(v)
            parts.append(f"<circle cx='{x(v):.1f}' cy='{y - 7 + (j % 4) * 4}' r='3.2' fill='{COLOURS[j % 8]}' "
                         f"fill-opacity='0.8'><title>{esc(r['roi'])} sections {a + 1}-{b + 1}: {v:.3f}</title></circle>")
    if not values:
        return [f"<text x='{x.left + 6}' y='{y + 4}' font-size='12' fill='#b00020'>no Dice ({esc(d['status'])})</text>"]
    m = sum(values) / len(values)
    s = (sum((v - m) ** 2 for v in values) / len(values)) ** 0.5
    lo, hi = max(x.low, m - s), min(1.0, m + s)
    parts.append(f"<line x1='{x(lo):.1f}' y1='{y + 9}' x2='{x(hi):.1f}' y2='{y + 9}' stroke='#333' stroke-width='2'/>"
                 f"<circle cx='{x(m):.1f}' cy='{y + 9}' r='3.5' fill='#333'><title>mean {m:.3f} ± {s:.3f} "
                 f"({len(values)} pairs)</title></circle>")
    return parts


class _Axis:
    """Dice value -> x in px."""

    def __init__(self, low, left, width):
        self.low, self.left, self.width = low, left, width

    def __call__(self, v):
        return self.left + (v - self.low) / (1.0 - self.low) * self.width


def dice_svg(details, flag_dice):
    """One row per stack: a dot per pair (colour per ROI), the stack's mean ± std as a bar."""
    x, row_h = _Axis(_axis_low(details), 150, 560), 30
    height = row_h * len(details) + 44
    parts = [f"<svg id='dice' xmlns='http://www.w3.org/2000/svg' width='{x.left + x.width + 30}' height='{height}'>"]
    step = 0.1 if x.low < 0.5 else 0.05
    for k in range(int(round((1.0 - x.low) / step)) + 1):
        v = x.low + k * step
        parts.append(f"<line x1='{x(v):.1f}' y1='8' x2='{x(v):.1f}' y2='{height - 30}' stroke='#e4e4e4'/>"
                     f"<text x='{x(v):.1f}' y='{height - 14}' font-size='11' text-anchor='middle'>{v:.2f}</text>")
    if flag_dice >= x.low:
        parts.append(f"<line x1='{x(flag_dice):.1f}' y1='8' x2='{x(flag_dice):.1f}' y2='{height - 30}' "
                     f"stroke='#b00020' stroke-dasharray='4 3'><title>flagged below Dice {flag_dice:g}</title></line>")
    for k, d in enumerate(details):
        y = 22 + k * row_h
        parts.append(f"<text x='{x.left - 8}' y='{y + 4}' font-size='12' text-anchor='end'>{esc(d['stack'])}</text>")
        parts += _stack_marks(d, y, x)
    parts.append("</svg>")
    return "\n".join(parts)


def _thumbs(out, stack, roi):
    tif = os.path.join(out, "stacks", stack, "thumbs", f"roi-{roi}.tif")
    return tif if os.path.isfile(tif) else None


def flagged_section(out, details, img_dir):
    blocks = []
    for d in details:
        for r in d["rois"]:
            tif = _thumbs(out, d["stack"], r["roi"])
            masks = os.path.join(out, "stacks", d["stack"], "lumen", r["roi"])
            for a, b, reasons in r["flagged"]:
                name = f"{d['stack']}-{r['roi']}-{a + 1}-{b + 1}"
                imgs = ""
                if tif:
                    fig.checkerboard(tif, a, b, os.path.join(img_dir, name + "-check.png"))
                    fig.outlines(tif, masks, a, b, os.path.join(img_dir, name + "-outline.png"))
                    imgs = (f"<img src='img/{esc(name)}-check.png' alt='checkerboard {esc(name)}'>"
                            f"<img src='img/{esc(name)}-outline.png' alt='outlines {esc(name)}'>")
                blocks.append(f"<div class='pair' data-pair='{esc(name)}'><b>{esc(d['stack'])} · {esc(r['roi'])} · "
                              f"sections {a + 1}–{b + 1}</b><br><span class='small'>{esc('; '.join(reasons))}</span>"
                              f"<br>{imgs or '<i>no thumbnails</i>'}</div>")
    if not blocks:
        return "<p>No pair is flagged.</p>"
    legend = ("<p class='small'>Left: checkerboard of the two registered sections. Right: the second section "
              "with the lumen outline of the first (blue) and of the second (green).</p>")
    return legend + "<div class='pairs'>" + "\n".join(blocks) + "</div>"


def _analysis_line(m):
    """The vessel analysis of one ROI (wsistack-cli analyse), or why there is none."""
    if m.get("status") != "ok":
        return esc(f"analysis: {m['status']}" if m.get("status") else "no analysis")
    return esc(f"centre line {_short(m['length'])} µm, mean radius {_short(m['mean_radius'])} µm, "
               f"tortuosity {float(m['tortuosity']):.3f}, {m['branch_points']} branch point(s)")


def vessels_section(out, details, img_dir):
    blocks = []
    for d in details:
        for r in d["rois"]:
            masks = os.path.join(out, "stacks", d["stack"], "lumen", r["roi"])
            if not os.path.isfile(os.path.join(masks, "masks.json")):
                continue
            name = f"{d['stack']}-{r['roi']}-side.png"
            stretch = fig.side_views(masks, os.path.join(img_dir, name))
            if stretch is None:
                continue
            v = r["vessel"]
            figures = (f"volume {_short(v['volume_um3'])} µm³, length {_short(v['length_um'])} µm, "
                       f"area {_short(v['area_um2'])} µm²") if v.get("volume_um3") else esc(v.get("status", "no mesh"))
            figures += "<br>" + _analysis_line(r.get("analysis", {}))
            z = f", z ×{stretch:.1f}" if stretch > 1 else ""
            blocks.append(f"<div class='vessel'><b>{esc(d['stack'])} · {esc(r['roi'])}</b><br>"
                          f"<img src='img/{esc(name)}' "
                          f"alt='side views {esc(name)}'><br><span class='small'>{figures}<br>along y | along x, "
                          f"sections top to bottom{z}</span></div>")
    return "\n".join(blocks) or "<p>No lumen masks yet.</p>"


def write_html(path, out, sheet, rows, details, limits):
    img_dir = os.path.join(os.path.dirname(path), "img")
    os.makedirs(img_dir, exist_ok=True)
    for old in glob.glob(os.path.join(img_dir, "*.png")):
        os.remove(old)
    counts = {}
    for d in details:
        counts[d["status"]] = counts.get(d["status"], 0) + 1
    tally = ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))
    body = [f"<h1>WSIStack cohort report</h1><p>{len(details)} stacks: {esc(tally)}. Sheet {esc(sheet)}; "
            f"written {time.strftime('%Y-%m-%d %H:%M')}. <a href='summary.csv'>summary.csv</a></p>",
            "<h2>Stacks</h2>", summary_table(rows),
            "<h2>Dice of consecutive sections per stack</h2>",
            "<p class='small'>A dot per pair (colour per ROI); bar: mean ± std over the stack's pairs; "
            f"dashed: Dice {limits['flag_dice']:g}, below which a pair is flagged.</p>",
            dice_svg(details, limits["flag_dice"]),
            "<h2>Flagged pairs</h2>", flagged_section(out, details, img_dir),
            "<h2>Vessels</h2>", vessels_section(out, details, img_dir)]
    page = (f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>WSIStack cohort report</title>"
            f"<style>{CSS}</style><script>{CHECK_IMAGES}</script></head><body>" + "\n".join(body) + "</body></html>\n")
    tmp = path + ".part"
    with open(tmp, "w") as f:
        f.write(page)
    os.replace(tmp, path)
