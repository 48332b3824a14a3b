"""The `compare` subcommand: scores a renderer image (and its indirect part) against a reference.

The full image is test vs reference. The indirect part, when asked for, is the
renderer's indirect image vs (reference full - reference direct). All scores use
scales taken from the full reference so that full and indirect are comparable:
HDR-FLIP's exposure range, LDR-FLIP's auto exposure, SSIM's data range
(max luminance of the full reference).
"""

import numpy as np

from . import exr
from .errors import ToolkitError
from .metrics import energy_ratio, flip_exposure_range, flip_hdr, flip_ldr, nrmse, relmse, rmse, ssim
from .tonemap import auto_exposure_scale, luminance


def add_arguments(parser):
    parser.add_argument("--test", required=True, help="renderer image (linear radiance EXR)")
    parser.add_argument("--ref", required=True, help="reference full image (EXR)")
    parser.add_argument("--test-indirect", help="renderer's indirect-only image (EXR)")
    parser.add_argument("--ref-direct", help="reference direct-only image (EXR); with --test-indirect")
    parser.add_argument("--error-map", help="write the full image's HDR-FLIP map as a colour-mapped PNG")
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")


def _load_checked(path, what, shape=None):
    image = exr.read_rgb(path)
    if not np.all(np.isfinite(image)):
        bad = int(np.count_nonzero(~np.isfinite(image)))
        raise ToolkitError(f"{path}: {what} contains {bad} NaN or infinite values")
    if shape is not None and image.shape != shape:
        raise ToolkitError(
            f"{path}: {what} is {image.shape[1]}x{image.shape[0]}, expected {shape[1]}x{shape[0]} like the reference"
        )
    return image


def score(test, reference, scales):
    """All metrics of one test/reference pair; returns (dict, HDR-FLIP map)."""
    hdr_flip, hdr_map = flip_hdr(test, np.maximum(reference, 0.0), scales["flip_exposure"])
    ldr_flip, _ = flip_ldr(np.maximum(test, 0.0), np.maximum(reference, 0.0), scales["ldr_exposure_scale"])
    result = {
        "hdr_flip": hdr_flip,
        "ldr_flip": ldr_flip,
        "relmse": relmse(test, reference),
        "ssim": ssim(test, reference, scales["ssim_data_range"]),
        "rmse": rmse(test, reference),
        "nrmse": nrmse(test, reference),
        "energy_ratio": energy_ratio(test, reference),
    }
    return result, hdr_map


def scales_from_reference(full_reference):
    data_range = float(luminance(full_reference).max())
    if data_range <= 0.0:
        raise ToolkitError("the full reference image is black; nothing can be scored against it")
    return {
        "flip_exposure": flip_exposure_range(full_reference),
        "ldr_exposure_scale": auto_exposure_scale(full_reference),
        "ssim_data_range": data_range,
    }


def run_compare(test_path, ref_path, test_indirect_path=None, ref_direct_path=None, error_map_path=None):
    if (test_indirect_path is None) != (ref_direct_path is None):
        raise ToolkitError("--test-indirect and --ref-direct must be given together")
    reference = _load_checked(ref_path, "reference")
    test = _load_checked(test_path, "test image", reference.shape)
    scales = scales_from_reference(reference)
    full, hdr_map = score(test, reference, scales)
    report = {
        "test": str(test_path),
        "reference": str(ref_path),
        "width": reference.shape[1],
        "height": reference.shape[0],
        "scales": scales,
        "full": full,
    }
    if test_indirect_path is not None:
        ref_direct = _load_checked(ref_direct_path, "reference direct image", reference.shape)
        test_indirect = _load_checked(test_indirect_path, "test indirect image", reference.shape)
        # The reference's indirect part is a difference of two noisy renders and can dip
        # below zero; relMSE/RMSE/SSIM see it as is, FLIP (which needs >= 0) sees it clamped.
        ref_indirect = reference - ref_direct
        report["test_indirect"] = str(test_indirect_path)
        report["ref_direct"] = str(ref_direct_path)
        report["indirect"], _ = score(test_indirect, ref_indirect, scales)
    if error_map_path is not None:
        write_error_map(error_map_path, hdr_map)
        report["error_map"] = str(error_map_path)
    return report


def write_error_map(path, error_map):
    """FLIP values in [0, 1] through matplotlib's magma colour map, saved as PNG."""
    import matplotlib

    matplotlib.use("Agg")
    from PIL import Image

    rgba = matplotlib.colormaps["magma"](np.clip(error_map, 0.0, 1.0))
    Image.fromarray((rgba[:, :, :3] * 255.0 + 0.5).astype(np.uint8)).save(path)


def format_table(report):
    parts = [p for p in ("full", "indirect") if p in report]
    metrics = ["hdr_flip", "ldr_flip", "relmse", "ssim", "rmse", "nrmse", "energy_ratio"]
    lines = [f"{'metric':<14}" + "".join(f"{p:>14}" for p in parts)]
    for m in metrics:
        values = [report[p][m] for p in parts]
        lines.append(f"{m:<14}" + "".join(f"{'-':>14}" if v is None else f"{v:>14.6g}" for v in values))
    return "\n".join(lines)
