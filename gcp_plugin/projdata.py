"""Find a usable PROJ data directory (one holding proj.db) before pyproj needs it.

pyproj installed from the system and used inside a virtual environment looks for proj.db
under the venv's prefix and finds nothing. The engine checks the usual places itself, tells
pyproj which one it uses, and records that choice in the audit.
"""

import os
import sys
import warnings
from pathlib import Path
from typing import Iterable, Optional

from .errors import CrsError

with warnings.catch_warnings():  # the engine says itself, once, when it finds no PROJ data (ensure_proj_data)
    warnings.filterwarnings("ignore", message="Valid PROJ data directory not found")
    import pyproj.datadir

_chosen: Optional[str] = None


def _candidates() -> Iterable[Path]:
    for var in ("PROJ_DATA", "PROJ_LIB"):
        value = os.environ.get(var)
        if value:
            for part in value.split(os.pathsep):
                yield Path(part)
    try:
        current = pyproj.datadir.get_data_dir()
        for part in current.split(os.pathsep):
            yield Path(part)
    except Exception:  # pyproj raises its own DataDirError when nothing is configured
        pass
    for prefix in (sys.prefix, sys.base_prefix, "/usr", "/usr/local", os.environ.get("CONDA_PREFIX", "")):
        if prefix:
            yield Path(prefix) / "share" / "proj"
    # QGIS on Windows and macOS ship their own copy beside the application.
    for env in ("QGIS_PREFIX_PATH", "OSGEO4W_ROOT"):
        value = os.environ.get(env)
        if value:
            yield Path(value) / "share" / "proj"


def ensure_proj_data() -> str:
    """Return the PROJ data directory in use, configuring pyproj when it has none.

    Raises :class:`CrsError` naming every place searched when no proj.db exists anywhere.
    """
    global _chosen
    if _chosen is not None:
        return _chosen
    searched = []
    for path in _candidates():
        searched.append(str(path))
        if (path / "proj.db").is_file():
            pyproj.datadir.set_data_dir(str(path))
            _chosen = str(path)
            return _chosen
    raise CrsError(
        "PROJ data not found: no proj.db in " + ", ".join(dict.fromkeys(searched))
        + "; install PROJ data (Debian: proj-data) or set PROJ_DATA"
    )
