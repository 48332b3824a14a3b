"""The bad-input corpus (tests/data/bad_inputs.json) through the renderer: every case keeps the
contract (one error line and exit 1, or warnings, exit 0 and finite outputs), via the same script
that writes the table in docs/RELIABILITY.md."""

import os
import subprocess
import sys

from conftest import REPO_ROOT


def test_every_bad_input_keeps_the_contract(lpv_binary):
    script = os.path.join(REPO_ROOT, "scripts", "bad_input_table.py")
    done = subprocess.run([sys.executable, script, "--binary", str(lpv_binary)], capture_output=True, text=True,
                          timeout=900)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "BROKEN" not in done.stdout
    assert "cases keep the contract" in done.stdout
