"""Texture filtering against its cost: material.anisotropy scored on a textured scene.

The reference for texture filtering is the same frame rendered at FACTOR x the size with
anisotropy 16 and box-filtered down, so that every texel footprint is integrated by
supersampling; each anisotropy setting at the target size is scored against it (direct light,
GI off, so that only the texture sampling differs). Geometry edges alias the same way at every
setting: the error floor that anisotropy cannot remove is the anisotropy-16 row.

    .venv/bin/python scripts/texture_filtering_study.py --scene PATH [--width 640 --height 360]

Prints a Markdown table: anisotropy, NRMSE, HDR-FLIP, G-buffer and compose medians (ms).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

from lpvlab import exr, metrics  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def render(binary, scene, width, height, anisotropy, out, frames):
    stats = os.path.join(out, "stats.json")
    command = [binary, "render", "--scene", scene, "--width", str(width), "--height", str(height),
               "--set", "gi.method=none", "--set", f"material.anisotropy={anisotropy}",
               "--set", "post.fxaa=false",
               "--frames", str(frames), "--out", out, "--stats", stats]
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        lines = done.stderr.strip().splitlines()
        sys.exit(lines[-1] if lines else f"error: {binary} exited with {done.returncode}")
    with open(stats, encoding="utf-8") as handle:
        return exr.read_rgb(os.path.join(out, "frame.exr")), json.load(handle)


def pass_median(stats, name):
    for entry in stats["passes"]:
        if entry["name"] == name:
            return f"{entry['median_ms']:.1f}"
    return "-"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", required=True)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=360)
    parser.add_argument("--factor", type=int, default=4)
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--binary", default=os.path.join(REPO, "build", "lpv"))
    args = parser.parse_args(argv)
    if not os.path.isfile(args.scene):
        sys.exit(f"error: {args.scene}: scene not found")
    if not os.path.isfile(args.binary):
        sys.exit(f"error: {args.binary}: renderer not found (build it first)")
    if args.factor < 2 or args.frames < 1 or args.width < 1 or args.height < 1:
        sys.exit("error: --factor must be at least 2, --frames, --width and --height at least 1")
    with tempfile.TemporaryDirectory() as work:
        big, _ = render(args.binary, args.scene, args.width * args.factor, args.height * args.factor, 16,
                        os.path.join(work, "reference"), 1)
        f = args.factor
        reference = big.reshape(args.height, f, args.width, f, 3).mean(axis=(1, 3))
        exposure = metrics.flip_exposure_range(reference)
        print("| anisotropy | NRMSE | HDR-FLIP | gbuffer ms | compose ms |")
        print("| ---: | ---: | ---: | ---: | ---: |")
        for anisotropy in (1, 2, 4, 8, 16):
            image, stats = render(args.binary, args.scene, args.width, args.height, anisotropy,
                                  os.path.join(work, str(anisotropy)), args.frames)
            flip, _ = metrics.flip_hdr(image, reference, exposure)
            print(f"| {anisotropy} | {metrics.nrmse(image, reference):.4f} | {flip:.4f} | "
                  f"{pass_median(stats, 'gbuffer')} | {pass_median(stats, 'compose')} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
