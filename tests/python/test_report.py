import json

import numpy as np
from conftest import assert_one_line_error, run_lpvlab
from synthetic_results import point, write_results

from lpvlab.report import equal_error, equal_time, pareto_front


def test_pareto_front_keeps_only_non_dominated_points():
    pairs = [(1.0, 0.5), (2.0, 0.3), (3.0, 0.4), (4.0, 0.1), (2.0, 0.6), (5.0, 0.1)]
    # (3, 0.4) is beaten by (2, 0.3); (2, 0.6) by (1, 0.5); (5, 0.1) by (4, 0.1).
    assert pareto_front(pairs) == [0, 1, 3]


def _points():
    return [point("box", "none", "a", 10.0, 0.5), point("box", "lpv", "fast", 20.0, 0.2, 0.4),
            point("box", "lpv", "slow", 60.0, 0.1, 0.2), point("box", "ssdo", "x", 1.0, 0.1, status="failed"),
            point("yard", "none", "a", 5.0, 0.3), point("yard", "lpv", "b", 15.0, 0.2)]


def test_equal_time_and_equal_error_tables():
    box = [p for p in _points() if p["scene"] == "box" and p["status"] == "ok"]
    assert equal_time(box, "full.hdr_flip", [15.0, 30.0, 100.0]) == {"none": [0.5, 0.5, 0.5],
                                                                      "lpv": [None, 0.2, 0.1]}
    assert equal_error(box, "full.hdr_flip", [0.15, 0.3, 0.6]) == {"none": [None, None, 10.0],
                                                                    "lpv": [60.0, 20.0, 20.0]}


def test_report_writes_charts_grids_and_markdown(tmp_path):
    results = write_results(tmp_path / "r", _points())
    out = tmp_path / "report"
    result = run_lpvlab("report", results, "--out", out, "--budgets-ms", "15,30,100")
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    from PIL import Image

    for name in ("pareto.png", "passes.png", "grid_box.jpg", "grid_yard.jpg"):
        with Image.open(out / name) as im:
            assert im.size[0] > 300 and im.size[1] > 150
            # A chart, not a blank canvas: many distinct colours.
            assert len(np.unique(np.asarray(im.convert("RGB")).reshape(-1, 3), axis=0)) > 20
    md = (out / "report.md").read_text()
    assert "![error against frame time](pareto.png)" in md and "grid_box.jpg" in md
    assert "| lpv | - | 0.2 | 0.1 |" in md  # the equal-time row for the given budgets
    assert "failed: error: --set: unknown value 'ssdo'" in md
    assert summary["scenes"]["box"]["pick"]["pick"]["label"] == "slow"
    assert summary["scenes"]["yard"]["pick"]["pick"]["label"] == "b"


def test_bad_input(tmp_path):
    results = write_results(tmp_path / "r", _points())
    assert_one_line_error(run_lpvlab("report", results, "--budgets-ms", "fast"), "--budgets-ms")
    assert_one_line_error(run_lpvlab("report", tmp_path / "missing"), "file not found")
