"""The committed references: present for every scene, small, with spp and noise floor; and the
renderer's direct light agrees with the reference's direct image (units, camera, falloff)."""

import json
import os
import subprocess

import numpy as np
import pytest
from conftest import REPO_ROOT

from lpvlab import exr
from lpvlab.compare import score, scales_from_reference
from lpvlab.render_job import renderer_env

REFERENCES = os.path.join(REPO_ROOT, "tests", "data", "references")
SCENES = ["cornell_box", "courtyard", "leak_wall", "offscreen_occluder", "cascade_span", "far_light", "plane_wall",
          "street_canyon", "open_plane"]
# A sunlit plane alone under a directional light has no noise: every path from the camera either
# sees the sun's direct light or escapes, so both seeds give the same image and no indirect light.
NOISELESS = {"open_plane"}


@pytest.mark.parametrize("scene", SCENES)
def test_reference_folder_is_complete(scene):
    folder = os.path.join(REFERENCES, scene)
    settings = json.loads(open(os.path.join(folder, "reference.json")).read())
    assert (settings["width"], settings["height"]) == (320, 240) and settings["spp"] >= 256
    assert settings["pixel_type"] == "half"
    assert not os.path.isabs(settings["scene"]) and settings["scene"] == f"scenes/{scene}.gltf"
    floor = settings["noise_floor"]
    assert floor["seeds"] == [0, 1]
    if scene in NOISELESS:
        assert floor["full"]["hdr_flip"] == 0.0
        full, direct = (exr.read_rgb(os.path.join(folder, f"{name}.exr")) for name in ("full", "direct"))
        assert np.array_equal(full, direct)
    else:
        assert 0.0 < floor["full"]["hdr_flip"] < 0.2
    for name in ("direct", "one_bounce", "full"):
        image = exr.read_rgb(os.path.join(folder, f"{name}.exr"))
        assert image.shape == (240, 320, 3) and np.all(np.isfinite(image))
    assert not os.path.exists(os.path.join(folder, "meshes"))


def test_references_stay_small():
    total = sum(os.path.getsize(os.path.join(d, f)) for d, _, files in os.walk(REFERENCES) for f in files)
    assert total < 8 * 1024 * 1024


# Tolerances of the direct-light agreement (renderer direct AOV vs reference direct.exr, 320x240):
# over pixels the reference lights with more than 5 % of its peak, the median relative difference
# is under 1 % and the mean radiance agrees within 2 %; mean HDR-FLIP under 0.05 (shadow-map edges
# and the reference's noise, whose own floor is about 0.008). Measured: median 0.07-0.09 %, mean
# within 0.2-0.9 %, HDR-FLIP 0.022-0.041.
@pytest.mark.parametrize("scene", ["cornell_box", "courtyard", "leak_wall"])
def test_renderer_direct_light_matches_the_reference(scene, lpv_binary, tmp_path):
    done = subprocess.run([lpv_binary, "render", "--scene", os.path.join(REPO_ROOT, "scenes", f"{scene}.gltf"),
                           "--width", "320", "--height", "240", "--aov", "direct", "--set", "gi.method=none",
                           "--out", str(tmp_path)], capture_output=True, text=True, env=renderer_env(), timeout=120)
    assert done.returncode == 0, done.stderr
    test = exr.read_rgb(tmp_path / "direct.exr")
    ref_direct = exr.read_rgb(os.path.join(REFERENCES, scene, "direct.exr"))
    ref_full = exr.read_rgb(os.path.join(REFERENCES, scene, "full.exr"))
    lit = ref_direct > 0.05 * ref_direct.max()
    assert np.median(np.abs(test[lit] - ref_direct[lit]) / ref_direct[lit]) < 0.01
    assert test.mean() / ref_direct.mean() == pytest.approx(1.0, abs=0.02)
    scores, _ = score(test, ref_direct, scales_from_reference(ref_full))
    assert scores["hdr_flip"] < 0.05
