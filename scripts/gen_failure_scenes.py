#!/usr/bin/env python3
"""Writes the failure-case scenes into scenes/ (or into the folder given as the one argument):

  leak_wall.gltf/.bin           two rooms split by a 2 cm wall, a spot light in the left room only:
                                any light on the right room's side is leakage through the wall
  offscreen_occluder.gltf/.bin  a sunlit red block just outside the left edge of the view, next to
                                the visible floor: its bounce and its occlusion are invisible to
                                screen-space methods
  cascade_span.gltf/.bin        a 48 m street seen from one end: the view crosses the borders of
                                every nested LPV cascade
  far_light.gltf/.bin           a closed 24 m hall lit down its far half only: the indirect light
                                near the camera has to travel 5 to 20 m through the volume
  open_plane.gltf/.bin          a sunlit 40 m grey ground plane alone: its true indirect light is
                                zero, so any indirect light is LPV self-illumination
  plane_wall.gltf/.bin          the same ground plane with one sunlit red wall: red bleeding on the
                                ground has to stay near the wall and fade within a few metres
  street_canyon.gltf/.bin       a 36 m street between two rows of 10 to 15 m high buildings, one
                                facade and a strip of the street sunlit, seen at eye height

Each scene is small, has one camera (aspect 4:3, the size the references are rendered at) and
KHR_lights_punctual lights. Python 3 standard library only; the output is deterministic
(byte-identical on every run). Conventions as in scripts/gen_scenes.py, whose glTF helpers are
reused here.
"""

import math
import os
import sys

sys.dont_write_bytecode = True  # keep scripts/ free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gen_scenes import GltfBuilder, box_node, look_rotation, quad_mesh, sub, sun_node, unit_cube_mesh  # noqa: E402

GENERATOR = "scripts/gen_failure_scenes.py"
ASPECT = 4.0 / 3.0


def _spot(builder, name, position, target, intensity, inner_deg, outer_deg, color=(1.0, 1.0, 1.0)):
    light = builder.add_light({"name": name, "type": "spot", "color": list(color), "intensity": intensity,
                               "spot": {"innerConeAngle": round(math.radians(inner_deg), 9),
                                        "outerConeAngle": round(math.radians(outer_deg), 9)}})
    up = (0.0, 0.0, -1.0) if abs(target[0] - position[0]) + abs(target[2] - position[2]) < 1e-9 else (0.0, 1.0, 0.0)
    return builder.add_node({"name": name, "translation": list(position),
                             "rotation": look_rotation(sub(target, position), up=up),
                             "extensions": {"KHR_lights_punctual": {"light": light}}})


def _camera(builder, eye, target, yfov_deg, znear, zfar):
    camera = builder.add_camera("view", math.radians(yfov_deg), ASPECT, znear, zfar)
    return builder.add_node({"name": "camera", "camera": camera, "translation": list(eye),
                             "rotation": look_rotation(sub(target, eye))})


def _room_quads(lo, hi, skip=()):
    """Inward-facing quads of the box [lo, hi]; skip names faces left open (e.g. 'front' = +Z)."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    faces = {
        "floor": [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)],
        "ceiling": [(x0, y1, z0), (x1, y1, z0), (x1, y1, z1), (x0, y1, z1)],
        "back": [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0)],
        "front": [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)],
        "left": [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)],
        "right": [(x1, y0, z0), (x1, y0, z1), (x1, y1, z1), (x1, y1, z0)],
    }
    inside = tuple(0.5 * (a + b) for a, b in zip(lo, hi))
    return [(tuple(corners), inside) for name, corners in faces.items() if name not in skip]


def leak_wall(out_dir):
    # Two 1 m rooms side by side (x in [-1.01, -0.01] and [0.01, 1.01]), open towards the camera
    # (+Z) like the Cornell box, separated by a 2 cm wall: far thinner than an LPV cell. Only the
    # left room has a light; with no environment light the right room is black in the reference.
    b = GltfBuilder(GENERATOR)
    white = b.add_material("white", (0.75, 0.75, 0.75, 1.0))
    orange = b.add_material("orange", (0.8, 0.4, 0.1, 1.0))
    nodes = []
    for name, lo, hi, material in (("left_room", (-1.01, 0.0, -1.0), (-0.01, 1.0, 0.0), orange),
                                   ("right_room", (0.01, 0.0, -1.0), (1.01, 1.0, 0.0), white)):
        # The shared wall is drawn by the divider box below, so each room skips its inner side.
        inner = "right" if name == "left_room" else "left"
        mesh = quad_mesh(b, name, _room_quads(lo, hi, skip=("front", inner)), material, +1)
        nodes.append(b.add_node({"name": name, "mesh": mesh}))
    divider = unit_cube_mesh(b, "divider_cube", white)
    nodes.append(box_node(b, "divider", divider, (-0.01, 0.0, -1.0), (0.01, 1.0, 0.0)))
    nodes.append(_spot(b, "left_spot", (-0.51, 0.95, -0.5), (-0.51, 0.0, -0.5), 4.0, 55.0, 70.0,
                       color=(1.0, 0.9, 0.8)))
    nodes.append(_camera(b, (0.0, 0.5, 2.2), (0.0, 0.5, -0.5), 40.0, 0.05, 20.0))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "leak_wall.gltf"), "leak_wall.bin")


def offscreen_occluder(out_dir):
    # Camera at (0, 1.2, 3) looking down -Z with a 45 degree vertical field of view: at 4:3 the
    # left edge of the view is x = -0.5523 * depth. The red block spans depths 1.5 .. 2.5 and
    # x in [-2.3, -1.5]: at its nearest far corner (depth 2.5) the edge is at x = -1.38, so all of
    # it stays off screen while its bounce (and occlusion) falls on the visible floor.
    b = GltfBuilder(GENERATOR)
    ground = b.add_material("ground", (0.7, 0.7, 0.7, 1.0))
    wall = b.add_material("back_wall", (0.7, 0.7, 0.7, 1.0))
    red = b.add_material("red", (0.85, 0.08, 0.05, 1.0))
    floor = quad_mesh(b, "floor", [(((-4.0, 0.0, -4.0), (4.0, 0.0, -4.0), (4.0, 0.0, 4.0), (-4.0, 0.0, 4.0)),
                                    (0.0, 1.0, 0.0))], ground, +1)
    back = quad_mesh(b, "back_wall", [(((-4.0, 0.0, -4.0), (4.0, 0.0, -4.0), (4.0, 3.0, -4.0), (-4.0, 3.0, -4.0)),
                                       (0.0, 1.0, 0.0))], wall, +1)
    red_cube = unit_cube_mesh(b, "red_cube", red)
    nodes = [b.add_node({"name": "floor", "mesh": floor}), b.add_node({"name": "back_wall", "mesh": back}),
             box_node(b, "offscreen_block", red_cube, (-2.3, 0.0, 0.5), (-1.5, 2.0, 1.5))]
    # Sun low in the east-south-east: it lights the back wall and the block's +X face, which looks
    # at the visible floor.
    nodes.append(sun_node(b, 30.0, 70.0, 3.0))
    nodes.append(_camera(b, (0.0, 1.2, 3.0), (0.0, 0.6, -2.0), 45.0, 0.05, 30.0))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "offscreen_occluder.gltf"), "offscreen_occluder.bin")


def cascade_span(out_dir):
    # A street 8 m wide and 48 m long seen from its south end at eye height: the view crosses
    # every cascade border of a nested LPV centred on the camera. Coloured walls on both sides and
    # blocks every 6 m give indirect light (and its seams) at every distance.
    b = GltfBuilder(GENERATOR)
    ground = b.add_material("ground", (0.55, 0.52, 0.48, 1.0))
    red = b.add_material("red_wall", (0.7, 0.1, 0.08, 1.0))
    blue = b.add_material("blue_wall", (0.15, 0.25, 0.7, 1.0))
    grey = b.add_material("block", (0.75, 0.75, 0.72, 1.0))
    street = quad_mesh(b, "street", [(((-4.0, 0.0, -44.0), (4.0, 0.0, -44.0), (4.0, 0.0, 4.0), (-4.0, 0.0, 4.0)),
                                      (0.0, 1.0, 0.0))], ground, +1)
    nodes = [b.add_node({"name": "street", "mesh": street})]
    red_cube, blue_cube, grey_cube = (unit_cube_mesh(b, n, m) for n, m in
                                      (("red_cube", red), ("blue_cube", blue), ("grey_cube", grey)))
    nodes.append(box_node(b, "west_wall", red_cube, (-4.4, 0.0, -44.0), (-4.0, 5.0, 4.0)))
    nodes.append(box_node(b, "east_wall", blue_cube, (4.0, 0.0, -44.0), (4.4, 5.0, 4.0)))
    for i in range(7):
        z = -2.0 - 6.0 * i
        x = -1.8 if i % 2 == 0 else 1.8
        nodes.append(box_node(b, "block_%d" % i, grey_cube, (x - 0.6, 0.0, z - 0.6), (x + 0.6, 1.2, z + 0.6)))
    # Sun high in the east: the west (red) wall is lit, the blue wall only indirectly.
    nodes.append(sun_node(b, 60.0, 80.0, 3.0))
    nodes.append(_camera(b, (0.0, 1.7, 3.0), (0.0, 1.0, -20.0), 50.0, 0.1, 100.0))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "cascade_span.gltf"), "cascade_span.bin")


def far_light(out_dir):
    # A closed hall 3 m wide, 3 m high, 24 m long. A wide spot in the middle shines down the far
    # (north) half only; the near half around the camera at the south end is lit only by light
    # that has bounced 5 to 20 m down the hall: beyond a fixed number of propagation steps of a
    # fine volume. The lit half is large so that the path-traced reference converges in minutes.
    b = GltfBuilder(GENERATOR)
    white = b.add_material("white", (0.75, 0.75, 0.75, 1.0))
    yellow = b.add_material("end_wall", (0.85, 0.75, 0.3, 1.0))
    hall = quad_mesh(b, "hall", _room_quads((-1.5, 0.0, -12.0), (1.5, 3.0, 12.0), skip=("back",)), white, +1)
    end = quad_mesh(b, "end_wall", [(((-1.5, 0.0, -12.0), (1.5, 0.0, -12.0), (1.5, 3.0, -12.0), (-1.5, 3.0, -12.0)),
                                     (0.0, 1.5, 0.0))], yellow, +1)
    nodes = [b.add_node({"name": "hall", "mesh": hall}), b.add_node({"name": "end_wall", "mesh": end})]
    nodes.append(_spot(b, "far_spot", (0.0, 2.0, -2.0), (0.0, 1.2, -12.0), 40.0, 50.0, 65.0))
    nodes.append(_camera(b, (0.0, 1.6, 11.0), (0.0, 1.4, -12.0), 50.0, 0.1, 60.0))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "far_light.gltf"), "far_light.bin")


def _ground(builder, material, x0=-20.0, x1=20.0, z0=-20.0, z1=20.0):
    """Ground quad at y = 0 over [x0, x1] x [z0, z1], facing up (default 40 x 40 m about the origin)."""
    quad = ((x0, 0.0, z0), (x1, 0.0, z0), (x1, 0.0, z1), (x0, 0.0, z1))
    return builder.add_node({"name": "ground", "mesh": quad_mesh(builder, "ground", [(quad, (0.0, 1.0, 0.0))],
                                                                 material, +1)})


def open_plane(out_dir):
    """Tests LPV self-illumination: a lone sunlit plane has no true indirect light at all."""
    # A 40 x 40 m plane of albedo 0.6; the camera 2.5 m up, pitched about 40 degrees down at the
    # plane's centre, so the plane fills the whole view (its far edge is 23 m away, off screen).
    b = GltfBuilder(GENERATOR)
    grey = b.add_material("ground", (0.6, 0.6, 0.6, 1.0))
    nodes = [_ground(b, grey)]
    nodes.append(sun_node(b, 50.0, 135.0, 3.0))
    nodes.append(_camera(b, (0.0, 2.5, 3.0), (0.0, 0.0, 0.0), 50.0, 0.05, 60.0))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "open_plane.gltf"), "open_plane.bin")


def plane_wall(out_dir):
    """Tests colour bleeding range: red bounce from one sunlit wall onto open ground, fading within metres."""
    # The open_plane ground with a red wall 6 m long, 3 m high, 20 cm thick, its front face at
    # z = 0 facing +Z. The sun is high in front of it (south-south-east), so the front face and
    # the ground before it are lit and the wall's shadow falls behind it; the raised camera, off to
    # one side, sees the front face and the ground in front of and beside the wall.
    b = GltfBuilder(GENERATOR)
    grey = b.add_material("ground", (0.6, 0.6, 0.6, 1.0))
    red = b.add_material("red_wall", (0.8, 0.1, 0.08, 1.0))
    nodes = [_ground(b, grey)]
    red_cube = unit_cube_mesh(b, "red_cube", red)
    nodes.append(box_node(b, "wall", red_cube, (-3.0, 0.0, -0.2), (3.0, 3.0, 0.0)))
    nodes.append(sun_node(b, 45.0, 20.0, 3.0))
    nodes.append(_camera(b, (3.5, 3.2, 8.5), (0.0, 0.6, 0.5), 50.0, 0.05, 60.0))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "plane_wall.gltf"), "plane_wall.bin")


def street_canyon(out_dir):
    """Tests multi-bounce light in a deep street canyon: one sunlit facade lights the shaded side and floor."""
    # A street 8 m wide (x in [-4, 4]) and 36 m long (z in [-32, 4]) between two rows of three
    # 12 m long, 8 m deep buildings: light grey ones on the west, 10 to 11 m high, beige ones on
    # the east, 12.5 to 15 m high. The sun, 62 degrees up in the west-north-west (azimuth 250: -X
    # and a little -Z, ahead of the camera on its left), lights the east row's street facade and a
    # strip about 3 m wide along the east side of the street; the west row casts the rest of the
    # street into shadow. The camera stands in the street at 1.7 m, looking north along it.
    b = GltfBuilder(GENERATOR)
    ground = b.add_material("ground", (0.5, 0.5, 0.48, 1.0))
    grey = b.add_material("west_facade", (0.72, 0.72, 0.7, 1.0))
    beige = b.add_material("east_facade", (0.78, 0.66, 0.5, 1.0))
    nodes = [_ground(b, ground, -24.0, 24.0, -40.0, 12.0)]  # street and 8 m past each end
    grey_cube, beige_cube = unit_cube_mesh(b, "grey_cube", grey), unit_cube_mesh(b, "beige_cube", beige)
    for i, (west_height, east_height) in enumerate(((10.0, 14.0), (11.0, 12.5), (10.5, 15.0))):
        z1 = 4.0 - 12.0 * i
        nodes.append(box_node(b, "west_%d" % i, grey_cube, (-12.0, 0.0, z1 - 12.0), (-4.0, west_height, z1)))
        nodes.append(box_node(b, "east_%d" % i, beige_cube, (4.0, 0.0, z1 - 12.0), (12.0, east_height, z1)))
    nodes.append(sun_node(b, 62.0, 250.0, 3.0))
    nodes.append(_camera(b, (-1.0, 1.7, 2.0), (0.5, 3.0, -30.0), 55.0, 0.1, 100.0))
    b.set_scene(nodes)
    b.write(os.path.join(out_dir, "street_canyon.gltf"), "street_canyon.bin")


SCENES = {"leak_wall": leak_wall, "offscreen_occluder": offscreen_occluder, "cascade_span": cascade_span,
          "far_light": far_light, "open_plane": open_plane, "plane_wall": plane_wall,
          "street_canyon": street_canyon}


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    # An optional folder argument writes elsewhere (the tests regenerate into a scratch folder).
    out_dir = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes")
    os.makedirs(out_dir, exist_ok=True)
    for write in SCENES.values():
        write(out_dir)


if __name__ == "__main__":
    main()
