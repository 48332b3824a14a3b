"""`lpv view` end to end under Xvfb (installed by scripts/setup_deps.sh): a scripted session
opens the window, changes settings and moves the camera, and its screenshot, window capture,
saved settings, saved camera and error panel are checked against `lpv render` and `lpvlab
compare` on the same images. Bad input gives one error line and exit 1."""

import json
import os
import shutil
import subprocess

import numpy as np
import pytest
from conftest import REPO_ROOT, run_lpvlab
from PIL import Image

from lpvlab import exr
from lpvlab.stability import load_path

CORNELL = os.path.join(REPO_ROOT, "scenes", "cornell_box.gltf")
REFERENCE = os.path.join(REPO_ROOT, "tests", "data", "references", "cornell_box", "full.exr")
XVFB_SCREEN = "-screen 0 1280x1024x24"  # 24-bit: the swapchain needs an 8-bit-per-channel visual


@pytest.fixture(scope="module")
def xvfb_run():
    path = shutil.which("xvfb-run")
    if path is None:
        pytest.fail("xvfb-run not found: scripts/setup_deps.sh installs xvfb (the viewer's tests need a display)")
    return path


def run_view(xvfb_run, lpv_binary, args, timeout=300, display=True):
    command = [lpv_binary, "view", *map(str, args)]
    if display:
        command = [xvfb_run, "-a", "-s", XVFB_SCREEN, *command]
    env = dict(os.environ)
    if not display:
        env.pop("DISPLAY", None)
        env.pop("WAYLAND_DISPLAY", None)
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout, env=env, cwd=REPO_ROOT)


def write_script(path, steps):
    path.write_text(json.dumps({"steps": steps}))
    return path


def png(path):
    return np.asarray(Image.open(path).convert("RGBA")).astype(np.int16)


def test_the_window_shows_what_render_renders_after_live_changes(tmp_path, xvfb_run, lpv_binary):
    script = write_script(tmp_path / "s.json", [
        {"frames": 2},
        {"set": {"gi.method": "lpv+ssdo", "tonemap.exposure_ev": 0.5, "lpv.cells": 8}},
        {"record_path": "path.json"},
        {"camera": {"move": [0.3, 0.1, 1.0], "look": [40, -15], "seconds": 0.5}},
        {"mode": "orbit"},
        {"camera": {"look": [-60, 10]}},
        {"frames": 2},
        {"stop_recording": True},
        {"save_camera": "camera.json"},
        {"save_config": "settings.json"},
        {"screenshot": "view"},
        {"panels": False},
        {"window_screenshot": "window_bare.png"},
        {"panels": True},
        {"window_screenshot": "window_panels.png"},
        {"vsync": False},
        {"set": {"render.width": 200, "render.height": 150}},
        {"frames": 3},
        {"vsync": True},
        {"frames": 1},
        {"screenshot": "resized"},
    ])
    out = tmp_path / "out"
    done = run_view(xvfb_run, lpv_binary, ["--scene", CORNELL, "--width", 320, "--height", 240, "--script", script,
                                           "--out", out, "--validate"])
    assert done.returncode == 0, done.stdout + done.stderr
    # Validation on: nothing reported, also at exit, when every object must have been destroyed.
    assert "validation" not in done.stderr, done.stderr
    view = png(out / "view.png")
    assert view.shape == (240, 320, 4)
    # The presented window without panels is the frame itself, pixel for pixel.
    assert np.array_equal(png(out / "window_bare.png")[..., :3], view[..., :3])
    # With the panels the window differs from the frame where they are drawn, and only there.
    panels = np.any(png(out / "window_panels.png")[..., :3] != view[..., :3], axis=2)
    assert 0.05 < panels.mean() < 0.95

    # lpv render with the saved settings and camera gives the same image.
    rendered = tmp_path / "render"
    result = subprocess.run([lpv_binary, "render", "--scene", CORNELL, "--config", out / "settings.json",
                             "--camera-json", out / "camera.json", "--out", rendered, "--validate"],
                            capture_output=True, text=True, timeout=300, cwd=REPO_ROOT)
    assert result.returncode == 0, result.stderr
    assert np.array_equal(png(rendered / "frame.png"), view)
    assert np.array_equal(exr.read_rgb(rendered / "frame.exr"), exr.read_rgb(out / "view.exr"))
    settings = json.loads((out / "settings.json").read_text())
    assert settings["gi.method"] == "lpv+ssdo" and settings["lpv.cells"] == 8
    # The camera moved: the frame is not the scene camera's.
    start = tmp_path / "start"
    subprocess.run([lpv_binary, "render", "--scene", CORNELL, "--config", out / "settings.json", "--out", start],
                   capture_output=True, timeout=300, check=True, cwd=REPO_ROOT)
    assert np.abs(png(start / "frame.png") - view).mean() > 5.0

    # The recorded camera path is a path file the stability tool reads: from the scene's camera to
    # the camera as saved, with the settings and the method as a variant beside none.
    path = load_path(str(out / "path.json"))
    assert path["frames"] >= 2 and path["set"]["lpv.cells"] == 8
    assert path["variants"]["current"]["gi.method"] == "lpv+ssdo"
    saved = np.array(json.loads((out / "camera.json").read_text())["camera"]["worldFromView"]).reshape(4, 4)
    assert np.allclose(path["camera"]["position"][1], saved[3, :3], atol=1e-5)

    # A new size from the settings resizes the window, and the frame follows it.
    assert png(out / "resized.png").shape == (150, 200, 4)


def test_the_error_panel_gives_the_numbers_of_lpvlab_compare(tmp_path, xvfb_run, lpv_binary):
    script = write_script(tmp_path / "s.json", [
        {"frames": 2}, {"compare": "split"}, {"error_json": "error.json"},
        {"set": {"gi.method": "none"}}, {"frames": 1}, {"error_json": "error_none.json"}])
    out = tmp_path / "out"
    done = run_view(xvfb_run, lpv_binary, ["--scene", CORNELL, "--width", 320, "--height", 240, "--reference", REFERENCE,
                                           "--script", script, "--out", out])
    assert done.returncode == 0, done.stdout + done.stderr
    shown = {}
    for name in ("error", "error_none"):
        panel = json.loads((out / f"{name}.json").read_text())
        compared = run_lpvlab("compare", "--test", panel["frame_exr"], "--ref", REFERENCE)
        assert compared.returncode == 0, compared.stderr
        full = json.loads(compared.stdout)["full"]
        for metric in ("energy_ratio", "nrmse", "hdr_flip"):
            assert panel[metric] == pytest.approx(full[metric], rel=1e-6), (name, metric)
        shown[name] = panel
    # The numbers follow the settings: the Cornell box is closer to the path tracer with the LPV.
    assert shown["error"]["nrmse"] < shown["error_none"]["nrmse"]
    assert shown["error"]["energy_ratio"] > shown["error_none"]["energy_ratio"]


def test_path_tracing_the_view_loads_a_reference_of_it(tmp_path, xvfb_run, lpv_binary):
    """The Reference tab's button (a script step here): the toolkit renders the current camera and
    lights in the background, and the panel scores the frame against what it made."""
    script = write_script(tmp_path / "s.json", [
        {"frames": 1}, {"camera": {"move": [0.2, 0.0, 0.5], "seconds": 0.5}}, {"frames": 1},
        {"save_camera": "camera.json"}, {"path_trace": 4}, {"error_json": "error.json"}])
    out = tmp_path / "out"
    done = run_view(xvfb_run, lpv_binary, ["--scene", CORNELL, "--width", 64, "--height", 48, "--script", script,
                                           "--out", out])
    assert done.returncode == 0, done.stdout + done.stderr
    reference = exr.read_rgb(out / "view" / "reference" / "full.exr")
    assert reference.shape == (48, 64, 3) and reference.mean() > 0.0
    # The reference was rendered from the moved camera, not the scene's.
    asked = json.loads((out / "view" / "reference_view.json").read_text())
    saved = json.loads((out / "camera.json").read_text())
    assert np.allclose(asked["camera"]["worldFromView"], saved["camera"]["worldFromView"])
    assert len(asked["lights"]) == 1
    panel = json.loads((out / "error.json").read_text())
    assert panel["reference"].endswith("full.exr")
    assert 0.3 < panel["energy_ratio"] < 2.0 and panel["nrmse"] > 0.0 and 0.0 < panel["hdr_flip"] < 1.0


def one_error_line(result, needle):
    assert result.returncode == 1, result.stdout + result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("error:") and needle in lines[0], lines[0]


def test_bad_input_in_view_mode_gives_one_error_line(tmp_path, xvfb_run, lpv_binary):
    not_exr = tmp_path / "not.exr"
    not_exr.write_text("not an image")
    script = write_script(tmp_path / "bad.json", [{"frames": 1}, {"jump": True}])
    size = ["--width", 320, "--height", 240]
    cases = [
        (["--scene", tmp_path / "missing.gltf"], "missing.gltf"),
        (["--scene", CORNELL, "--set", "lpv.cells=1000"], "lpv.cells"),
        (["--scene", CORNELL, "--frames", 0], "--frames"),
        (["--scene", CORNELL, *size, "--reference", not_exr], "not.exr"),
        (["--scene", CORNELL, "--width", 64, "--height", 48, "--reference", REFERENCE], "320x240"),
        (["--scene", CORNELL, *size, "--script", script], "unknown action 'jump'"),
        (["--scene", CORNELL, "--camera-json", tmp_path / "nocamera.json"], "nocamera.json"),
    ]
    for args, needle in cases:
        one_error_line(run_view(xvfb_run, lpv_binary, args), needle)
    # No display at all: one line that says so.
    one_error_line(run_view(xvfb_run, lpv_binary, ["--scene", CORNELL, "--frames", 1], display=False), "no display")
