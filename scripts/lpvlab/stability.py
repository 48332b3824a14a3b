"""The `stability` subcommand: temporal stability along scripted camera, light and object paths.

A path file (configs/paths/*.json) animates one scene over N frames; every frame is rendered
by its own `lpv render` run, and consecutive frames are compared:
  diff_p50, diff_p95      percentiles of |Y_t - Y_(t-1)| over all pixels of all frame pairs
                          (Y = Rec. 709 luminance of the compared image, linear radiance)
  diff_p50_rel, _p95_rel  the same divided by the mean luminance of frame 0's full image
  flip_mean, flip_max     mean HDR-FLIP of frame t against frame t-1 (exposure range from frame 0's
                          full image), averaged and maximised over the pairs
Both the full frame and the renderer's indirect AOV (when it has one) are compared;
"image": "full" compares the full frame only.

Path file:
    {
      "description": "free text",
      "scene": "cornell_box",                 a name in scenes/ or a glTF path
      "frames": 8,                            at least 2
      "width": 320, "height": 240,            default 320x240
      "set": {"lpv.mode": "manual"},          fixed --set values
      "variants": {"snap": {}, "no_snap": {"some.key": false}},   each renders the whole path
      "camera": {"position": [[x, y, z], [x, y, z]], "target": [[...], [...]]},  from, to
      "nodes": {"tall_block": {"translate": [[0, 0, 0], [0.1, 0, 0]]},
                "sun": {"rotate_y_deg": [0, 2]}},
      "keys": {"sun.azimuth_deg": [30, 32]},  --set values interpolated from, to
      "image": "indirect" | "full"            default indirect (= indirect and full)
    }
Everything is linear in t = i / (frames - 1). The camera and nodes are moved by rewriting a
copy of the glTF per frame (the renderer has no camera or node override keys); "keys" go to
--set, so light paths can also use the renderer's sun.* keys on scenes without lights.
"""

import json
import math
import os
import shutil
import sys
import tempfile

import numpy as np

from . import exr
from .errors import ToolkitError, load_json_file
from .metrics import flip_exposure_range, flip_hdr
from .render_job import render, repo_relative, resolve
from .sweep import RESERVED_KEYS, _check_settings, _scene_entry, file_digest, renderer_capabilities
from .tonemap import luminance

# gi.method is an ordinary key here (variants compare methods); the frame size has its own keys.
RESERVED = {k: v for k, v in RESERVED_KEYS.items() if k != "gi.method"}
PATH_KEYS = ("description", "scene", "frames", "width", "height", "set", "variants", "camera", "nodes", "keys",
             "image")


def add_arguments(parser):
    parser.add_argument("paths", nargs="*", default=[os.path.join("configs", "paths")],
                        help="path files or folders of them (default configs/paths)")
    parser.add_argument("--binary", default=os.path.join("build", "lpv"), help="the renderer (default build/lpv)")
    parser.add_argument("--out", default=os.path.join("out", "stability"), help="output folder")
    parser.add_argument("--frames", type=int, help="override every path's frame count (quick runs)")
    parser.add_argument("--size", help="override every path's WIDTHxHEIGHT (quick runs)")
    parser.add_argument("--keep-frames", action="store_true", help="keep every frame's EXR under --out")
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")


# ---------------------------------------------------------------- path files

def _vec3_pair(path, where, value):
    ok = (isinstance(value, list) and len(value) == 2 and
          all(isinstance(v, list) and len(v) == 3 and all(isinstance(c, (int, float)) for c in v) for v in value))
    if not ok:
        raise ToolkitError(f"{path}: {where} must be [[x, y, z], [x, y, z]] (from, to)")
    return [np.array(v, dtype=np.float64) for v in value]


def _number_pair(path, where, value):
    if not (isinstance(value, list) and len(value) == 2 and all(isinstance(v, (int, float)) and
                                                                not isinstance(v, bool) for v in value)):
        raise ToolkitError(f"{path}: {where} must be [from, to] numbers")
    return [float(v) for v in value]


def load_path(path):
    path = os.fspath(path)
    doc = load_json_file(path)
    if not isinstance(doc, dict):
        raise ToolkitError(f"{path}: top level must be an object")
    unknown = [k for k in doc if k not in PATH_KEYS]
    if unknown:
        raise ToolkitError(f"{path}: unknown key '{unknown[0]}' (known: {', '.join(PATH_KEYS)})")
    if "scene" not in doc:
        raise ToolkitError(f"{path}: missing key 'scene'")
    name, scene = _scene_entry(path, "scene", doc["scene"])
    frames = doc.get("frames", 8)
    if isinstance(frames, bool) or not isinstance(frames, int) or frames < 2:
        raise ToolkitError(f"{path}: 'frames' must be an integer >= 2")
    fixed = doc.get("set", {})
    _check_settings(path, "set", fixed, lists=False, reserved=RESERVED)
    variants = doc.get("variants", {"default": {}})
    if not isinstance(variants, dict) or not variants:
        raise ToolkitError(f"{path}: 'variants' must be a non-empty object {{name: {{key: value}}}}")
    for vname, settings in variants.items():
        _check_settings(path, f"variants.{vname}", settings, lists=False, reserved=RESERVED)
    camera = doc.get("camera")
    if camera is not None:
        if not isinstance(camera, dict) or set(camera) - {"position", "target"} or "position" not in camera:
            raise ToolkitError(f"{path}: 'camera' must have 'position' and optional 'target' [from, to] pairs")
        camera = {k: _vec3_pair(path, f"camera.{k}", v) for k, v in camera.items()}
    nodes = doc.get("nodes", {})
    if not isinstance(nodes, dict):
        raise ToolkitError(f"{path}: 'nodes' must be an object {{node name: motion}}")
    motions = {}
    for node, motion in nodes.items():
        if not isinstance(motion, dict) or not motion or set(motion) - {"translate", "rotate_y_deg"}:
            raise ToolkitError(f"{path}: nodes.{node} must have 'translate' and/or 'rotate_y_deg'")
        motions[node] = {}
        if "translate" in motion:
            motions[node]["translate"] = _vec3_pair(path, f"nodes.{node}.translate", motion["translate"])
        if "rotate_y_deg" in motion:
            motions[node]["rotate_y_deg"] = _number_pair(path, f"nodes.{node}.rotate_y_deg", motion["rotate_y_deg"])
    keys = doc.get("keys", {})
    if not isinstance(keys, dict):
        raise ToolkitError(f"{path}: 'keys' must be an object {{config key: [from, to]}}")
    keys = {k: _number_pair(path, f"keys.{k}", v) for k, v in keys.items()}
    _check_settings(path, "keys", {k: v[0] for k, v in keys.items()}, lists=False, reserved=RESERVED)
    image = doc.get("image", "indirect")
    if image not in ("indirect", "full"):
        raise ToolkitError(f"{path}: 'image' must be 'indirect' or 'full'")
    width, height = doc.get("width", 320), doc.get("height", 240)
    for key, value in (("width", width), ("height", height)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 16:
            raise ToolkitError(f"{path}: '{key}' must be an integer >= 16")
    return {"name": os.path.splitext(os.path.basename(path))[0], "path": repo_relative(path),
            "description": doc.get("description", ""), "scene_name": name, "scene": scene, "frames": frames,
            "width": width, "height": height, "set": fixed, "variants": variants, "camera": camera,
            "nodes": motions, "keys": keys, "image": image}


def find_path_files(entries):
    files = []
    for entry in entries:
        if os.path.isdir(entry):
            files += sorted(os.path.join(entry, n) for n in os.listdir(entry) if n.endswith(".json"))
        else:
            files.append(entry)
    if not files:
        raise ToolkitError(f"{', '.join(entries)}: no path files (*.json)")
    return files


# ---------------------------------------------------------------- per-frame glTF

def _quat_multiply(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz]


def look_at_quaternion(position, target):
    """Rotation (x, y, z, w) turning local -Z towards target with +Y as close to world up as possible."""
    forward = np.asarray(target, float) - np.asarray(position, float)
    z = -forward / np.linalg.norm(forward)
    up = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.999 else np.array([0.0, 0.0, -1.0])
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    m = np.stack([x, y, z], axis=1)
    w = math.sqrt(max(0.0, 1.0 + m[0, 0] + m[1, 1] + m[2, 2])) / 2.0
    if w > 1e-6:
        q = [(m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w), (m[1, 0] - m[0, 1]) / (4 * w), w]
    else:  # 180-degree turn: pick the largest diagonal
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(max(0.0, 1.0 + m[i, i] - m[j, j] - m[k, k])) * 2.0
        q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
        q[i], q[j], q[k] = 0.25 * s, (m[j, i] + m[i, j]) / s, (m[k, i] + m[i, k]) / s
    return [float(c) for c in np.array(q) / np.linalg.norm(q)]


class FrameScenes:
    """Writes one glTF per frame into a scratch folder, next to links to the original's files."""

    def __init__(self, spec, folder):
        self.spec = spec
        self.folder = folder
        source = resolve(spec["scene"])
        if source.endswith(".glb"):
            if spec["camera"] or spec["nodes"]:
                raise ToolkitError(f"{spec['path']}: camera and node paths need a .gltf scene, not .glb")
        self.source = source
        self.animated = bool(spec["camera"] or spec["nodes"])
        if not self.animated:
            return
        with open(source, encoding="utf-8") as f:
            self.doc = json.load(f)
        nodes = self.doc.get("nodes", [])
        children = {c for n in nodes for c in n.get("children", [])}
        self.indices = {}
        if spec["camera"]:
            cams = [i for i, n in enumerate(nodes) if "camera" in n]
            if not cams:
                raise ToolkitError(f"{spec['path']}: the scene has no camera node to move")
            self.indices["<camera>"] = cams[0]
        for name in spec["nodes"]:
            found = [i for i, n in enumerate(nodes) if n.get("name") == name]
            if not found:
                raise ToolkitError(f"{spec['path']}: nodes.{name}: no node of that name in {spec['scene']}")
            self.indices[name] = found[0]
        for name, index in self.indices.items():
            if index in children or "matrix" in nodes[index]:
                raise ToolkitError(f"{spec['path']}: node '{nodes[index].get('name', index)}' must be a root node "
                                   f"with translation/rotation (not a child, no matrix) to be moved")
        base = os.path.dirname(source)
        for item in self.doc.get("buffers", []) + self.doc.get("images", []):
            uri = item.get("uri", "")
            if uri and not uri.startswith("data:"):
                link = os.path.join(folder, uri)
                os.makedirs(os.path.dirname(link), exist_ok=True)
                if not os.path.exists(link):
                    try:
                        os.symlink(os.path.abspath(os.path.join(base, uri)), link)
                    except OSError:
                        shutil.copyfile(os.path.join(base, uri), link)

    def scene_for(self, t, index):
        if not self.animated:
            return self.source
        doc = json.loads(json.dumps(self.doc))
        nodes = doc["nodes"]
        camera = self.spec["camera"]
        if camera:
            node = nodes[self.indices["<camera>"]]
            position = camera["position"][0] + t * (camera["position"][1] - camera["position"][0])
            node["translation"] = [float(c) for c in position]
            if "target" in camera:
                target = camera["target"][0] + t * (camera["target"][1] - camera["target"][0])
                node["rotation"] = look_at_quaternion(position, target)
        for name, motion in self.spec["nodes"].items():
            node = nodes[self.indices[name]]
            if "translate" in motion:
                offset = motion["translate"][0] + t * (motion["translate"][1] - motion["translate"][0])
                node["translation"] = [float(a + b) for a, b in zip(node.get("translation", [0, 0, 0]), offset)]
            if "rotate_y_deg" in motion:
                a0, a1 = motion["rotate_y_deg"]
                half = math.radians(a0 + t * (a1 - a0)) / 2.0
                node["rotation"] = _quat_multiply([0.0, math.sin(half), 0.0, math.cos(half)],
                                                  node.get("rotation", [0.0, 0.0, 0.0, 1.0]))
        path = os.path.join(self.folder, f"frame_{index:03d}.gltf")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(doc, f)
        return path


# ---------------------------------------------------------------- metrics

def frame_pair_scores(images, full_first):
    """Frame-to-frame statistics of a list of HxWx3 images (see the module text)."""
    diffs = [np.abs(luminance(b) - luminance(a)).reshape(-1) for a, b in zip(images, images[1:])]
    pooled = np.concatenate(diffs)
    mean_full = float(luminance(full_first).mean())
    exposure = flip_exposure_range(np.maximum(full_first, 0.0))
    flips = [flip_hdr(np.maximum(b, 0.0), np.maximum(a, 0.0), exposure)[0] for a, b in zip(images, images[1:])]
    scale = mean_full if mean_full > 0 else float("nan")
    p50, p95 = float(np.percentile(pooled, 50)), float(np.percentile(pooled, 95))
    return {"pairs": len(diffs), "diff_p50": p50, "diff_p95": p95, "diff_mean": float(pooled.mean()),
            "diff_p50_rel": p50 / scale, "diff_p95_rel": p95 / scale, "flip_mean": float(np.mean(flips)),
            "flip_max": float(np.max(flips)), "flip_per_pair": flips}


# ---------------------------------------------------------------- running

def _parse_size(text):
    if text is None:
        return None
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise ToolkitError(f"--size: '{text}' is not WIDTHxHEIGHT") from None
    if w < 16 or h < 16:
        raise ToolkitError("--size: at least 16x16")
    return w, h


def run_stability(args):
    from tqdm import tqdm

    files = find_path_files(args.paths)
    specs = [load_path(f) for f in files]
    if args.frames is not None and args.frames < 2:
        raise ToolkitError("--frames must be at least 2")
    size = _parse_size(args.size)
    if not os.path.isfile(resolve(args.binary)):
        raise ToolkitError(f"{args.binary}: renderer not found (build it: ninja -C build lpv)")
    capabilities = renderer_capabilities(args.binary)
    digest = file_digest(resolve(args.binary))
    total = sum((args.frames or s["frames"]) * len(s["variants"]) for s in specs)
    report = {"renderer": args.binary, "paths": {}}
    with tqdm(total=total, unit="frame", desc="stability", leave=False, file=sys.stderr) as progress:
        for spec in specs:
            frames = args.frames or spec["frames"]
            width, height = size or (spec["width"], spec["height"])
            with_indirect = spec["image"] == "indirect" and "indirect" in capabilities["aovs"]
            entry = {"scene": spec["scene_name"], "path_file": spec["path"], "description": spec["description"],
                     "frames": frames, "width": width, "height": height,
                     "images": ["indirect", "full"] if with_indirect else ["full"], "variants": {}}
            if spec["image"] == "indirect" and not with_indirect:
                entry["note"] = "the renderer has no indirect AOV: only the full frame is compared"
            for variant, variant_settings in spec["variants"].items():
                entry["variants"][variant] = _run_variant(spec, variant, variant_settings, frames, width, height,
                                                          with_indirect, args, progress)
            report["paths"][spec["name"]] = entry
    if file_digest(resolve(args.binary)) != digest:
        raise ToolkitError(f"{args.binary} changed while the paths ran (rebuilt?); run it again")
    report["renderer_sha256"] = digest
    return report


def _run_variant(spec, variant, variant_settings, frames, width, height, with_indirect, args, progress):
    images = {"full": [], "indirect": []} if with_indirect else {"full": []}
    with tempfile.TemporaryDirectory(prefix="lpv-stability-") as tmp:
        scenes = FrameScenes(spec, tmp)
        for i in range(frames):
            t = i / (frames - 1)
            settings = {**spec["set"], **variant_settings,
                        **{k: a + t * (b - a) for k, (a, b) in spec["keys"].items()}}
            out = os.path.join(tmp, f"out_{i:03d}")
            code, message = render(args.binary, scenes.scene_for(t, i), out, width, height, 1, 0,
                                   ["indirect"] if with_indirect else [], settings)
            progress.update(1)
            if code != 0:
                progress.update(frames - 1 - i)
                return {"status": "failed", "message": f"frame {i}: {message}"}
            for image in images:
                name = "frame.exr" if image == "full" else "indirect.exr"
                images[image].append(exr.read_rgb(os.path.join(out, name)))
                if args.keep_frames:
                    keep = os.path.join(args.out, spec["name"], variant)
                    os.makedirs(keep, exist_ok=True)
                    shutil.copyfile(os.path.join(out, name), os.path.join(keep, f"{image}_{i:03d}.exr"))
    full_first = images["full"][0]
    return {"status": "ok", "mean_luminance_full": float(luminance(full_first).mean()),
            "images": {image: frame_pair_scores(frames_of, full_first) for image, frames_of in images.items()}}


def format_table(report):
    lines = [f"{'path':<26}{'variant':<18}{'image':<10}{'p50':>10}{'p95':>10}{'p95 rel':>10}{'FLIP':>9}"
             f"{'FLIP max':>10}"]
    for name, entry in report["paths"].items():
        for variant, r in entry["variants"].items():
            if r["status"] != "ok":
                lines.append(f"{name:<26}{variant:<18}failed: {r['message']}")
                continue
            for image, s in r["images"].items():
                lines.append(f"{name:<26}{variant:<18}{image:<10}{s['diff_p50']:>10.3g}{s['diff_p95']:>10.3g}"
                             f"{s['diff_p95_rel']:>10.3g}{s['flip_mean']:>9.3g}{s['flip_max']:>10.3g}")
    return "\n".join(lines)
