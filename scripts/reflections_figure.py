#!/usr/bin/env python3
"""The environment reflection figure of docs/ENVIRONMENT_REFLECTIONS.md: scenes/reflective_spheres.gltf
under scenes/environments/sky.exr, one row each: the renderer's indirect light (gi.method=ambient,
reflections on), the path tracer's (full - direct of tests/data/references_sky/reflective_spheres,
background masked by the renderer's silhouettes) and the renderer with ambient.reflections=false
(the black mirror it had before). One exposure for all rows, filmic curve, labels burnt in.

Usage: .venv/bin/python scripts/reflections_figure.py OUT.png   (after scripts/build.sh)
"""
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image, ImageDraw

from lpvlab.exr import read_rgb  # scripts/ is on the path when run as scripts/reflections_figure.py
from lpvlab.render_job import renderer_env
from lpvlab.tonemap import filmic_hejl

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(REPO, "tests", "data", "references_sky", "reflective_spheres")


def render(out, reflections):
    subprocess.run([os.path.join(REPO, "build", "lpv"), "render", "--scene", os.path.join(REPO, "scenes", "reflective_spheres.gltf"),
                    "--width", "320", "--height", "240", "--aov", "indirect,depth", "--out", out,
                    "--set", "gi.method=ambient", "--set", "ambient.enabled=true",
                    "--set", f"ambient.reflections={str(reflections).lower()}"],
                   check=True, capture_output=True, env=renderer_env())
    depth = read_rgb(os.path.join(out, "depth.exr"))[..., 0]
    return read_rgb(os.path.join(out, "indirect.exr")), depth < 0.99 * depth.max()


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: reflections_figure.py OUT.png")
    with tempfile.TemporaryDirectory() as scratch:
        on, covered = render(os.path.join(scratch, "on"), True)
        off, _ = render(os.path.join(scratch, "off"), False)
    reference = (read_rgb(os.path.join(REFERENCE, "full.exr")) - read_rgb(os.path.join(REFERENCE, "direct.exr")))
    reference *= covered[..., None]
    rows = [("renderer: split-sum reflections", on), ("path tracer, same map", reference),
            ("renderer: ambient.reflections=false", off)]
    crop = slice(70, 170)  # the band of rows that holds the spheres
    tiles = []
    for label, image in rows:
        pixels = (np.clip(filmic_hejl(np.maximum(image[crop], 0.0) * 1.5), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
        tile = Image.fromarray(pixels).resize((640, 200), Image.NEAREST)
        canvas = Image.new("RGB", (640, 220))
        canvas.paste(tile, (0, 20))
        ImageDraw.Draw(canvas).text((6, 4), label, fill=(255, 255, 255))
        tiles.append(canvas)
    figure = Image.new("RGB", (640, 220 * len(tiles)))
    for i, tile in enumerate(tiles):
        figure.paste(tile, (0, 220 * i))
    figure.save(sys.argv[1])


if __name__ == "__main__":
    main()
