#!/usr/bin/env python3
"""Writes the glTF loader's test fixtures into tests/data/gltf/ (run from the repository root).

Each fixture is tiny and tests one rule of src/scene/gltf_loader.h; tests/test_gltf_loader.cpp
states the expected result of each, derived from the values written here. Deterministic output.
"""

import json
import math
import os
import struct
import sys

sys.dont_write_bytecode = True  # keep scripts/ free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gen_scenes import (ARRAY_BUFFER, FLOAT, UBYTE, UINT, USHORT,  # noqa: E402
                        GltfBuilder, write_png)

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "gltf")
GENERATOR = "scripts/gen_test_data.py"

TRI_POSITIONS = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
TRI_NORMALS = [(0.0, 0.0, 1.0)] * 3
TRI_UVS = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]


def path(name):
    return os.path.join(OUT, name)


def triangle_mesh(b, material=None, normals=True, uvs=True, name="triangle"):
    attributes = {"POSITION": b.add_floats(TRI_POSITIONS, "VEC3", with_bounds=True)}
    if normals:
        attributes["NORMAL"] = b.add_floats(TRI_NORMALS, "VEC3")
    if uvs:
        attributes["TEXCOORD_0"] = b.add_floats(TRI_UVS, "VEC2")
    primitive = {"attributes": attributes, "indices": b.add_indices([0, 1, 2], USHORT)}
    if material is not None:
        primitive["material"] = material
    return b.add_mesh(name, [primitive])


def single_triangle(material=True):
    """The minimal valid scene: one triangle, one material, one node, one scene."""
    b = GltfBuilder(GENERATOR)
    m = b.add_material("red_plastic", (0.8, 0.2, 0.1, 1.0), metallic=0.25, roughness=0.6, doubleSided=True) \
        if material else None
    b.set_scene([b.add_node({"name": "tri", "mesh": triangle_mesh(b, m)})])
    return b


def write_json(name, doc):
    with open(path(name), "w", newline="\n") as f:
        f.write(json.dumps(doc, indent=1) + "\n")


def quad_with_indices(name, component_type):
    b = GltfBuilder(GENERATOR)
    positions = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (1.0, 1.0, 0.0)]
    attributes = {"POSITION": b.add_floats(positions, "VEC3", with_bounds=True),
                  "NORMAL": b.add_floats([(0.0, 0.0, 1.0)] * 4, "VEC3")}
    mesh = b.add_mesh("quad", [{"attributes": attributes, "indices": b.add_indices([0, 1, 2, 2, 1, 3], component_type)}])
    b.set_scene([b.add_node({"mesh": mesh})])
    b.write(path(name + ".gltf"), name + ".bin")


def interleaved():
    """Primitive 0: 4 vertices, stride 28 = position (12) + normal (12) + normalized ushort UV (4).
    Primitive 1: 3 vertices, stride 16 = position (12) + normalized ubyte UV (2) + padding (2)."""
    b = GltfBuilder(GENERATOR)
    quad = [((0, 0, 0), (0, 0, 1), (0, 0)), ((2, 0, 0), (0, 0, 1), (65535, 0)),
            ((2, 2, 0), (0, 0, 1), (65535, 65535)), ((0, 2, 0), (0, 0, 1), (13107, 65535))]
    data = b"".join(struct.pack("<3f3f2H", *p, *n, *uv) for p, n, uv in quad)
    view = b.add_view(data, ARRAY_BUFFER, stride=28)
    positions = b.add_accessor(view, FLOAT, 4, "VEC3", 0, minimum=[0.0, 0.0, 0.0], maximum=[2.0, 2.0, 0.0])
    normals = b.add_accessor(view, FLOAT, 4, "VEC3", 12)
    uvs = b.add_accessor(view, USHORT, 4, "VEC2", 24, normalized=True)
    tri = [((0, 0, 1), (0, 0)), ((1, 0, 1), (255, 51)), ((0, 1, 1), (51, 255))]
    data2 = b"".join(struct.pack("<3f2B2x", *p, *uv) for p, uv in tri)
    view2 = b.add_view(data2, ARRAY_BUFFER, stride=16)
    positions2 = b.add_accessor(view2, FLOAT, 3, "VEC3", 0, minimum=[0.0, 0.0, 1.0], maximum=[1.0, 1.0, 1.0])
    uvs2 = b.add_accessor(view2, UBYTE, 3, "VEC2", 12, normalized=True)
    mesh = b.add_mesh("interleaved", [
        {"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs},
         "indices": b.add_indices([0, 1, 2, 0, 2, 3])},
        {"attributes": {"POSITION": positions2, "TEXCOORD_0": uvs2}}])
    b.set_scene([b.add_node({"mesh": mesh})])
    b.write(path("interleaved.gltf"), "interleaved.bin")


def strip_and_fan():
    b = GltfBuilder(GENERATOR)
    strip = [(0.0, 1.0, 0.0), (0.0, 0.0, 0.0), (1.0, 1.0, 0.0), (1.0, 0.0, 0.0), (2.0, 1.0, 0.0)]
    mesh = b.add_mesh("strip", [{"attributes": {"POSITION": b.add_floats(strip, "VEC3", with_bounds=True),
                                                "NORMAL": b.add_floats([(0.0, 0.0, 1.0)] * 5, "VEC3")},
                                 "mode": 5}])  # no indices: 0..4 are generated
    b.set_scene([b.add_node({"mesh": mesh})])
    b.write(path("strip.gltf"), "strip.bin")

    b = GltfBuilder(GENERATOR)
    fan = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0), (-1.0, 1.0, 0.0)]
    mesh = b.add_mesh("fan", [{"attributes": {"POSITION": b.add_floats(fan, "VEC3", with_bounds=True),
                                              "NORMAL": b.add_floats([(0.0, 0.0, 1.0)] * 5, "VEC3")},
                               "indices": b.add_indices([0, 1, 2, 3, 4], UBYTE), "mode": 6}])
    b.set_scene([b.add_node({"mesh": mesh})])
    b.write(path("fan.gltf"), "fan.bin")


def points(with_triangles):
    b = GltfBuilder(GENERATOR)
    point_positions = b.add_floats([(5.0, 5.0, 5.0), (6.0, 5.0, 5.0), (5.0, 6.0, 5.0)], "VEC3", with_bounds=True)
    primitives = [{"attributes": {"POSITION": point_positions}, "mode": 0},
                  {"attributes": {"POSITION": point_positions}, "mode": 0}]
    if with_triangles:
        primitives.append({"attributes": {"POSITION": b.add_floats(TRI_POSITIONS, "VEC3", with_bounds=True),
                                          "NORMAL": b.add_floats(TRI_NORMALS, "VEC3")}})
    b.set_scene([b.add_node({"mesh": b.add_mesh("mixed", primitives)})])
    name = "points_and_triangles" if with_triangles else "points_only"
    b.write(path(name + ".gltf"), name + ".bin")


def points_and_lines():
    """A model made only of points and lines, with no camera and no lights (as the
    glTF-Asset-Generator's primitive-mode models are): a 9x9 grid of red POINTS in the z = 0
    plane (x, y in [-1, 1]), a green LINE_LOOP square around it (indexed, 4 vertices), blue
    LINES (two segments, the grid's diagonals) and a white LINE_STRIP zigzag at z = 0.5 with
    normals (+Z, so it is lit); the first three have no normals (drawn unlit)."""
    b = GltfBuilder(GENERATOR)
    red = b.add_material("red", (1.0, 0.0, 0.0, 1.0), metallic=0.0)
    green = b.add_material("green", (0.0, 1.0, 0.0, 1.0), metallic=0.0)
    blue = b.add_material("blue", (0.0, 0.0, 1.0, 1.0), metallic=0.0)
    white = b.add_material("white", (1.0, 1.0, 1.0, 1.0), metallic=0.0)
    grid = [(-1.0 + 0.25 * i, -1.0 + 0.25 * j, 0.0) for j in range(9) for i in range(9)]
    square = [(-1.2, -1.2, 0.0), (1.2, -1.2, 0.0), (1.2, 1.2, 0.0), (-1.2, 1.2, 0.0)]
    diagonals = [(-1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 1.0, 0.0), (1.0, -1.0, 0.0)]
    zigzag = [(-1.0 + 0.5 * i, 0.2 * (i % 2), 0.5) for i in range(5)]
    primitives = [
        {"attributes": {"POSITION": b.add_floats(grid, "VEC3", with_bounds=True)}, "mode": 0, "material": red},
        {"attributes": {"POSITION": b.add_floats(square, "VEC3", with_bounds=True)}, "mode": 2, "material": green,
         "indices": b.add_indices([0, 1, 2, 3], UBYTE)},
        {"attributes": {"POSITION": b.add_floats(diagonals, "VEC3", with_bounds=True)}, "mode": 1, "material": blue},
        {"attributes": {"POSITION": b.add_floats(zigzag, "VEC3", with_bounds=True),
                        "NORMAL": b.add_floats([(0.0, 0.0, 1.0)] * 5, "VEC3")}, "mode": 3, "material": white},
    ]
    b.set_scene([b.add_node({"mesh": b.add_mesh("points_and_lines", primitives)})])
    b.write(path("points_and_lines.gltf"), "points_and_lines.bin")


def no_normals():
    """Two triangles sharing the edge (0,0,0)-(1,0,0): one in the z = 0 plane (face normal +Z),
    one in the y = 0 plane (face normal +Y). Smooth normals would blend them at the shared edge."""
    b = GltfBuilder(GENERATOR)
    positions = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    mesh = b.add_mesh("roof", [{"attributes": {"POSITION": b.add_floats(positions, "VEC3", with_bounds=True)},
                                "indices": b.add_indices([0, 1, 2, 0, 3, 1])}])
    b.set_scene([b.add_node({"mesh": mesh})])
    b.write(path("no_normals.gltf"), "no_normals.bin")


def hierarchy():
    """parent (matrix: translate (1,2,3), uniform scale 2) with children: a mesh node
    (TRS: T (0,1,0), R 90 deg about +Z, S (1,1,3)), a camera at local (0,0,5), a spot light at
    local (1,0,0) rotated +90 deg about +X, and an orthographic camera (skipped).
    Roots beside it: a directional light (no transform) and a point light at (0,3,0)."""
    b = GltfBuilder(GENERATOR)
    mesh = triangle_mesh(b)
    s45 = math.sqrt(0.5)
    camera = b.add_camera("child_camera", 0.9, 1.5, 0.1, 100.0)
    ortho = len(b.doc["cameras"])
    b.doc["cameras"].append({"type": "orthographic", "orthographic": {"xmag": 1.0, "ymag": 1.0, "znear": 0.1,
                                                                        "zfar": 10.0}})
    spot = b.add_light({"name": "spot", "type": "spot", "color": [1.0, 1.0, 1.0], "intensity": 7.0, "range": 12.0,
                        "spot": {"innerConeAngle": 0.3, "outerConeAngle": 0.6}})
    sun = b.add_light({"name": "sun", "type": "directional", "intensity": 4.5})
    bulb = b.add_light({"name": "bulb", "type": "point", "color": [1.0, 0.5, 0.25], "intensity": 20.0, "range": 10.0})
    child = b.add_node({"name": "child", "mesh": mesh, "translation": [0.0, 1.0, 0.0],
                        "rotation": [0.0, 0.0, s45, s45], "scale": [1.0, 1.0, 3.0]})
    cam = b.add_node({"name": "camera", "camera": camera, "translation": [0.0, 0.0, 5.0]})
    light = b.add_node({"name": "spot", "translation": [1.0, 0.0, 0.0], "rotation": [s45, 0.0, 0.0, s45],
                        "extensions": {"KHR_lights_punctual": {"light": spot}}})
    ortho_node = b.add_node({"name": "ortho", "camera": ortho})
    parent = b.add_node({"name": "parent", "children": [child, cam, light, ortho_node],
                         "matrix": [2.0, 0, 0, 0, 0, 2.0, 0, 0, 0, 0, 2.0, 0, 1.0, 2.0, 3.0, 1.0]})
    sun_node = b.add_node({"name": "sun", "extensions": {"KHR_lights_punctual": {"light": sun}}})
    bulb_node = b.add_node({"name": "bulb", "translation": [0.0, 3.0, 0.0],
                            "extensions": {"KHR_lights_punctual": {"light": bulb}}})
    b.set_scene([parent, sun_node, bulb_node])
    b.write(path("hierarchy.gltf"), "hierarchy.bin")


def scene_selection():
    # Two scenes, "scene": 1 selects the second: only the node at x = 10 is drawn.
    b = GltfBuilder(GENERATOR)
    mesh = triangle_mesh(b)
    first = b.add_node({"name": "in_scene_0", "mesh": mesh})
    second = b.add_node({"name": "in_scene_1", "mesh": mesh, "translation": [10.0, 0.0, 0.0]})
    b.doc["scenes"] = [{"nodes": [first]}, {"nodes": [second]}]
    b.doc["scene"] = 1
    b.write(path("default_scene.gltf"), "default_scene.bin")

    # No scenes at all: every root node is drawn (root 0 with child 1, root 2); the one mesh is
    # instanced three times.
    b = GltfBuilder(GENERATOR)
    mesh = triangle_mesh(b)
    b.add_node({"name": "root_a", "mesh": mesh, "children": [1]})
    b.add_node({"name": "child_of_a", "mesh": mesh, "translation": [0.0, 0.0, -4.0]})
    b.add_node({"name": "root_b", "mesh": mesh, "translation": [3.0, 0.0, 0.0]})
    b.write(path("no_scene.gltf"), "no_scene.bin")


def textured():
    """Two triangles with the same positions; the second has its U axis mirrored. The material
    has a base-colour texture (2x2 PNG, CLAMP / MIRRORED / NEAREST) and a normal map (1x1 PNG),
    so the loader must compute tangents: +X with w = +1, then -X with w = -1."""
    texels = {(0, 0): (255, 0, 0, 255), (1, 0): (0, 255, 0, 255), (0, 1): (0, 0, 255, 255), (1, 1): (255, 255, 255, 128)}
    write_png(path("tex_2x2.png"), 2, 2, 4, lambda x, y: texels[(x, y)])
    write_png(path("normal_1x1.png"), 1, 1, 3, lambda x, y: (128, 128, 255))
    b = GltfBuilder(GENERATOR)
    base = b.add_texture("tex_2x2.png", {"magFilter": 9728, "wrapS": 33071, "wrapT": 33648})
    normal = b.add_texture("normal_1x1.png", {})
    material = b.add_material("textured", (1.0, 1.0, 1.0, 1.0), base_color_texture=base,
                              normalTexture={"index": normal, "scale": 0.5})
    positions = b.add_floats(TRI_POSITIONS, "VEC3", with_bounds=True)
    normals = b.add_floats(TRI_NORMALS, "VEC3")
    mesh = b.add_mesh("textured", [
        {"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": b.add_floats(TRI_UVS, "VEC2")},
         "material": material},
        {"attributes": {"POSITION": positions, "NORMAL": normals,
                        "TEXCOORD_0": b.add_floats([(0.0, 0.0), (-1.0, 0.0), (0.0, 1.0)], "VEC2")},
         "material": material}])
    b.set_scene([b.add_node({"mesh": mesh})])
    b.write(path("textured.gltf"), "textured.bin")


def image_fallbacks():
    b = single_triangle()
    b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    b.doc["images"] = [{"uri": "missing.png"}]
    b.doc["textures"] = [{"source": 0}]
    b.write(path("missing_texture.gltf"), "missing_texture.bin")

    with open(path("not_an_image.dds"), "wb") as f:
        f.write(b"DDS |" + bytes(range(64)))
    b = single_triangle()
    b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    b.doc["images"] = [{"uri": "not_an_image.dds", "mimeType": "image/vnd-ms.dds"}]
    b.doc["textures"] = [{"source": 0}]
    b.write(path("bad_image.gltf"), "bad_image.bin")


def invalid_files():
    with open(path("malformed.gltf"), "w", newline="\n") as f:
        f.write('{"asset": {"version": "2.0"}, "nodes": [{"mesh": 0}\n')

    b = single_triangle()
    b.doc["extensionsUsed"] = ["EXT_made_up_extension"]
    b.doc["extensionsRequired"] = ["EXT_made_up_extension"]
    b.write(path("unknown_extension.gltf"), "unknown_extension.bin")

    b = GltfBuilder(GENERATOR)
    mesh = b.add_mesh("bad_indices", [{"attributes": {"POSITION": b.add_floats(TRI_POSITIONS, "VEC3", True)},
                                       "indices": b.add_indices([0, 1, 7])}])
    b.set_scene([b.add_node({"mesh": mesh})])
    b.write(path("index_out_of_range.gltf"), "index_out_of_range.bin")

    b = single_triangle()
    b.write(path("missing_bin.gltf"), "missing_bin_tmp.bin")
    os.remove(path("missing_bin_tmp.bin"))
    with open(path("missing_bin.gltf")) as f:
        doc = json.load(f)
    doc["buffers"][0]["uri"] = "does_not_exist.bin"
    write_json("missing_bin.gltf", doc)

    # POSITION claims 100 vertices in a buffer view that holds 3.
    b = single_triangle()
    b.doc["accessors"][0]["count"] = 100
    b.write(path("oob_accessor.gltf"), "oob_accessor.bin")

    b = GltfBuilder(GENERATOR)
    mesh = b.add_mesh("nan", [{"attributes": {"POSITION": b.add_floats(
        [(0.0, 0.0, 0.0), (float("nan"), 0.0, 0.0), (0.0, 1.0, 0.0)], "VEC3")}}])
    b.set_scene([b.add_node({"mesh": mesh})])
    b.write(path("nan_position.gltf"), "nan_position.bin")

    b = single_triangle()
    view = b.add_view(struct.pack("<B3x3f", 1, 0.5, 0.5, 0.5))
    b.doc["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": view, "componentType": UBYTE},
                                       "values": {"bufferView": view, "byteOffset": 4}}
    b.write(path("sparse.gltf"), "sparse.bin")


def versions():
    for name, version, min_version in [("version3", "3.0", None), ("version_21", "2.1", None), ("minversion_21", "2.1", "2.1"),
                                       ("minversion_22", "2.2", "2.2")]:
        b = single_triangle()
        b.doc["asset"]["version"] = version
        if min_version:
            b.doc["asset"]["minVersion"] = min_version
        b.write(path(name + ".gltf"), name + ".bin")


def main():
    os.makedirs(OUT, exist_ok=True)
    single_triangle().write(path("triangle.gltf"), "triangle.bin")
    single_triangle().write_glb(path("triangle.glb"))
    single_triangle().write(path("triangle_embedded.gltf"), embed=True)
    interleaved()
    for name, component_type in [("indices_u8", UBYTE), ("indices_u16", USHORT), ("indices_u32", UINT)]:
        quad_with_indices(name, component_type)
    strip_and_fan()
    points(with_triangles=True)
    points(with_triangles=False)
    points_and_lines()
    no_normals()
    hierarchy()
    scene_selection()
    textured()
    image_fallbacks()
    invalid_files()
    versions()
    b = single_triangle()
    b.doc["materials"][0]["alphaMode"] = "BLEND"
    b.write(path("blend.gltf"), "blend.bin")
    b = single_triangle(material=False)
    b.write(path("no_material.gltf"), "no_material.bin")


if __name__ == "__main__":
    main()
