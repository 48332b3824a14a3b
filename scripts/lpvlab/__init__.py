"""lpvlab: accuracy toolkit for the LPV renderer.

Reads and writes EXR images, scores renderer output against a path-traced
reference (FLIP, relMSE, SSIM, RMSE) and renders that reference with Mitsuba 3
from the same glTF scene; sweeps renderer settings x GI methods (locally or on a
Dask cluster), charts speed against error, picks the cheapest good setting per
scene, measures temporal stability and regenerates docs/ACCURACY.md. Run it as ``python -m lpvlab`` with ``scripts/`` on
PYTHONPATH (or through ``scripts/lpvlab.sh``).
"""

from .errors import ToolkitError

__all__ = ["ToolkitError"]
__version__ = "0.1.0"
