"""scripts/calibration_table.py: the markdown table of a calibration sweep, its labels and its
comparison with gi.method=none, and one error line for a missing or wrong file."""

import csv
import os
import subprocess
import sys

from conftest import REPO_ROOT

SCRIPT = os.path.join(REPO_ROOT, "scripts", "calibration_table.py")


def _run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def _write(path, rows):
    fields = sorted({k for r in rows for k in r})
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)


def test_table_labels_settings_and_compares_with_none(tmp_path):
    rows = [
        {"scene": "box", "method": "none", "status": "ok", "full_nrmse": "0.9", "full_hdr_flip": "0.5",
         "reference_indirect_of_direct": "1.25"},
        {"scene": "box", "method": "lpv", "status": "ok", "set:lpv.propagation": "directional",
         "set:lpv.self_exclusion": "true", "set:lpv.multiple_bounces": "false", "indirect_energy_ratio": "0.8",
         "one_bounce_energy_ratio": "1.1", "indirect_nrmse": "0.6", "one_bounce_nrmse": "0.4",
         "indirect_of_direct": "1.0", "full_nrmse": "0.4", "full_hdr_flip": "0.6"},
        {"scene": "box", "method": "vpl_gather", "status": "ok", "full_nrmse": "0.9", "full_hdr_flip": "0.2"},
        {"scene": "box", "method": "lpv", "status": "failed", "full_nrmse": "0.1"},
    ]
    path = tmp_path / "results.csv"
    _write(path, rows)
    done = _run(str(path))
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert len(lines) == 2 + 3  # header, separator, three ok rows (the failed one left out)
    assert "none (reference indirect / direct 1.250)" in lines[2]
    assert "| lpv directional + self-exclusion |" in lines[3]
    assert "0.800 (1.100)" in lines[3] and "0.600 (0.400)" in lines[3]
    assert lines[3].endswith("| yes / no |")
    assert lines[4].endswith("| tie / yes |")


def test_missing_or_wrong_file_gives_one_error_line(tmp_path):
    done = _run(str(tmp_path / "absent.csv"))
    assert done.returncode != 0 and done.stderr.strip().startswith("error:") and len(done.stderr.strip().splitlines()) == 1
    other = tmp_path / "other.csv"
    other.write_text("a,b\n1,2\n")
    done = _run(str(other))
    assert done.returncode != 0 and "not a sweep results.csv" in done.stderr
    assert _run().returncode != 0
