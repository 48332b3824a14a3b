"""docs/ACCURACY.md's calibration table (lpvlab.accuracy.calibration_table): each method at its
shipped settings, energy and NRMSE of the indirect light, and the comparison with gi.method=none."""

from synthetic_results import point

from lpvlab.accuracy import calibration_table


def _scored(p, full_nrmse, energy=None, one_bounce_energy=None, of_direct=None):
    p["full"]["nrmse"] = full_nrmse
    if p["indirect"] is not None:
        p["indirect"].update({"energy_ratio": energy, "nrmse": 0.5, "of_direct": of_direct, "reference_of_direct": 0.25})
    p["one_bounce"] = {"energy_ratio": one_bounce_energy, "nrmse": 0.4}
    return p


def test_each_method_at_its_shipped_settings_against_none():
    points = [
        _scored(point("box", "none", "default", 10, 0.5, 0.9), 0.8, 0.0, 0.0, 0.0),
        # lpv: a manual point that scores better is not what ships; the auto point is.
        _scored(point("box", "lpv", "lpv.cells=32", 40, 0.1, 0.2, settings={"lpv.mode": "manual"}), 0.1, 2.0),
        _scored(point("box", "lpv", "lpv.mode=auto", 20, 0.6, 0.3, settings={"lpv.mode": "auto"}), 0.4, 0.75, 1.2, 0.3),
        _scored(point("box", "ssao", "default", 15, 0.5, 0.9), 0.8, 0.0, 0.0, 0.0),
        point("box", "ssdo", "default", 0, 0, status="failed"),
    ]
    table = calibration_table({"box": points}).splitlines()
    assert len(table) == 2 + 3  # header, separator, lpv, ssao, ssdo (none is the floor, not a row)
    lpv = next(row for row in table if "| lpv |" in row)
    assert "0.75 (1.2)" in lpv and "0.3 (0.25)" in lpv and "0.4 (0.8)" in lpv and "0.6 (0.5)" in lpv
    assert lpv.endswith("| yes / no |")
    assert next(row for row in table if "| ssao |" in row).endswith("| tie / tie |")
    assert "| ssdo | - |" in next(row for row in table if "| ssdo |" in row)
