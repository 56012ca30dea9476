"""The Processing provider ``gcp`` ("GCP Detect"). Algorithm ids are frozen once released."""

import os

from qgis.core import QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from .accuracy_report import AccuracyReportAlgorithm
from .base import tr
from .detect_frames import DetectFramesAlgorithm
from .detect_targets import DetectTargetsAlgorithm
from .export_markers import ExportMarkersAlgorithm
from .make_target import MakeTargetAlgorithm
from .verify_run import VerifyRunAlgorithm

RESOURCES = os.path.join(os.path.dirname(os.path.dirname(__file__)), "resources")


class GcpProvider(QgsProcessingProvider):
    def loadAlgorithms(self):  # noqa: N802 (QGIS's name)
        for alg in (DetectTargetsAlgorithm(), VerifyRunAlgorithm(), MakeTargetAlgorithm(), ExportMarkersAlgorithm(),
                    AccuracyReportAlgorithm(), DetectFramesAlgorithm()):
            self.addAlgorithm(alg)

    def id(self):
        return "gcp"

    def name(self):
        return tr("GCP Detect")

    def longName(self):  # noqa: N802 (QGIS's name)
        return self.name()

    def icon(self):
        return QIcon(os.path.join(RESOURCES, "icons", "gcp_detect.svg"))
