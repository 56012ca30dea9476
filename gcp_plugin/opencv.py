"""OpenCV, imported when first used: ``from .opencv import cv2`` at the top of a module.

QGIS does not bring OpenCV. The plugin must load without it, to say how to install it when an
algorithm runs (processing.base.require_opencv) rather than fail to load with a traceback; so no
engine module imports ``cv2`` itself at its top. The first attribute looked up imports it.
"""

import importlib


class _Deferred:
    """A module imported on first attribute access."""

    def __init__(self, name: str):
        self._name = name
        self._module = None

    def __getattr__(self, attr: str):
        if self._module is None:
            self._module = importlib.import_module(self._name)
        return getattr(self._module, attr)


cv2 = _Deferred("cv2")
