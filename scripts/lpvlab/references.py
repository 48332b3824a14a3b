"""Committed references (tests/data/references/<scene>/) and their noise floor.

A reference folder holds direct.exr, one_bounce.exr, full.exr and reference.json (written by
the `reference` command). `noise-floor` compares it with a second render of the same scene
made with another seed and stores the scores under "noise_floor" in reference.json: no
renderer can be scored meaningfully below them.
"""

import json
import os

import numpy as np

from . import exr
from .compare import score, scales_from_reference
from .errors import ToolkitError

DEFAULT_ROOT = os.path.join("tests", "data", "references")


def add_noise_floor_arguments(parser):
    parser.add_argument("--ref", required=True, help="reference folder (direct.exr, full.exr, reference.json)")
    parser.add_argument("--other", required=True, help="a second render of the same scene with another --seed")
    parser.add_argument("--write", action="store_true", help="store the result in REF/reference.json")
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")


class Reference:
    """The images of one reference folder, checked against the resolution the caller needs."""

    def __init__(self, folder, width=None, height=None):
        self.folder = os.fspath(folder)
        settings_path = os.path.join(self.folder, "reference.json")
        if not os.path.isfile(settings_path):
            raise ToolkitError(f"{settings_path}: file not found (no reference for this scene?)")
        try:
            with open(settings_path, encoding="utf-8") as f:
                self.settings = json.load(f)
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise ToolkitError(f"{settings_path}: not valid JSON ({exc})") from None
        self.full = exr.read_rgb(os.path.join(self.folder, "full.exr"))
        self.direct = exr.read_rgb(os.path.join(self.folder, "direct.exr"))
        if self.direct.shape != self.full.shape:
            raise ToolkitError(f"{self.folder}: direct.exr and full.exr differ in size")
        h, w = self.full.shape[:2]
        if width is not None and (w, h) != (width, height):
            raise ToolkitError(f"{self.folder}: reference is {w}x{h}, the render is {width}x{height}; "
                               f"render at the reference's size or make a reference of this size")
        self.width, self.height = w, h
        self.scales = scales_from_reference(self.full)
        # One bounce (path depth 3) is what a single-bounce method such as vpl_gather or the LPV
        # without multiple bounces can reach at best; older reference folders may lack it.
        one_bounce_path = os.path.join(self.folder, "one_bounce.exr")
        self.one_bounce = exr.read_rgb(one_bounce_path) if os.path.isfile(one_bounce_path) else None
        if self.one_bounce is not None and self.one_bounce.shape != self.full.shape:
            raise ToolkitError(f"{self.folder}: one_bounce.exr and full.exr differ in size")

    @property
    def indirect(self):
        return self.full - self.direct

    @property
    def indirect_one_bounce(self):
        """The first indirect bounce alone (one_bounce minus direct), or None without one_bounce.exr."""
        return None if self.one_bounce is None else self.one_bounce - self.direct


def noise_floor(ref_folder, other_folder):
    """Scores of the second seed's render against the reference: full and indirect parts."""
    ref = Reference(ref_folder)
    other = Reference(other_folder, ref.width, ref.height)
    full, _ = score(other.full, ref.full, ref.scales)
    # The second render's indirect part stands where a renderer's (non-negative) indirect AOV
    # would: clamp its noise-induced negatives as that AOV cannot have them (FLIP needs >= 0).
    indirect, _ = score(np.maximum(other.indirect, 0.0), ref.indirect, ref.scales)
    return {"seeds": [ref.settings.get("seed"), other.settings.get("seed")], "spp": ref.settings.get("spp"),
            "full": full, "indirect": indirect}


def run_noise_floor(args):
    floor = noise_floor(args.ref, args.other)
    if args.write:
        path = os.path.join(args.ref, "reference.json")
        with open(path, encoding="utf-8") as f:
            settings = json.load(f)
        settings["noise_floor"] = floor
        with open(path, "w", encoding="utf-8") as f:
            json.dump(settings, f, indent=2)
            f.write("\n")
    return floor


def format_noise_floor_table(report):
    metrics = ["hdr_flip", "ldr_flip", "relmse", "ssim", "rmse"]
    lines = [f"{'metric':<10}{'full':>14}{'indirect':>14}"]
    for m in metrics:
        lines.append(f"{m:<10}{report['full'][m]:>14.6g}{report['indirect'][m]:>14.6g}")
    return "\n".join(lines)
