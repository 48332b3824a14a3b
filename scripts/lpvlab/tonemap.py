"""The display transform used to make LDR-FLIP inputs.

This mirrors the renderer's default tone mapping in shaders/shared/color.h
(filmic Hejl-Burgess-Dawson curve with automatic exposure from the log-average
luminance, key 0.18). Keep the two in step: if the shader changes its operator,
delta or key, change ldr_display() to match.
"""

import numpy as np

LUMINANCE_WEIGHTS = np.array([0.2126, 0.7152, 0.0722], dtype=np.float64)
LOG_AVERAGE_DELTA = 1e-4  # keeps log() finite on black pixels
DEFAULT_KEY = 0.18


def luminance(rgb):
    """Rec. 709 luminance of an HxWx3 linear image."""
    return np.asarray(rgb, dtype=np.float64) @ LUMINANCE_WEIGHTS


def log_average_luminance(rgb, delta=LOG_AVERAGE_DELTA):
    """exp(mean(log(delta + Y))), the geometric mean used by auto exposure."""
    return float(np.exp(np.mean(np.log(delta + np.maximum(luminance(rgb), 0.0)))))


def auto_exposure_scale(reference_rgb, key=DEFAULT_KEY):
    """The multiplier that maps the reference's log-average luminance to the key."""
    return key / log_average_luminance(reference_rgb)


def filmic_hejl(rgb):
    """Hejl-Burgess-Dawson filmic curve; its output is already display-encoded (gamma included)."""
    x = np.maximum(0.0, np.asarray(rgb, dtype=np.float64) - 0.004)
    return (x * (6.2 * x + 0.5)) / (x * (6.2 * x + 1.7) + 0.06)


def ldr_display(rgb, exposure_scale):
    """Linear radiance -> display values in [0, 1], as the renderer shows them."""
    return np.clip(filmic_hejl(np.asarray(rgb, dtype=np.float64) * exposure_scale), 0.0, 1.0)
