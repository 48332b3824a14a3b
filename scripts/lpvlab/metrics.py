"""Image error metrics: relMSE, RMSE, SSIM, HDR-FLIP and LDR-FLIP.

Conventions (also in docs/REFERENCE.md):
- relMSE = mean((x - y)^2 / (y^2 + 0.01)) over all pixels and colour channels,
  x = test, y = reference.
- RMSE = sqrt(mean((x - y)^2)) over all pixels and channels.
- SSIM (Wang et al. 2004) is computed on luminance, with an 11x11 Gaussian window of
  sigma 1.5, K1 = 0.01, K2 = 0.03, over the 'valid' region (no padding), with the
  data range passed in by the caller.
- FLIP via flip_evaluator.evaluate, which calls sys.exit() on bad input, so every
  input is validated here first and a MetricError is raised instead.
"""

import numpy as np

from .errors import ToolkitError
from .tonemap import ldr_display, luminance

RELMSE_EPSILON = 0.01
SSIM_SIGMA = 1.5
SSIM_RADIUS = 5  # 11x11 window, as in Wang et al.
SSIM_K1 = 0.01
SSIM_K2 = 0.03


class MetricError(ToolkitError):
    """Inputs a metric cannot score (shape mismatch, NaN, negative HDR values...)."""


def _check_pair(test, reference, what):
    test = np.asarray(test)
    reference = np.asarray(reference)
    if test.shape != reference.shape:
        raise MetricError(f"{what}: image sizes differ: test {test.shape} vs reference {reference.shape}")
    if test.size == 0:
        raise MetricError(f"{what}: empty image")
    for name, image in (("test", test), ("reference", reference)):
        if not np.issubdtype(image.dtype, np.number):
            raise MetricError(f"{what}: {name} image is not numeric")
        if not np.all(np.isfinite(image)):
            raise MetricError(f"{what}: {name} image contains NaN or infinite values")
    return test.astype(np.float64), reference.astype(np.float64)


def relmse(test, reference):
    x, y = _check_pair(test, reference, "relMSE")
    return float(np.mean((x - y) ** 2 / (y * y + RELMSE_EPSILON)))


def rmse(test, reference):
    x, y = _check_pair(test, reference, "RMSE")
    return float(np.sqrt(np.mean((x - y) ** 2)))


def nrmse(test, reference):
    """RMSE over the reference's mean (all channels): an error on the scale of the light itself,
    so that it reads the same in a bright and a dark scene. None for an all-black reference."""
    x, y = _check_pair(test, reference, "NRMSE")
    mean = float(np.mean(y))
    if not mean > 0.0:
        return None
    return float(np.sqrt(np.mean((x - y) ** 2)) / mean)


def energy_ratio(test, reference):
    """mean(test) / mean(reference): 1 when the image carries the reference's energy. None for an
    all-black reference."""
    x, y = _check_pair(test, reference, "energy ratio")
    mean = float(np.mean(y))
    if not mean > 0.0:
        return None
    return float(np.mean(x) / mean)


def _gaussian_kernel(sigma=SSIM_SIGMA, radius=SSIM_RADIUS):
    offsets = np.arange(-radius, radius + 1, dtype=np.float64)
    weights = np.exp(-0.5 * (offsets / sigma) ** 2)
    return weights / weights.sum()


def _filter_valid(image, kernel):
    """Separable correlation keeping only the fully covered ('valid') pixels."""
    rows = np.apply_along_axis(lambda r: np.convolve(r, kernel, mode="valid"), 1, image)
    return np.apply_along_axis(lambda c: np.convolve(c, kernel, mode="valid"), 0, rows)


def ssim(test, reference, data_range):
    """Mean SSIM of the luminance of two HxWx3 images (or of two HxW images)."""
    x, y = _check_pair(test, reference, "SSIM")
    if not np.isfinite(data_range) or data_range <= 0.0:
        raise MetricError(f"SSIM: data_range must be positive, got {data_range}")
    if x.ndim == 3:
        x, y = luminance(x), luminance(y)
    window = 2 * SSIM_RADIUS + 1
    if x.shape[0] < window or x.shape[1] < window:
        raise MetricError(f"SSIM: images must be at least {window}x{window} pixels, got {x.shape[1]}x{x.shape[0]}")
    kernel = _gaussian_kernel()
    mu_x, mu_y = _filter_valid(x, kernel), _filter_valid(y, kernel)
    var_x = _filter_valid(x * x, kernel) - mu_x * mu_x
    var_y = _filter_valid(y * y, kernel) - mu_y * mu_y
    cov_xy = _filter_valid(x * y, kernel) - mu_x * mu_y
    c1 = (SSIM_K1 * data_range) ** 2
    c2 = (SSIM_K2 * data_range) ** 2
    ssim_map = ((2 * mu_x * mu_y + c1) * (2 * cov_xy + c2)) / ((mu_x**2 + mu_y**2 + c1) * (var_x + var_y + c2))
    return float(np.mean(ssim_map))


def _check_flip_inputs(test, reference, mode):
    x, y = _check_pair(test, reference, f"{mode}-FLIP")
    if x.ndim != 3 or x.shape[2] != 3:
        raise MetricError(f"{mode}-FLIP: images must be HxWx3, got shape {x.shape}")
    if x.min() < 0.0 or y.min() < 0.0:
        raise MetricError(f"{mode}-FLIP: images must be non-negative")
    if mode == "LDR" and (x.max() > 1.0 or y.max() > 1.0):
        raise MetricError("LDR-FLIP: images must lie in [0, 1]")
    return np.ascontiguousarray(x, dtype=np.float32), np.ascontiguousarray(y, dtype=np.float32)


def flip_exposure_range(full_reference):
    """The HDR-FLIP exposure parameters FLIP would pick for this (full) reference.

    Passing the same parameters when scoring the direct and indirect parts keeps
    all of a scene's images on one scale, and lets an all-black part be scored.
    """
    import flip_evaluator

    _, y = _check_flip_inputs(full_reference, full_reference, "HDR")
    if luminance(y).max() <= 0.0:
        raise MetricError("HDR-FLIP: the full reference is black; no exposure range can be derived")
    _, _, params = flip_evaluator.evaluate(y, y, "HDR", applyMagma=False, computeMeanError=False)
    return {k: params[k] for k in ("startExposure", "stopExposure", "numExposures")}


def flip_hdr(test, reference, exposure):
    """Mean HDR-FLIP and the error map (HxW); exposure from flip_exposure_range()."""
    import flip_evaluator

    x, y = _check_flip_inputs(test, reference, "HDR")
    start, stop = float(exposure["startExposure"]), float(exposure["stopExposure"])
    if not (np.isfinite(start) and np.isfinite(stop) and start <= stop):
        raise MetricError(f"HDR-FLIP: bad exposure range [{start}, {stop}]")
    params = {"startExposure": start, "stopExposure": stop, "numExposures": int(exposure["numExposures"])}
    error_map, mean_error, _ = flip_evaluator.evaluate(y, x, "HDR", applyMagma=False, parameters=params)
    return float(mean_error), np.asarray(error_map)[:, :, 0]


def flip_ldr(test, reference, exposure_scale):
    """Mean LDR-FLIP of both images after the project's display transform, and the map."""
    import flip_evaluator

    if not np.isfinite(exposure_scale) or exposure_scale <= 0.0:
        raise MetricError(f"LDR-FLIP: exposure scale must be positive, got {exposure_scale}")
    x, y = _check_pair(test, reference, "LDR-FLIP")
    x, y = _check_flip_inputs(ldr_display(x, exposure_scale), ldr_display(y, exposure_scale), "LDR")
    error_map, mean_error, _ = flip_evaluator.evaluate(y, x, "LDR", applyMagma=False)
    return float(mean_error), np.asarray(error_map)[:, :, 0]
