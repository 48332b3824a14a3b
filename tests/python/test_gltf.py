import json
import math

import numpy as np
import pytest
from gltf_builder import GltfBuilder

from lpvlab.errors import ToolkitError
from lpvlab.gltf import load_scene, triangulate

TRIANGLE = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 0]], np.float32)


def _hierarchy_builder():
    """Parent: translation (1, 2, 3). Child: 90 degrees about +Z, uniform scale 2, holds the triangle."""
    b = GltfBuilder()
    mesh = b.mesh(TRIANGLE, np.array([0, 1, 2], np.uint16))
    s = math.sin(math.pi / 4)
    child = b.node(root=False, mesh=mesh, rotation=[0, 0, s, s], scale=[2, 2, 2])
    b.node(children=[child], translation=[1, 2, 3])
    return b


# By hand: scale 2 -> (2,0,0), (0,2,0), (0,0,0); rotate +90 about Z: (x, y) -> (-y, x)
# -> (0,2,0), (-2,0,0), (0,0,0); translate -> (1,4,3), (-1,2,3), (1,2,3).
EXPECTED_WORLD = np.array([[1, 4, 3], [-1, 2, 3], [1, 2, 3]], float)


@pytest.mark.parametrize("kind", ["data-uri", "bin", "glb"])
def test_triangle_positions_after_node_transforms(tmp_path, kind):
    path = _hierarchy_builder().write(tmp_path / ("t.glb" if kind == "glb" else "t.gltf"), kind)
    scene = load_scene(path)
    assert len(scene.meshes) == 1
    mesh = scene.meshes[0]
    np.testing.assert_allclose(mesh.positions[mesh.triangles[0]], EXPECTED_WORLD, atol=1e-6)
    assert mesh.normals is None and any("flat shading" in w for w in scene.warnings)


def test_matrix_node_and_mirroring_keeps_front_faces(tmp_path):
    b = GltfBuilder()
    mesh = b.mesh(TRIANGLE, np.array([0, 1, 2], np.uint32), normals=[[0, 0, 1]] * 3)
    # Column-major matrix mirroring x and translating by (0, 0, 5).
    b.node(mesh=mesh, matrix=[-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1])
    mesh = load_scene(b.write(tmp_path / "m.gltf")).meshes[0]
    p = mesh.positions[mesh.triangles[0]]
    assert sorted(map(tuple, p)) == sorted([(-1, 0, 5), (0, 1, 5), (0, 0, 5)])
    # The object-space triangle winds counter-clockwise about +Z; after the mirror the world
    # triangle must still wind about its (unchanged) normal +Z.
    assert np.cross(p[1] - p[0], p[2] - p[0])[2] > 0
    np.testing.assert_allclose(mesh.normals, [[0, 0, 1]] * 3)


def test_strip_and_fan_with_uint8_indices_and_byte_stride(tmp_path):
    square = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], np.float32)
    b = GltfBuilder()
    strip = b.mesh(square, np.array([0, 1, 2, 3], np.uint8), mode=5, stride_padding=4)
    fan = b.mesh(square, np.array([0, 1, 3, 2], np.uint8), mode=6)
    b.node(mesh=strip)
    b.node(mesh=fan, translation=[10, 0, 0])
    scene = load_scene(b.write(tmp_path / "s.gltf"))
    strip_mesh, fan_mesh = scene.meshes
    np.testing.assert_array_equal(strip_mesh.positions[:, :2], square[:, :2])  # byteStride skipped the padding
    np.testing.assert_array_equal(strip_mesh.triangles, [[0, 1, 2], [1, 3, 2]])
    np.testing.assert_array_equal(fan_mesh.triangles, [[1, 3, 0], [3, 2, 0]])
    for mesh in scene.meshes:  # both cover the unit square facing +Z
        for tri in mesh.positions[mesh.triangles]:
            assert np.cross(tri[1] - tri[0], tri[2] - tri[0])[2] == pytest.approx(1.0)


def test_triangulate_drops_degenerate_strip_triangles():
    # Spec: triangle i = (v_i, v_{i+1+i%2}, v_{i+2-i%2}). For 0,1,2,2,3,4: i=0 (0,1,2); i=1 (1,2,2) and
    # i=2 (2,2,3) are degenerate; i=3 is odd: (v3, v5, v4) = (2, 4, 3).
    np.testing.assert_array_equal(triangulate(np.array([0, 1, 2, 2, 3, 4]), 5), [[0, 1, 2], [2, 4, 3]])


def test_camera_and_lights_follow_their_nodes(tmp_path):
    b = _hierarchy_builder()
    s = math.sin(math.pi / 4)
    b.node(camera=b.camera(0.7, 0.1, 50.0), translation=[0, 1, 5])
    # Rotated -90 degrees about X: local -Z (forward) becomes world -Y (pointing down).
    b.node(translation=[0, 3, 0], rotation=[-s, 0, 0, s],
           extensions={"KHR_lights_punctual": {"light": b.light(type="spot", intensity=7.0, color=[1, 0.5, 0.25],
                                                                spot={"innerConeAngle": 0.2,
                                                                      "outerConeAngle": 0.4})}})
    scene = load_scene(b.write(tmp_path / "c.gltf"))
    camera = scene.cameras[0]
    assert camera.yfov == pytest.approx(0.7) and camera.znear == pytest.approx(0.1)
    np.testing.assert_allclose(camera.world_from_view[:3, 3], [0, 1, 5])
    light = scene.lights[0]
    assert light.type == "spot" and light.intensity == 7.0
    np.testing.assert_allclose(light.position, [0, 3, 0], atol=1e-12)
    np.testing.assert_allclose(light.direction, [0, -1, 0], atol=1e-12)
    assert (light.inner_cone, light.outer_cone) == (0.2, 0.4)


def test_missing_buffer_file_names_the_file(tmp_path):
    path = _hierarchy_builder().write(tmp_path / "t.gltf", "bin")
    (tmp_path / "t.bin").unlink()
    with pytest.raises(ToolkitError, match="t.bin"):
        load_scene(path)


def test_out_of_range_index_and_nan_positions_are_errors(tmp_path):
    b = GltfBuilder()
    b.node(mesh=b.mesh(TRIANGLE, np.array([0, 1, 7], np.uint16)))
    with pytest.raises(ToolkitError, match="index out of range"):
        load_scene(b.write(tmp_path / "i.gltf"))
    b = GltfBuilder()
    bad = TRIANGLE.copy()
    bad[1, 1] = np.nan
    b.node(mesh=b.mesh(bad))
    with pytest.raises(ToolkitError, match="NaN"):
        load_scene(b.write(tmp_path / "n.gltf"))


def test_not_json_is_a_clear_error(tmp_path):
    path = tmp_path / "x.gltf"
    path.write_text("{ not json")
    with pytest.raises(ToolkitError, match="x.gltf"):
        load_scene(path)
    path.write_text(json.dumps({"nodes": []}))
    with pytest.raises(ToolkitError, match="asset"):
        load_scene(path)
