"""One renderer run (`lpv render`) and its scores: the unit of work of `sweep` and `stability`.

A job is a plain dict (picklable, JSON-able) so that it can run in a local process pool or on a
Dask worker of another machine. Paths inside a job are relative to the repository root where
possible and are resolved against the root of the checkout the worker imported lpvlab from, so
each worker runs the renderer, scenes and references of its own machine. The job returns the
result and the small files it produced as bytes; the caller writes them where it wants.
"""

import json
import os
import subprocess
import tempfile

import numpy as np

from . import exr
from .compare import score, write_error_map
from .errors import ToolkitError
from .tonemap import luminance

REPO_ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
LAVAPIPE_ICD = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
METRICS = ("hdr_flip", "ldr_flip", "relmse", "ssim", "rmse", "nrmse", "energy_ratio")


def repo_relative(path):
    """path relative to the repository root when it lies inside it, else absolute."""
    absolute = os.path.abspath(path)
    if os.path.commonpath([absolute, REPO_ROOT]) == REPO_ROOT:
        return os.path.relpath(absolute, REPO_ROOT)
    return absolute


def resolve(path):
    return path if os.path.isabs(path) else os.path.join(REPO_ROOT, path)


def format_set_value(value):
    """A JSON value as `lpv render --set` reads it: true/false, numbers, strings, r,g,b."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return ",".join(format_set_value(v) for v in value)
    return str(value)


def renderer_env():
    env = dict(os.environ)
    if not env.get("VK_ICD_FILENAMES") and not env.get("VK_DRIVER_FILES") and os.path.isfile(LAVAPIPE_ICD):
        env["VK_ICD_FILENAMES"] = LAVAPIPE_ICD  # headless lavapipe, as scripts/env.sh selects it
    return env


def renderer_error(stderr, returncode):
    """The renderer's own one-line message ('error: ...'), else its last line, else the exit code."""
    lines = [line.strip() for line in (stderr or "").splitlines() if line.strip()]
    errors = [line for line in lines if line.startswith("error:")]
    if errors:
        return errors[-1]
    return lines[-1] if lines else f"lpv exited with status {returncode}"


def render(binary, scene, out_dir, width, height, frames, warmup, aovs, settings, config=None, timeout=600):
    """Runs `lpv render`; returns (returncode, message). The outputs land in out_dir."""
    cmd = [resolve(binary), "render", "--scene", resolve(scene), "--width", str(width), "--height", str(height),
           "--frames", str(frames), "--warmup", str(warmup), "--out", out_dir,
           "--stats", os.path.join(out_dir, "stats.json")]
    if config:
        cmd += ["--config", resolve(config)]
    if aovs:
        cmd += ["--aov", ",".join(aovs)]
    for key, value in settings.items():
        cmd += ["--set", f"{key}={format_set_value(value)}"]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=renderer_env())
    except subprocess.TimeoutExpired:
        return 124, f"lpv render timed out after {timeout} s"
    except OSError as exc:
        return 127, f"{binary}: cannot run the renderer ({exc.strerror})"
    if done.returncode != 0:
        return done.returncode, renderer_error(done.stderr, done.returncode)
    return 0, ""


def stats_summary(stats):
    """Per-pass GPU medians, frame times and what the renderer's automatic modes chose."""
    summary = {
        "frame_gpu_ms": stats.get("frame_gpu_ms_median"),
        "frame_cpu_ms": stats.get("frame_cpu_ms_median"),
        "passes": {p["name"]: p.get("median_ms") for p in stats.get("passes", []) if "name" in p},
        "device": stats.get("device"),
    }
    if "lpv" in stats:
        summary["lpv"] = stats["lpv"]  # what lpv.mode=auto chose (cascades, extents, iterations)
    return summary


def _read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def _error_map_png(error_map, folder, name):
    path = os.path.join(folder, name)
    write_error_map(path, error_map)
    return _read_bytes(path)


def region_means(image, regions):
    """Mean luminance inside each region [x0, y0, x1, y1] (fractions of width and height)."""
    h, w = image.shape[:2]
    result = {}
    for name, (x0, y0, x1, y1) in regions.items():
        c0, c1 = int(round(x0 * w)), max(int(round(x0 * w)) + 1, int(round(x1 * w)))
        r0, r1 = int(round(y0 * h)), max(int(round(y0 * h)) + 1, int(round(y1 * h)))
        result[name] = float(luminance(image[r0:r1, c0:c1]).mean())
    return result


def run_point(job):
    """Renders one sweep point and scores it; never raises for renderer or input failures.

    job keys: binary, scene, reference (folder or None), width, height, frames, warmup, aovs,
    settings (ordered --set values), config, timeout, regions ({name: [x0, y0, x1, y1]}).
    """
    from .references import Reference

    result = {"status": "failed", "message": "", "stats": None, "full": None, "indirect": None, "one_bounce": None,
              "regions": None}
    files = {}
    with tempfile.TemporaryDirectory(prefix="lpv-point-") as tmp:
        code, message = render(job["binary"], job["scene"], tmp, job["width"], job["height"], job["frames"],
                               job["warmup"], job["aovs"], job["settings"], job.get("config"), job.get("timeout", 600))
        if code != 0:
            result["message"] = message
            return result, files
        try:
            with open(os.path.join(tmp, "stats.json"), encoding="utf-8") as f:
                result["stats"] = stats_summary(json.load(f))
            files["frame.png"] = _read_bytes(os.path.join(tmp, "frame.png"))
            files["frame.exr"] = _read_bytes(os.path.join(tmp, "frame.exr"))
            if job.get("reference"):
                ref = Reference(resolve(job["reference"]), job["width"], job["height"])
                test = exr.read_rgb(os.path.join(tmp, "frame.exr"))
                result["full"], full_map = score(test, ref.full, ref.scales)
                files["error_full.png"] = _error_map_png(full_map, tmp, "error_full.png")
                indirect_path = os.path.join(tmp, "indirect.exr")
                if "indirect" in job["aovs"] and os.path.isfile(indirect_path):
                    test_indirect = exr.read_rgb(indirect_path)
                    result["indirect"], indirect_map = score(test_indirect, ref.indirect, ref.scales)
                    files["indirect.exr"] = _read_bytes(indirect_path)
                    files["error_indirect.png"] = _error_map_png(indirect_map, tmp, "error_indirect.png")
                    if ref.indirect_one_bounce is not None:
                        result["one_bounce"], _ = score(test_indirect, ref.indirect_one_bounce, ref.scales)
                    # Indirect light as a fraction of the reference's direct light: the measure that
                    # stays defined where the reference has no indirect light at all (a lit plane
                    # alone, whose energy ratio and NRMSE are undefined).
                    direct_mean = float(np.mean(ref.direct))
                    result["indirect"]["of_direct"] = (float(np.mean(test_indirect)) / direct_mean
                                                       if direct_mean > 0.0 else None)
                    result["indirect"]["reference_of_direct"] = (float(np.mean(ref.indirect)) / direct_mean
                                                                 if direct_mean > 0.0 else None)
                if job.get("regions"):
                    result["regions"] = {"test": region_means(test, job["regions"]),
                                         "reference": region_means(ref.full, job["regions"])}
                    if result["indirect"] is not None:
                        result["regions"]["test_indirect"] = region_means(test_indirect, job["regions"])
                        result["regions"]["reference_indirect"] = region_means(ref.indirect, job["regions"])
        except ToolkitError as exc:
            result["message"] = str(exc)
            return result, files
        if result["stats"]["frame_gpu_ms"] is None or not np.isfinite(result["stats"]["frame_gpu_ms"]):
            result["message"] = "stats.json has no frame_gpu_ms_median"
            return result, files
    result["status"] = "ok"
    return result, files
