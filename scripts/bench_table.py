#!/usr/bin/env python3
"""Combines the stats JSON of repeated benchmark runs into one table of medians.

usage: bench_table.py OUT.json RUN.json [RUN.json ...]
Per pass: the median over runs of each run's per-frame median GPU time, and the spread of
those run medians (min..max). Prints a Markdown table and writes OUT.json.
"""
import json
import statistics
import sys


def host_line(host):
    """One line naming the machine: CPU model, cores, SIMD extensions."""
    if not host:
        return "machine: not recorded"
    return f"machine: {host.get('cpu_model') or 'unknown CPU'}, {host.get('cores')} cores, " \
           f"SIMD {' '.join(host.get('simd') or []) or 'none listed'}"


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 1
    runs = []
    for path in argv[2:]:
        with open(path) as f:
            runs.append(json.load(f))
    names = [p["name"] for p in runs[0]["passes"]]
    rows = []
    for name in names:
        medians = [next(p["median_ms"] for p in r["passes"] if p["name"] == name) for r in runs]
        rows.append({"pass": name, "median_ms": statistics.median(medians), "min_run_ms": min(medians),
                     "max_run_ms": max(medians)})
    frame = [r["frame_gpu_ms_median"] for r in runs]
    cpu = [r["frame_cpu_ms_median"] for r in runs]
    first = runs[0]
    result = {"device": first["device"], "driver": first["driver"], "host": first.get("host"),
              "resolution": first["resolution"],
              "frames": first["frames"], "warmup": first["warmup"], "runs": len(runs),
              "scene": first["scene"]["path"], "passes": rows,
              "frame_gpu_ms_median": statistics.median(frame), "frame_cpu_ms_median": statistics.median(cpu)}
    with open(argv[1], "w") as f:
        json.dump(result, f, indent=2)
    print(f"{result['device']} ({result['driver']}), {result['resolution'][0]}x{result['resolution'][1]}, "
          f"{result['scene']}, {len(runs)} runs x {result['frames']} frames (+{result['warmup']} warm-up)")
    print(host_line(result["host"]))
    print()
    print("| pass | median ms | run medians min..max |")
    print("|---|---:|---:|")
    for r in rows:
        print(f"| {r['pass']} | {r['median_ms']:.2f} | {r['min_run_ms']:.2f}..{r['max_run_ms']:.2f} |")
    print(f"| **frame (GPU)** | **{result['frame_gpu_ms_median']:.2f}** | {min(frame):.2f}..{max(frame):.2f} |")
    print(f"| frame (CPU wall) | {result['frame_cpu_ms_median']:.2f} | {min(cpu):.2f}..{max(cpu):.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
