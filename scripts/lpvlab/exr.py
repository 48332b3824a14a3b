"""Float RGB EXR input and output through the OpenEXR Python package.

flip_evaluator's own loader decodes PIZ-compressed files wrongly, so every EXR in
the toolkit goes through here. Images are numpy arrays of shape (height, width, 3),
float32, row 0 = top of the image (the EXR's first scanline with the default
INCREASING_Y line order).
"""

import os

import numpy as np
import OpenEXR

from .errors import ToolkitError

_COMPRESSIONS = {
    "zip": OpenEXR.ZIP_COMPRESSION,
    "piz": OpenEXR.PIZ_COMPRESSION,
    "none": OpenEXR.NO_COMPRESSION,
}


def read_rgb(path):
    """Reads the R, G, B channels (or a single Y channel, replicated) as float32 HxWx3."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise ToolkitError(f"{path}: file not found")
    try:
        with OpenEXR.File(path, separate_channels=True) as exr_file:
            channels = {name: np.asarray(ch.pixels) for name, ch in exr_file.channels().items()}
    except Exception as exc:  # OpenEXR raises plain RuntimeError/ValueError with long texts
        first_line = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ToolkitError(f"{path}: not a readable EXR file ({first_line})") from None
    if all(name in channels for name in ("R", "G", "B")):
        planes = [channels["R"], channels["G"], channels["B"]]
    elif "Y" in channels:
        planes = [channels["Y"]] * 3
    else:
        raise ToolkitError(f"{path}: EXR has no R,G,B or Y channels (has {sorted(channels)})")
    return np.stack([p.astype(np.float32) for p in planes], axis=-1)


_PIXEL_TYPES = {"float": np.float32, "half": np.float16}


def write_rgb(path, image, compression="zip", pixel_type="float"):
    """Writes an HxWx3 array as R, G, B channels (ZIP compression by default).

    pixel_type "float" stores float32; "half" stores float16 (half the size, about three
    significant digits, used for committed references whose noise is far above that).
    """
    image = np.asarray(image, dtype=np.float32)
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"write_rgb expects HxWx3, got shape {image.shape}")
    if pixel_type == "half" and np.abs(image).max(initial=0.0) > np.finfo(np.float16).max:
        raise ValueError("write_rgb: values exceed the half-float range")
    image = image.astype(_PIXEL_TYPES[pixel_type])
    header = {
        "compression": _COMPRESSIONS[compression],
        "type": OpenEXR.scanlineimage,
    }
    channels = {name: np.ascontiguousarray(image[:, :, i]) for i, name in enumerate("RGB")}
    os.makedirs(os.path.dirname(os.path.abspath(os.fspath(path))), exist_ok=True)
    with OpenEXR.File(header, channels) as exr_file:
        exr_file.write(os.fspath(path))
