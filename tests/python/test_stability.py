import json
import math

import numpy as np
import pytest
from conftest import REPO_ROOT, assert_one_line_error, run_lpvlab

from lpvlab.errors import ToolkitError
from lpvlab.stability import FrameScenes, frame_pair_scores, load_path, look_at_quaternion


def _write(tmp_path, doc, name="p.json"):
    path = tmp_path / name
    path.write_text(json.dumps(doc))
    return path


def test_frame_pair_scores_of_known_images():
    base = np.zeros((10, 10, 3), np.float32)
    base[:, :, :] = 1.0
    moved = base.copy()
    moved[:1, :, :] = 2.0  # 10 % of the pixels change by luminance 1.0
    scores = frame_pair_scores([base, base, moved], base)
    assert scores["pairs"] == 2
    # 200 pixel differences, 10 of them 1.0: p50 0, p95 between 0 and 1, mean 0.05.
    assert scores["diff_p50"] == 0.0 and scores["diff_mean"] == pytest.approx(0.05)
    assert scores["diff_p95"] == pytest.approx(np.percentile([0.0] * 190 + [1.0] * 10, 95))
    assert scores["flip_per_pair"][0] == 0.0 and scores["flip_per_pair"][1] > 0.0


def test_look_at_quaternion_matches_the_gltf_convention():
    # Looking down -Z from anywhere: the identity rotation.
    np.testing.assert_allclose(look_at_quaternion([1, 2, 3], [1, 2, -5]), [0, 0, 0, 1], atol=1e-12)
    # Looking down +X: 90 degrees about -Y... i.e. local -Z turns to +X: rotation of -90 degrees about +Y.
    q = look_at_quaternion([0, 0, 0], [1, 0, 0])
    np.testing.assert_allclose(q, [0, -math.sin(math.pi / 4), 0, math.cos(math.pi / 4)], atol=1e-12)


@pytest.mark.parametrize("doc,needle", [
    ({"scene": "cornell_box", "cam": {}}, "unknown key 'cam'"),
    ({"scene": "nowhere"}, "scene 'nowhere' not found"),
    ({"scene": "cornell_box", "frames": 1}, "'frames' must be an integer >= 2"),
    ({"scene": "cornell_box", "camera": {"position": [[0, 0, 0]]}}, "camera.position"),
    ({"scene": "cornell_box", "nodes": {"tall_block": {"spin": 1}}}, "nodes.tall_block"),
    ({"scene": "cornell_box", "set": {"render.width": 64}}, "use \"width\""),
])
def test_bad_path_files(tmp_path, doc, needle):
    with pytest.raises(ToolkitError) as info:
        load_path(_write(tmp_path, doc))
    assert needle in str(info.value)


def test_unknown_node_is_named(tmp_path):
    spec = load_path(_write(tmp_path, {"scene": "cornell_box", "nodes": {"no_block": {"translate": [[0, 0, 0], [1, 0, 0]]}}}))
    with pytest.raises(ToolkitError, match="nodes.no_block: no node of that name"):
        FrameScenes(spec, str(tmp_path))


def test_frame_scenes_move_the_camera_and_nodes(tmp_path):
    spec = load_path(_write(tmp_path, {"scene": "cornell_box", "frames": 3,
                                       "camera": {"position": [[0, 0.3, 0.8], [0.2, 0.3, 0.8]]},
                                       "nodes": {"tall_block": {"translate": [[0, 0, 0], [0.1, 0, 0]]}}}))
    scenes = FrameScenes(spec, str(tmp_path))
    doc = json.loads(open(scenes.scene_for(0.5, 1)).read())
    camera = next(n for n in doc["nodes"] if "camera" in n)
    block = next(n for n in doc["nodes"] if n.get("name") == "tall_block")
    assert camera["translation"] == pytest.approx([0.1, 0.3, 0.8])
    assert block["translation"] == pytest.approx([0.05, 0, 0])
    assert (tmp_path / "cornell_box.bin").exists()  # the buffer travels with the per-frame glTF


def test_static_path_is_exactly_stable_and_a_moving_camera_is_not(tmp_path, lpv_binary):
    static = _write(tmp_path, {"scene": "cornell_box", "frames": 2, "width": 64, "height": 48, "image": "full"},
                    "static.json")
    moving = _write(tmp_path, {"scene": "cornell_box", "frames": 3, "width": 64, "height": 48, "image": "full",
                               "camera": {"position": [[-0.05, 0.273, 0.8], [0.05, 0.273, 0.8]],
                                          "target": [[-0.05, 0.273, -0.5], [0.05, 0.273, -0.5]]}},
                    "moving.json")
    result = run_lpvlab("stability", static, moving, "--binary", lpv_binary, "--out", tmp_path / "out")
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    still = report["paths"]["static"]["variants"]["default"]
    assert still["status"] == "ok" and list(still["images"]) == ["full"]
    assert still["images"]["full"]["diff_p95"] == 0.0 and still["images"]["full"]["flip_mean"] == 0.0
    move = report["paths"]["moving"]["variants"]["default"]["images"]["full"]
    assert move["pairs"] == 2 and move["diff_p95"] > 0.0 and 0.0 < move["flip_mean"] < 1.0
    table = run_lpvlab("stability", static, "--binary", lpv_binary, "--table")
    assert table.returncode == 0 and "static" in table.stdout


def test_indirect_aov_is_compared_too_when_the_renderer_has_it(tmp_path, lpv_binary):
    from lpvlab.sweep import renderer_capabilities

    assert "indirect" in renderer_capabilities(lpv_binary)["aovs"]
    path = _write(tmp_path, {"scene": "cornell_box", "frames": 2, "width": 64, "height": 48,
                             "variants": {"lpv": {"gi.method": "lpv"}}}, "both.json")
    report = json.loads(run_lpvlab("stability", path, "--binary", lpv_binary).stdout)
    result = report["paths"]["both"]["variants"]["lpv"]
    assert set(result["images"]) == {"indirect", "full"}
    # Nothing moves, and the LPV is deterministic: both images repeat exactly.
    assert result["images"]["indirect"]["diff_p95"] == 0.0 and result["images"]["full"]["flip_max"] == 0.0
    assert result["mean_luminance_full"] > 0.0


def test_renderer_errors_mark_the_variant_failed(tmp_path, lpv_binary):
    path = _write(tmp_path, {"scene": "cornell_box", "frames": 2, "width": 32, "height": 24, "image": "full",
                             "variants": {"bad": {"no_such.key": 1}}})
    report = json.loads(run_lpvlab("stability", path, "--binary", lpv_binary).stdout)
    bad = report["paths"]["p"]["variants"]["bad"]
    assert bad["status"] == "failed" and "no_such.key" in bad["message"]


def test_committed_paths_load():
    import glob
    import os

    files = sorted(glob.glob(os.path.join(REPO_ROOT, "configs", "paths", "*.json")))
    assert len(files) >= 4
    for f in files:
        spec = load_path(f)
        assert spec["variants"]


def test_bad_cli_input(tmp_path):
    assert_one_line_error(run_lpvlab("stability", tmp_path / "none.json"), "file not found")
    assert_one_line_error(run_lpvlab("stability", tmp_path), "no path files")
