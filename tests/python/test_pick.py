import json

import pytest
from conftest import assert_one_line_error, run_lpvlab
from synthetic_results import point, write_results

from lpvlab.pick import pick_scene


def _points():
    return [
        point("box", "none", "a", 10.0, 0.50),
        point("box", "lpv", "cells=16", 20.0, 0.104),   # within 5 % of the best (0.100): cheapest such
        point("box", "lpv", "cells=32", 40.0, 0.100),   # the best
        point("box", "lpv", "cells=64", 80.0, 0.101),
        point("box", "lpv", "auto", 30.0, 0.120, settings={"lpv.mode": "auto"},
              stats_extra={"lpv": {"cascades": 2, "cells": 32, "iterations": 12}}),
        point("box", "ssdo", "x", 5.0, 0.01, status="failed"),  # failed points never win
        point("yard", "none", "a", 8.0, 0.3),
        point("yard", "lpv", "b", 9.0, 0.2),
    ]


def test_cheapest_within_margin_and_auto_comparison():
    result = pick_scene([p for p in _points() if p["scene"] == "box"], "full.hdr_flip", 0.05, 0.0)
    assert result["best"]["label"] == "cells=32" and result["best"]["error"] == pytest.approx(0.1)
    assert result["limit"] == pytest.approx(0.105)
    assert result["pick"]["label"] == "cells=16" and result["within_margin"] == 3
    assert result["speedup_over_best"] == pytest.approx(2.0)
    (auto,) = result["auto"]
    assert auto["within_margin"] is False and auto["time_vs_pick"] == pytest.approx(1.5)
    assert auto["error_vs_best"] == pytest.approx(1.2)
    assert auto["auto_chose"] == {"cascades": 2, "cells": 32, "iterations": 12}


def test_zero_margin_picks_the_best_and_a_wide_margin_the_fastest():
    box = [p for p in _points() if p["scene"] == "box"]
    assert pick_scene(box, "full.hdr_flip", 0.0, 0.0)["pick"]["label"] == "cells=32"
    assert pick_scene(box, "full.hdr_flip", 10.0, 0.0)["pick"]["label"] == "a"


def test_ssim_is_turned_into_an_error():
    box = [p for p in _points() if p["scene"] == "box"]
    assert pick_scene(box, "full.ssim", 0.0, 0.0)["best"]["label"] == "cells=32"


def test_cli_per_scene_json_and_table(tmp_path):
    results = write_results(tmp_path / "r", _points(), with_images=False)
    out = run_lpvlab("pick", results, "--margin", "0.05")
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    assert set(report["scenes"]) == {"box", "yard"}
    assert report["scenes"]["box"]["pick"]["label"] == "cells=16"
    assert report["scenes"]["yard"]["pick"]["label"] == "b"
    table = run_lpvlab("pick", results, "--table")
    assert table.returncode == 0 and "cells=16" in table.stdout and "outside" in table.stdout


def test_indirect_metric_without_indirect_scores_says_so(tmp_path):
    results = write_results(tmp_path / "r", _points(), with_images=False)
    report = json.loads(run_lpvlab("pick", results, "--metric", "indirect.hdr_flip").stdout)
    assert report["scenes"]["box"]["points"] == 0 and "indirect.hdr_flip" in report["scenes"]["box"]["note"]


def test_bad_input(tmp_path):
    assert_one_line_error(run_lpvlab("pick", tmp_path / "none.json"), "file not found")
    (tmp_path / "x.json").write_text("{\"no\": 1}")
    assert_one_line_error(run_lpvlab("pick", tmp_path / "x.json"), "not a sweep results file")
    results = write_results(tmp_path / "r", _points(), with_images=False)
    assert_one_line_error(run_lpvlab("pick", results, "--margin", "-1"), "--margin")
