#!/usr/bin/env python3
"""Side-by-side figure of the indirect light of sweep points against the path tracer's.

Usage: .venv/bin/python scripts/indirect_figure.py SWEEP_DIR OUT.png SCENE[,SCENE...] LABEL=SET [LABEL=SET ...]

Per scene one row: the reference's indirect light (full - direct, tests/data/references/<scene>/)
then, per column, the indirect AOV of the sweep point of that scene whose settings contain every
key=value of SET (keys joined by '+', e.g. "before=lpv.oriented_blocking=false+lpv.multiple_bounces=false").
One exposure per row (the reference's 99th luminance percentile maps to 0.9), filmic curve, labels
burnt in above each column. Used for docs/LPV_CALIBRATION.md.
"""
import json
import os
import sys

import numpy as np
from PIL import Image, ImageDraw

from lpvlab.exr import read_rgb  # scripts/ is on the path when run as scripts/indirect_figure.py
from lpvlab.tonemap import filmic_hejl, luminance

REFERENCES = os.path.join("tests", "data", "references")


def settings_match(point, wanted):
    settings = {k: str(v).lower() for k, v in point.get("settings", {}).items()}
    return all(settings.get(k) == v for k, v in wanted.items())


def parse_column(text):
    label, _, spec = text.partition("=")
    wanted = {}
    for item in filter(None, spec.split("+")):
        key, _, value = item.partition("=")
        wanted[key] = value.lower()
    return label, wanted


def display(rgb, scale):
    return (np.clip(filmic_hejl(np.maximum(rgb, 0.0) * scale), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    sweep_dir, out_path, scenes = argv[0], argv[1], argv[2].split(",")
    columns = [parse_column(c) for c in argv[3:]]
    with open(os.path.join(sweep_dir, "results.json")) as handle:
        points = json.load(handle)["points"]
    rows = []
    for scene in scenes:
        ref = os.path.join(REFERENCES, scene)
        indirect = read_rgb(os.path.join(ref, "full.exr")) - read_rgb(os.path.join(ref, "direct.exr"))
        scale = 0.9 / max(float(np.percentile(luminance(np.maximum(indirect, 0.0)), 99)), 1e-6)
        tiles = [display(indirect, scale)]
        for label, wanted in columns:
            match = [p for p in points if p["scene"] == scene and p["method"] != "none" and settings_match(p, wanted)]
            if len(match) != 1:
                sys.exit(f"error: {scene}: {len(match)} sweep points match column {label!r}")
            tiles.append(display(read_rgb(os.path.join(sweep_dir, match[0]["folder"], "indirect.exr")), scale))
        rows.append(np.concatenate(tiles, axis=1))
    header = np.full((18, rows[0].shape[1], 3), 255, np.uint8)
    image = Image.fromarray(np.concatenate([header] + rows, axis=0))
    draw = ImageDraw.Draw(image)
    width = rows[0].shape[1] // (1 + len(columns))
    for i, label in enumerate(["path tracer"] + [c[0] for c in columns]):
        draw.text((i * width + 4, 3), label, fill=(0, 0, 0))
    image.save(out_path)


if __name__ == "__main__":
    main(sys.argv[1:])
