import os
import sys

import pytest

# The toolkit lives in scripts/lpvlab; tests import it without installing it.
REPO_ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCRIPTS = os.path.join(REPO_ROOT, "scripts")
sys.path.insert(0, SCRIPTS)


@pytest.fixture(scope="session")
def lpv_binary():
    """The renderer the end-to-end tests drive: build/lpv, or $LPV_BINARY. ctest builds it first."""
    path = os.environ.get("LPV_BINARY", os.path.join(REPO_ROOT, "build", "lpv"))
    if not os.access(path, os.X_OK):
        pytest.fail(f"{path}: renderer not built (ninja -C build lpv); the sweep and stability tests need it")
    return path


def run_lpvlab(*args, timeout=300, cwd=REPO_ROOT):
    """Runs the CLI as a user would (python -m lpvlab) and returns the CompletedProcess."""
    import subprocess

    env = dict(os.environ, PYTHONPATH=SCRIPTS)
    return subprocess.run([sys.executable, "-m", "lpvlab", *map(str, args)], capture_output=True, text=True,
                          env=env, timeout=timeout, cwd=cwd)


def assert_one_line_error(result, needle):
    assert result.returncode == 1, result.stdout + result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("lpvlab: error:") and needle in lines[0], lines[0]
