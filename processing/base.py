"""The thin base every GCP Detect algorithm shares, and the enum spellings of QGIS 3.22 to 3.40+.

Enums are always fully scoped (Qt6 / QGIS 4 ready). QGIS 3.36 moved the Processing enums to
``Qgis.*``; the older scoped spelling is used where the newer one does not exist.
"""

import contextlib
import html
import os
import re

import numpy
from qgis.core import (
    Qgis,
    QgsFeatureSink,
    QgsProcessing,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from ..gcp_plugin.errors import GcpError
from ..gcp_plugin.records import REASONS

if hasattr(Qgis, "ProcessingSourceType"):  # QGIS >= 3.36
    SOURCE_RASTER = Qgis.ProcessingSourceType.Raster
    SOURCE_POLYGON = Qgis.ProcessingSourceType.VectorPolygon
    SOURCE_POINT = Qgis.ProcessingSourceType.VectorPoint
    SOURCE_FILE = Qgis.ProcessingSourceType.File
    NUMBER_INTEGER = Qgis.ProcessingNumberParameterType.Integer
    NUMBER_DOUBLE = Qgis.ProcessingNumberParameterType.Double
    FLAG_ADVANCED = Qgis.ProcessingParameterFlag.Advanced
    FLAG_OPTIONAL = Qgis.ProcessingParameterFlag.Optional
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
    FLAG_OPTIONAL = QgsProcessingParameterDefinition.Flag.FlagOptional
    FILE_BEHAVIOR_FILE = QgsProcessingParameterFile.Behavior.File
    FILE_BEHAVIOR_FOLDER = QgsProcessingParameterFile.Behavior.Folder
    WKB_POINT = QgsWkbTypes.Type.Point
FAST_INSERT = QgsFeatureSink.Flag.FastInsert

HELP_URL = "https://github.com/gcp-detect/gcp_detect#readme"
ICONS = os.path.join(os.path.dirname(os.path.dirname(__file__)), "resources", "icons")
# Search words of every algorithm (the toolbox searches names and tags), beside each one's own TAGS.
TAGS = ("gcp", "ground control", "ground control point", "GCP Detect", "photogrammetry", "orthophoto", "drone",
        "uav", "survey", "target", "marker", "OpenDroneMap", "ODM", "Metashape", "Pix4D")


def tr(text: str, context: str = "GcpDetect") -> str:
    return QCoreApplication.translate(context, text)


def opencv_pip_command(numpy_version=None) -> str:
    """The pip command that adds OpenCV to a QGIS Python without touching its numpy (QGIS's GDAL bindings
    are built against it: a wheel that pulls numpy 2 into a numpy 1 QGIS breaks QGIS itself). numpy 1.x:
    an OpenCV release built for it (4.8 to 4.10) and numpy kept at its version; numpy 2.x: 4.10 to 4.x (OpenCV 5 is not supported)."""
    major = None
    if numpy_version:
        with contextlib.suppress(ValueError):
            major = int(str(numpy_version).split(".")[0])
    if major is not None and major >= 2:
        opencv = "opencv-python-headless>=4.10,<5"
    else:
        opencv = "opencv-python-headless>=4.8,<4.11"
    keep = f"numpy=={numpy_version}" if numpy_version and major is not None else "numpy<2"
    return f'python -m pip install "{opencv}" "{keep}"'


def require_opencv() -> None:
    """OpenCV is the one dependency QGIS does not bring; say how to get it instead of a traceback."""
    try:
        import cv2  # noqa: F401 (the probe itself: OpenCV, the one dependency QGIS lacks, may be missing)
    except ImportError:
        raise QgsProcessingException(
            tr(
                "GCP Detect needs OpenCV in QGIS's Python. Debian/Ubuntu: apt install python3-opencv; "
                "Windows (OSGeo4W shell) or macOS: {command} (pinned to keep the numpy QGIS was built with)"
            ).format(command=opencv_pip_command(numpy.__version__))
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


def make_folders(*paths) -> None:
    """Create the folders of output files that do not exist yet (right before writing them), or say why not."""
    for path in paths:
        folder = os.path.dirname(os.path.abspath(path)) if path else ""
        if folder and not os.path.isdir(folder):
            try:
                os.makedirs(folder, exist_ok=True)
            except OSError as exc:
                raise QgsProcessingException(tr("{path}: output folder {folder} cannot be created ({error})").format(
                    path=path, folder=folder, error=exc.strerror)) from None


def make_sink_folders(alg, parameters, context, *keys) -> None:
    """:func:`make_folders` for feature sink outputs written to files (a GeoPackage in a new folder)."""
    for key in keys:
        if parameters.get(key) in (None, ""):
            continue
        dest = alg.parameterAsOutputLayer(parameters, key, context)
        path = (dest or "").split("|")[0]
        if path and "://" not in path and not path.startswith(("memory:", "ogr:", "postgres:", "spatialite:")) \
                and os.path.splitext(path)[1]:
            make_folders(path)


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


def engine_bounds(limits, name: str) -> dict:
    """``minValue`` (and ``maxValue`` where there is one) of a number parameter: the range the engine's
    check holds the value to, from its dataclass's ``LIMITS`` (e.g. ``DetectParams.LIMITS``)."""
    lowest, highest = limits[name]
    return {"minValue": lowest} if highest is None else {"minValue": lowest, "maxValue": highest}


def enum_parameter(name, description, options, default=None, allow_multiple=False, optional=False):
    """An enum parameter whose values are the option strings themselves (``TARGET_TYPE=cross``), as
    qgis_process, scripts and saved models give them: inserting an option renumbers nothing. The options
    are codes (never translated); their meanings go into the parameter's help."""
    return QgsProcessingParameterEnum(name, description, list(options), allow_multiple, default, optional, True)


def _enum_texts(value):
    """An enum value as given (a string, an index, a list of them, "a,b"), as a list of stripped strings."""
    if value is None:
        return []
    items = value if isinstance(value, (list, tuple)) else str(value).split(",")
    texts = []
    for item in items:
        if isinstance(item, float) and item.is_integer():
            item = int(item)
        text = str(item).strip()
        if text:
            texts.append(text)
    return texts


def reasons_help() -> str:
    """Every review reason code with its meaning, from the engine's one list (records.REASONS), as HTML."""
    items = "".join(f"<li><b>{code}</b>: {html.escape(text)}</li>" for code, text in REASONS.items())
    return "<br><br><b>{title}</b> {where}<ul>{items}</ul>".format(
        title=tr("Review reasons"), where=tr("(the field reason of a review row)"), items=items)


class GcpAlgorithm(QgsProcessingAlgorithm):
    """Shared naming, help and instance creation; subclasses define ``ALG_ID``, ``NAME``, ``HELP``.

    Enum parameters take their option strings (see :func:`enum_parameter`). ``LEGACY_ENUMS`` maps a
    parameter name to its options in the order released with indices (0.1.0): an index given there
    (``TARGET_TYPE=3``, a saved model's value) still means the option it meant then.
    """

    ALG_ID = ""
    NAME = ""
    GROUP = "Detection"
    GROUP_ID = "detection"
    HELP = ""
    TAGS = ()  # search words of the toolbox, beside the shared ones
    ICON = "gcp_detect.svg"
    LEGACY_ENUMS = {}
    LISTS_REASONS = False  # the help ends with every review reason (the engine's one list)
    # Input parameters QGIS does not check: their files go to the engine, which names each bad one and goes on
    # with the others (QGIS would refuse a whole batch for one raster it cannot load).
    RAW_INPUTS = ()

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
        return self.tr(self.HELP) + (reasons_help() if self.LISTS_REASONS else "")

    def helpUrl(self):  # noqa: N802 (QGIS's name)
        return HELP_URL

    def tags(self):
        return list(dict.fromkeys(TAGS + tuple(self.TAGS)))

    def svgIconPath(self):  # noqa: N802 (QGIS's name)
        return os.path.join(ICONS, self.ICON)

    def icon(self):
        return QIcon(self.svgIconPath())

    def _enum_options(self, definition, value):
        """The option strings of ``value`` for the static-string enum ``definition``; raises naming the
        parameter when one is not an option (nor a released index of it)."""
        options = definition.options()
        legacy = self.LEGACY_ENUMS.get(definition.name(), ())
        out = []
        for text in _enum_texts(value):
            lowered = {o.lower(): o for o in options}
            if text in options:
                out.append(text)
            elif text.lower() in lowered:
                out.append(lowered[text.lower()])
            elif re.fullmatch(r"\d+", text) and int(text) < len(legacy) and legacy[int(text)] in options:
                out.append(legacy[int(text)])
            else:
                raise QgsProcessingException(tr("{name}: '{value}' is not one of {options}").format(
                    name=definition.name(), value=text, options=", ".join(options)))
        if len(out) > 1 and not definition.allowMultiple():
            raise QgsProcessingException(tr("{name}: one value expected, got {value}").format(
                name=definition.name(), value=", ".join(out)))
        return out

    def _static_enum(self, name):
        definition = self.parameterDefinition(name)
        if not isinstance(definition, QgsProcessingParameterEnum) or not definition.usesStaticStrings():
            raise KeyError(name)
        return definition

    def enum_value(self, parameters, name, context) -> str:
        """The option string of the enum ``name`` (its default when not given)."""
        definition = self._static_enum(name)
        value = parameters.get(name)
        if value is None or value == "" or value == []:
            value = definition.defaultValue()
        elif not isinstance(value, (str, int, float, list, tuple)):  # a property (model, batch expression)
            value = self.parameterAsString(parameters, name, context)
        found = self._enum_options(definition, value)
        return found[0] if found else ""

    def enum_values(self, parameters, name, context) -> list:
        """The option strings of the multiple-choice enum ``name``, in the order given."""
        definition = self._static_enum(name)
        value = parameters.get(name)
        if value is None:
            value = definition.defaultValue()
        elif not isinstance(value, (str, int, float, list, tuple)):
            value = self.parameterAsString(parameters, name, context)
        return list(dict.fromkeys(self._enum_options(definition, value)))

    def value_problem(self, definition, value, context):
        """None when ``value`` is acceptable for ``definition``, else the message: QGIS's check, except that
        static-string enums also take released indices and any case, and name their options when refused."""
        if isinstance(definition, QgsProcessingParameterEnum) and definition.usesStaticStrings() and \
                isinstance(value, (str, int, float, list, tuple)) and value not in ("", []):
            try:
                self._enum_options(definition, value)
            except QgsProcessingException as exc:
                return str(exc)
            return None
        if definition.checkValueIsAcceptable(value, context):
            return None
        return tr("Incorrect parameter value for {name}").format(name=definition.name())

    def checkParameterValues(self, parameters, context):  # noqa: N802 (QGIS's name)
        for definition in self.parameterDefinitions():
            if definition.name() in self.RAW_INPUTS:
                continue
            problem = self.value_problem(definition, parameters.get(definition.name()), context)
            if problem:
                return False, problem
        return True, ""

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
    path = layer.source().split("|")[0] if layer is not None and layer.providerType() == "ogr" else ""
    if path and os.path.isfile(path):  # a file: name it, as it is on disk
        return source, tr("layer '{name}' ({key}, {path})").format(name=name, key=key, path=path)
    return source, tr("layer '{name}' ({key})").format(name=name, key=key)


def same_layer(alg, parameters, context, first, second) -> bool:
    """Whether two layer parameters name one and the same layer (by its data source)."""
    a = alg.parameterAsVectorLayer(parameters, first, context)
    b = alg.parameterAsVectorLayer(parameters, second, context)
    return a is not None and b is not None and a.source() == b.source()


def crs_text(crs) -> str:
    """A QgsCoordinateReferenceSystem as the engine takes it: its EPSG code, else its WKT."""
    return crs.authid() if crs.authid().upper().startswith("EPSG:") else crs.toWkt()
