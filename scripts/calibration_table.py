#!/usr/bin/env python3
"""Markdown table of a calibration sweep (configs/sweeps/calibration.json) for docs/LPV_CALIBRATION.md.

Usage: scripts/lpvlab.sh sweep configs/sweeps/calibration.json --jobs 2 --out out/sweeps/calibration
       .venv/bin/python scripts/calibration_table.py out/sweeps/calibration/results.csv

Per scene and setting: indirect energy ratio (mean against the reference's full minus direct),
indirect NRMSE, full-image NRMSE and HDR-FLIP, and whether the full image is closer to the
reference than gi.method=none by each of the two.
"""
import csv
import sys


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, TypeError, ValueError):
        return None


def fmt(value):
    return "-" if value is None else f"{value:.3f}"


def setting(row):
    parts = [f"{key[4:]}={row[key]}" for key in sorted(row) if key.startswith("set:") and row[key] not in ("", None)]
    return row["method"] + (" " + " ".join(parts) if parts else "")


def main(path):
    try:
        with open(path, newline="") as handle:
            rows = [r for r in csv.DictReader(handle) if r.get("status", "ok") == "ok"]
    except OSError as error:
        sys.exit(f"error: {path}: {error.strerror}")
    if not rows or "scene" not in rows[0] or "method" not in rows[0]:
        sys.exit(f"error: {path}: not a sweep results.csv (no rows with scene and method)")
    floors = {r["scene"]: r for r in rows if r["method"] == "none"}
    print("| scene | setting | indirect energy | indirect NRMSE | full NRMSE (none) | full HDR-FLIP (none) | beats none by NRMSE / FLIP |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        if r["method"] == "none":
            continue
        floor = floors.get(r["scene"], {})
        full_nrmse, full_flip = number(r, "full_nrmse"), number(r, "full_hdr_flip")
        none_nrmse, none_flip = number(floor, "full_nrmse"), number(floor, "full_hdr_flip")
        beats = [
            "-" if a is None or b is None else ("yes" if a < b else "no")
            for a, b in ((full_nrmse, none_nrmse), (full_flip, none_flip))
        ]
        print(f"| {r['scene']} | {setting(r)} | {fmt(number(r, 'indirect_energy_ratio'))} | {fmt(number(r, 'indirect_nrmse'))} "
              f"| {fmt(full_nrmse)} ({fmt(none_nrmse)}) | {fmt(full_flip)} ({fmt(none_flip)}) | {beats[0]} / {beats[1]} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("error: usage: calibration_table.py RESULTS.csv")
    main(sys.argv[1])
