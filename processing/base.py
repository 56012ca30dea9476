"""The thin base every GCP Detect algorithm shares, and the enum spellings of QGIS 3.22 to 3.40+.

Enums are always fully scoped (Qt6 / QGIS 4 ready). QGIS 3.36 moved the Processing enums to
``Qgis.*``; the older scoped spelling is used where the newer one does not exist.
"""

import contextlib
import os

from qgis.core import (
    Qgis,
    QgsFeatureSink,
    QgsProcessing,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QCoreApplication

from ..gcp_plugin.errors import GcpError

if hasattr(Qgis, "ProcessingSourceType"):  # QGIS >= 3.36
    SOURCE_RASTER = Qgis.ProcessingSourceType.Raster
    SOURCE_POLYGON = Qgis.ProcessingSourceType.VectorPolygon
    SOURCE_POINT = Qgis.ProcessingSourceType.VectorPoint
    SOURCE_FILE = Qgis.ProcessingSourceType.File
    NUMBER_INTEGER = Qgis.ProcessingNumberParameterType.Integer
    NUMBER_DOUBLE = Qgis.ProcessingNumberParameterType.Double
    FLAG_ADVANCED = Qgis.ProcessingParameterFlag.Advanced
    FILE_BEHAVIOR_FILE = Qgis.ProcessingFileParameterBehavior.File
    FILE_BEHAVIOR_FOLDER = Qgis.ProcessingFileParameterBehavior.Folder
    WKB_POINT = Qgis.WkbType.Point
else:  # QGIS 3.22 - 3.34
    SOURCE_RASTER = QgsProcessing.SourceType.TypeRaster
    SOURCE_POLYGON = QgsProcessing.SourceType.TypeVectorPolygon
    SOURCE_POINT = QgsProcessing.SourceType.TypeVectorPoint
    SOURCE_FILE = QgsProcessing.SourceType.TypeFile
    NUMBER_INTEGER = QgsProcessingParameterNumber.Type.Integer
    NUMBER_DOUBLE = QgsProcessingParameterNumber.Type.Double
    FLAG_ADVANCED = QgsProcessingParameterDefinition.Flag.FlagAdvanced
    FILE_BEHAVIOR_FILE = QgsProcessingParameterFile.Behavior.File
    FILE_BEHAVIOR_FOLDER = QgsProcessingParameterFile.Behavior.Folder
    WKB_POINT = QgsWkbTypes.Type.Point
FAST_INSERT = QgsFeatureSink.Flag.FastInsert

HELP_URL = "https://github.com/gcp-detect/gcp_detect#readme"


def tr(text: str, context: str = "GcpDetect") -> str:
    return QCoreApplication.translate(context, text)


def require_opencv() -> None:
    """OpenCV is the one dependency QGIS does not bring; say how to get it instead of a traceback."""
    try:
        import cv2  # noqa: F401
    except ImportError:
        raise QgsProcessingException(
            tr(
                "GCP Detect needs OpenCV in QGIS's Python. Debian/Ubuntu: apt install python3-opencv; "
                "Windows (OSGeo4W shell) or macOS: python -m pip install opencv-python-headless"
            )
        ) from None


@contextlib.contextmanager
def engine_errors():
    """Engine errors become QgsProcessingException with the engine's one-line message."""
    try:
        yield
    except GcpError as exc:
        raise QgsProcessingException(str(exc)) from None


def progress_for(feedback):
    """The engine's ``progress(done, total, label)`` callable, reporting to a Processing feedback."""

    def progress(done, total, label=None):
        if total:
            feedback.setProgress(100.0 * done / total)
        if label:
            feedback.setProgressText(label)

    return progress


def advanced(param):
    param.setFlags(param.flags() | FLAG_ADVANCED)
    return param


def raster_path(layer) -> str:
    """The file behind a GDAL raster layer; anything else (WMS, XYZ, memory) is refused by name."""
    if layer is None:
        raise QgsProcessingException(tr("an input raster layer could not be loaded"))
    if layer.providerType() != "gdal":
        raise QgsProcessingException(
            tr("{name}: not a file-based raster (provider {provider}); save it as GeoTIFF first").format(
                name=layer.name(), provider=layer.providerType()
            )
        )
    path = layer.source().split("|")[0]
    if not os.path.exists(path):
        raise QgsProcessingException(tr("{path}: raster file not found").format(path=path))
    return path


class GcpAlgorithm(QgsProcessingAlgorithm):
    """Shared naming, help and instance creation; subclasses define ``ALG_ID``, ``NAME``, ``HELP``."""

    ALG_ID = ""
    NAME = ""
    GROUP = "Detection"
    GROUP_ID = "detection"
    HELP = ""

    def tr(self, text):
        return QCoreApplication.translate(type(self).__name__, text)

    def createInstance(self):  # noqa: N802 (QGIS's name)
        return type(self)()

    def name(self):
        return self.ALG_ID

    def displayName(self):  # noqa: N802 (QGIS's name)
        return self.tr(self.NAME)

    def group(self):
        return self.tr(self.GROUP)

    def groupId(self):  # noqa: N802 (QGIS's name)
        return self.GROUP_ID

    def shortHelpString(self):  # noqa: N802 (QGIS's name)
        return self.tr(self.HELP)

    def helpUrl(self):  # noqa: N802 (QGIS's name)
        return HELP_URL

    def add(self, param, help_text: str, is_advanced: bool = False):
        """Add a parameter with its help string (shown as a tooltip and in the help panel)."""
        param.setHelp(self.tr(help_text))
        if is_advanced:
            advanced(param)
        self.addParameter(param)
        return param


def marker_layer(alg, parameters, key, context, required=True):
    """(source, label) of a marker layer parameter (VALIDATED, REVIEW, OBSERVATIONS): the feature source and
    "layer 'name' (KEY)" for messages; (None, None) when an optional one is not given. A missing required
    layer is refused by name: these parameters are optional only so that no layer is pre-selected."""
    if parameters.get(key) in (None, ""):
        if required:
            raise QgsProcessingException(tr(
                "{key}: no layer given; choose the VALIDATED (or OBSERVATIONS) layer of a detection run").format(key=key))
        return None, None
    source = alg.parameterAsSource(parameters, key, context)
    if source is None:
        raise QgsProcessingException(alg.invalidSourceError(parameters, key))
    layer = alg.parameterAsVectorLayer(parameters, key, context)
    name = (layer.name() if layer is not None else "") or source.sourceName() or key
    label = tr("layer '{name}' ({key})").format(name=name, key=key)
    return source, label


def same_layer(alg, parameters, context, first, second) -> bool:
    """Whether two layer parameters name one and the same layer (by its data source)."""
    a = alg.parameterAsVectorLayer(parameters, first, context)
    b = alg.parameterAsVectorLayer(parameters, second, context)
    return a is not None and b is not None and a.source() == b.source()


def crs_text(crs) -> str:
    """A QgsCoordinateReferenceSystem as the engine takes it: its EPSG code, else its WKT."""
    return crs.authid() if crs.authid().upper().startswith("EPSG:") else crs.toWkt()


def survey_layer(alg, parameters, context, feedback, gcps, heights):
    """The engine survey from the point layer GCPS_LAYER with GCPS_NAME_FIELD and GCPS_HEIGHT_FIELD
    (None when the layer is not given); the CSV ``gcps`` and the layer exclude each other."""
    from .features import guess_name_field, survey_from_source

    key = "GCPS_LAYER"
    if parameters.get(key) in (None, ""):
        return None
    if gcps:
        raise QgsProcessingException(tr(
            "surveyed GCPs given twice: as a CSV (GCPS) and as a point layer (GCPS_LAYER); give one of the two"))
    source = alg.parameterAsSource(parameters, key, context)
    if source is None:
        raise QgsProcessingException(alg.invalidSourceError(parameters, key))
    layer = alg.parameterAsVectorLayer(parameters, key, context)
    if layer is not None and layer.providerType() != "memory":
        label = layer.source()  # a file layer: the audit hashes the file
    else:
        label = (layer.name() if layer is not None else "") or source.sourceName() or "GCP layer"
    wanted = alg.parameterAsString(parameters, "GCPS_NAME_FIELD", context)
    name_field = guess_name_field(source.fields(), wanted or "name")
    if name_field is None or (wanted and wanted != "name" and name_field.lower() != wanted.lower()):
        listing = ", ".join(source.fields().names()) or "none"
        raise QgsProcessingException(tr(
            "{label}: no GCP name field '{wanted}' (fields: {listing}); choose GCPS_NAME_FIELD").format(
            label=label, wanted=wanted or "name", listing=listing))
    if parameters.get("GCPS_CRS") not in (None, "") and alg.parameterAsCrs(parameters, "GCPS_CRS", context).isValid():
        feedback.pushWarning(tr("GCPS_CRS is ignored for a GCP layer: its own CRS is the survey's"))
    height_field = alg.parameterAsString(parameters, "GCPS_HEIGHT_FIELD", context) or None
    with engine_errors():
        survey = survey_from_source(source, name_field, height_field, heights, label)
    feedback.pushInfo(tr("{n} surveyed GCPs from {label} (names from '{field}', CRS {crs})").format(
        n=len(survey.points), label=label, field=name_field, crs=survey.crs))
    return survey
