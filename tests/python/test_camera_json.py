import json
import math

import numpy as np
import pytest

from lpvlab.camera_json import load_camera_json
from lpvlab.errors import ToolkitError
from lpvlab.mitsuba_scene import look_at_from_world_from_view


def _write(tmp_path, doc):
    path = tmp_path / "stats.json"
    path.write_text(json.dumps(doc))
    return path


def test_camera_and_lights_are_read_column_major(tmp_path):
    # Column-major: the last four numbers are the translation column.
    doc = {"camera": {"worldFromView": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 4, 5, 1], "yfov": 0.5},
           "lights": [{"type": "spot", "intensity": 2, "position": [0, 1, 0], "direction": [0, -2, 0],
                       "innerConeAngle": 0.1, "outerConeAngle": 0.2}, {"type": 0, "direction": [0, 0, -1]}]}
    camera, lights = load_camera_json(_write(tmp_path, doc))
    np.testing.assert_array_equal(camera.world_from_view[:3, 3], [3, 4, 5])
    assert camera.znear == 0.05 and camera.zfar == 0.0
    origin, target, up = look_at_from_world_from_view(camera.world_from_view)
    np.testing.assert_allclose(target - origin, [0, 0, -1])  # looks down -Z
    np.testing.assert_allclose(up, [0, 1, 0])
    assert lights[0].type == "spot" and lights[0].direction == (0.0, -1.0, 0.0)  # normalised
    assert lights[1].type == "directional" and lights[1].outer_cone == pytest.approx(math.pi / 4)


@pytest.mark.parametrize("doc,needle", [
    ({"camera": {"worldFromView": [1, 0, 0], "yfov": 0.5}}, "worldFromView"),
    ({"camera": {"worldFromView": [1] * 16}}, "yfov"),
    ({"camera": {"worldFromView": [1] * 16, "yfov": 4.0}}, "yfov"),
    ({"lights": [{"type": "area"}]}, "lights[0].type"),
    ({"lights": [{"type": "point", "intensity": "bright"}]}, "intensity"),
])
def test_bad_keys_are_named(tmp_path, doc, needle):
    with pytest.raises(ToolkitError) as info:
        load_camera_json(_write(tmp_path, doc))
    assert needle in str(info.value) and "stats.json" in str(info.value)
