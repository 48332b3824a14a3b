"""Camera and lights the renderer actually used, read from its stats JSON (--camera-json).

The renderer fits a camera when the glTF has none and adds a default sun when it has no
lights; it writes what it used so that the reference can match it. Schema (extra keys
are ignored; "lights" is optional, and when present and non-empty it replaces the
glTF's lights):

    {
      "camera": {
        "worldFromView": [16 floats, column-major 4x4; the view looks down its -Z, +Y up],
        "yfov": radians (vertical field of view),
        "aspect": width / height (0 or absent = the image's),
        "znear": metres,
        "zfar": metres (0 or absent = infinite)
      },
      "lights": [
        {
          "type": "directional" | "spot" | "point"  (or 0 | 1 | 2 as in gpu_types.h),
          "color": [r, g, b] linear,
          "intensity": candela (point, spot) or lux (directional), read as W/sr and W/m^2,
          "position": [x, y, z] world (point, spot),
          "direction": [x, y, z] world, the direction the light shines (spot, directional),
          "innerConeAngle": radians, "outerConeAngle": radians (spot),
          "range": metres (0 or absent = unbounded)
        }
      ]
    }
"""

import json
import math
import os

import numpy as np

from .errors import ToolkitError, load_json_file
from .gltf import Camera, Light

_LIGHT_TYPES = {"directional": "directional", "spot": "spot", "point": "point", 0: "directional", 1: "spot",
                2: "point"}


def _vector(value, size, where):
    try:
        array = np.array(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise ToolkitError(f"{where} must be a list of {size} numbers") from None
    if array.size != size or not np.all(np.isfinite(array)):
        raise ToolkitError(f"{where} must be a list of {size} finite numbers")
    return array


def _number(desc, key, where, default=None):
    value = desc.get(key, default)
    if value is None:
        raise ToolkitError(f"{where}: missing key '{key}'")
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ToolkitError(f"{where}.{key} must be a finite number")
    return float(value)


def load_camera_json(path):
    """(Camera or None, list of Light or None) from a renderer stats JSON."""
    path = os.fspath(path)
    doc = load_json_file(path)
    if not isinstance(doc, dict):
        raise ToolkitError(f"{path}: top level must be an object")
    camera = None
    if "camera" in doc:
        desc = doc["camera"]
        where = f"{path}: camera"
        if not isinstance(desc, dict):
            raise ToolkitError(f"{where} must be an object")
        matrix = _vector(desc.get("worldFromView"), 16, f"{where}.worldFromView").reshape(4, 4).T
        yfov = _number(desc, "yfov", where)
        if not 0.0 < yfov < math.pi:
            raise ToolkitError(f"{where}.yfov must be in (0, pi) radians, got {yfov}")
        camera = Camera(matrix, yfov, _number(desc, "aspect", where, 0.0), _number(desc, "znear", where, 0.05),
                        _number(desc, "zfar", where, 0.0))
    lights = None
    if doc.get("lights"):
        if not isinstance(doc["lights"], list):
            raise ToolkitError(f"{path}: lights must be an array")
        lights = [_light(desc, f"{path}: lights[{i}]") for i, desc in enumerate(doc["lights"])]
    return camera, lights


def _light(desc, where):
    if not isinstance(desc, dict):
        raise ToolkitError(f"{where} must be an object")
    kind = _LIGHT_TYPES.get(desc.get("type"))
    if kind is None:
        raise ToolkitError(f"{where}.type must be directional, spot or point, got {desc.get('type')!r}")
    direction = _vector(desc.get("direction", [0.0, 0.0, -1.0]), 3, f"{where}.direction")
    if np.linalg.norm(direction) == 0.0:
        raise ToolkitError(f"{where}.direction must not be zero")
    return Light(kind, tuple(_vector(desc.get("color", [1.0, 1.0, 1.0]), 3, f"{where}.color")),
                 _number(desc, "intensity", where, 1.0),
                 tuple(_vector(desc.get("position", [0.0, 0.0, 0.0]), 3, f"{where}.position")),
                 tuple(direction / np.linalg.norm(direction)),
                 _number(desc, "innerConeAngle", where, 0.0), _number(desc, "outerConeAngle", where, math.pi / 4),
                 _number(desc, "range", where, 0.0))
