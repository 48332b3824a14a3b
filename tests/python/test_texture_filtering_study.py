"""scripts/texture_filtering_study.py on the repository's textured scene: five scored rows, with
the anisotropy setting reaching the frame; a missing scene is one error line."""

import os
import subprocess
import sys

from conftest import REPO_ROOT

SCRIPT = os.path.join(REPO_ROOT, "scripts", "texture_filtering_study.py")


def test_the_study_scores_every_setting(lpv_binary):
    scene = os.path.join(REPO_ROOT, "scenes", "textured_mask.gltf")
    done = subprocess.run([sys.executable, SCRIPT, "--scene", scene, "--binary", str(lpv_binary), "--width", "64",
                           "--height", "48", "--factor", "2", "--frames", "1"], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    rows = [line.split("|")[1:-1] for line in done.stdout.splitlines() if line.startswith("| ") and "---" not in line]
    assert [row[0].strip() for row in rows[1:]] == ["1", "2", "4", "8", "16"]
    nrmse = {row[0].strip(): float(row[1]) for row in rows[1:]}
    assert all(value > 0.0 for value in nrmse.values())
    # The setting reaches the sampler: filtered and unfiltered frames differ from the reference by
    # different amounts (which is closer depends on the scene; on Sponza it is the filtered one).
    assert abs(nrmse["16"] - nrmse["1"]) > 1e-4


def test_a_missing_scene_is_one_error_line(lpv_binary):
    done = subprocess.run([sys.executable, SCRIPT, "--scene", "no_such.gltf", "--binary", str(lpv_binary)],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 1
    assert done.stderr.strip().splitlines() == ["error: no_such.gltf: scene not found"]
