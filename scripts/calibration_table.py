#!/usr/bin/env python3
"""Markdown table of a calibration sweep (configs/sweeps/calibration.json) for docs/LPV_CALIBRATION.md.

Usage: scripts/lpvlab.sh sweep configs/sweeps/calibration.json --jobs 2 --out out/sweeps/calibration
       .venv/bin/python scripts/calibration_table.py out/sweeps/calibration/results.csv

Per scene and setting: indirect energy ratio and NRMSE against the reference's full minus direct
and against its first bounce alone (one_bounce minus direct), the indirect light as a fraction of
the direct light (with the reference's in the scene's `none` row: the measure that stays defined
on a lit plane alone), full-image NRMSE and HDR-FLIP, and whether the full image is closer to the
reference than gi.method=none by each of the two (to three decimals; "tie" when equal).
"""
import csv
import sys

from lpvlab.accuracy import closer_than  # scripts/ is on the path when run as scripts/calibration_table.py


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, TypeError, ValueError):
        return None


def fmt(value):
    return "-" if value is None else f"{value:.3f}"


def setting(row):
    """A short label: "lpv directional + self-exclusion + bounces"; other keys as key=value."""
    values = {key[4:]: row[key] for key in sorted(row) if key.startswith("set:") and row[key] not in ("", None)}
    parts = []
    if "lpv.propagation" in values:
        parts.append(values.pop("lpv.propagation"))
    for key, name in (("lpv.self_exclusion", "self-exclusion"), ("lpv.multiple_bounces", "bounces")):
        if key in values and values.pop(key) == "true":
            parts.append("+ " + name)
    parts += [f"{key.split('.', 1)[-1]}={value}" for key, value in values.items()]
    return " ".join([row["method"]] + parts)


def main(path):
    try:
        with open(path, newline="") as handle:
            rows = [r for r in csv.DictReader(handle) if r.get("status", "ok") == "ok"]
    except OSError as error:
        sys.exit(f"error: {path}: {error.strerror}")
    if not rows or "scene" not in rows[0] or "method" not in rows[0]:
        sys.exit(f"error: {path}: not a sweep results.csv (no rows with scene and method)")
    floors = {r["scene"]: r for r in rows if r["method"] == "none"}
    print("| scene | setting | indirect energy (1st bounce) | indirect NRMSE (1st bounce) | indirect / direct "
          "| full NRMSE | full HDR-FLIP | beats none by NRMSE / FLIP |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        if r["method"] == "none":
            print(f"| {r['scene']} | none (reference indirect / direct {fmt(number(r, 'reference_indirect_of_direct'))}) "
                  f"| | | | {fmt(number(r, 'full_nrmse'))} | {fmt(number(r, 'full_hdr_flip'))} | |")
            continue
        floor = floors.get(r["scene"], {})
        beats = [closer_than(number(r, key), number(floor, key)) for key in ("full_nrmse", "full_hdr_flip")]
        print(f"| {r['scene']} | {setting(r)} | {fmt(number(r, 'indirect_energy_ratio'))} "
              f"({fmt(number(r, 'one_bounce_energy_ratio'))}) | {fmt(number(r, 'indirect_nrmse'))} "
              f"({fmt(number(r, 'one_bounce_nrmse'))}) | {fmt(number(r, 'indirect_of_direct'))} "
              f"| {fmt(number(r, 'full_nrmse'))} | {fmt(number(r, 'full_hdr_flip'))} | {beats[0]} / {beats[1]} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("error: usage: calibration_table.py RESULTS.csv")
    main(sys.argv[1])
