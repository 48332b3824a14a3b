#!/usr/bin/env python3
"""Table of a variant benchmark (scripts/bench_variants.sh): per variant, the median over runs of
each run's per-frame median GPU time of every pass, the GI passes' total (LPV, SSAO/SSDO, combine),
the rest of the frame, and with an LPV the propagation time per cascade step and its memory.

usage: bench_variants_table.py OUT_DIR VARIANT_COUNT
Reads OUT_DIR/v<i>.name and OUT_DIR/v<i>_run<r>.json; writes OUT_DIR/bench.json.
"""
import glob
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_table import host_line  # noqa: E402

# Passes the direct-lighting frame has without any GI; everything else counts as GI cost.
DIRECT_PASSES = ("shadow", "gbuffer", "light_prepass", "compose", "exposure", "tonemap")


def pass_ms(run, name):
    return next((p["median_ms"] for p in run["passes"] if p["name"] == name), 0.0)


def summarise(runs):
    names = [p["name"] for p in runs[0]["passes"]]
    per_pass = {n: statistics.median(pass_ms(r, n) for r in runs) for n in names}
    propagate = [n for n in names if n.startswith("lpv_propagate_c")]
    gi_total = [sum(pass_ms(r, n) for n in names if n not in DIRECT_PASSES) for r in runs]
    frame = [r["frame_gpu_ms_median"] for r in runs]
    lpv = runs[0].get("lpv") or {}
    steps = sum(c["iterations"] or 0 for c in lpv.get("cascades", []))  # None: radiance hints gather, no steps
    prop = [sum(pass_ms(r, n) for n in propagate) for r in runs]
    return {
        "passes": per_pass,
        "propagate_ms": statistics.median(prop),
        "propagate_steps": steps,
        "ms_per_step": statistics.median(prop) / steps if steps else 0.0,
        "gi_ms": statistics.median(gi_total),
        "frame_ms": statistics.median(frame),
        "frame_range_ms": [min(frame), max(frame)],
        "rest_ms": statistics.median(f - g for f, g in zip(frame, gi_total)),
        "cascades": lpv.get("cascades", []),
        "cells": lpv.get("cells"),
        "memory_bytes": lpv.get("memory_bytes", 0),
        "runs": len(runs),
    }


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 1
    out, count = argv[1], int(argv[2])
    results = []
    for i in range(count):
        with open(os.path.join(out, f"v{i}.name")) as f:
            name = f.read().strip()
        runs = []
        for path in sorted(glob.glob(os.path.join(out, f"v{i}_run*.json"))):
            with open(path) as f:
                runs.append(json.load(f))
        results.append({"variant": name, **summarise(runs)})
    first = json.load(open(glob.glob(os.path.join(out, "v0_run*.json"))[0]))
    meta = {"device": first["device"], "driver": first["driver"], "host": first.get("host"),
            "resolution": first["resolution"],
            "frames": first["frames"], "warmup": first["warmup"], "scene": first["scene"]["path"]}
    with open(os.path.join(out, "bench.json"), "w") as f:
        json.dump({**meta, "variants": results}, f, indent=2)
    print(f"{meta['device']} ({meta['driver']}), {meta['resolution'][0]}x{meta['resolution'][1]}, {meta['scene']}, "
          f"{results[0]['runs']} runs x {meta['frames']} frames (+{meta['warmup']} warm-up), medians in ms")
    print(host_line(meta["host"]))
    print()
    # Columns: the GI passes any variant has, in first-seen order; propagation summed over cascades.
    columns = []
    for r in results:
        for name in r["passes"]:
            shown = "lpv_propagate" if name.startswith("lpv_propagate_c") else name
            if name not in DIRECT_PASSES and shown not in columns:
                columns.append(shown)
    has_lpv = any(r["propagate_steps"] for r in results)
    header = ["variant"] + columns + (["ms/step", "LPV MiB"] if has_lpv else []) + ["GI total", "rest of frame", "frame"]
    print("| " + " | ".join(header) + " |")
    print("|---|" + "---:|" * (len(header) - 1))
    for r in results:
        cells = [r["variant"]]
        for c in columns:
            if c == "lpv_propagate":
                cells.append(f"{r['propagate_ms']:.2f} ({r['propagate_steps']})" if r["propagate_steps"] else "")
            else:
                cells.append(f"{r['passes'][c]:.2f}" if c in r["passes"] else "")
        if has_lpv:
            cells += [f"{r['ms_per_step']:.3f}" if r["propagate_steps"] else "", f"{r['memory_bytes'] / 2**20:.1f}"]
        cells += [f"{r['gi_ms']:.2f}", f"{r['rest_ms']:.2f}", f"{r['frame_ms']:.2f}"]
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
