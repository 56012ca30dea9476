"""GCP Detect engine: finds ground control point targets in georeferenced rasters.

QGIS-free: it needs rasterio, pyproj, OpenCV, numpy, scipy and Pillow only. The QGIS plugin around it lives
in the ``processing`` package of the plugin folder.
"""

# First of all: projdata imports pyproj under a filter for its "no PROJ data" warning (the engine
# says that itself, once, when it finds none), before any other module imports pyproj.
from . import projdata  # noqa: F401, I001

__version__ = "0.1.0"

from .audit import verify_run  # noqa: E402
from .errors import CrsError, GcpError, InputError, SurveyError, TemplateError, VerifyError  # noqa: E402
from .pipeline import DetectParams, RunResult, run_detection, write_outputs  # noqa: E402
from .targets import load_templates  # noqa: E402

__all__ = [
    "__version__", "verify_run", "GcpError", "InputError", "CrsError", "TemplateError", "SurveyError",
    "VerifyError", "DetectParams", "RunResult", "run_detection", "write_outputs", "load_templates",
]
