"""The Processing provider ``gcp`` ("GCP Detect"): the algorithms and the shipped models.

Algorithm ids are frozen once released. Every ``resources/models/*.model3`` is added as an algorithm
(``gcp:<file name without .model3 and underscores>``, e.g. ``gcp:detectandverify``), as QGIS plugins add
models to their provider; a model that cannot be read is reported in the log and left out.
"""

import os

from qgis.core import Qgis, QgsApplication, QgsMessageLog, QgsProcessingModelAlgorithm, QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from .accuracy_report import AccuracyReportAlgorithm
from .base import ICONS, TAGS, tr
from .detect_frames import DetectFramesAlgorithm
from .detect_targets import DetectTargetsAlgorithm
from .export_markers import ExportMarkersAlgorithm
from .make_target import MakeTargetAlgorithm
from .verify_run import VerifyRunAlgorithm

RESOURCES = os.path.join(os.path.dirname(os.path.dirname(__file__)), "resources")
MODELS = os.path.join(RESOURCES, "models")


def model_id(path: str) -> str:
    """The algorithm name of a shipped model: its file name without extension and underscores."""
    return os.path.splitext(os.path.basename(path))[0].replace("_", "").lower()


class GcpModel(QgsProcessingModelAlgorithm):
    """A shipped model under a stable id (``name()``); its title stays the model's own name."""

    def __init__(self, path: str):
        super().__init__()
        self.path = path
        self.loaded = self.fromFile(path)
        self.title = super().name()

    def name(self):
        return model_id(self.path)

    def displayName(self):  # noqa: N802 (QGIS's name)
        return self.title

    def group(self):
        return tr("Models")

    def groupId(self):  # noqa: N802 (QGIS's name)
        return "models"

    def tags(self):
        return list(TAGS) + ["model"]

    def svgIconPath(self):  # noqa: N802 (QGIS's name)
        return os.path.join(ICONS, "model.svg")

    def icon(self):
        return QIcon(self.svgIconPath())

    def createInstance(self):  # noqa: N802 (QGIS's name)
        return GcpModel(self.path)

    def reattach(self) -> bool:
        """Resolve the steps' algorithms again: a model read while its provider is being registered does not
        find them (the modeler would flag it invalid); True when every step has its algorithm."""
        return all([self.childAlgorithm(child_id).reattach() for child_id in self.childAlgorithms()])


def shipped_models(folder: str = MODELS):
    """The models of ``folder`` that load, in file name order."""
    models = []
    for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        if name.endswith(".model3"):
            model = GcpModel(os.path.join(folder, name))
            if model.loaded:
                models.append(model)
            else:
                QgsMessageLog.logMessage(tr("{name}: the model could not be read; not added").format(name=name),
                                         "GCP Detect", Qgis.MessageLevel.Warning)
    return models


class GcpProvider(QgsProcessingProvider):
    def loadAlgorithms(self):  # noqa: N802 (QGIS's name)
        for alg in (DetectTargetsAlgorithm(), VerifyRunAlgorithm(), MakeTargetAlgorithm(), ExportMarkersAlgorithm(),
                    AccuracyReportAlgorithm(), DetectFramesAlgorithm()):
            self.addAlgorithm(alg)
        self.models = shipped_models()
        for model in self.models:
            self.addAlgorithm(model)
        if not getattr(self, "_listening", False):
            QgsApplication.processingRegistry().providerAdded.connect(self._provider_added)
            self._listening = True

    def _provider_added(self, provider_id):
        if provider_id == self.id():
            for model in self.models:
                model.reattach()

    def id(self):
        return "gcp"

    def name(self):
        return tr("GCP Detect")

    def longName(self):  # noqa: N802 (QGIS's name)
        return self.name()

    def icon(self):
        return QIcon(os.path.join(RESOURCES, "icons", "gcp_detect.svg"))
