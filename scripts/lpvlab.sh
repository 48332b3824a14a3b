#!/usr/bin/env bash
# Runs the accuracy toolkit from the repository's venv: scripts/lpvlab.sh COMMAND ...
# (reference, compare, noise-floor, sweep, report, pick, stability, accuracy; --help lists them).
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo_root/scripts/setup_python.sh"
PYTHONPATH="$repo_root/scripts${PYTHONPATH:+:$PYTHONPATH}" exec "$repo_root/.venv/bin/python" -m lpvlab "$@"
