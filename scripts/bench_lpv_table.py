#!/usr/bin/env python3
"""Tables of the LPV benchmark (scripts/bench_lpv.sh): per variant, the median over runs of each
run's per-frame median GPU time of every LPV pass, the LPV total, the rest of the frame and the
propagation time per cascade step.

usage: bench_lpv_table.py OUT_DIR VARIANT_COUNT
Reads OUT_DIR/v<i>.name and OUT_DIR/v<i>_run<r>.json; writes OUT_DIR/bench_lpv.json.
"""
import glob
import json
import os
import statistics
import sys

LPV_PASSES = ("rsm", "lpv_inject", "lpv_geometry", "lpv_resolve")


def pass_ms(run, name):
    return next((p["median_ms"] for p in run["passes"] if p["name"] == name), 0.0)


def summarise(runs):
    names = [p["name"] for p in runs[0]["passes"]]
    per_pass = {n: statistics.median(pass_ms(r, n) for r in runs) for n in names}
    propagate = [n for n in names if n.startswith("lpv_propagate_c")]
    lpv_total = [sum(pass_ms(r, n) for n in names if n in LPV_PASSES or n in propagate) for r in runs]
    frame = [r["frame_gpu_ms_median"] for r in runs]
    lpv = runs[0].get("lpv") or {}
    steps = sum(c["iterations"] for c in lpv.get("cascades", []))
    prop = [sum(pass_ms(r, n) for n in propagate) for r in runs]
    return {
        "passes": per_pass,
        "propagate_ms": statistics.median(prop),
        "propagate_steps": steps,
        "ms_per_step": statistics.median(prop) / steps if steps else 0.0,
        "lpv_ms": statistics.median(lpv_total),
        "frame_ms": statistics.median(frame),
        "frame_range_ms": [min(frame), max(frame)],
        "rest_ms": statistics.median(f - l for f, l in zip(frame, lpv_total)),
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
    meta = {"device": first["device"], "driver": first["driver"], "resolution": first["resolution"],
            "frames": first["frames"], "warmup": first["warmup"], "scene": first["scene"]["path"]}
    with open(os.path.join(out, "bench_lpv.json"), "w") as f:
        json.dump({**meta, "variants": results}, f, indent=2)
    print(f"{meta['device']} ({meta['driver']}), {meta['resolution'][0]}x{meta['resolution'][1]}, {meta['scene']}, "
          f"{results[0]['runs']} runs x {meta['frames']} frames (+{meta['warmup']} warm-up), medians in ms")
    print()
    print("| variant | rsm | inject | geometry | propagate (steps) | ms/step | resolve | LPV total | rest of frame | frame | LPV MiB |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in results:
        p = r["passes"]
        print(f"| {r['variant']} | {p.get('rsm', 0):.2f} | {p.get('lpv_inject', 0):.2f} | {p.get('lpv_geometry', 0):.2f} "
              f"| {r['propagate_ms']:.2f} ({r['propagate_steps']}) | {r['ms_per_step']:.3f} | {p.get('lpv_resolve', 0):.2f} "
              f"| {r['lpv_ms']:.2f} | {r['rest_ms']:.2f} | {r['frame_ms']:.2f} | {r['memory_bytes'] / 2**20:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
