"""scripts/gen_failure_scenes.py: deterministic, matches the committed scenes, and each scene
is built the way its failure case needs."""

import math
import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import REPO_ROOT

from lpvlab.gltf import load_scene

NAMES = ["leak_wall", "offscreen_occluder", "cascade_span", "far_light", "open_plane", "plane_wall", "street_canyon"]


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("scenes")
    subprocess.run([sys.executable, os.path.join(REPO_ROOT, "scripts", "gen_failure_scenes.py"), str(out)], check=True)
    return out


@pytest.mark.parametrize("name", NAMES)
def test_generator_reproduces_the_committed_scene(generated, name):
    for ext in (".gltf", ".bin"):
        assert (generated / (name + ext)).read_bytes() == open(os.path.join(REPO_ROOT, "scenes", name + ext), "rb").read()


@pytest.mark.parametrize("name", NAMES)
def test_each_scene_has_a_camera_and_punctual_lights(generated, name):
    scene = load_scene(generated / f"{name}.gltf")
    assert len(scene.cameras) == 1 and scene.lights
    assert not scene.warnings


def _view_space(scene, points):
    camera = scene.cameras[0]
    view_from_world = np.linalg.inv(camera.world_from_view)
    homogeneous = np.c_[points, np.ones(len(points))]
    return (view_from_world @ homogeneous.T).T[:, :3], camera


def test_offscreen_block_is_outside_the_view_but_near_it(generated):
    scene = load_scene(generated / "offscreen_occluder.gltf")
    block = next(m for m in scene.meshes if m.material is not None and
                 scene.materials[m.material].base_color[0] > 0.8)
    view, camera = _view_space(scene, block.positions)
    tan_x = math.tan(camera.yfov / 2) * 4 / 3
    # Every corner left of the left frustum plane (x / -z < -tan_x), the nearest within 25 % of it.
    ratio = view[:, 0] / -view[:, 2]
    assert np.all(ratio < -tan_x) and ratio.max() > -1.25 * tan_x


def test_leak_wall_is_thinner_than_a_fine_lpv_cell(generated):
    scene = load_scene(generated / "leak_wall.gltf")
    xs = np.concatenate([m.positions[:, 0] for m in scene.meshes])
    inner = xs[np.abs(xs) < 0.1]
    assert inner.max() - inner.min() <= 0.02 + 1e-6  # 2 cm; a 2.4 m, 32-cell volume has 7.5 cm cells
    assert all(light.position[0] < 0 for light in scene.lights)  # the light is in the left room only
