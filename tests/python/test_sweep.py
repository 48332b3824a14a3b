"""sweep: file validation, a tiny end-to-end sweep with the committed Cornell box reference,
the cache, failed points, and the same sweep on a Dask LocalCluster giving identical results."""

import csv
import json
import os
import subprocess

import pytest
from conftest import REPO_ROOT, assert_one_line_error, run_lpvlab

from lpvlab.errors import ToolkitError
from lpvlab.sweep import expand_points, load_sweep

TINY = os.path.join(REPO_ROOT, "configs", "sweeps", "tiny.json")


def _write(tmp_path, doc, name="s.json"):
    path = tmp_path / name
    path.write_text(json.dumps(doc))
    return path


BASE = {"scenes": ["cornell_box"], "methods": ["none"]}
# The validation tests check methods against a list given as the renderer's (run_sweep passes
# the real one, `lpv methods --json`; see the tests at the end).
METHODS = ["none", "ssdo", "lpv"]


@pytest.mark.parametrize("change,needle", [
    ({"grdi": {}}, "unknown key 'grdi'"),
    ({"scenes": ["no_such_scene"]}, "scene 'no_such_scene' not found"),
    ({"methods": ["none", "radiosity"]}, "unknown GI method 'radiosity'"),
    ({"width": 640, "height": 480}, "reference of 'cornell_box' is 320x240"),
    ({"scenes": ["textured_mask"]}, "has no reference"),
    ({"grid": {"shadow.resolution": 256}}, "grid.shadow.resolution must be a non-empty list"),
    ({"grid": {"gi.method": ["lpv"]}}, "use \"methods\""),
    ({"grid": {"Shadow Res": [1]}}, "not a config key"),
    ({"method_grid": {"pathtracer": {"a.b": [1]}}}, "unknown GI method 'pathtracer'"),
    ({"scene_set": {"courtyard": {"a.b": 1}}}, "not one of the sweep's scenes"),
    ({"frames": 0}, "'frames' must be an integer >= 1"),
])
def test_bad_sweep_files_name_the_problem(tmp_path, change, needle):
    with pytest.raises(ToolkitError) as info:
        load_sweep(_write(tmp_path, {**BASE, **change}), METHODS)
    assert needle in str(info.value) and "s.json" in str(info.value)


def test_missing_required_keys_and_bad_json(tmp_path):
    with pytest.raises(ToolkitError, match="missing key 'methods'"):
        load_sweep(_write(tmp_path, {"scenes": ["cornell_box"]}))
    bad = tmp_path / "bad.json"
    bad.write_text("{ not json")
    with pytest.raises(ToolkitError, match="not valid JSON"):
        load_sweep(bad)


def test_cli_reports_a_bad_sweep_in_one_line(tmp_path):
    assert_one_line_error(run_lpvlab("sweep", _write(tmp_path, {**BASE, "bogus": 1})), "unknown key 'bogus'")
    assert_one_line_error(run_lpvlab("sweep", tmp_path / "absent.json"), "absent.json: file not found")


def test_points_cross_methods_grid_and_method_grid(tmp_path):
    sweep = load_sweep(_write(tmp_path, {**BASE, "methods": ["none", "lpv"], "grid": {"shadow.resolution": [256, 512]},
                                         "method_grid": {"lpv": {"lpv.cells": [16, 32]}},
                                         "scene_set": {"cornell_box": {"lpv.extent": 1.6}},
                                         "extra_points": [{"method": "lpv", "set": {"lpv.mode": "auto"}}]}))
    points = expand_points(sweep)
    # none: 2 shadow sizes; lpv: 2 shadow sizes x 2 cell counts; one extra auto point.
    assert [p["method"] for p in points] == ["none"] * 2 + ["lpv"] * 4 + ["lpv"]
    assert points[2]["settings"] == {"lpv.extent": 1.6, "shadow.resolution": 256, "lpv.cells": 16, "gi.method": "lpv"}
    assert points[-1]["settings"]["lpv.mode"] == "auto" and points[-1]["extra"]
    assert points[2]["label"] == "shadow.resolution=256, lpv.cells=16" and points[-1]["label"] == "lpv.mode=auto"
    assert len({p["id"] for p in points}) == len(points)


@pytest.fixture(scope="module")
def tiny_local(tmp_path_factory, lpv_binary):
    out = tmp_path_factory.mktemp("tiny_local")
    result = run_lpvlab("sweep", TINY, "--out", out, "--binary", lpv_binary)
    assert result.returncode == 0, result.stderr
    return out, json.loads(result.stdout)


def test_tiny_sweep_writes_csv_json_and_scores_against_the_reference(tiny_local):
    out, summary = tiny_local
    assert summary["points"] == 2 and summary["failed"] == 0 and summary["rendered"] == 2
    with open(out / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["set:shadow.resolution"] for r in rows] == ["256", "512"]
    for row in rows:
        assert row["status"] == "ok" and row["method"] == "none"
        assert float(row["frame_gpu_ms"]) > 0 and float(row["pass:shadow_ms"]) > 0
        # No GI against a reference with all bounces: a clear, non-zero error, well short of total.
        assert 0.05 < float(row["full_hdr_flip"]) < 0.95
        assert 0.0 < float(row["full_ssim"]) < 1.0
        # gi.method=none has no indirect light: energy 0 against all bounces and the first alone,
        # and the reference's indirect light is a stated fraction of its direct light.
        assert float(row["indirect_energy_ratio"]) == 0.0 and float(row["one_bounce_energy_ratio"]) == 0.0
        assert float(row["indirect_of_direct"]) == 0.0 and float(row["reference_indirect_of_direct"]) > 0.1
    doc = json.loads((out / "results.json").read_text())
    assert doc["noise_floor"]["cornell_box"]["full"]["hdr_flip"] < float(rows[0]["full_hdr_flip"])
    for point in doc["points"]:
        folder = out / point["folder"]
        assert (folder / "frame.png").is_file() and (folder / "error_full.png").is_file()


def test_second_run_comes_from_the_cache_with_identical_scores(tiny_local, lpv_binary):
    out, first = tiny_local
    again = run_lpvlab("sweep", TINY, "--out", out, "--binary", lpv_binary)
    assert again.returncode == 0, again.stderr
    summary = json.loads(again.stdout)
    assert summary["cached"] == 2 and summary["rendered"] == 0
    assert [r["full_relmse"] for r in summary["rows"]] == [r["full_relmse"] for r in first["rows"]]


def test_a_point_the_renderer_rejects_is_recorded_as_failed(tmp_path, lpv_binary):
    sweep = _write(tmp_path, {**BASE, "grid": {"no_such.key": [1]}, "frames": 1, "warmup": 0})
    result = run_lpvlab("sweep", sweep, "--out", tmp_path / "out", "--binary", lpv_binary)
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    assert summary["failed"] == 1
    row = summary["rows"][0]
    assert row["status"] == "failed" and "no_such.key" in row["message"] and row["message"].startswith("error:")
    assert (tmp_path / "out" / "results.csv").is_file()


def test_missing_renderer_is_one_line(tmp_path):
    assert_one_line_error(run_lpvlab("sweep", TINY, "--binary", tmp_path / "nope", "--out", tmp_path / "o"),
                          "renderer not found")


def test_dask_local_cluster_gives_identical_results(tiny_local, tmp_path, lpv_binary, monkeypatch):
    from distributed import LocalCluster

    from conftest import SCRIPTS

    out, local = tiny_local
    monkeypatch.setenv("PYTHONPATH", SCRIPTS)  # the worker processes import lpvlab like the client does
    with LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1", processes=True,
                      dashboard_address=":0") as cluster:
        result = run_lpvlab("sweep", TINY, "--out", tmp_path / "dask", "--binary", lpv_binary, "--no-cache",
                            "--scheduler", cluster.scheduler_address)
    assert result.returncode == 0, result.stderr
    remote = json.loads(result.stdout)
    assert remote["rendered"] == 2 and remote["failed"] == 0
    a = json.loads((out / "results.json").read_text())["points"]
    b = json.loads((tmp_path / "dask" / "results.json").read_text())["points"]
    assert [p["id"] for p in a] == [p["id"] for p in b]
    for pa, pb in zip(a, b):
        # Everything but the measured times is identical: same images, same scores, bit for bit.
        assert pa["full"] == pb["full"] and pa["indirect"] == pb["indirect"] and pa["settings"] == pb["settings"]
        assert pa["cache_key"] == pb["cache_key"]
        assert (out / pa["folder"] / "frame.exr").read_bytes() == (tmp_path / "dask" / pb["folder"] / "frame.exr").read_bytes()


def test_unreachable_scheduler_is_one_line(tmp_path, lpv_binary):
    assert_one_line_error(run_lpvlab("sweep", TINY, "--out", tmp_path / "o", "--binary", lpv_binary, "--no-cache",
                                     "--scheduler", "tcp://127.0.0.1:1"), "cannot reach the Dask scheduler")
    assert_one_line_error(run_lpvlab("sweep", TINY, "--out", tmp_path / "o", "--binary", lpv_binary,
                                     "--scheduler", "localhost"), "not an address")


def test_accuracy_regenerates_its_document(tmp_path, lpv_binary):
    paths = tmp_path / "paths"
    paths.mkdir()
    (paths / "still.json").write_text(json.dumps({"scene": "cornell_box", "frames": 2, "width": 32, "height": 24,
                                                  "image": "full"}))
    doc = tmp_path / "ACCURACY.md"
    result = run_lpvlab("accuracy", "--sweep", TINY, "--paths", paths, "--binary", lpv_binary,
                        "--work", tmp_path / "work", "--doc", doc, "--figures", tmp_path / "figures")
    assert result.returncode == 0, result.stderr
    text = doc.read_text()
    assert "![Pareto chart](figures/pareto.png)" in text and (tmp_path / "figures" / "pareto.png").is_file()
    assert "| cornell_box | none | 2/2 |" in text  # the method table row
    assert "| still | default | - | - | 0 / 0 (0) | 0 / 0 |" in text  # a static path is exactly stable
    assert "This run took" in text and "from an empty cache" in text


def test_toolkit_takes_the_gi_methods_from_the_renderer(lpv_binary):
    """The toolkit keeps no list of GI methods: it reads `lpv methods --json`, which must be the
    gi.method key's allowed values (what the renderer's error line names), in the same order."""
    from lpvlab.render_job import renderer_env
    from lpvlab.sweep import renderer_capabilities

    done = subprocess.run([lpv_binary, "render", "--scene", os.path.join(REPO_ROOT, "scenes", "cornell_box.gltf"),
                           "--set", "gi.method=no_such_method"], capture_output=True, text=True, env=renderer_env(),
                          timeout=60)
    assert done.returncode == 1 and "is not one of:" in done.stderr, done.stderr
    allowed = [m.strip() for m in done.stderr.strip().splitlines()[-1].split("is not one of:")[1].split(",")]
    methods = renderer_capabilities(lpv_binary)["gi_methods"]
    assert methods == allowed
    assert "radiance_hints" in methods and "vpl_gather" in methods
    listed = json.loads(subprocess.run([lpv_binary, "methods", "--json"], capture_output=True, text=True, timeout=60).stdout)
    assert sorted(listed["gi_method_summaries"]) == sorted(methods)
    assert "indirect" in listed["aovs"] and "final" in listed["debug_views"]


def test_sweep_rejects_a_method_the_renderer_lacks(tmp_path, lpv_binary):
    result = run_lpvlab("sweep", _write(tmp_path, {**BASE, "methods": ["none", "radiosity"]}), "--binary", lpv_binary,
                        "--out", str(tmp_path / "out"))
    assert_one_line_error(result, "unknown GI method 'radiosity' (the renderer knows: none, ambient")


def _references_with_environment(tmp_path):
    """A references folder whose cornell_box reference names an environment light."""
    folder = tmp_path / "refs" / "cornell_box"
    folder.mkdir(parents=True)
    ref = json.loads(open(os.path.join(REPO_ROOT, "tests", "data", "references", "cornell_box", "reference.json")).read())
    ref["environment"] = {"file": "scenes/environments/sky.exr", "scale": 0.5, "images": ["full"]}
    (folder / "reference.json").write_text(json.dumps(ref))
    return str(tmp_path / "refs")


def test_a_reference_with_an_environment_lights_every_point_with_the_same_map(tmp_path):
    refs = _references_with_environment(tmp_path)
    points = expand_points(load_sweep(_write(tmp_path, {**BASE, "methods": ["none", "ssdo"], "references": refs})))
    for point in points:
        assert point["settings"]["ambient.enabled"] is True
        assert point["settings"]["ambient.intensity"] == 0.5
        assert point["settings"]["ambient.environment"].endswith(os.path.join("scenes", "environments", "sky.exr"))
    # Without an environment in the reference, the sweep adds nothing (ambient stays off).
    plain = expand_points(load_sweep(_write(tmp_path, {**BASE, "methods": ["ssdo"]}, name="plain.json")))
    assert "ambient.enabled" not in plain[0]["settings"]


@pytest.mark.parametrize("change", [{"set": {"ambient.intensity": 1.0}},
                                    {"grid": {"ambient.enabled": [False, True]}},
                                    {"extra_points": [{"method": "ssdo", "set": {"ambient.environment": "x.exr"}}]}])
def test_a_sweep_cannot_change_the_environment_its_reference_was_lit_with(tmp_path, change):
    refs = _references_with_environment(tmp_path)
    with pytest.raises(ToolkitError, match="its reference has an environment light"):
        load_sweep(_write(tmp_path, {**BASE, "references": refs, **change}))
