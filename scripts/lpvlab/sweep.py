"""The `sweep` subcommand: scenes x a grid of `--set` values x GI methods, rendered and scored.

Sweep file (configs/sweeps/*.json), every key but "scenes" and "methods" optional:

    {
      "name": "tiny",                         default: the file name without .json
      "description": "free text",
      "scenes": ["cornell_box", "scenes/x.gltf"],   names in scenes/ or glTF paths
      "methods": ["none", "lpv"],             values of gi.method, one axis of the grid
      "grid": {"shadow.resolution": [256, 512]},    crossed with every method
      "method_grid": {"lpv": {"lpv.cells": [16, 32]}},  extra axes for one method only
      "set": {"render.frustum_culling": true},      fixed for every point
      "scene_set": {"cornell_box": {"lpv.extent": 1.6}},  fixed for one scene (over "set")
      "extra_points": [{"method": "lpv", "set": {"lpv.mode": "auto"}, "scenes": ["cornell_box"]}],
      "width": 320, "height": 240,            must match the references
      "frames": 3, "warmup": 1,               counted and warm-up frames per point
      "config": "configs/preview.json",       --config for every point
      "references": "tests/data/references",  folder of <scene>/{full,direct}.exr
      "regions": {"leak_wall": {"dark_side": [0.5, 0.3, 0.9, 0.8]}},  mean-luminance boxes
      "timeout_s": 600                        per point
    }

A point is one scene, one method, one value per grid key. Its cache key is a hash of
everything that decides its images (the point, the scene file, the reference, the renderer
binary's contents), so a rebuilt renderer or a changed scene re-renders and nothing else does.
"""

import csv
import hashlib
import itertools
import json
import os
import re
import shutil
import sys
import time

from .errors import ToolkitError, load_json_file
from .render_job import METRICS, repo_relative, resolve, run_point

TOP_LEVEL_KEYS = ("name", "description", "scenes", "methods", "grid", "method_grid", "set", "scene_set", "extra_points",
                  "width", "height", "frames", "warmup", "config", "references", "regions", "timeout_s")
RESERVED_KEYS = {"gi.method": "use \"methods\"", "render.width": "use \"width\"", "render.height": "use \"height\"",
                 "render.frames": "use \"frames\"", "render.warmup": "use \"warmup\""}
DEFAULT_REFERENCES = os.path.join("tests", "data", "references")


def add_arguments(parser):
    parser.add_argument("sweep", help="sweep file (configs/sweeps/*.json)")
    parser.add_argument("--out", help="output folder (default out/sweeps/<name>)")
    parser.add_argument("--binary", default=os.path.join("build", "lpv"), help="the renderer (default build/lpv)")
    parser.add_argument("--jobs", type=int, default=1,
                        help="local worker processes (default 1: parallel renders share the cores and inflate "
                             "each other's frame times; raise it when only the errors matter)")
    parser.add_argument("--scheduler", help="address of a running Dask distributed scheduler, tcp://HOST:PORT")
    parser.add_argument("--cache", help="cache folder (default <out>/cache)")
    parser.add_argument("--no-cache", action="store_true", help="render every point, ignore and keep no cache")
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")


# ---------------------------------------------------------------- sweep file

def _fail(path, message):
    raise ToolkitError(f"{path}: {message}")


def _scalar_ok(value):
    if isinstance(value, (bool, int, float, str)):
        return True
    return isinstance(value, list) and len(value) == 3 and all(isinstance(v, (int, float)) for v in value)


def _check_settings(path, where, settings, lists, reserved=None):
    reserved = RESERVED_KEYS if reserved is None else reserved
    if not isinstance(settings, dict):
        _fail(path, f"{where} must be an object of config keys")
    for key, value in settings.items():
        if not isinstance(key, str) or not re.fullmatch(r"[a-z0-9_]+(\.[a-z0-9_]+)+", key):
            _fail(path, f"{where}: '{key}' is not a config key (dotted lower-case, e.g. shadow.resolution)")
        if key in reserved:
            _fail(path, f"{where}: '{key}' cannot be set here; {reserved[key]}")
        values = value if lists else [value]
        if lists and (not isinstance(value, list) or not value):
            _fail(path, f"{where}.{key} must be a non-empty list of values")
        for v in values:
            if not _scalar_ok(v):
                _fail(path, f"{where}.{key}: {json.dumps(v)} is not a number, bool, string or r,g,b triple")


def _scene_entry(path, where, entry):
    if not isinstance(entry, str) or not entry:
        _fail(path, f"{where} must be a scene name or a glTF path")
    if entry.endswith((".gltf", ".glb")):
        scene_path = entry
    else:
        scene_path = os.path.join("scenes", entry + ".gltf")
    if not os.path.isfile(resolve(scene_path)):
        _fail(path, f"{where}: scene '{entry}' not found ({scene_path})")
    name = os.path.splitext(os.path.basename(scene_path))[0]
    return name, scene_path


def _method(path, where, method, gi_methods):
    """A value of gi.method: checked against the renderer's list (`lpv methods --json`) when known."""
    if not isinstance(method, str) or not method:
        _fail(path, f"{where}: a GI method must be a non-empty string")
    if gi_methods is not None and method not in gi_methods:
        _fail(path, f"{where}: unknown GI method '{method}' (the renderer knows: {', '.join(gi_methods)})")
    return method


def _int(path, doc, key, default, low):
    value = doc.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        _fail(path, f"'{key}' must be an integer >= {low}, got {json.dumps(value)}")
    return value


def load_sweep(path, gi_methods=None):
    """Reads and validates a sweep file; returns a dict with scenes resolved and defaults filled.
    gi_methods: the renderer's GI methods (renderer_capabilities), to check the methods against;
    None checks only their form."""
    path = os.fspath(path)
    doc = load_json_file(path)
    if not isinstance(doc, dict):
        _fail(path, "top level must be an object")
    unknown = [k for k in doc if k not in TOP_LEVEL_KEYS]
    if unknown:
        _fail(path, f"unknown key '{unknown[0]}' (known: {', '.join(TOP_LEVEL_KEYS)})")
    for key in ("scenes", "methods"):
        if key not in doc:
            _fail(path, f"missing key '{key}'")
        if not isinstance(doc[key], list) or not doc[key]:
            _fail(path, f"'{key}' must be a non-empty list")
    scenes = dict(_scene_entry(path, f"scenes[{i}]", s) for i, s in enumerate(doc["scenes"]))
    methods = [_method(path, f"methods[{i}]", m, gi_methods) for i, m in enumerate(doc["methods"])]
    grid = doc.get("grid", {})
    _check_settings(path, "grid", grid, lists=True)
    method_grid = doc.get("method_grid", {})
    if not isinstance(method_grid, dict):
        _fail(path, "'method_grid' must be an object {method: {key: [values]}}")
    for method, axes in method_grid.items():
        _method(path, f"method_grid.{method}", method, gi_methods)
        _check_settings(path, f"method_grid.{method}", axes, lists=True)
    fixed = doc.get("set", {})
    _check_settings(path, "set", fixed, lists=False)
    scene_set = doc.get("scene_set", {})
    if not isinstance(scene_set, dict):
        _fail(path, "'scene_set' must be an object {scene: {key: value}}")
    for scene, settings in scene_set.items():
        if scene not in scenes:
            _fail(path, f"scene_set: '{scene}' is not one of the sweep's scenes")
        _check_settings(path, f"scene_set.{scene}", settings, lists=False)
    extra = doc.get("extra_points", [])
    if not isinstance(extra, list):
        _fail(path, "'extra_points' must be a list")
    extra_points = []
    for i, point in enumerate(extra):
        where = f"extra_points[{i}]"
        if not isinstance(point, dict) or set(point) - {"method", "set", "scenes"} or "method" not in point:
            _fail(path, f"{where} must be an object with 'method' and optional 'set', 'scenes'")
        _check_settings(path, f"{where}.set", point.get("set", {}), lists=False)
        point_scenes = point.get("scenes", list(scenes))
        for j, s in enumerate(point_scenes):
            if _scene_entry(path, f"{where}.scenes[{j}]", s)[0] not in scenes:
                _fail(path, f"{where}.scenes[{j}]: '{s}' is not one of the sweep's scenes")
        extra_points.append({"method": _method(path, f"{where}.method", point["method"], gi_methods),
                             "set": point.get("set", {}),
                             "scenes": [_scene_entry(path, "", s)[0] for s in point_scenes]})
    width, height = _int(path, doc, "width", 320, 1), _int(path, doc, "height", 240, 1)
    references = doc.get("references", DEFAULT_REFERENCES)
    if not isinstance(references, str):
        _fail(path, "'references' must be a folder path")
    reference_dirs, reference_settings = {}, {}
    for name in scenes:
        folder = os.path.join(references, name)
        settings_file = os.path.join(resolve(folder), "reference.json")
        if not os.path.isfile(settings_file):
            _fail(path, f"scene '{name}' has no reference ({os.path.join(folder, 'reference.json')} not found)")
        with open(settings_file, encoding="utf-8") as f:
            ref = json.load(f)
        if (ref.get("width"), ref.get("height")) != (width, height):
            _fail(path, f"the reference of '{name}' is {ref.get('width')}x{ref.get('height')}, the sweep renders "
                        f"{width}x{height}: set width/height to the reference's size")
        reference_dirs[name] = folder
        reference_settings[name] = _environment_settings(path, name, ref, fixed, scene_set, grid, method_grid,
                                                         extra_points)
    regions = doc.get("regions", {})
    if not isinstance(regions, dict):
        _fail(path, "'regions' must be an object {scene: {name: [x0, y0, x1, y1]}}")
    for scene, boxes in regions.items():
        if scene not in scenes:
            _fail(path, f"regions: '{scene}' is not one of the sweep's scenes")
        for name, box in (boxes.items() if isinstance(boxes, dict) else [("?", None)]):
            ok = isinstance(box, list) and len(box) == 4 and all(isinstance(v, (int, float)) for v in box)
            if not ok or not (0 <= box[0] < box[2] <= 1 and 0 <= box[1] < box[3] <= 1):
                _fail(path, f"regions.{scene}.{name} must be [x0, y0, x1, y1] fractions with x0 < x1, y0 < y1")
    config = doc.get("config")
    if config is not None and not os.path.isfile(resolve(config)):
        _fail(path, f"config '{config}' not found")
    name = doc.get("name", os.path.splitext(os.path.basename(path))[0])
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        _fail(path, "'name' must be letters, digits, '_', '-' or '.'")
    return {"name": name, "description": doc.get("description", ""), "path": repo_relative(path),
            "scenes": scenes, "methods": methods, "grid": grid, "method_grid": method_grid, "set": fixed,
            "scene_set": scene_set,
            "extra_points": extra_points, "width": width, "height": height,
            "frames": _int(path, doc, "frames", 3, 1), "warmup": _int(path, doc, "warmup", 1, 0),
            "config": config, "references": reference_dirs, "reference_settings": reference_settings,
            "regions": regions,
            "timeout_s": _int(path, doc, "timeout_s", 600, 1)}


AMBIENT_KEYS = ("ambient.enabled", "ambient.environment", "ambient.intensity")


def _environment_settings(path, scene, ref, fixed, scene_set, grid, method_grid, extra_points):
    """The renderer settings a reference's environment light implies (reference.json "environment",
    written by `reference --environment`): the same map and scale as the SH ambient light, for every
    point of that scene, so that the renderer and the path tracer light the scene alike. A sweep
    that sets an ambient key itself for such a scene is refused; a reference without an environment
    implies nothing (the renderer's ambient light is off by default)."""
    environment = ref.get("environment")
    if not environment:
        return {}
    given = [k for k in AMBIENT_KEYS if k in fixed or k in scene_set.get(scene, {}) or k in grid
             or any(k in axes for axes in method_grid.values())
             or any(k in e["set"] and scene in e["scenes"] for e in extra_points)]
    if given:
        _fail(path, f"scene '{scene}': its reference has an environment light, which sets {', '.join(given)}; "
                    f"do not set them in the sweep")
    return {"ambient.enabled": True, "ambient.environment": resolve(environment["file"]),
            "ambient.intensity": environment.get("scale", 1.0)}


def expand_points(sweep):
    """Every point of the sweep, in a fixed order: scene, method, grid (row-major), extras last."""
    points = []
    for scene in sweep["scenes"]:
        for method in sweep["methods"]:
            axes = dict(sweep["grid"])
            axes.update(sweep["method_grid"].get(method, {}))
            keys = list(axes)
            varying = [k for k in keys if len(axes[k]) > 1]  # single-valued axes are constants: not in labels
            for values in itertools.product(*(axes[k] for k in keys)):
                grid = dict(zip(keys, values))
                points.append({"scene": scene, "method": method, "grid": grid,
                               "label": ", ".join(f"{k}={_short(grid[k])}" for k in varying) or "default"})
        for extra in sweep["extra_points"]:
            if scene in extra["scenes"]:
                points.append({"scene": scene, "method": extra["method"], "grid": dict(extra["set"]), "extra": True,
                               "label": ", ".join(f"{k}={_short(v)}" for k, v in extra["set"].items()) or "default"})
    seen = set()
    for point in points:
        point["settings"] = {**sweep.get("reference_settings", {}).get(point["scene"], {}), **sweep["set"],
                             **sweep["scene_set"].get(point["scene"], {}), **point["grid"], "gi.method": point["method"]}
        digest = hashlib.sha256(json.dumps([point["scene"], point["settings"]], sort_keys=True).encode())
        point["id"] = f"{point['scene']}-{point['method']}-{digest.hexdigest()[:8]}"
        if point["id"] in seen:
            raise ToolkitError(f"{sweep['path']}: point {point['scene']} {point['method']} {point['label']} "
                               f"appears twice (an extra point repeats a grid point?)")
        seen.add(point["id"])
    return points


def _short(value):
    return json.dumps(value) if isinstance(value, (list, bool)) else str(value)


# ---------------------------------------------------------------- renderer identity and cache

def file_digest(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _scene_digest(scene_path):
    """The glTF and the files it names (buffers, images): changing any re-renders the point."""
    digest = hashlib.sha256(file_digest(resolve(scene_path)).encode())
    try:
        with open(resolve(scene_path), encoding="utf-8") as f:
            doc = json.load(f)
    except (UnicodeDecodeError, json.JSONDecodeError):
        return digest.hexdigest()  # a .glb or broken file: its own bytes are the whole story
    folder = os.path.dirname(resolve(scene_path))
    for item in doc.get("buffers", []) + doc.get("images", []):
        uri = item.get("uri", "")
        if uri and not uri.startswith("data:") and os.path.isfile(os.path.join(folder, uri)):
            digest.update(file_digest(os.path.join(folder, uri)).encode())
    return digest.hexdigest()


def renderer_capabilities(binary):
    """What the renderer offers: the AOV names `lpv render --help` lists (the sweep asks for
    'indirect' only if it is there), and its config keys and GI methods (in chart order) from
    `lpv methods --json` (the renderer's one key table and registry; the toolkit keeps no copy)."""
    import subprocess

    from .render_job import renderer_env

    try:
        done = subprocess.run([resolve(binary), "render", "--help"], capture_output=True, text=True, timeout=60,
                              env=renderer_env())
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise ToolkitError(f"{binary}: cannot run the renderer ({exc})") from None
    aovs = []
    for line in done.stdout.splitlines():
        if line.strip().startswith("--aov"):
            aovs = [a.strip() for a in line.split(":", 1)[-1].split(",") if a.strip()]
    try:
        listed = subprocess.run([resolve(binary), "methods", "--json"], capture_output=True, text=True, timeout=60,
                                env=renderer_env())
        document = json.loads(listed.stdout) if listed.returncode == 0 else {}
        methods = document["gi_methods"]
        keys = [key["name"] for key in document["config_keys"]]
    except (OSError, subprocess.TimeoutExpired, ValueError, KeyError, TypeError):
        methods, keys = None, []
    if not isinstance(methods, list) or not all(isinstance(m, str) for m in methods):
        raise ToolkitError(f"{binary}: 'lpv methods --json' gave no list of GI methods")
    return {"aovs": aovs, "config_keys": keys, "gi_methods": methods}


def make_job(sweep, point, binary, aovs):
    return {"binary": binary, "scene": sweep["scenes"][point["scene"]],
            "reference": sweep["references"][point["scene"]], "width": sweep["width"], "height": sweep["height"],
            "frames": sweep["frames"], "warmup": sweep["warmup"], "aovs": aovs, "settings": point["settings"],
            "config": sweep["config"], "timeout": sweep["timeout_s"],
            "regions": sweep["regions"].get(point["scene"], {})}


def cache_key(job, binary_digest, scene_digest, reference_digest):
    material = {"job": job, "binary": binary_digest, "scene": scene_digest, "reference": reference_digest}
    return hashlib.sha256(json.dumps(material, sort_keys=True).encode()).hexdigest()[:24]


def _reference_digest(folder):
    folder = resolve(folder)
    return hashlib.sha256("".join(file_digest(os.path.join(folder, n)) for n in ("full.exr", "direct.exr"))
                          .encode()).hexdigest()


class Cache:
    """One folder per finished point: result.json plus its files. Writes are atomic (rename)."""

    def __init__(self, folder):
        self.folder = folder

    def load(self, key):
        entry = os.path.join(self.folder, key)
        try:
            with open(os.path.join(entry, "result.json"), encoding="utf-8") as f:
                result = json.load(f)
        except (OSError, json.JSONDecodeError):
            return None
        files = {}
        for name in result.pop("files", []):
            try:
                with open(os.path.join(entry, name), "rb") as f:
                    files[name] = f.read()
            except OSError:
                return None
        return result, files

    def store(self, key, result, files):
        os.makedirs(self.folder, exist_ok=True)
        staging = os.path.join(self.folder, f".{key}.{os.getpid()}")
        shutil.rmtree(staging, ignore_errors=True)
        os.makedirs(staging)
        for name, data in files.items():
            with open(os.path.join(staging, name), "wb") as f:
                f.write(data)
        with open(os.path.join(staging, "result.json"), "w", encoding="utf-8") as f:
            json.dump({**result, "files": sorted(files)}, f, indent=1)
        final = os.path.join(self.folder, key)
        shutil.rmtree(final, ignore_errors=True)
        os.replace(staging, final)


# ---------------------------------------------------------------- executors

def _run_local(jobs, workers, progress):
    from concurrent.futures import ProcessPoolExecutor, as_completed

    results = [None] * len(jobs)
    if workers == 1:
        for i, job in enumerate(jobs):
            results[i] = run_point(job)
            progress.update(1)
        return results
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(run_point, job): i for i, job in enumerate(jobs)}
        for future in as_completed(futures):
            results[futures[future]] = future.result()
            progress.update(1)
    return results


def connect_dask(address):
    """A Client of the scheduler at address; a one-line ToolkitError when it cannot be reached."""
    try:
        from distributed import Client
    except ImportError:
        raise ToolkitError("--scheduler needs the 'distributed' package (scripts/requirements.txt)") from None
    if not re.fullmatch(r"(tcp|tls)://[^\s/]+:\d+", address):
        raise ToolkitError(f"--scheduler: '{address}' is not an address like tcp://HOST:PORT")
    try:
        return Client(address, timeout="5s", set_as_default=True)
    except (OSError, TimeoutError) as exc:
        raise ToolkitError(f"--scheduler: cannot reach the Dask scheduler at {address} ({exc})") from None


def _run_dask(jobs, client, progress):
    from distributed import as_completed

    results = [None] * len(jobs)
    # pure=False: a point is a measurement (its timings change run to run); never deduplicate.
    futures = client.map(run_point, jobs, pure=False)
    index = {f.key: i for i, f in enumerate(futures)}
    for future in as_completed(futures):
        results[index[future.key]] = future.result()
        progress.update(1)
    return results


# ---------------------------------------------------------------- running a sweep

ROW_FIELDS = ["sweep", "id", "scene", "method", "label", "status", "message", "cached", "frame_gpu_ms",
              "frame_cpu_ms"] + [f"{part}_{m}" for part in ("full", "indirect", "one_bounce") for m in METRICS] + [
              "indirect_of_direct", "reference_indirect_of_direct"]


def run_sweep(args):
    from tqdm import tqdm

    load_sweep(args.sweep)  # the file's own errors first, before the renderer runs
    if args.scheduler and not re.fullmatch(r"(tcp|tls)://[^\s/]+:\d+", args.scheduler):
        raise ToolkitError(f"--scheduler: '{args.scheduler}' is not an address like tcp://HOST:PORT")
    if args.jobs < 1:
        raise ToolkitError(f"--jobs must be at least 1, got {args.jobs}")
    binary = repo_relative(args.binary)
    if not os.path.isfile(resolve(binary)) or not os.access(resolve(binary), os.X_OK):
        raise ToolkitError(f"{args.binary}: renderer not found or not executable (build it: ninja -C build lpv)")
    capabilities = renderer_capabilities(binary)
    sweep = load_sweep(args.sweep, capabilities["gi_methods"])
    out = args.out or os.path.join("out", "sweeps", sweep["name"])
    # Ask for the indirect AOV only when this renderer has one: without it only the full image is scored.
    aovs = [a for a in ("direct", "indirect") if a in capabilities["aovs"]]
    points = expand_points(sweep)
    jobs = [make_job(sweep, p, binary, aovs) for p in points]
    binary_digest = file_digest(resolve(binary))
    scene_digests = {n: _scene_digest(p) for n, p in sweep["scenes"].items()}
    reference_digests = {n: _reference_digest(f) for n, f in sweep["references"].items()}
    keys = [cache_key(j, binary_digest, scene_digests[p["scene"]], reference_digests[p["scene"]])
            for j, p in zip(jobs, points)]
    cache = None if args.no_cache else Cache(args.cache or os.path.join(out, "cache"))

    outcomes = [cache.load(k) if cache else None for k in keys]
    todo = [i for i, o in enumerate(outcomes) if o is None]
    t0 = time.perf_counter()
    client = connect_dask(args.scheduler) if args.scheduler and todo else None
    try:
        with tqdm(total=len(todo), unit="point", desc=f"sweep {sweep['name']}", leave=False, file=sys.stderr,
                  disable=not todo) as progress:
            todo_jobs = [jobs[i] for i in todo]
            if client is not None:
                fresh = _run_dask(todo_jobs, client, progress)
            else:
                fresh = _run_local(todo_jobs, args.jobs, progress)
    finally:
        if client is not None:
            client.close()
    if todo and file_digest(resolve(binary)) != binary_digest:
        # Rebuilt while the points ran: they mix two renderers. Keep nothing, say so.
        raise ToolkitError(f"{args.binary} changed while the sweep ran (rebuilt?); nothing was kept, run it again")
    for i, outcome in zip(todo, fresh):
        outcomes[i] = outcome
        if cache is not None and outcome[0]["status"] == "ok":
            cache.store(keys[i], *outcome)  # failed points are retried next time (the renderer may have caught up)

    rows, records = [], []
    for i, (point, key, (result, files)) in enumerate(zip(points, keys, outcomes)):
        folder = os.path.join(out, "points", point["id"])
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        for name, data in files.items():
            with open(os.path.join(folder, name), "wb") as f:
                f.write(data)
        record = {"sweep": sweep["name"], "id": point["id"], "scene": point["scene"], "method": point["method"],
                  "label": point["label"], "grid": point["grid"], "settings": point["settings"],
                  "extra": point.get("extra", False), "cache_key": key, "cached": i not in todo,
                  "folder": os.path.relpath(folder, out), "files": sorted(files), **result}
        records.append(record)
        rows.append(_row(record))
    document = {"sweep": sweep, "renderer": {"binary": binary, "sha256": binary_digest, **capabilities},
                "aovs": aovs, "points": records,
                "noise_floor": {n: _noise_floor(f) for n, f in sweep["references"].items()},
                "seconds": time.perf_counter() - t0}
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "results.json"), "w", encoding="utf-8") as f:
        json.dump(document, f, indent=1)
    write_csv(os.path.join(out, "results.csv"), rows)
    failed = sum(r["status"] != "ok" for r in records)
    return {"sweep": sweep["name"], "out": out, "points": len(records), "rendered": len(todo),
            "cached": len(records) - len(todo), "failed": failed, "results_json": os.path.join(out, "results.json"),
            "results_csv": os.path.join(out, "results.csv"), "rows": rows}


def _noise_floor(folder):
    with open(os.path.join(resolve(folder), "reference.json"), encoding="utf-8") as f:
        return json.load(f).get("noise_floor")


def _row(record):
    row = {k: record.get(k) for k in ("sweep", "id", "scene", "method", "label", "status", "message", "cached")}
    stats = record.get("stats") or {}
    row["frame_gpu_ms"] = stats.get("frame_gpu_ms")
    row["frame_cpu_ms"] = stats.get("frame_cpu_ms")
    for part in ("full", "indirect", "one_bounce"):
        for m in METRICS:
            row[f"{part}_{m}"] = (record.get(part) or {}).get(m)
    row["indirect_of_direct"] = (record.get("indirect") or {}).get("of_direct")
    row["reference_indirect_of_direct"] = (record.get("indirect") or {}).get("reference_of_direct")
    for key, value in record["grid"].items():
        row[f"set:{key}"] = _short(value)
    for name, ms in (stats.get("passes") or {}).items():
        row[f"pass:{name}_ms"] = ms
    for kind, means in (record.get("regions") or {}).items():
        for name, value in means.items():
            row[f"region:{name}:{kind}"] = value
    return row


def write_csv(path, rows):
    fields = list(ROW_FIELDS)
    for row in rows:
        fields += [k for k in row if k not in fields]
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("" if row.get(k) is None else row.get(k)) for k in fields})


def load_results(path):
    """results.json of a sweep (or the folder holding it)."""
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "results.json")
    doc = load_json_file(path)
    if not isinstance(doc, dict) or not isinstance(doc.get("points"), list):
        raise ToolkitError(f"{path}: not a sweep results file (no 'points' list)")
    doc["_folder"] = os.path.dirname(os.path.abspath(path))
    return doc


def format_table(report):
    lines = [f"{'point':<36}{'status':<8}{'gpu ms':>9}{'full FLIP':>11}{'ind. FLIP':>11}  message"]
    for row in report["rows"]:
        def num(v):
            return f"{v:.4g}" if isinstance(v, (int, float)) else "-"
        lines.append(f"{row['id']:<36}{row['status']:<8}{num(row['frame_gpu_ms']):>9}"
                     f"{num(row['full_hdr_flip']):>11}{num(row['indirect_hdr_flip']):>11}  {row['message'] or ''}")
    lines.append(f"{report['points']} points, {report['rendered']} rendered, {report['cached']} cached, "
                 f"{report['failed']} failed; {report['results_csv']}")
    return "\n".join(lines)
