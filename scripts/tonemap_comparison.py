#!/usr/bin/env python3
"""Every tone-mapping operator and post effect side by side on one scene: docs/tonemap_operators.png.

Usage: .venv/bin/python scripts/tonemap_comparison.py [OUT.png] [--scene FILE] [--size WxH]

Renders the scene once per operator with build/lpv (the defaults otherwise: auto exposure,
key 0.18, sRGB encoding), then once per post effect (with the default operator), and lays the
frames out three to a row, each labelled. The operator list is read from `lpv methods --json`,
so a new operator shows up without editing this script; effects are listed in EFFECTS.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

from PIL import Image, ImageDraw

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LPV = os.path.join(REPO, "build", "lpv")

# Post effects shown after the operators: label -> --set assignments.
EFFECTS = {
    "bloom (threshold 0.6, intensity 0.8)": ["post.bloom=true", "post.bloom_threshold=0.6", "post.bloom_intensity=0.8"],
    "film grain (strength 0.08, seed 7)": ["post.grain=true", "post.grain_strength=0.08", "post.grain_seed=7"],
    "duiker, a measured-curve file": ["tonemap.operator=duiker", "tonemap.film_curve=tests/data/film_curve_sigmoid.txt"],
    "grading: sepia 3-D table + levels": ["post.grading=true", "post.grading_lut=tests/data/luts/sepia_contrast.cube",
                                          "post.levels_gamma=1.3"],
    "grading: two tables blended 0.3": ["post.grading=true", "post.grading_lut=tests/data/luts/sepia_contrast.cube",
                                        "post.grading_lut_b=tests/data/luts/affine_warm.cube", "post.grading_blend=0.3"],
    "FXAA": ["post.fxaa=true"],
}


def operator_names():
    listing = json.loads(subprocess.run([LPV, "methods", "--json"], check=True, capture_output=True, text=True).stdout)
    for key in listing["config_keys"]:
        if key["name"] == "tonemap.operator":
            return key["allowed"]
    sys.exit("error: lpv methods --json lists no tonemap.operator key")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", default=os.path.join(REPO, "docs", "tonemap_operators.png"))
    parser.add_argument("--scene", default=os.path.join(REPO, "scenes", "cornell_box.gltf"))
    parser.add_argument("--size", default="200x150")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    label_height = 16
    panels = [(name, ["tonemap.operator=" + name]) for name in operator_names()] + list(EFFECTS.items())
    columns = 3
    rows = (len(panels) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * width, rows * (height + label_height)), "white")
    draw = ImageDraw.Draw(sheet)
    with tempfile.TemporaryDirectory() as scratch:
        for i, (name, assignments) in enumerate(panels):
            out = os.path.join(scratch, str(i))
            command = [LPV, "render", "--scene", args.scene, "--width", str(width), "--height", str(height), "--out", out]
            for assignment in assignments:
                command += ["--set", assignment]
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
            x, y = (i % columns) * width, (i // columns) * (height + label_height)
            sheet.paste(Image.open(os.path.join(out, "frame.png")).convert("RGB"), (x, y + label_height))
            draw.text((x + 4, y + 2), name, fill="black")
    sheet.save(args.out)
    print(args.out)


if __name__ == "__main__":
    main()
