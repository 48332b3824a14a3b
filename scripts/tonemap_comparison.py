#!/usr/bin/env python3
"""Every tone-mapping operator side by side on one scene: docs/tonemap_operators.png.

Usage: .venv/bin/python scripts/tonemap_comparison.py [OUT.png] [--scene FILE] [--size WxH]

Renders the scene once per operator with build/lpv (the defaults otherwise: auto exposure,
key 0.18, sRGB encoding) and lays the frames out three to a row, each labelled with its
operator name. The operator list is read from `lpv methods --json`, so a new operator shows up
without editing this script.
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
    parser.add_argument("--size", default="240x180")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    label_height = 16
    names = operator_names()
    columns = 3
    rows = (len(names) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * width, rows * (height + label_height)), "white")
    draw = ImageDraw.Draw(sheet)
    with tempfile.TemporaryDirectory() as scratch:
        for i, name in enumerate(names):
            out = os.path.join(scratch, name)
            subprocess.run([LPV, "render", "--scene", args.scene, "--width", str(width), "--height", str(height),
                            "--set", "tonemap.operator=" + name, "--out", out], check=True, stdout=subprocess.DEVNULL)
            x, y = (i % columns) * width, (i // columns) * (height + label_height)
            sheet.paste(Image.open(os.path.join(out, "frame.png")).convert("RGB"), (x, y + label_height))
            draw.text((x + 4, y + 2), name, fill="black")
    sheet.save(args.out)
    print(args.out)


if __name__ == "__main__":
    main()
