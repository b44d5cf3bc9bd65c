"""The report's pictures, drawn with Pillow from the CLI's outputs (no rendering of our own beyond
compositing): the alignment check of a pair (checkerboard of the two registered ROI sections, and
their lumen outlines, blue for the first and green for the second, as in the paper's supplement),
and a vessel's side views (its registered lumen masks projected along y and along x, one band of
rows per section, brightness = how much of the column is lumen).
"""

import json
import os

from PIL import Image, ImageChops, ImageFilter, ImageOps

BLUE, GREEN = (40, 90, 255), (0, 200, 60)


def _page(tif, index):
    with Image.open(tif) as im:
        im.seek(index)
        return im.convert("RGB")


def checkerboard(tif, a, b, out, tiles=8):
    """Sections a and b (0-based pages of a registered ROI stack) in alternating squares."""
    first, second = _page(tif, a), _page(tif, b)
    w, h = first.size
    side = max(1, max(w, h) // tiles)
    mask = Image.new("L", (w, h), 0)
    for ty in range(0, h, side):
        for tx in range(0, w, side):
            if (tx // side + ty // side) % 2:
                mask.paste(255, (tx, ty, min(w, tx + side), min(h, ty + side)))
    Image.composite(second, first, mask).save(out)


def _outline(mask_png, size):
    with Image.open(mask_png) as m:
        mask = m.convert("L").resize(size, Image.NEAREST)
    edge = mask.filter(ImageFilter.FIND_EDGES)
    return edge.point(lambda v: 255 if v > 0 else 0).filter(ImageFilter.MaxFilter(3))


def outlines(tif, mask_dir, a, b, out):
    """Section b, lightened, with the lumen outline of a (blue) and of b (green)."""
    base = _page(tif, b)
    canvas = Image.blend(base, Image.new("RGB", base.size, (255, 255, 255)), 0.35)
    for index, colour in ((a, BLUE), (b, GREEN)):
        png = os.path.join(mask_dir, f"section-{index + 1:02d}.png")
        if os.path.isfile(png):
            canvas.paste(Image.new("RGB", base.size, colour), (0, 0), _outline(png, base.size))
    canvas.save(out)


def _masks(mask_dir):
    with open(os.path.join(mask_dir, "masks.json")) as f:
        doc = json.load(f)
    images = []
    for s in doc["sections"]:
        png = os.path.join(mask_dir, s["file"]) if s.get("file") else None
        images.append(Image.open(png).convert("L") if png and os.path.isfile(png) else None)
    return doc, images


def side_views(mask_dir, out, thickness_um=4.0, width=220):
    """Projections of the lumen masks along y (left) and along x (right), sections top to bottom.
    Returns the vertical exaggeration (1 = true proportions) or None without masks."""
    doc, images = _masks(mask_dir)
    present = [im for im in images if im is not None]
    if not present:
        return None
    w, h = present[0].size
    px_um = float(doc["mpp"][0]) * float(doc["downsample"]) * max(w, h) / width
    band = max(1, round(thickness_um / px_um))
    exaggeration = 1.0
    if band * len(images) < 60:  # too flat to read: stretch z, and say so
        exaggeration = max(1.0, 60 / (band * len(images)))
        band = max(1, round(band * exaggeration))
    views = []
    for axis in (0, 1):
        rows = Image.new("L", (width, band * len(images)), 0)
        for k, im in enumerate(images):
            if im is None:
                continue
            src = im if axis == 0 else im.transpose(Image.TRANSPOSE)
            line = src.resize((width, 1), Image.BOX)  # the column means: lumen fraction along the axis
            rows.paste(line.resize((width, band), Image.NEAREST), (0, k * band))
        views.append(ImageOps.colorize(ImageChops.invert(ImageOps.autocontrast(rows)), (150, 20, 30), (255, 255, 255)))
    pair = Image.new("RGB", (2 * width + 10, views[0].height), (255, 255, 255))
    pair.paste(views[0], (0, 0))
    pair.paste(views[1], (width + 10, 0))
    pair.save(out)
    return exaggeration
