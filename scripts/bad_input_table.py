#!/usr/bin/env python3
"""Runs the bad-input corpus (tests/data/bad_inputs.json) through `lpv render` and prints a
Markdown table of what each case gives: exit status, the error or warning line, and whether that
is the contract (docs/RELIABILITY.md). Exits 1 when any case breaks it.

Usage: .venv/bin/python scripts/bad_input_table.py [--binary build/lpv] [--corpus FILE]

The contract: exit 1 with exactly one stderr line starting "error: ", naming every `names` entry
(other lines may only be the scene's warnings); or, for inputs the renderer accepts with a warning, exit 0 with the named warnings, every
other stderr line a warning, and no NaN or infinity in frame.exr or the AOVs.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lpvlab.exr import read_rgb  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_case(binary, case, out):
    args = [a.replace("OUT", out) for a in case["args"]]
    cmd = [binary, "render", "--width", "64", "--height", "48", "--set", "shadow.resolution=256", "--out", out,
           "--aov", "indirect", "--timeout", "120", *args]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, timeout=300)
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    problems = []
    if done.returncode != case["exit"]:
        problems.append(f"exit {done.returncode}, expected {case['exit']}")
    errors = [line for line in lines if line.startswith("error: ")]
    if case["exit"] == 1:
        if len(errors) != 1 or any(not line.startswith(("error: ", "warning: ")) for line in lines):
            problems.append(f"{len(errors)} 'error:' lines among {len(lines)} stderr lines, expected one (and warnings)")
        for name in case.get("names", []):
            if not any(name in line for line in errors):
                problems.append(f"does not name {name!r}")
    else:
        if any(not line.startswith("warning: ") for line in lines):
            problems.append("a stderr line that is not a warning")
        for name in case.get("warnings", []):
            if not any(name in line for line in lines):
                problems.append(f"no warning naming {name!r}")
        for image in ("frame.exr", "indirect.exr"):
            path = os.path.join(out, image)
            if not os.path.isfile(path):
                problems.append(f"{image} missing")
            elif not np.all(np.isfinite(read_rgb(path))):
                problems.append(f"{image} has NaN or infinite samples")
    shown = (errors or lines or ["(nothing on stderr)"])[0]
    return done.returncode, shown, problems


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", default=os.path.join(REPO, "build", "lpv"))
    parser.add_argument("--corpus", default=os.path.join(REPO, "tests", "data", "bad_inputs.json"))
    args = parser.parse_args(argv)
    if not os.path.isfile(args.binary):
        sys.exit(f"error: {args.binary}: renderer not found (build it first)")
    with open(args.corpus, encoding="utf-8") as handle:
        cases = json.load(handle)["cases"]
    print("| case | exit | first stderr line | contract |")
    print("| --- | ---: | --- | --- |")
    broken = 0
    for case in cases:
        with tempfile.TemporaryDirectory() as out:
            code, line, problems = run_case(args.binary, case, out)
        line = line.replace("|", "\\|").replace(REPO + "/", "")
        if len(line) > 140:
            line = line[:137] + "..."
        broken += bool(problems)
        print(f"| {case['case']} | {code} | `{line}` | {'kept' if not problems else 'BROKEN: ' + '; '.join(problems)} |")
    print(f"\n{len(cases) - broken} of {len(cases)} cases keep the contract.")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
