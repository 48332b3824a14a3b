import json
import os
import subprocess
import sys

import numpy as np
import pytest

from lpvlab import exr

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")


def run_lpvlab(*args):
    env = dict(os.environ, PYTHONPATH=SCRIPTS)
    return subprocess.run([sys.executable, "-m", "lpvlab", *map(str, args)], capture_output=True, text=True,
                          env=env, timeout=120)


@pytest.fixture
def images(tmp_path):
    rng = np.random.default_rng(5)
    direct = rng.random((20, 24, 3)).astype(np.float32)
    indirect = 0.3 * rng.random((20, 24, 3)).astype(np.float32)
    paths = {}
    for name, image in {"ref": direct + indirect, "ref_direct": direct, "test_indirect": indirect,
                        "test_off": direct + indirect + 0.1}.items():
        paths[name] = tmp_path / f"{name}.exr"
        exr.write_rgb(paths[name], image)
    return paths


def test_compare_identical_full_and_indirect_is_perfect(images, tmp_path):
    png = tmp_path / "map.png"
    result = run_lpvlab("compare", "--test", images["ref"], "--ref", images["ref"],
                        "--test-indirect", images["test_indirect"], "--ref-direct", images["ref_direct"],
                        "--error-map", png)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    # The indirect part is (direct + indirect) - direct in float32, so it differs from the
    # stored indirect image by rounding only: allow that much, no more.
    for part in ("full", "indirect"):
        assert report[part]["relmse"] == pytest.approx(0.0, abs=1e-10)
        assert report[part]["rmse"] == pytest.approx(0.0, abs=1e-6)
        assert report[part]["hdr_flip"] == pytest.approx(0.0, abs=1e-4)
        assert report[part]["ssim"] == pytest.approx(1.0, abs=1e-6)
    from PIL import Image
    with Image.open(png) as im:
        assert im.size == (24, 20)


def test_compare_offset_reports_known_rmse_and_a_table(images):
    result = run_lpvlab("compare", "--test", images["test_off"], "--ref", images["ref"])
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["full"]["rmse"] == pytest.approx(0.1, rel=1e-4)
    assert report["full"]["hdr_flip"] > 0.0 and report["full"]["ldr_flip"] > 0.0
    table = run_lpvlab("compare", "--test", images["test_off"], "--ref", images["ref"], "--table")
    assert table.returncode == 0 and table.stdout.splitlines()[0].split() == ["metric", "full"]


def _assert_one_line_error(result, needle):
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("lpvlab: error:") and needle in lines[0]


def test_missing_file(images, tmp_path):
    _assert_one_line_error(run_lpvlab("compare", "--test", tmp_path / "absent.exr", "--ref", images["ref"]),
                           "absent.exr")


def test_different_resolutions(images, tmp_path):
    small = tmp_path / "small.exr"
    exr.write_rgb(small, np.ones((10, 12, 3), np.float32))
    _assert_one_line_error(run_lpvlab("compare", "--test", small, "--ref", images["ref"]), "small.exr")


def test_nan_pixels(images, tmp_path):
    image = np.ones((20, 24, 3), np.float32)
    image[4, 5, 0] = np.nan
    bad = tmp_path / "nan.exr"
    exr.write_rgb(bad, image)
    _assert_one_line_error(run_lpvlab("compare", "--test", bad, "--ref", images["ref"]), "NaN")


def test_indirect_needs_both_images(images):
    _assert_one_line_error(run_lpvlab("compare", "--test", images["ref"], "--ref", images["ref"],
                                      "--test-indirect", images["test_indirect"]), "--ref-direct")


def test_unknown_argument_is_one_line_too(images):
    _assert_one_line_error(run_lpvlab("compare", "--test", images["ref"], "--bogus"), "")
