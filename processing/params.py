"""The parameters algorithms share, in groups: defined once, defaults from the engine.

Each group is a mixin of :class:`base.GcpAlgorithm`, as 3liz's QuickOSM shares its parameter blocks;
it adds its parameters (``add_*``) and reads them back, into the engine's parameters where it has them:

- :class:`TargetParameters` (what is searched for), :class:`MatchingParameters` (the correlation
  cut-off and where the search runs), :class:`SurveyParameters` (the surveyed GCPs, as a CSV or a point
  layer, and the association gates), :class:`ProjectParameter` and :class:`ReviewLayers` (the REVIEW
  and MISSING outputs): together :class:`DetectionParameters`, of gcp:detecttargets and gcp:detectframes;
- :class:`PoseFreeParameters` (frames without poses: the mode and the naming hints) of gcp:detectframes;
- :class:`ControlLayers` (the VALIDATED and REVIEW inputs) of gcp:exportmarkers and gcp:accuracyreport.

Parameter names are class constants, as in QGIS's own algorithms. Their values are frozen: users'
models and scripts name them. Defaults come from the engine's dataclasses, never typed here: an
algorithm names its own in ``ENGINE_DEFAULTS`` (:class:`params.DetectParams` or
:class:`frames.FramesParams`); the survey gates come from :class:`params.ControlParams` (the engine's
``gcp_plugin/params.py``).

Help texts are class attributes (``*_HELP``, and ``*_LABEL`` for a label that differs between the
algorithms), translated at run time in the algorithm's own context, as ``HELP`` is; an algorithm
overrides the ones that read differently for it. ``tools/extract_strings.py`` collects them, and the
labels written in the mixins' methods, for every algorithm that inherits them.

Also here: the reading of a CRS parameter (:func:`crs_parameter`) and the raw-input helper
(:func:`raw_values`). Imports go one way: ``base`` <- ``features`` <- ``params`` <- the algorithms.
"""

from qgis.core import (
    Qgis,
    QgsProcessingException,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from ..gcp_plugin.coded import CODED_TYPES, read_id_mapping
from ..gcp_plugin.params import ControlParams, DetectParams, parse_scales
from ..gcp_plugin.targets import BUILTIN_TARGETS, resolve_templates
from .base import (
    FILE_BEHAVIOR_FILE,
    NUMBER_DOUBLE,
    NUMBER_INTEGER,
    SOURCE_POINT,
    crs_text,
    engine_bounds,
    engine_errors,
    enum_parameter,
    marker_layer,
    same_layer,
    tr,
)
from .features import guess_name_field, survey_from_source

# Enum values are the option strings (TARGET_TYPE=cross). The index order released in 0.1.0 is kept in
# the LEGACY_* tuples only, so that an index from an old script or model still means what it meant.
TARGET_TYPES = list(BUILTIN_TARGETS) + list(CODED_TYPES)
# The dialog's cap on parallel tiles or frames; the engine takes any count (task_pool caps it at the cores).
MAX_WORKERS_UI = 64
DEFAULT_TARGET_TYPE = "checkerboard"
LEGACY_TARGET_TYPES = ("checkerboard", "checkerboard_border", "cross_square", "cross", "ring", "aruco_4x4_50",
                       "aruco_4x4_100", "aruco_5x5_100", "aruco_6x6_250", "aruco_original", "apriltag_36h11")
LEGACY_SIZE_UNITS = ("px", "m")
HEIGHT_OPTIONS = ["undeclared", "ellipsoidal", "orthometric"]
HEIGHT_KINDS = {"undeclared": None, "ellipsoidal": "ellipsoidal", "orthometric": "orthometric"}  # -> the engine's
LEGACY_HEIGHTS = ("undeclared", "ellipsoidal", "orthometric")
DEFAULT_PROJECT_ID = "gcp"
if hasattr(Qgis, "ProcessingFieldParameterDataType"):  # QGIS >= 3.36
    FIELD_NUMERIC = Qgis.ProcessingFieldParameterDataType.Numeric
    FIELD_ANY = Qgis.ProcessingFieldParameterDataType.Any
else:
    FIELD_NUMERIC = QgsProcessingParameterField.DataType.Numeric
    FIELD_ANY = QgsProcessingParameterField.DataType.Any


def raw_values(value) -> list:
    """A multiple-input parameter as given (layers, layer ids or file paths; one value becomes a list),
    without the empty entries: the detection algorithms pass files QGIS cannot load on to the engine,
    which names each bad one and goes on with the others."""
    if value is None or value == "":
        return []
    return [v for v in (value if isinstance(value, (list, tuple)) else [value]) if v not in (None, "")]


def crs_parameter(alg, parameters, name, context):
    """The CRS parameter ``name`` as the engine takes it (:func:`base.crs_text`); a text QGIS does not know
    is passed on as given, for the engine to refuse by name; None when not given (or the project CRS)."""
    crs = alg.parameterAsCrs(parameters, name, context)
    if crs.isValid():
        return crs_text(crs)
    raw = parameters.get(name)
    if isinstance(raw, str) and raw.strip() and raw.strip().lower() != "projectcrs":
        return raw.strip()
    return None


class TargetParameters:
    """TEMPLATE, TARGET_TYPE, TARGET_SIZE (and TARGET_SIZE_UNIT), GCP_PATTERN, ID_MAPPING, ROTATION."""

    TEMPLATE = "TEMPLATE"
    TARGET_TYPE = "TARGET_TYPE"
    TARGET_SIZE = "TARGET_SIZE"
    TARGET_SIZE_UNIT = "TARGET_SIZE_UNIT"
    GCP_PATTERN = "GCP_PATTERN"
    ID_MAPPING = "ID_MAPPING"
    ROTATION = "ROTATION"

    ENGINE_DEFAULTS = DetectParams()  # the engine's parameters of the algorithm: their defaults are the defaults
    TARGET_SIZE_UNITS = ("px", "m")  # the options of TARGET_SIZE_UNIT; () when the size is in metres only (no unit)

    TEMPLATE_HELP = (
        "An image of one target, cut so that the target centre is the image centre; or a folder of such "
        "images (each is matched). When given it wins over the built-in target type."
    )
    TARGET_TYPE_HELP = (
        "A built-in target searched when no template is given (no crop needed): checkerboard (2x2, dark "
        "top-left), checkerboard_border (inside a light border), cross_square (black square, white cross), "
        "cross (white cross on dark ground), ring (bull's-eye); or a coded type that reads each marker's ID "
        "and names the GCP after it: aruco_4x4_50, aruco_4x4_100, aruco_5x5_100, aruco_6x6_250, aruco_original, "
        "apriltag_36h11. On the command line and in models give the name (TARGET_TYPE=cross)."
    )
    TARGET_SIZE_LABEL = "Built-in target size"
    TARGET_SIZE_HELP = "Side of the built-in target, in the unit below: metres use each raster's ground sample distance."
    TARGET_SIZE_UNIT_HELP = "Unit of the built-in target size: px (pixels) or m (metres on the ground)."
    GCP_PATTERN_HELP = "Pattern of the GCP name given to a coded marker; {id} is replaced by its ID."
    ID_MAPPING_HELP = "CSV with a marker id and a GCP name per row; wins over the pattern."
    ROTATION_HELP = "Find targets at any heading (the matched angle is reported); off searches axis-aligned targets only."

    def add_target_parameters(self):
        self.add(QgsProcessingParameterFile(self.TEMPLATE, self.tr("Target template (image or folder)"),
                                            FILE_BEHAVIOR_FILE, optional=True), self.TEMPLATE_HELP)
        self.add(enum_parameter(self.TARGET_TYPE, self.tr("Built-in target type"), TARGET_TYPES, DEFAULT_TARGET_TYPE),
                 self.TARGET_TYPE_HELP)
        self.add(QgsProcessingParameterNumber(self.TARGET_SIZE, self.tr(self.TARGET_SIZE_LABEL), NUMBER_DOUBLE,
                                              optional=True, minValue=0.0), self.TARGET_SIZE_HELP)
        if self.TARGET_SIZE_UNITS:
            self.add(enum_parameter(self.TARGET_SIZE_UNIT, self.tr("Target size unit"), self.TARGET_SIZE_UNITS,
                                    self.TARGET_SIZE_UNITS[0]), self.TARGET_SIZE_UNIT_HELP)
        self.add(QgsProcessingParameterString(self.GCP_PATTERN, self.tr("GCP name of a coded marker"),
                                              self.ENGINE_DEFAULTS.gcp_pattern), self.GCP_PATTERN_HELP, True)
        self.add(QgsProcessingParameterFile(self.ID_MAPPING, self.tr("Coded marker id to GCP name (CSV)"),
                                            FILE_BEHAVIOR_FILE, optional=True), self.ID_MAPPING_HELP, True)
        self.add(QgsProcessingParameterBoolean(self.ROTATION, self.tr("Search any yaw"),
                                               defaultValue=self.ENGINE_DEFAULTS.rotation), self.ROTATION_HELP)

    def target_size(self, parameters, context):
        """TARGET_SIZE as a number; None when not given."""
        if parameters.get(self.TARGET_SIZE) in (None, ""):
            return None
        return self.parameterAsDouble(parameters, self.TARGET_SIZE, context)

    def target_size_text(self, parameters, context):
        """TARGET_SIZE with its unit as the engine reads a size ("48.0px", "0.6m"); None when not given."""
        size = self.target_size(parameters, context)
        if size is None:
            return None
        unit = self.enum_value(parameters, self.TARGET_SIZE_UNIT, context) if self.TARGET_SIZE_UNITS else "m"
        return f"{size}{unit}"

    def check_target_size(self, size_text):
        """Called before a template or built-in target is resolved (not for a coded one): raises where the
        algorithm needs a size the engine would not ask for. Nothing by default."""

    def read_targets(self, parameters, context, params):
        """The templates to search; for a coded TARGET_TYPE without TEMPLATE none, and ``params`` (the engine's
        DetectParams or FramesParams) gets the coded type, GCP_PATTERN and ID_MAPPING. Sets ROTATION too."""
        params.rotation = self.parameterAsBoolean(parameters, self.ROTATION, context)
        template = self.parameterAsFile(parameters, self.TEMPLATE, context)
        kind = self.enum_value(parameters, self.TARGET_TYPE, context)
        if kind in CODED_TYPES and not template:
            mapping = self.parameterAsFile(parameters, self.ID_MAPPING, context)
            params.coded = kind
            params.gcp_pattern = self.parameterAsString(parameters, self.GCP_PATTERN, context) or \
                self.ENGINE_DEFAULTS.gcp_pattern
            params.id_mapping = read_id_mapping(mapping) if mapping else None
            return []
        size = self.target_size_text(parameters, context)
        self.check_target_size(size)
        return resolve_templates([template] if template else [], kind, size)


class MatchingParameters:
    """MIN_THRESHOLD and K_SIGMA (the correlation cut-off); MAX_WORKERS and SCHEDULER (where the search runs)."""

    MIN_THRESHOLD = "MIN_THRESHOLD"
    K_SIGMA = "K_SIGMA"
    MAX_WORKERS = "MAX_WORKERS"
    SCHEDULER = "SCHEDULER"

    ENGINE_DEFAULTS = DetectParams()

    MIN_THRESHOLD_HELP = "Floor of the cut-off on the correlation score. Raising it cuts false positives, risks misses."
    K_SIGMA_HELP = (
        "Coarse cut-off = max(minimum correlation - 0.05, mean + k x std of the correlation surface), never "
        "above the minimum correlation. Places no more contrasted than the ground are not candidates, so "
        "textured ground needs no tuning here."
    )
    MAX_WORKERS_LABEL = "Parallel tiles"
    MAX_WORKERS_HELP = "Tiles read and matched at once; each has its own dataset handle. Results do not depend on it."
    SCHEDULER_HELP = (
        "Address of a Dask scheduler: tls://host:8786 (certificates from Dask's security configuration), or "
        "tcp://host:8786 on a trusted network only (a plain scheduler runs code from anyone who reaches its port). "
        "The tiles run on its workers instead of here, with the same results. Every worker needs the engine "
        "(see the README) and must read the rasters under the same paths; only paths and parameters are sent, "
        "never pixels. Empty: run here."
    )

    def add_matching_parameters(self):
        self.add(QgsProcessingParameterNumber(self.MIN_THRESHOLD, self.tr("Minimum correlation"), NUMBER_DOUBLE,
                                              self.ENGINE_DEFAULTS.min_threshold,
                                              **engine_bounds(DetectParams.LIMITS, "min_threshold")),
                 self.MIN_THRESHOLD_HELP, True)
        self.add(QgsProcessingParameterNumber(self.K_SIGMA, self.tr("Adaptive cut-off k (sigma)"), NUMBER_DOUBLE,
                                              self.ENGINE_DEFAULTS.k_sigma, **engine_bounds(DetectParams.LIMITS, "k_sigma")),
                 self.K_SIGMA_HELP, True)

    def add_worker_parameters(self):
        self.add(QgsProcessingParameterNumber(self.MAX_WORKERS, self.tr(self.MAX_WORKERS_LABEL), NUMBER_INTEGER,
                                              self.ENGINE_DEFAULTS.max_workers,
                                              minValue=DetectParams.LIMITS["max_workers"][0], maxValue=MAX_WORKERS_UI),
                 self.MAX_WORKERS_HELP, True)
        self.add(QgsProcessingParameterString(self.SCHEDULER, self.tr("Dask scheduler"), "", optional=True),
                 self.SCHEDULER_HELP, True)

    def matching_values(self, parameters, context) -> dict:
        """The engine's keyword arguments of the group: min_threshold, k_sigma, max_workers, scheduler."""
        return {
            "min_threshold": self.parameterAsDouble(parameters, self.MIN_THRESHOLD, context),
            "k_sigma": self.parameterAsDouble(parameters, self.K_SIGMA, context),
            "max_workers": self.parameterAsInt(parameters, self.MAX_WORKERS, context),
            "scheduler": (self.parameterAsString(parameters, self.SCHEDULER, context) or "").strip() or None,
        }


class SurveyParameters:
    """GCPS, GCPS_CRS, HEIGHTS, (MATCH_RADIUS_M, RESIDUAL_BUDGET_M,) GCPS_LAYER, GCPS_NAME_FIELD, GCPS_HEIGHT_FIELD."""

    GCPS = "GCPS"
    GCPS_CRS = "GCPS_CRS"
    HEIGHTS = "HEIGHTS"
    MATCH_RADIUS_M = "MATCH_RADIUS_M"
    RESIDUAL_BUDGET_M = "RESIDUAL_BUDGET_M"
    GCPS_LAYER = "GCPS_LAYER"
    GCPS_NAME_FIELD = "GCPS_NAME_FIELD"
    GCPS_HEIGHT_FIELD = "GCPS_HEIGHT_FIELD"

    CONTROL_DEFAULTS = ControlParams()
    DEFAULT_NAME_FIELD = "name"

    GCPS_HELP = (
        "CSV of surveyed points: name, easting/northing (or lon/lat), height; comma, semicolon or tab, "
        "decimal comma allowed. Each validated marker is tied to one point, its residual measured."
    )
    GCPS_CRS_HELP = "CRS of the survey's coordinates (lon/lat columns default to EPSG:4326)."
    HEIGHTS_HELP = "undeclared, ellipsoidal or orthometric: carried, unchanged in value and labelled, into every export."
    MATCH_RADIUS_M_HELP = "Largest distance between a marker and the surveyed point it is tied to."
    RESIDUAL_BUDGET_M_HELP = "A marker whose residual exceeds this goes to REVIEW (residual_exceeds_budget)."
    GCPS_LAYER_HELP = (
        "Surveyed points as a point layer, instead of the CSV (give one of the two). The layer's CRS is the "
        "survey's (the CRS of the surveyed GCPs is ignored); heights are labelled as above."
    )
    GCPS_NAME_FIELD_HELP = (
        "Field of the GCP layer holding the point names (unique, not empty). Default 'name'; when the layer "
        "has no such field, a field called label, point, gcp, id, ... is taken."
    )
    GCPS_HEIGHT_FIELD_HELP = (
        "Numeric field of the GCP layer holding the heights. Empty: the geometry's Z when the layer has Z, "
        "else the points carry no height."
    )

    def add_survey_parameters(self, gates=False):
        """The survey as a CSV (GCPS, GCPS_CRS) or a point layer, HEIGHTS; with ``gates`` the association's
        MATCH_RADIUS_M and RESIDUAL_BUDGET_M after HEIGHTS."""
        self.add(QgsProcessingParameterFile(self.GCPS, self.tr("Surveyed GCPs (CSV)"), FILE_BEHAVIOR_FILE,
                                            optional=True), self.GCPS_HELP)
        self.add(QgsProcessingParameterCrs(self.GCPS_CRS, self.tr("CRS of the surveyed GCPs"), optional=True),
                 self.GCPS_CRS_HELP)
        self.add(enum_parameter(self.HEIGHTS, self.tr("Survey heights are"), HEIGHT_OPTIONS, HEIGHT_OPTIONS[0]),
                 self.HEIGHTS_HELP)
        if gates:
            self.add(QgsProcessingParameterNumber(self.MATCH_RADIUS_M, self.tr("Match radius (m)"), NUMBER_DOUBLE,
                                                  self.CONTROL_DEFAULTS.match_radius_m,
                                                  **engine_bounds(ControlParams.LIMITS, "match_radius_m")),
                     self.MATCH_RADIUS_M_HELP, True)
            self.add(QgsProcessingParameterNumber(self.RESIDUAL_BUDGET_M, self.tr("Residual budget (m)"),
                                                  NUMBER_DOUBLE, self.CONTROL_DEFAULTS.residual_budget_m,
                                                  **engine_bounds(ControlParams.LIMITS, "residual_budget_m")),
                     self.RESIDUAL_BUDGET_M_HELP, True)
        self.add(QgsProcessingParameterFeatureSource(self.GCPS_LAYER, self.tr("Surveyed GCPs (point layer)"),
                                                     [SOURCE_POINT], optional=True), self.GCPS_LAYER_HELP)
        self.add(QgsProcessingParameterField(self.GCPS_NAME_FIELD, self.tr("GCP name field"), self.DEFAULT_NAME_FIELD,
                                             self.GCPS_LAYER, FIELD_ANY, optional=True), self.GCPS_NAME_FIELD_HELP)
        self.add(QgsProcessingParameterField(self.GCPS_HEIGHT_FIELD, self.tr("GCP height field"), None,
                                             self.GCPS_LAYER, FIELD_NUMERIC, optional=True),
                 self.GCPS_HEIGHT_FIELD_HELP)

    def read_control(self, parameters, context, feedback) -> ControlParams:
        """The survey parameters as the engine's :class:`params.ControlParams`: the CSV (``gcps``, None when not
        given) with its CRS, or the point layer read into ``survey``; the heights; the gates where the algorithm
        has them (else the engine's defaults). The CSV and the layer exclude each other."""
        gcps = self.parameterAsFile(parameters, self.GCPS, context)
        heights = HEIGHT_KINDS[self.enum_value(parameters, self.HEIGHTS, context)]
        survey = self.survey_from_layer(parameters, context, feedback, gcps, heights)
        gates = {}
        for key, name in (("match_radius_m", self.MATCH_RADIUS_M), ("residual_budget_m", self.RESIDUAL_BUDGET_M)):
            if self.parameterDefinition(name) is not None:
                gates[key] = self.parameterAsDouble(parameters, name, context)
        gcps_crs = self.parameterAsCrs(parameters, self.GCPS_CRS, context)
        return ControlParams(gcps or None, crs_text(gcps_crs) if gcps and gcps_crs.isValid() else None, heights,
                             survey=survey, **gates)

    def survey_from_layer(self, parameters, context, feedback, gcps, heights):
        """The engine survey from the point layer GCPS_LAYER with GCPS_NAME_FIELD and GCPS_HEIGHT_FIELD
        (None when the layer is not given); the CSV ``gcps`` and the layer exclude each other."""
        key = self.GCPS_LAYER
        if parameters.get(key) in (None, ""):
            return None
        if gcps:
            raise QgsProcessingException(tr(
                "surveyed GCPs given twice: as a CSV (GCPS) and as a point layer (GCPS_LAYER); give one of the two"))
        source = self.parameterAsSource(parameters, key, context)
        if source is None:
            raise QgsProcessingException(self.invalidSourceError(parameters, key))
        layer = self.parameterAsVectorLayer(parameters, key, context)
        if layer is not None and layer.providerType() != "memory":
            label = layer.source()  # a file layer: the audit hashes the file
        else:
            label = (layer.name() if layer is not None else "") or source.sourceName() or "GCP layer"
        wanted = self.parameterAsString(parameters, self.GCPS_NAME_FIELD, context)
        name_field = guess_name_field(source.fields(), wanted or self.DEFAULT_NAME_FIELD)
        if name_field is None or (wanted and wanted != self.DEFAULT_NAME_FIELD and name_field.lower() != wanted.lower()):
            listing = ", ".join(source.fields().names()) or "none"
            raise QgsProcessingException(tr(
                "{label}: no GCP name field '{wanted}' (fields: {listing}); choose GCPS_NAME_FIELD").format(
                label=label, wanted=wanted or self.DEFAULT_NAME_FIELD, listing=listing))
        if parameters.get(self.GCPS_CRS) not in (None, "") and \
                self.parameterAsCrs(parameters, self.GCPS_CRS, context).isValid():
            feedback.pushWarning(tr("GCPS_CRS is ignored for a GCP layer: its own CRS is the survey's"))
        height_field = self.parameterAsString(parameters, self.GCPS_HEIGHT_FIELD, context) or None
        with engine_errors():
            survey = survey_from_source(source, name_field, height_field, heights, label)
        feedback.pushInfo(tr("{n} surveyed GCPs from {label} (names from '{field}', CRS {crs})").format(
            n=len(survey.points), label=label, field=name_field, crs=survey.crs))
        return survey


class ProjectParameter:
    """PROJECT_ID: the run's name in the audit and the prefix of the files it writes."""

    PROJECT_ID = "PROJECT_ID"
    PROJECT_ID_HELP = "Project identifier written into the audit log."

    def add_project_id(self):
        self.add(QgsProcessingParameterString(self.PROJECT_ID, self.tr("Project id"), DEFAULT_PROJECT_ID),
                 self.PROJECT_ID_HELP, True)

    def project_id(self, parameters, context) -> str:
        return self.parameterAsString(parameters, self.PROJECT_ID, context) or DEFAULT_PROJECT_ID


class ReviewLayers:
    """REVIEW and MISSING, the point layers of a detection run beside its validated one: the doubtful
    detections (for the operator) and the surveyed GCPs found nowhere."""

    REVIEW = "REVIEW"
    MISSING = "MISSING"

    REVIEW_LABEL = "Markers for review"
    REVIEW_HELP = "Doubtful hits with the reason in field 'reason'; fields accept and note are for the operator."
    MISSING_LABEL = "Surveyed GCPs not found"
    MISSING_HELP = "Surveyed points found in no raster, at their surveyed position (with GCPS only)."

    def add_review_layers(self):
        self.add(QgsProcessingParameterFeatureSink(self.REVIEW, self.tr(self.REVIEW_LABEL), SOURCE_POINT),
                 self.REVIEW_HELP)
        self.add(QgsProcessingParameterFeatureSink(self.MISSING, self.tr(self.MISSING_LABEL), SOURCE_POINT,
                                                   optional=True, createByDefault=True), self.MISSING_HELP)


class PoseFreeParameters:
    """POSES, GSD, FLIGHT_HEIGHT, FOCAL_MM, PIXEL_UM, SCALES, SURVEY_TOLERANCE and OBLIQUE: frames without poses (gcp:detectframes),
    searched whole and named by the survey's geometry; defaults from :class:`frames.FramesParams`."""

    POSES = "POSES"
    GSD = "GSD"
    FLIGHT_HEIGHT = "FLIGHT_HEIGHT"
    FOCAL_MM = "FOCAL_MM"
    PIXEL_UM = "PIXEL_UM"
    SCALES = "SCALES"
    SURVEY_TOLERANCE = "SURVEY_TOLERANCE"
    OBLIQUE = "OBLIQUE"

    POSES_HELP = (
        "auto: a frame without a usable pose (no GPS position, heading or focal length in its tags) is searched "
        "whole and its targets are named by the layout of the survey (alone with three or more targets, else "
        "through the frames it overlaps); yes: such frames are skipped; no: every frame is named so, its tags "
        "ignored."
    )
    GSD_HELP = (
        "Frames without poses: the rough ground sampling distance in m per pixel (right within a factor 1.5). With "
        "the target size in metres it gives the target size in pixels, and it prunes the naming. Empty: "
        "from the flight height below, else the template scales."
    )
    FLIGHT_HEIGHT_HELP = "Frames without poses, instead of the GSD: the flight height above the ground, m."
    FOCAL_MM_HELP = "With the flight height: the focal length of the camera, mm."
    PIXEL_UM_HELP = "With the flight height: the pixel pitch of the sensor, micrometres."
    SCALES_HELP = (
        "Frames without poses and without a GSD: scale factors of the template (its size in pixels), comma "
        "separated, or a range MIN:MAX (0.6:1.7) searched in steps of about 1.3x."
    )

    SURVEY_TOLERANCE_HELP = (
        "Frames without poses: how far a surveyed point may lie from its target, in metres, added to the naming's "
        "tolerances. A few centimetres for an RTK survey (0: the image tolerances only); 1 to 3 m for an averaged "
        "handheld GNSS position, at the cost of fewer names where targets are that close together."
    )

    OBLIQUE_HELP = (
        "Frames without poses: where the search finds a weak hit (an oblique view's foreshortened target looks "
        "shorter along the tilt), search the frame again squeezed across (to 0.8 and 0.65 of its width), where "
        "such targets look square. A forward-tilted camera is assumed (its frame's rows along the horizon)."
    )

    def add_posefree_parameters(self, modes):
        defaults = self.ENGINE_DEFAULTS
        self.add(enum_parameter(self.POSES, self.tr("Frames without poses"), modes, defaults.poses), self.POSES_HELP)
        self.add(QgsProcessingParameterNumber(self.GSD, self.tr("Rough GSD (m/px)"), NUMBER_DOUBLE, defaults.gsd_m,
                                              optional=True, minValue=0.0, maxValue=10.0), self.GSD_HELP)
        for name, label, default, help_text in (
                (self.FLIGHT_HEIGHT, self.tr("Flight height above ground (m)"), defaults.flight_height_m,
                 self.FLIGHT_HEIGHT_HELP),
                (self.FOCAL_MM, self.tr("Focal length (mm)"), defaults.focal_mm, self.FOCAL_MM_HELP),
                (self.PIXEL_UM, self.tr("Pixel pitch (µm)"), defaults.pixel_um, self.PIXEL_UM_HELP)):
            self.add(QgsProcessingParameterNumber(name, label, NUMBER_DOUBLE, default, optional=True, minValue=0.0),
                     help_text, True)
        self.add(QgsProcessingParameterString(self.SCALES, self.tr("Template scales"),
                                              ",".join(str(s) for s in defaults.scales)), self.SCALES_HELP, True)
        self.add(QgsProcessingParameterNumber(self.SURVEY_TOLERANCE, self.tr("Survey tolerance (m)"), NUMBER_DOUBLE,
                                              defaults.survey_tolerance_m, minValue=0.0, maxValue=20.0),
                 self.SURVEY_TOLERANCE_HELP, True)
        self.add(QgsProcessingParameterBoolean(self.OBLIQUE, self.tr("Search oblique frames again squeezed"),
                                               defaults.oblique), self.OBLIQUE_HELP, True)

    def posefree_values(self, parameters, context) -> dict:
        """The engine's keyword arguments of the group: poses, gsd_m, flight_height_m, focal_mm, pixel_um, scales,
        survey_tolerance_m, oblique."""
        def number(name):
            if parameters.get(name) in (None, ""):
                return None
            return self.parameterAsDouble(parameters, name, context)

        with engine_errors():
            scales = parse_scales(self.parameterAsString(parameters, self.SCALES, context) or
                                  ",".join(str(s) for s in self.ENGINE_DEFAULTS.scales))
        return {"poses": self.enum_value(parameters, self.POSES, context), "gsd_m": number(self.GSD),
                "flight_height_m": number(self.FLIGHT_HEIGHT), "focal_mm": number(self.FOCAL_MM),
                "pixel_um": number(self.PIXEL_UM), "scales": scales,
                "survey_tolerance_m": self.parameterAsDouble(parameters, self.SURVEY_TOLERANCE, context),
                "oblique": self.parameterAsBool(parameters, self.OBLIQUE, context)}


class DetectionParameters(TargetParameters, MatchingParameters, SurveyParameters, ProjectParameter, ReviewLayers):
    """Every group both detection algorithms (gcp:detecttargets, gcp:detectframes) have, and the released
    index order of their shared enums (``LEGACY_ENUMS``, which an algorithm extends with its own)."""

    LEGACY_ENUMS = {TargetParameters.TARGET_TYPE: LEGACY_TARGET_TYPES, SurveyParameters.HEIGHTS: LEGACY_HEIGHTS}


class ControlLayers:
    """VALIDATED and REVIEW, the operator's layers of one detection run, as the control algorithms read them."""

    VALIDATED = "VALIDATED"
    REVIEW = "REVIEW"

    VALIDATED_HELP = (
        "The VALIDATED layer of Detect GCP targets (run with surveyed GCPs); required. A layer holding "
        "review rows nobody accepted (such as REVIEW) is refused."
    )
    REVIEW_HELP = "The edited REVIEW layer: markers ticked 'accept' are included."

    def add_control_layers(self):
        # Optional only so that no layer is pre-selected (the active layer may be REVIEW): VALIDATED is required.
        self.add(QgsProcessingParameterFeatureSource(self.VALIDATED, self.tr("Validated markers"), [SOURCE_POINT],
                                                     optional=True), self.VALIDATED_HELP)
        self.add(QgsProcessingParameterFeatureSource(self.REVIEW, self.tr("Reviewed markers"), [SOURCE_POINT],
                                                     optional=True), self.REVIEW_HELP)

    def control_layers(self, parameters, context):
        """((source, label) of VALIDATED, (source, label) of REVIEW, (None, None) when not given); one layer
        given as both is refused."""
        validated = marker_layer(self, parameters, self.VALIDATED, context)
        review = marker_layer(self, parameters, self.REVIEW, context, required=False)
        if review[0] is not None and same_layer(self, parameters, context, self.VALIDATED, self.REVIEW):
            raise QgsProcessingException(self.tr("{label} is given as VALIDATED and as REVIEW; give each layer once")
                                         .format(label=validated[1]))
        return validated, review
