"""The `reference` subcommand: path-traced references of a glTF scene with Mitsuba 3.

Writes into --out: direct.exr (path max_depth 2), one_bounce.exr (max_depth 3) and
full.exr (max_depth --max-bounces-full, 64 by default, standing in for 'all bounces'),
reference.json with every setting, and meshes/ (the PLY files Mitsuba read).
Integrator: Mitsuba's 'path' ignores a 'mask' opacity on shadow rays (a fully cut-away
surface still casts a full shadow from a punctual light) and counts passing through it
as a bounce. 'volpath' handles both (null interfaces add no depth, shadow rays pass
them) and gives the same result as 'path' on opaque scenes, so --integrator auto picks
'volpath' when any material is alpha-masked and 'path' otherwise.
All three images use the same seeds, so their differences (the indirect parts) share
the direct light's noise and come out less noisy than independent renders would.

--environment EXR adds an environment light (lat-long, in the renderer's convention:
u = atan2(x, z) / 2 pi from +Z towards +X, v = acos(y) / pi from +Y; the renderer's
ambient.environment) times --environment-scale (its ambient.intensity) to full.exr only.
direct.exr and one_bounce.exr stay the punctual lights', so that full - direct, what the
toolkit scores the renderer's indirect AOV against, holds all the environment's light: the
renderer counts its SH ambient light as indirect. Mitsuba's envmap reads u = atan2(x, -z) /
2 pi, so the map is handed over with its columns permuted (environment_for_mitsuba).
"""

import json
import os
import platform
import shutil
import tempfile
import time

import numpy as np

from . import exr
from .camera_json import load_camera_json
from .errors import ToolkitError
from .gltf import load_scene
from .mitsuba_scene import build_scene_dict, look_at_from_world_from_view

VARIANT = "scalar_rgb"
IMAGES = {"direct": 2, "one_bounce": 3, "full": None}  # name -> Mitsuba max_depth (None = the 'full' cap)


def _select_camera_and_lights(scene, camera_json, warnings):
    camera, lights, source = None, None, {}
    if camera_json is not None:
        camera, lights = load_camera_json(camera_json)
    if camera is not None:
        source["camera"] = "camera-json"
    elif scene.cameras:
        camera = scene.cameras[0]
        source["camera"] = "gltf"
        if len(scene.cameras) > 1:
            warnings.append(f"{len(scene.cameras)} cameras in the scene; the first in node order is used")
    else:
        raise ToolkitError("the scene has no camera; pass --camera-json with the camera the renderer used")
    if lights:
        source["lights"] = "camera-json"
    elif scene.lights:
        lights = scene.lights
        source["lights"] = "gltf"
    else:
        raise ToolkitError("the scene has no lights; pass --camera-json with the lights the renderer used")
    return camera, lights, source


def environment_for_mitsuba(image):
    """The lat-long `image` (renderer convention) with its columns in Mitsuba's envmap order.

    The renderer's u_r = atan2(x, z) / 2 pi and Mitsuba's u_m = atan2(x, -z) / 2 pi of the same
    direction satisfy u_m = 1/2 - u_r (mod 1): on column centres (j + 1/2) / W, Mitsuba's column
    j_m shows the renderer's column (W/2 - 1 - j_m) mod W. Exact for an even width.
    """
    width = image.shape[1]
    if width % 2:
        raise ToolkitError(f"the environment map is {width} pixels wide; the column mapping needs an even width")
    columns = (width // 2 - 1 - np.arange(width)) % width
    return np.ascontiguousarray(image[:, columns, :])


def _check_args(args):
    if args.width < 1 or args.height < 1:
        raise ToolkitError(f"--width/--height must be positive, got {args.width}x{args.height}")
    if args.spp < 1 or args.pass_spp < 1:
        raise ToolkitError("--spp and --pass-spp must be at least 1")
    if args.max_bounces_full < 3:
        raise ToolkitError("--max-bounces-full must be at least 3")
    if not (args.environment_scale >= 0.0 and np.isfinite(args.environment_scale)):
        raise ToolkitError(f"--environment-scale must be a finite number >= 0, got {args.environment_scale}")
    names = [n.strip() for n in args.images.split(",") if n.strip()]
    unknown = [n for n in names if n not in IMAGES]
    if unknown or not names:
        raise ToolkitError(f"--images: unknown image(s) {unknown}; choose from {list(IMAGES)}")
    return names


def render_passes(mi, scene, integrator, spp, pass_spp, seed, progress):
    """Mean of passes of at most pass_spp samples (seeds seed*1000003 + pass), weighted by spp."""
    total = None
    done = 0
    index = 0
    while done < spp:
        n = min(pass_spp, spp - done)
        image = np.array(mi.render(scene, integrator=integrator, spp=n, seed=seed * 1000003 + index),
                         dtype=np.float64)
        total = image * n if total is None else total + image * n
        done += n
        index += 1
        progress.update(n)
    return (total / spp).astype(np.float32)


def run_reference(args):
    import drjit
    import mitsuba as mi
    from tqdm import tqdm

    names = _check_args(args)
    warnings = []
    t_start = time.perf_counter()
    scene = load_scene(args.scene)
    camera, lights, source = _select_camera_and_lights(scene, args.camera_json, warnings)
    warnings.extend(scene.warnings)
    os.makedirs(args.out, exist_ok=True)
    mi.set_variant(VARIANT)
    scene_dict, summary = build_scene_dict(scene, camera, lights, args.width, args.height,
                                           os.path.join(args.out, "meshes"), warnings)
    def load(scene_dict):
        try:
            return mi.load_dict(scene_dict)
        except Exception as exc:  # Mitsuba reports plugin errors as RuntimeError with long texts
            first_line = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
            raise ToolkitError(f"{args.scene}: Mitsuba could not load the converted scene ({first_line})") from None

    mi_scene = load(scene_dict)
    mi_scene_with_environment = mi_scene
    environment = None
    if args.environment:
        latlong = exr.read_rgb(args.environment)
        with tempfile.TemporaryDirectory() as scratch:
            converted = os.path.join(scratch, "environment.exr")
            exr.write_rgb(converted, environment_for_mitsuba(latlong))
            mi_scene_with_environment = load({**scene_dict, "environment": {
                "type": "envmap", "filename": converted, "scale": float(args.environment_scale)}})
        environment = {"file": args.environment, "scale": args.environment_scale,
                       "size": [int(latlong.shape[1]), int(latlong.shape[0])], "images": ["full"],
                       "note": "direct and one_bounce are the punctual lights only; full adds the environment"}
    load_seconds = time.perf_counter() - t_start
    integrator_type = args.integrator
    if integrator_type == "auto":
        masked = any(m.alpha_mode == "MASK" for m in scene.materials)
        integrator_type = "volpath" if masked else "path"

    timings, depths = {}, {}
    with tqdm(total=args.spp * len(names), unit="spp", desc="reference", leave=False) as progress:
        for name in names:
            depth = IMAGES[name] if IMAGES[name] is not None else args.max_bounces_full
            integrator = mi.load_dict({"type": integrator_type, "max_depth": depth})
            t0 = time.perf_counter()
            target = mi_scene_with_environment if name == "full" else mi_scene
            image = render_passes(mi, target, integrator, args.spp, args.pass_spp, args.seed, progress)
            timings[name] = time.perf_counter() - t0
            depths[name] = depth
            if not np.all(np.isfinite(image)):
                warnings.append(f"{name}: {int(np.count_nonzero(~np.isfinite(image)))} non-finite values set to 0")
                image = np.nan_to_num(image, nan=0.0, posinf=0.0, neginf=0.0)
            exr.write_rgb(os.path.join(args.out, f"{name}.exr"), image, pixel_type=args.pixel_type)

    origin, target, up = look_at_from_world_from_view(camera.world_from_view)
    report = {
        # As given on the command line: committed references must not carry this machine's paths.
        "scene": args.scene,
        "out": args.out,
        "images": {name: f"{name}.exr" for name in names},
        "width": args.width,
        "height": args.height,
        "spp": args.spp,
        "pass_spp": args.pass_spp,
        "seed": args.seed,
        "pixel_type": args.pixel_type,
        "integrator": {"type": integrator_type, "max_depth": depths,
                       "note": "full uses a finite max_depth cap standing in for all bounces"},
        "camera": {"source": source["camera"], "origin": origin.tolist(), "target": target.tolist(),
                   "up": up.tolist(), "yfov": camera.yfov, "znear": camera.znear, "zfar": camera.zfar,
                   "worldFromView": np.asarray(camera.world_from_view).T.reshape(-1).tolist()},
        "lights": {"source": source["lights"], "list": [vars(light) for light in lights]},
        "environment": environment,
        "geometry": summary,
        "timings_s": {"load": load_seconds, **timings, "total": time.perf_counter() - t_start},
        "mitsuba": {"version": mi.__version__, "drjit": drjit.__version__, "variant": VARIANT},
        "host": {"python": platform.python_version(), "machine": platform.machine(), "cpus": os.cpu_count()},
        "warnings": warnings,
    }
    if not args.keep_meshes:
        shutil.rmtree(os.path.join(args.out, "meshes"), ignore_errors=True)
    with open(os.path.join(args.out, "reference.json"), "w", encoding="utf-8") as f:
        json.dump(report, f, indent=2, default=lambda v: v.tolist() if hasattr(v, "tolist") else str(v))
    return report


def format_table(report):
    lines = [f"{'image':<12}{'max_depth':>10}{'seconds':>10}"]
    for name in report["images"]:
        lines.append(f"{name:<12}{report['integrator']['max_depth'][name]:>10}{report['timings_s'][name]:>10.2f}")
    lines += [f"warning: {w}" for w in report["warnings"]]
    return "\n".join(lines)
