import numpy as np
import pytest

from lpvlab import exr
from lpvlab.errors import ToolkitError


@pytest.mark.parametrize("compression", ["zip", "piz", "none"])
def test_round_trip_is_exact_and_keeps_row_order(tmp_path, compression):
    image = np.random.default_rng(3).random((7, 11, 3)).astype(np.float32) * 100.0
    image[0, :, :] = 5.0  # a marked top row: row 0 must stay row 0
    path = tmp_path / f"img_{compression}.exr"
    exr.write_rgb(path, image, compression)
    back = exr.read_rgb(path)
    assert back.dtype == np.float32 and back.shape == (7, 11, 3)
    np.testing.assert_array_equal(back, image)
    assert np.all(back[0] == 5.0)


def test_missing_and_garbage_files_raise_toolkit_error(tmp_path):
    with pytest.raises(ToolkitError, match="not found"):
        exr.read_rgb(tmp_path / "nope.exr")
    junk = tmp_path / "junk.exr"
    junk.write_bytes(b"this is not an EXR file at all")
    with pytest.raises(ToolkitError, match="junk.exr"):
        exr.read_rgb(junk)
