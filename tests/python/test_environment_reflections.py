"""The environment's specular reflection (split-sum image-based lighting) against a path tracer
lit by the same map: scenes/reflective_spheres.gltf (a mirror, GGX metals of roughness 0.3 and
0.6, a white diffuse sphere) under scenes/environments/sky.exr, reference in
tests/data/references_sky/reflective_spheres (Mitsuba 'conductor' / 'roughconductor' with the
base colour, no Fresnel falloff, docs/REFERENCE.md). The renderer's indirect AOV holds all of
the environment's light; the reference's full - direct does too.

Tolerances, over each sphere's pixels (one-pixel erosion of the renderer's silhouette):
- energy (mean against the reference's mean) within 3 % for the mirror and the diffuse sphere
  and 10 % for the rough metals (the split sum's n = v = r lobe and the prefiltered chain's
  roughness steps); measured 0.999, 1.001, 0.939, 1.011;
- the mirror's median per-pixel relative error under 1 % (measured 0.11 %): its reflection
  lands where the path tracer's does, horizon and sun included. Its NRMSE is not a useful
  measure here: the path tracer also sees the neighbouring sphere and averages the sun's
  sub-pixel edge, a few pixels of radiance 120 that the pixel-centre raster does not;
- with ambient.reflections=false the metals lose all their environment light (the old black
  mirror), while the diffuse sphere keeps its SH ambient."""

import os
import subprocess

import numpy as np
import pytest
from conftest import REPO_ROOT

from lpvlab import exr
from lpvlab.render_job import renderer_env

REFERENCE = os.path.join(REPO_ROOT, "tests", "data", "references_sky", "reflective_spheres")
# Left to right in the image, each inside its own quarter of the 320-pixel width.
SPHERES = ["mirror", "gold_rough_0_3", "copper_rough_0_6", "white_diffuse"]
ENERGY_TOLERANCE = {"mirror": 0.03, "gold_rough_0_3": 0.10, "copper_rough_0_6": 0.10, "white_diffuse": 0.03}


def render(lpv_binary, out, *settings):
    command = [lpv_binary, "render", "--scene", os.path.join(REPO_ROOT, "scenes", "reflective_spheres.gltf"),
               "--width", "320", "--height", "240", "--aov", "indirect,depth", "--out", str(out),
               "--set", "gi.method=ambient", "--set", "ambient.enabled=true"]
    for setting in settings:
        command += ["--set", setting]
    done = subprocess.run(command, capture_output=True, text=True, env=renderer_env(), timeout=120)
    assert done.returncode == 0, done.stderr
    depth = exr.read_rgb(out / "depth.exr")[..., 0]
    return exr.read_rgb(out / "indirect.exr"), eroded(depth < 0.99 * depth.max())


def eroded(mask):
    """The mask less every pixel with a 4-neighbour outside it (or on the image border): no
    silhouette pixel, where the path tracer's pixel filter mixes in the background."""
    inner = mask.copy()
    inner[1:, :] &= mask[:-1, :]
    inner[:-1, :] &= mask[1:, :]
    inner[:, 1:] &= mask[:, :-1]
    inner[:, :-1] &= mask[:, 1:]
    inner[0, :] = inner[-1, :] = inner[:, 0] = inner[:, -1] = False
    return inner


def sphere_masks(covered):
    masks = {}
    for i, name in enumerate(SPHERES):
        band = np.zeros_like(covered)
        band[:, 80 * i:80 * (i + 1)] = True
        masks[name] = covered & band
        assert masks[name].sum() > 1500, name
    return masks


@pytest.fixture(scope="module")
def reference_indirect():
    return exr.read_rgb(os.path.join(REFERENCE, "full.exr")) - exr.read_rgb(os.path.join(REFERENCE, "direct.exr"))


def test_reflections_match_the_path_tracer_with_the_same_map(lpv_binary, tmp_path, reference_indirect):
    indirect, covered = render(lpv_binary, tmp_path)
    for name, mask in sphere_masks(covered).items():
        ratio = indirect[mask].mean() / reference_indirect[mask].mean()
        assert ratio == pytest.approx(1.0, abs=ENERGY_TOLERANCE[name]), name
    mirror = sphere_masks(covered)["mirror"]
    test, ref = indirect[mirror].mean(axis=1), reference_indirect[mirror].mean(axis=1)
    assert np.median(np.abs(test - ref) / ref) < 0.01


def test_without_reflections_metals_lose_the_environment(lpv_binary, tmp_path, reference_indirect):
    indirect, covered = render(lpv_binary, tmp_path, "ambient.reflections=false")
    masks = sphere_masks(covered)
    for name in ("mirror", "gold_rough_0_3", "copper_rough_0_6"):
        assert indirect[masks[name]].mean() < 1e-3 * reference_indirect[masks[name]].mean(), name
    diffuse = masks["white_diffuse"]
    assert indirect[diffuse].mean() / reference_indirect[diffuse].mean() == pytest.approx(1.0, abs=0.03)
