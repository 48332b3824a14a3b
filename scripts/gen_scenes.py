#!/usr/bin/env python3
"""Writes the project's own test scenes into scenes/ (run from the repository root):

  cornell_box.gltf/.bin      the Cornell box (standard dimensions, metres), spot light, camera
  courtyard.gltf/.bin        an open ~30 m courtyard with a colonnade and a low directional sun
  textured_mask.gltf/.bin    a checker floor, an alpha-masked quad and a wall, spot light
  checker.png, leaf_mask.png its textures

Python 3 standard library only. The output is deterministic (byte-identical on every run).
Conventions: glTF 2.0, metres, +Y up, cameras and lights look down their local -Z,
KHR_lights_punctual intensities in candela (spot/point) and lux (directional).
The GltfBuilder and write_png helpers are reused by scripts/gen_test_data.py.
"""

import json
import math
import os
import struct
import zlib

FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


# ---------------------------------------------------------------- small vector helpers

def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def add(a, b): return tuple(x + y for x, y in zip(a, b))
def scale(a, s): return tuple(x * s for x in a)
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def normalize(a): return scale(a, 1.0 / math.sqrt(dot(a, a)))


def quat_from_basis(x, y, z):
    """Unit quaternion (x, y, z, w) of the rotation whose matrix has columns x, y, z."""
    m00, m11, m22 = x[0], y[1], z[2]
    trace = m00 + m11 + m22
    if trace > 0:
        s = 0.5 / math.sqrt(trace + 1.0)
        q = ((y[2] - z[1]) * s, (z[0] - x[2]) * s, (x[1] - y[0]) * s, 0.25 / s)
    elif m00 > m11 and m00 > m22:
        s = 2.0 * math.sqrt(1.0 + m00 - m11 - m22)
        q = (0.25 * s, (y[0] + x[1]) / s, (z[0] + x[2]) / s, (y[2] - z[1]) / s)
    elif m11 > m22:
        s = 2.0 * math.sqrt(1.0 + m11 - m00 - m22)
        q = ((y[0] + x[1]) / s, 0.25 * s, (z[1] + y[2]) / s, (z[0] - x[2]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m22 - m00 - m11)
        q = ((z[0] + x[2]) / s, (z[1] + y[2]) / s, 0.25 * s, (x[1] - y[0]) / s)
    return normalize(q)


def look_rotation(forward, up=(0.0, 1.0, 0.0)):
    """Rotation that turns local -Z into `forward` with local +Y as close to `up` as possible."""
    z = normalize(scale(forward, -1.0))
    x = normalize(cross(up, z))
    y = cross(z, x)
    return [round(c, 9) for c in quat_from_basis(x, y, z)]


# ---------------------------------------------------------------- PNG

def write_png(path, width, height, channels, pixel):
    """pixel(x, y) -> tuple of `channels` bytes; channels 3 (RGB) or 4 (RGBA)."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter type None
        for x in range(width):
            rows.extend(pixel(x, y))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    color_type = {3: 2, 4: 6}[channels]
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


# ---------------------------------------------------------------- glTF builder

class GltfBuilder:
    def __init__(self, generator):
        self.doc = {"asset": {"version": "2.0", "generator": generator}}
        self.bin = bytearray()

    def _list(self, key, item):
        items = self.doc.setdefault(key, [])
        items.append(item)
        return len(items) - 1

    def add_view(self, data, target=None, stride=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride is not None:
            view["byteStride"] = stride
        if target is not None:
            view["target"] = target
        self.bin.extend(data)
        return self._list("bufferViews", view)

    def add_accessor(self, view, component_type, count, kind, offset=0, normalized=False, minimum=None, maximum=None):
        accessor = {"bufferView": view, "componentType": component_type, "count": count, "type": kind}
        if offset:
            accessor["byteOffset"] = offset
        if normalized:
            accessor["normalized"] = True
        if minimum is not None:
            accessor["min"], accessor["max"] = minimum, maximum
        return self._list("accessors", accessor)

    def add_floats(self, values, kind, with_bounds=False):
        """values: list of tuples (VEC2/3/4) or floats (SCALAR)."""
        n = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[kind]
        flat = [float(c) for v in values for c in (v if n > 1 else (v,))]
        view = self.add_view(struct.pack("<%df" % len(flat), *flat), ARRAY_BUFFER)
        minimum = maximum = None
        if with_bounds:
            # min/max must match the stored (float32) values exactly
            stored = struct.unpack("<%df" % len(flat), struct.pack("<%df" % len(flat), *flat))
            minimum = [min(stored[i::n]) for i in range(n)]
            maximum = [max(stored[i::n]) for i in range(n)]
        return self.add_accessor(view, FLOAT, len(values), kind, minimum=minimum, maximum=maximum)

    def add_indices(self, indices, component_type=USHORT):
        fmt = {UBYTE: "B", USHORT: "H", UINT: "I"}[component_type]
        view = self.add_view(struct.pack("<%d%s" % (len(indices), fmt), *indices), ELEMENT_ARRAY_BUFFER)
        return self.add_accessor(view, component_type, len(indices), "SCALAR")

    def add_material(self, name, color, metallic=0.0, roughness=1.0, **extra):
        material = {"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": [round(c, 6) for c in color], "metallicFactor": metallic, "roughnessFactor": roughness}}
        texture = extra.pop("base_color_texture", None)
        if texture is not None:
            material["pbrMetallicRoughness"]["baseColorTexture"] = {"index": texture}
        material.update(extra)
        return self._list("materials", material)

    def add_texture(self, uri, sampler):
        image = self._list("images", {"uri": uri})
        sampler_index = self._list("samplers", sampler)
        return self._list("textures", {"sampler": sampler_index, "source": image})

    def add_mesh(self, name, primitives):
        return self._list("meshes", {"name": name, "primitives": primitives})

    def add_node(self, node):
        return self._list("nodes", node)

    def add_light(self, light):
        self.doc.setdefault("extensionsUsed", ["KHR_lights_punctual"])
        lights = self.doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {"lights": []})["lights"]
        lights.append(light)
        return len(lights) - 1

    def add_camera(self, name, yfov, aspect, znear, zfar):
        return self._list("cameras", {"name": name, "type": "perspective", "perspective": {
            "yfov": round(yfov, 9), "aspectRatio": round(aspect, 9), "znear": znear, "zfar": zfar}})

    def set_scene(self, nodes):
        self.doc["scenes"] = [{"nodes": nodes}]
        self.doc["scene"] = 0

    def write(self, gltf_path, bin_name=None, embed=False):
        """Writes .gltf with an external .bin (bin_name) or a base64 data URI (embed)."""
        import base64
        while len(self.bin) % 4:
            self.bin.append(0)
        doc = dict(self.doc)
        if embed:
            uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode("ascii")
        else:
            uri = bin_name
            with open(os.path.join(os.path.dirname(gltf_path), bin_name), "wb") as f:
                f.write(self.bin)
        doc["buffers"] = [{"byteLength": len(self.bin), "uri": uri}]
        with open(gltf_path, "w", newline="\n") as f:
            f.write(json.dumps(doc, indent=1) + "\n")

    def write_glb(self, glb_path):
        while len(self.bin) % 4:
            self.bin.append(0)
        doc = dict(self.doc)
        doc["buffers"] = [{"byteLength": len(self.bin)}]
        text = json.dumps(doc, separators=(",", ":")).encode("utf-8")
        text += b" " * (-len(text) % 4)
        body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(self.bin), 0x004E4942) + self.bin
        with open(glb_path, "wb") as f:
            f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


# ---------------------------------------------------------------- geometry helpers

def quad_mesh(builder, name, quads, material, facing, uvs=None):
    """quads: list of (4 corners, reference point). Each quad gets a flat normal pointing towards
    (facing = +1) or away from (facing = -1) its reference point and is wound counter-clockwise
    around that normal (glTF front face). uvs: optional list of 4 (u, v) per quad, per corner."""
    positions, normals, texcoords, indices = [], [], [], []
    for q, (corners, ref) in enumerate(quads):
        n = normalize(cross(sub(corners[1], corners[0]), sub(corners[2], corners[0])))
        centre = scale(add(add(corners[0], corners[1]), add(corners[2], corners[3])), 0.25)
        order = (0, 1, 2, 3)
        if dot(n, sub(ref, centre)) * facing < 0:  # wrong side: reverse the corner order
            order = (0, 3, 2, 1)
            n = scale(n, -1.0)
        corners = tuple(corners[i] for i in order)
        base = len(positions)
        positions.extend(corners)
        normals.extend([n] * 4)
        if uvs is not None:
            texcoords.extend(uvs[q][i] for i in order)
        indices.extend([base, base + 1, base + 2, base, base + 2, base + 3])
    attributes = {"POSITION": builder.add_floats(positions, "VEC3", with_bounds=True),
                  "NORMAL": builder.add_floats(normals, "VEC3")}
    if uvs is not None:
        attributes["TEXCOORD_0"] = builder.add_floats(texcoords, "VEC2")
    return builder.add_mesh(name, [{"attributes": attributes, "indices": builder.add_indices(indices),
                                    "material": material}])


def unit_cube_mesh(builder, name, material):
    """Cube [-0.5, 0.5]^3 with outward flat normals (placed and sized by node TRS)."""
    c = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    faces = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    return quad_mesh(builder, name, [(tuple(c[i] for i in f), (0.0, 0.0, 0.0)) for f in faces], material, -1)


def box_node(builder, name, mesh, lo, hi):
    centre = [round(0.5 * (a + b), 6) for a, b in zip(lo, hi)]
    size = [round(b - a, 6) for a, b in zip(lo, hi)]
    return builder.add_node({"name": name, "mesh": mesh, "translation": centre, "scale": size})


def sphere_primitive(builder, radius=1.0, rings=48, segments=96):
    """UV sphere around the origin with smooth (radial) normals, counter-clockwise from outside:
    a primitive without a material, whose accessors several meshes can share."""
    positions, normals, indices = [], [], []
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments + 1):
            phi = 2.0 * math.pi * j / segments
            n = (math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi))
            n = tuple(round(c, 7) for c in n)
            normals.append(n)
            positions.append(scale(n, radius))
    for i in range(rings):
        for j in range(segments):
            a, b = i * (segments + 1) + j, (i + 1) * (segments + 1) + j
            indices.extend([a, b, a + 1, a + 1, b, b + 1])
    attributes = {"POSITION": builder.add_floats(positions, "VEC3", with_bounds=True),
                  "NORMAL": builder.add_floats(normals, "VEC3")}
    return {"attributes": attributes, "indices": builder.add_indices(indices)}


def sun_node(builder, elevation_deg, azimuth_deg, illuminance, color=(1.0, 0.95, 0.85)):
    """Directional light node; azimuth 0 = towards +Z, 90 = towards +X (the direction the sun is in)."""
    el, az = math.radians(elevation_deg), math.radians(azimuth_deg)
    towards_sun = (math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az))
    light = builder.add_light({"name": "sun", "type": "directional", "color": list(color), "intensity": illuminance})
    return builder.add_node({"name": "sun", "translation": [round(c * 40.0, 6) for c in towards_sun],
                             "rotation": look_rotation(tuple(-c for c in towards_sun)),
                             "extensions": {"KHR_lights_punctual": {"light": light}}})


# ---------------------------------------------------------------- scenes

def cornell_box(out_dir):
    b = GltfBuilder("scripts/gen_scenes.py")
    # The measured Cornell box data (mm), turned 180 degrees about Y so that the camera looks
    # down -Z, then centred in x: X = 0.278 - x/1000, Y = y/1000, Z = -z/1000. The open side
    # is at Z = 0, the back wall at Z = -0.5592; the red wall is on the camera's left.
    def p(x, y, z): return (round(0.278 - x / 1000.0, 6), round(y / 1000.0, 6), round(-z / 1000.0, 6))
    inside = p(278, 274, 280)
    white = b.add_material("white", (0.73, 0.73, 0.73, 1.0))
    red = b.add_material("red", (0.63, 0.065, 0.05, 1.0))
    green = b.add_material("green", (0.14, 0.45, 0.09, 1.0))
    walls = [
        ("floor", white, [p(552.8, 0, 0), p(0, 0, 0), p(0, 0, 559.2), p(549.6, 0, 559.2)]),
        ("ceiling", white, [p(556, 548.8, 0), p(556, 548.8, 559.2), p(0, 548.8, 559.2), p(0, 548.8, 0)]),
        ("back_wall", white, [p(549.6, 0, 559.2), p(0, 0, 559.2), p(0, 548.8, 559.2), p(556, 548.8, 559.2)]),
        ("red_wall", red, [p(552.8, 0, 0), p(549.6, 0, 559.2), p(556, 548.8, 559.2), p(556, 548.8, 0)]),
        ("green_wall", green, [p(0, 0, 559.2), p(0, 0, 0), p(0, 548.8, 0), p(0, 548.8, 559.2)]),
    ]
    nodes = []
    for name, material, corners in walls:
        mesh = quad_mesh(b, name, [(tuple(corners), inside)], material, +1)
        nodes.append(b.add_node({"name": name, "mesh": mesh}))
    blocks = [
        ("short_block", 165, [(130, 65), (82, 225), (240, 272), (290, 114)]),
        ("tall_block", 330, [(423, 247), (265, 296), (314, 456), (472, 406)]),
    ]
    for name, height, footprint in blocks:
        centre = p(sum(x for x, _ in footprint) / 4, height / 2, sum(z for _, z in footprint) / 4)
        quads = [(tuple(p(x, height, z) for x, z in footprint), centre)]
        for i in range(4):
            (x0, z0), (x1, z1) = footprint[i], footprint[(i + 1) % 4]
            quads.append(((p(x0, 0, z0), p(x1, 0, z1), p(x1, height, z1), p(x0, height, z0)), centre))
        mesh = quad_mesh(b, name, quads, white, -1)
        nodes.append(b.add_node({"name": name, "mesh": mesh}))

    light = b.add_light({"name": "ceiling_spot", "type": "spot", "color": [1.0, 0.85, 0.7], "intensity": 3.0,
                         "spot": {"innerConeAngle": round(math.radians(50), 9),
                                  "outerConeAngle": round(math.radians(60), 9)}})
    nodes.append(b.add_node({"name": "ceiling_spot", "translation": [0.0, 0.5388, -0.2796],
                             "rotation": look_rotation((0.0, -1.0, 0.0), up=(0.0, 0.0, -1.0)),
                             "extensions": {"KHR_lights_punctual": {"light": light}}}))
    camera = b.add_camera("front", math.radians(39.3), 4.0 / 3.0, 0.05, 10.0)
    nodes.append(b.add_node({"name": "camera", "camera": camera, "translation": [0.0, 0.273, 0.8]}))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "cornell_box.gltf"), "cornell_box.bin")


def courtyard(out_dir):
    b = GltfBuilder("scripts/gen_scenes.py")
    ground_material = b.add_material("ground", (0.55, 0.52, 0.48, 1.0))
    wall_material = b.add_material("wall", (0.7, 0.7, 0.68, 1.0))
    column_material = b.add_material("column", (0.75, 0.73, 0.7, 1.0))
    red_material = b.add_material("red_wall", (0.7, 0.08, 0.06, 1.0))
    yellow_material = b.add_material("yellow_wall", (0.75, 0.65, 0.1, 1.0))
    half = 15.0
    ground = quad_mesh(b, "ground", [(((-half, 0.0, -half), (half, 0.0, -half), (half, 0.0, half), (-half, 0.0, half)),
                                      (0.0, 1.0, 0.0))], ground_material, +1)
    nodes = [b.add_node({"name": "ground", "mesh": ground})]
    wall_cube = unit_cube_mesh(b, "wall_cube", wall_material)
    column_cube = unit_cube_mesh(b, "column_cube", column_material)
    red_cube = unit_cube_mesh(b, "red_cube", red_material)
    yellow_cube = unit_cube_mesh(b, "yellow_cube", yellow_material)
    nodes += [
        box_node(b, "low_wall_north", wall_cube, (-half, 0.0, -half), (half, 1.0, -half + 0.4)),
        box_node(b, "low_wall_west", wall_cube, (-half, 0.0, -half + 0.4), (-half + 0.4, 1.0, half)),
        box_node(b, "red_wall_east", red_cube, (half - 0.4, 0.0, -12.0), (half, 4.0, 6.0)),
        box_node(b, "yellow_wall", yellow_cube, (-10.0, 0.0, -9.4), (-2.0, 3.5, -9.0)),
    ]
    for i in range(10):  # colonnade along x = 6, one column mesh shared by ten nodes
        z = -10.0 + 2.0 * i
        nodes.append(box_node(b, "column_%d" % i, column_cube, (5.75, 0.0, z - 0.25), (6.25, 4.0, z + 0.25)))
    nodes.append(box_node(b, "architrave", column_cube, (5.6, 4.0, -10.4), (6.4, 4.5, 8.4)))

    # Sun 35 degrees above the horizon in the south-east (+X, +Z): the column shadows fall
    # across the courtyard towards the north-west, in view of the raised camera, and the red
    # wall's inner face is lit only indirectly (a bounce for the LPV to carry).
    nodes.append(sun_node(b, 35.0, 45.0, 3.0))
    eye, target = (-12.0, 7.0, 12.0), (3.0, 0.0, -3.0)  # raised, so that the ground shadows show
    camera = b.add_camera("overlook", math.radians(55.0), 16.0 / 9.0, 0.1, 100.0)
    nodes.append(b.add_node({"name": "camera", "camera": camera, "translation": list(eye),
                             "rotation": look_rotation(sub(target, eye))}))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "courtyard.gltf"), "courtyard.bin")


def reflective_spheres(out_dir):
    """Four spheres under the environment alone (no ground): a mirror, two rough metals and a
    white diffuse sphere, far enough apart that each mostly reflects the sky. The scene for the
    environment's specular reflection against a path tracer lit by the same map
    (tests/data/references_sky/reflective_spheres)."""
    b = GltfBuilder("scripts/gen_scenes.py")
    spheres = [("mirror", (0.95, 0.95, 0.95, 1.0), 1.0, 0.0),
               ("gold_rough_0_3", (1.0, 0.78, 0.34, 1.0), 1.0, 0.3),
               ("copper_rough_0_6", (0.95, 0.64, 0.54, 1.0), 1.0, 0.6),
               ("white_diffuse", (0.8, 0.8, 0.8, 1.0), 0.0, 1.0)]
    nodes = []
    sphere = sphere_primitive(b)
    for i, (name, color, metallic, roughness) in enumerate(spheres):
        material = b.add_material(name, color, metallic=metallic, roughness=roughness)
        mesh = b.add_mesh(name, [dict(sphere, material=material)])
        nodes.append(b.add_node({"name": name, "mesh": mesh, "translation": [round(-4.125 + 2.75 * i, 6), 1.0, 0.0]}))
    # A dim sun from the map's own sun direction (55 degrees up, 30 degrees from +Z towards +X):
    # the path tracer wants a punctual light, and its direct light stays out of the indirect AOV.
    nodes.append(sun_node(b, 55.0, 30.0, 0.5, color=(1.0, 1.0, 1.0)))
    eye, target = (0.0, 1.5, 9.0), (0.0, 1.0, 0.0)
    camera = b.add_camera("front", math.radians(50.0), 4.0 / 3.0, 0.1, 100.0)
    nodes.append(b.add_node({"name": "camera", "camera": camera, "translation": list(eye),
                             "rotation": look_rotation(sub(target, eye))}))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "reflective_spheres.gltf"), "reflective_spheres.bin")


def checker_pixel(x, y):
    return (200, 200, 200) if ((x // 8) + (y // 8)) % 2 == 0 else (60, 60, 60)


def leaf_mask_pixel(x, y):
    """Green, opaque, with a round hole in the middle and two slots near the top and bottom."""
    hole = (x - 31.5) ** 2 + (y - 31.5) ** 2 < 14.0 ** 2
    slot = (4 <= y < 9 or 55 <= y < 60) and 8 <= x < 56
    return (60, 140, 50, 0 if hole or slot else 255)


def textured_mask(out_dir):
    write_png(os.path.join(out_dir, "checker.png"), 64, 64, 3, checker_pixel)
    write_png(os.path.join(out_dir, "leaf_mask.png"), 64, 64, 4, leaf_mask_pixel)
    b = GltfBuilder("scripts/gen_scenes.py")
    repeat = {"magFilter": 9728, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}
    clamp = {"magFilter": 9729, "minFilter": 9729, "wrapS": 33071, "wrapT": 33071}
    checker = b.add_texture("checker.png", repeat)
    leaf = b.add_texture("leaf_mask.png", clamp)
    floor_material = b.add_material("checker_floor", (1.0, 1.0, 1.0, 1.0), base_color_texture=checker)
    wall_material = b.add_material("back_wall", (0.8, 0.8, 0.8, 1.0))
    mask_material = b.add_material("leaf_mask", (1.0, 1.0, 1.0, 1.0), base_color_texture=leaf,
                                   alphaMode="MASK", alphaCutoff=0.5, doubleSided=True)
    floor = quad_mesh(b, "floor", [(((-3.0, 0.0, -3.0), (-3.0, 0.0, 3.0), (3.0, 0.0, 3.0), (3.0, 0.0, -3.0)),
                                    (0.0, 1.0, 0.0))], floor_material, +1,
                      uvs=[[(0.0, 0.0), (0.0, 4.0), (4.0, 4.0), (4.0, 0.0)]])
    wall = quad_mesh(b, "back_wall", [(((-3.0, 0.0, -2.5), (3.0, 0.0, -2.5), (3.0, 3.0, -2.5), (-3.0, 3.0, -2.5)),
                                       (0.0, 1.0, 0.0))], wall_material, +1)
    # glTF UV (0, 0) is the top-left of the image: the top corners get v = 0.
    mask = quad_mesh(b, "mask_quad", [(((-0.8, 0.3, 0.0), (0.8, 0.3, 0.0), (0.8, 1.9, 0.0), (-0.8, 1.9, 0.0)),
                                       (0.0, 1.0, 1.0))], mask_material, +1,
                     uvs=[[(0.0, 1.0), (1.0, 1.0), (1.0, 0.0), (0.0, 0.0)]])
    nodes = [b.add_node({"name": "floor", "mesh": floor}), b.add_node({"name": "back_wall", "mesh": wall}),
             b.add_node({"name": "mask_quad", "mesh": mask})]
    spot_position, spot_target = (1.5, 3.2, 3.0), (0.0, 0.6, -1.2)
    spot = b.add_light({"name": "spot", "type": "spot", "color": [1.0, 1.0, 1.0], "intensity": 60.0,
                        "spot": {"innerConeAngle": round(math.radians(30), 9),
                                 "outerConeAngle": round(math.radians(40), 9)}})
    nodes.append(b.add_node({"name": "spot", "translation": list(spot_position),
                             "rotation": look_rotation(sub(spot_target, spot_position)),
                             "extensions": {"KHR_lights_punctual": {"light": spot}}}))
    eye, target = (0.0, 1.5, 5.0), (0.0, 0.9, -1.0)
    camera = b.add_camera("front", math.radians(45.0), 16.0 / 9.0, 0.05, 50.0)
    nodes.append(b.add_node({"name": "camera", "camera": camera, "translation": list(eye),
                             "rotation": look_rotation(sub(target, eye))}))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "textured_mask.gltf"), "textured_mask.bin")


def main():
    out_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes")
    os.makedirs(out_dir, exist_ok=True)
    cornell_box(out_dir)
    courtyard(out_dir)
    textured_mask(out_dir)
    reflective_spheres(out_dir)


if __name__ == "__main__":
    main()
