"""Sweep results written by hand (no renderer): known times and errors for pick and report."""

import json

import numpy as np

from lpvlab import exr


def point(scene, method, label, ms, full_flip, indirect_flip=None, settings=None, status="ok", stats_extra=None,
          passes=None):
    stats = {"frame_gpu_ms": ms, "frame_cpu_ms": ms, "device": "synthetic",
             "passes": passes or {"shadow": ms * 0.25, "gbuffer": ms * 0.25, "gi": ms * 0.5}}
    stats.update(stats_extra or {})
    full = {"hdr_flip": full_flip, "ldr_flip": full_flip, "relmse": full_flip * 2, "ssim": 1 - full_flip,
            "rmse": full_flip}
    indirect = None if indirect_flip is None else {"hdr_flip": indirect_flip, "ldr_flip": indirect_flip,
                                                   "relmse": indirect_flip, "ssim": 1 - indirect_flip,
                                                   "rmse": indirect_flip}
    return {"id": f"{scene}-{method}-{label}", "scene": scene, "method": method, "label": label,
            "grid": {}, "settings": {"gi.method": method, **(settings or {})}, "status": status,
            "message": "" if status == "ok" else "error: --set: unknown value 'ssdo'",
            "stats": stats if status == "ok" else None, "full": full if status == "ok" else None,
            "indirect": indirect if status == "ok" else None, "folder": f"points/{scene}-{method}-{label}",
            "files": []}


def write_results(folder, points, with_images=True, size=(32, 24)):
    """results.json + per-point frame/error PNGs + a reference folder per scene."""
    from PIL import Image

    folder.mkdir(parents=True, exist_ok=True)
    w, h = size
    references = {}
    for scene in sorted({p["scene"] for p in points}):
        ref = folder / "refs" / scene
        ref.mkdir(parents=True, exist_ok=True)
        rng = np.random.default_rng(len(scene))
        direct = rng.random((h, w, 3)).astype(np.float32)
        exr.write_rgb(ref / "direct.exr", direct)
        exr.write_rgb(ref / "full.exr", direct * 1.5)
        (ref / "reference.json").write_text(json.dumps({"width": w, "height": h, "spp": 4}))
        references[scene] = str(ref)
    if with_images:
        for p in points:
            pf = folder / p["folder"]
            pf.mkdir(parents=True, exist_ok=True)
            Image.new("RGB", (w, h), (200, 100, 50)).save(pf / "frame.png")
            Image.new("RGB", (w, h), (20, 10, 50)).save(pf / "error_full.png")
    doc = {"sweep": {"name": "synthetic", "references": references}, "renderer": {"sha256": "0" * 64},
           "points": points, "noise_floor": {s: {"spp": 4, "full": {"hdr_flip": 0.01}} for s in references}}
    (folder / "results.json").write_text(json.dumps(doc))
    return folder / "results.json"
