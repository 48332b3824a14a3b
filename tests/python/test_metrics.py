import math

import numpy as np
import pytest

from lpvlab import metrics, tonemap
from lpvlab.metrics import MetricError


def _image(seed=0, shape=(24, 32, 3)):
    return np.random.default_rng(seed).random(shape).astype(np.float32) * 2.0


def test_identical_images_score_perfectly():
    y = _image()
    exposure = metrics.flip_exposure_range(y)
    assert metrics.relmse(y, y) == 0.0
    assert metrics.rmse(y, y) == 0.0
    assert metrics.ssim(y, y, data_range=2.0) == pytest.approx(1.0, abs=1e-12)
    assert metrics.flip_hdr(y, y, exposure)[0] == 0.0
    assert metrics.flip_ldr(y, y, tonemap.auto_exposure_scale(y))[0] == 0.0


def test_constant_offset_gives_hand_computed_relmse_and_rmse():
    # y = 0.3 everywhere, x = y + 0.1: relMSE = 0.1^2 / (0.3^2 + 0.01) = 0.01 / 0.1 = 0.1, RMSE = 0.1.
    y = np.full((8, 8, 3), 0.3)
    x = y + 0.1
    assert metrics.relmse(x, y) == pytest.approx(0.1, rel=1e-12)
    assert metrics.rmse(x, y) == pytest.approx(0.1, rel=1e-12)
    # relMSE is asymmetric: the denominator uses the reference, 0.01 / (0.4^2 + 0.01) = 1/17.
    assert metrics.relmse(y, x) == pytest.approx(1.0 / 17.0, rel=1e-12)


def test_ssim_of_constant_images_is_the_luminance_term():
    # No variance: SSIM = (2ab + C1)/(a^2 + b^2 + C1), C1 = (0.01 L)^2; the contrast term is C2/C2 = 1.
    a, b, data_range = 0.5, 0.25, 1.0
    c1 = (0.01 * data_range) ** 2
    expected = (2 * a * b + c1) / (a * a + b * b + c1)
    value = metrics.ssim(np.full((16, 16), b), np.full((16, 16), a), data_range)
    assert value == pytest.approx(expected, rel=1e-9)


def test_ssim_matches_scikit_image_reference_implementation():
    skimage_metrics = pytest.importorskip("skimage.metrics")
    y = _image(1)
    x = np.clip(y + np.random.default_rng(2).normal(0, 0.2, y.shape), 0, None)
    ours = metrics.ssim(x, y, data_range=2.0)
    theirs = skimage_metrics.structural_similarity(
        tonemap.luminance(x), tonemap.luminance(y), gaussian_weights=True, sigma=1.5,
        use_sample_covariance=False, data_range=2.0)
    assert ours == pytest.approx(theirs, abs=1e-6)
    assert ours < 0.95  # the noise must actually show


@pytest.mark.parametrize("bad", ["shape", "nan", "negative"])
def test_flip_input_validation_raises_instead_of_exiting(bad):
    y = _image()
    x = y.copy()
    if bad == "shape":
        x = x[:-1]
    elif bad == "nan":
        x[3, 4, 1] = np.nan
    else:
        x[0, 0, 0] = -0.5
    exposure = metrics.flip_exposure_range(y)
    with pytest.raises(MetricError):
        metrics.flip_hdr(x, y, exposure)
    if bad != "negative":  # LDR clamps after tone mapping, negatives are legal there
        with pytest.raises(MetricError):
            metrics.flip_ldr(x, y, 1.0)


def test_flip_rejects_bad_exposure_and_black_full_reference():
    y = _image()
    with pytest.raises(MetricError):
        metrics.flip_hdr(y, y, {"startExposure": 2.0, "stopExposure": -1.0, "numExposures": 2})
    with pytest.raises(MetricError):
        metrics.flip_exposure_range(np.zeros_like(y))
    with pytest.raises(MetricError):
        metrics.flip_ldr(y, y, float("nan"))


def test_black_part_is_scored_on_the_full_references_scale():
    full = _image()
    exposure = metrics.flip_exposure_range(full)
    black = np.zeros_like(full)
    assert metrics.flip_hdr(black, black, exposure)[0] == 0.0
    error, error_map = metrics.flip_hdr(full * 0.5, black, exposure)
    assert error > 0.0 and error_map.shape == full.shape[:2]


def test_flip_grows_with_the_error():
    y = _image()
    exposure = metrics.flip_exposure_range(y)
    small = metrics.flip_hdr(y * 1.05, y, exposure)[0]
    large = metrics.flip_hdr(y * 1.5, y, exposure)[0]
    assert 0.0 < small < large


def test_filmic_curve_and_auto_exposure():
    assert tonemap.filmic_hejl(0.004) == 0.0
    assert tonemap.filmic_hejl(0.0) == 0.0
    # x = 1: (6.2 + 0.5) / (6.2 + 1.7 + 0.06) with x = 1 - 0.004 -> compute by hand below.
    x = 0.996
    assert tonemap.filmic_hejl(1.0) == pytest.approx(x * (6.2 * x + 0.5) / (x * (6.2 * x + 1.7) + 0.06))
    assert tonemap.filmic_hejl(1e6) == pytest.approx(1.0, abs=1e-6)
    grey = np.full((4, 4, 3), 0.5)
    assert tonemap.log_average_luminance(grey) == pytest.approx(0.5 + tonemap.LOG_AVERAGE_DELTA, rel=1e-12)
    assert tonemap.auto_exposure_scale(grey) == pytest.approx(0.18 / (0.5 + 1e-4), rel=1e-12)
    assert math.isclose(float(tonemap.luminance(np.array([1.0, 1.0, 1.0]))), 1.0)


def test_nrmse_and_energy_ratio_by_hand():
    reference = np.full((4, 4, 3), 2.0)
    test = reference.copy()
    test[0, 0, :] = 6.0  # one pixel 4 too bright: RMSE sqrt(16 / 16) = 1, mean 2.25
    assert metrics.nrmse(test, reference) == pytest.approx(0.5)
    assert metrics.energy_ratio(test, reference) == pytest.approx(2.25 / 2.0)
    assert metrics.energy_ratio(0.5 * reference, reference) == pytest.approx(0.5)
    # An all-black reference has no scale: no number rather than a division by zero.
    assert metrics.nrmse(test, np.zeros_like(reference)) is None
    assert metrics.energy_ratio(test, np.zeros_like(reference)) is None
    with pytest.raises(MetricError):
        metrics.nrmse(test[:2], reference)
