"""gcp:detecttargets — find GCP targets in orthophotos; validated and review layers, audit JSON, CSV."""

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsFeature,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsMapLayer,
    QgsPointXY,
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsProcessingUtils,
)

from ..gcp_plugin.coded import CODED_TYPES, read_id_mapping
from ..gcp_plugin.pipeline import ControlParams, DetectParams, parse_scales, run_detection, tie_to_survey, write_outputs
from ..gcp_plugin.targets import BUILTIN_TARGETS, resolve_templates
from .base import (
    FAST_INSERT,
    FILE_BEHAVIOR_FILE,
    NUMBER_DOUBLE,
    NUMBER_INTEGER,
    SOURCE_POINT,
    SOURCE_POLYGON,
    SOURCE_RASTER,
    WKB_POINT,
    GcpAlgorithm,
    crs_text,
    engine_errors,
    enum_parameter,
    make_folders,
    make_sink_folders,
    progress_for,
    raster_path,
    require_opencv,
    survey_layer,
)
from .features import FIELD_TYPES, aoi_from_source, detection_fields, to_feature
from .styles import StylePostProcessor, layer_name

_DEFAULTS = DetectParams()
# Enum values are the option strings (TARGET_TYPE=cross). The index order released in 0.1.0 is kept in
# LEGACY_ENUMS only, so that an index from an old script or model still means what it meant.
TARGET_TYPES = list(BUILTIN_TARGETS) + list(CODED_TYPES)
SIZE_UNITS = ["px", "m"]
HEIGHT_OPTIONS = ["undeclared", "ellipsoidal", "orthometric"]
HEIGHT_KINDS = {"undeclared": None, "ellipsoidal": "ellipsoidal", "orthometric": "orthometric"}
LEGACY_TARGET_TYPES = ("checkerboard", "checkerboard_border", "cross_square", "cross", "ring", "aruco_4x4_50",
                       "aruco_4x4_100", "aruco_5x5_100", "aruco_6x6_250", "aruco_original", "apriltag_36h11")
LEGACY_HEIGHTS = ("undeclared", "ellipsoidal", "orthometric")
if hasattr(Qgis, "ProcessingFieldParameterDataType"):  # QGIS >= 3.36
    FIELD_NUMERIC = Qgis.ProcessingFieldParameterDataType.Numeric
    FIELD_ANY = Qgis.ProcessingFieldParameterDataType.Any
else:
    FIELD_NUMERIC = QgsProcessingParameterField.DataType.Numeric
    FIELD_ANY = QgsProcessingParameterField.DataType.Any


def _raw_inputs(value):
    """INPUT as given: a list of layers, layer ids or file paths (one value becomes a list)."""
    if value is None or value == "":
        return []
    return [v for v in (value if isinstance(value, (list, tuple)) else [value]) if v not in (None, "")]


class DetectTargetsAlgorithm(GcpAlgorithm):
    ALG_ID = "detecttargets"
    ICON = "detecttargets.svg"
    LISTS_REASONS = True
    TAGS = ("detect", "find", "template matching", "checkerboard", "ArUco", "AprilTag", "residual")
    NAME = "Detect GCP targets"
    LEGACY_ENUMS = {"TARGET_TYPE": LEGACY_TARGET_TYPES, "TARGET_SIZE_UNIT": ("px", "m"), "HEIGHTS": LEGACY_HEIGHTS}
    HELP = (
        "Finds ground control point targets in georeferenced orthophotos by normalised cross-correlation "
        "with a template image, tile by tile (memory stays bounded), and ties every hit to map coordinates "
        "in one projected target CRS.<br><br>"
        "<b>VALIDATED</b> holds markers that passed every check; <b>REVIEW</b> holds every doubtful hit "
        "with a reason (all listed below). The loaded layers are named after the project id and the input. "
        "A template cut from imagery with ground around the target is reduced to the target itself (and "
        "replaced by the built-in model when it shows a built-in kind); the audit says what was used. "
        "The audit JSON records parameters, input hashes, library versions and every detection; the CSV "
        "lists the validated markers.<br><br>"
        "Pixel coordinates are continuous, (0, 0) at the top-left corner of the top-left pixel."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS's name)
        self.add(
            QgsProcessingParameterMultipleLayers("INPUT", self.tr("Input rasters"), SOURCE_RASTER),
            "One or more orthophotos (GeoTIFF or any GDAL raster file). A raster without CRS is still "
            "searched; its hits go to REVIEW with reason no_georeference.",
        )
        self.add(
            QgsProcessingParameterFile("TEMPLATE", self.tr("Target template (image or folder)"), FILE_BEHAVIOR_FILE,
                                       optional=True),
            "An image of one target, cut so that the target centre is the image centre; or a folder of such "
            "images (each is matched). When given it wins over the built-in target type.",
        )
        self.add(
            enum_parameter("TARGET_TYPE", self.tr("Built-in target type"), TARGET_TYPES, "checkerboard"),
            "A built-in target searched when no template is given (no crop needed): checkerboard (2x2, dark "
            "top-left), checkerboard_border (inside a light border), cross_square (black square, white cross), "
            "cross (white cross on dark ground), ring (bull's-eye); or a coded type that reads each marker's ID "
            "and names the GCP after it: aruco_4x4_50, aruco_4x4_100, aruco_5x5_100, aruco_6x6_250, aruco_original, "
            "apriltag_36h11. On the command line and in models give the name (TARGET_TYPE=cross).",
        )
        self.add(
            QgsProcessingParameterNumber("TARGET_SIZE", self.tr("Built-in target size"), NUMBER_DOUBLE,
                                         optional=True, minValue=0.0),
            "Side of the built-in target, in the unit below: metres use each raster's ground sample distance.",
        )
        self.add(
            enum_parameter("TARGET_SIZE_UNIT", self.tr("Target size unit"), SIZE_UNITS, "px"),
            "Unit of the built-in target size: px (pixels) or m (metres on the ground).",
        )
        self.add(
            QgsProcessingParameterString("GCP_PATTERN", self.tr("GCP name of a coded marker"), "GCP{id}"),
            "Pattern of the GCP name given to a coded marker; {id} is replaced by its ID.", True,
        )
        self.add(
            QgsProcessingParameterFile("ID_MAPPING", self.tr("Coded marker id to GCP name (CSV)"),
                                       FILE_BEHAVIOR_FILE, optional=True),
            "CSV with a marker id and a GCP name per row; wins over the pattern.", True,
        )
        self.add(
            QgsProcessingParameterBoolean("ROTATION", self.tr("Search any yaw"), defaultValue=True),
            "Find targets at any heading (the matched angle is reported); off searches axis-aligned targets only.",
        )
        self.add(
            QgsProcessingParameterCrs("TARGET_CRS", self.tr("Target CRS"), optional=True),
            "Projected CRS of the markers. Default: the raster's CRS when it is projected, else the UTM "
            "zone at the raster's centre. Geographic CRSs are refused.",
        )
        self.add(
            QgsProcessingParameterFeatureSource("AOI", self.tr("Area of interest"), [SOURCE_POLYGON], optional=True),
            "Optional polygons; markers outside them go to REVIEW with reason outside_aoi.",
        )
        self.add(
            QgsProcessingParameterNumber("CHUNK_SIZE", self.tr("Tile size (px)"), NUMBER_INTEGER,
                                         _DEFAULTS.chunk_size, minValue=64, maxValue=65536),
            "Side of the square tiles read at once. Peak memory grows with its square.", True,
        )
        self.add(
            QgsProcessingParameterNumber("OVERLAP", self.tr("Tile overlap (px)"), NUMBER_INTEGER,
                                         optional=True, minValue=0),
            "Overlap between neighbouring tiles, so no target is cut at a seam. Empty: what the largest "
            "template footprint needs with its verification window (at least 64 px; 256 px for coded "
            "targets). A value that is too small is refused.", True,
        )
        self.add(
            QgsProcessingParameterNumber("MAX_WORKERS", self.tr("Parallel tiles"), NUMBER_INTEGER,
                                         _DEFAULTS.max_workers, minValue=1, maxValue=64),
            "Tiles read and matched at once; each has its own dataset handle. Results do not depend on it.",
            True,
        )
        self.add(
            QgsProcessingParameterString("SCHEDULER", self.tr("Dask scheduler"), "", optional=True),
            "Address of a Dask scheduler: tls://host:8786 (certificates from Dask's security configuration), or "
            "tcp://host:8786 on a trusted network only (a plain scheduler runs code from anyone who reaches its port). "
            "The tiles run on its workers instead of here, with the same results. Every worker needs the engine "
            "(see the README) and must read the rasters under the same paths; only paths and parameters are sent, "
            "never pixels. Empty: run here.", True,
        )
        self.add(
            QgsProcessingParameterNumber("MIN_THRESHOLD", self.tr("Minimum correlation"), NUMBER_DOUBLE,
                                         _DEFAULTS.min_threshold, minValue=0.0, maxValue=1.0),
            "Floor of the cut-off on the correlation score. Raising it cuts false positives, risks misses.",
            True,
        )
        self.add(
            QgsProcessingParameterNumber("K_SIGMA", self.tr("Adaptive cut-off k (sigma)"), NUMBER_DOUBLE,
                                         _DEFAULTS.k_sigma, minValue=0.0, maxValue=10.0),
            "Coarse cut-off = max(minimum correlation - 0.05, mean + k x std of the correlation surface), never "
            "above the minimum correlation. Places no more contrasted than the ground are not candidates, so "
            "textured ground needs no tuning here.", True,
        )
        self.add(
            QgsProcessingParameterString("SCALES", self.tr("Template scales"),
                                         ",".join(str(s) for s in _DEFAULTS.scales)),
            "Scale factors of the template, comma separated (1.0,0.75,0.5), or a range MIN:MAX (0.6:1.6) "
            "searched in steps of about 1.3x.", True,
        )
        self.add(
            QgsProcessingParameterString("PROJECT_ID", self.tr("Project id"), "gcp"),
            "Project identifier written into the audit log.", True,
        )
        self.add(
            QgsProcessingParameterFile("GCPS", self.tr("Surveyed GCPs (CSV)"), FILE_BEHAVIOR_FILE, optional=True),
            "CSV of surveyed points: name, easting/northing (or lon/lat), height; comma, semicolon or tab, "
            "decimal comma allowed. Each validated marker is tied to one point, its residual measured.",
        )
        self.add(
            QgsProcessingParameterCrs("GCPS_CRS", self.tr("CRS of the surveyed GCPs"), optional=True),
            "CRS of the survey's coordinates (lon/lat columns default to EPSG:4326).",
        )
        self.add(
            enum_parameter("HEIGHTS", self.tr("Survey heights are"), HEIGHT_OPTIONS, "undeclared"),
            "undeclared, ellipsoidal or orthometric: carried, unchanged in value and labelled, into every export.",
        )
        self.add(
            QgsProcessingParameterNumber("MATCH_RADIUS_M", self.tr("Match radius (m)"), NUMBER_DOUBLE, 1.0,
                                         minValue=0.0),
            "Largest distance between a marker and the surveyed point it is tied to.", True,
        )
        self.add(
            QgsProcessingParameterNumber("RESIDUAL_BUDGET_M", self.tr("Residual budget (m)"), NUMBER_DOUBLE, 0.05,
                                         minValue=0.0),
            "A marker whose residual exceeds this goes to REVIEW (residual_exceeds_budget).", True,
        )
        self.add(
            QgsProcessingParameterFeatureSource("GCPS_LAYER", self.tr("Surveyed GCPs (point layer)"), [SOURCE_POINT],
                                                optional=True),
            "Surveyed points as a point layer, instead of the CSV (give one of the two). The layer's CRS is the "
            "survey's (the CRS of the surveyed GCPs is ignored); heights are labelled as above.",
        )
        self.add(
            QgsProcessingParameterField("GCPS_NAME_FIELD", self.tr("GCP name field"), "name", "GCPS_LAYER",
                                        FIELD_ANY, optional=True),
            "Field of the GCP layer holding the point names (unique, not empty). Default 'name'; when the layer "
            "has no such field, a field called label, point, gcp, id, ... is taken.",
        )
        self.add(
            QgsProcessingParameterField("GCPS_HEIGHT_FIELD", self.tr("GCP height field"), None, "GCPS_LAYER",
                                        FIELD_NUMERIC, optional=True),
            "Numeric field of the GCP layer holding the heights. Empty: the geometry's Z when the layer has Z, "
            "else the points carry no height.",
        )
        self.add(
            QgsProcessingParameterFeatureSink("VALIDATED", self.tr("Validated markers"), SOURCE_POINT),
            "Markers that passed every check, in the target CRS.",
        )
        self.add(
            QgsProcessingParameterFeatureSink("REVIEW", self.tr("Markers for review"), SOURCE_POINT),
            "Doubtful hits with the reason in field 'reason'; fields accept and note are for the operator.",
        )
        self.add(
            QgsProcessingParameterFeatureSink("MISSING", self.tr("Surveyed GCPs not found"), SOURCE_POINT,
                                              optional=True, createByDefault=True),
            "Surveyed points found in no raster, at their surveyed position (with GCPS only).",
        )
        self.add(
            QgsProcessingParameterFileDestination("AUDIT_JSON", self.tr("Audit log"), self.tr("JSON files (*.json)")),
            "Audit JSON: summary, parameters, inputs with SHA-256, versions, every detection.",
        )
        self.add(
            QgsProcessingParameterFileDestination("CSV", self.tr("Export CSV"), self.tr("CSV files (*.csv)")),
            "Validated markers as CSV (image_path, pixel_x, pixel_y, projected_x, projected_y, confidence, ...).",
        )
        self.addOutput(QgsProcessingOutputNumber("VALIDATED_COUNT", self.tr("Validated markers")))
        self.addOutput(QgsProcessingOutputNumber("REVIEW_COUNT", self.tr("Markers for review")))
        self.addOutput(QgsProcessingOutputString("TARGET_CRS_USED", self.tr("Target CRS used")))

    def checkParameterValues(self, parameters, context):  # noqa: N802 (QGIS's name)
        # QGIS refuses a whole batch with "Incorrect parameter value for INPUT" when one raster cannot
        # be loaded as a layer (missing, empty, not a raster). Those are left to the engine instead,
        # which names each bad file and its problem and processes the others.
        for definition in self.parameterDefinitions():
            name = definition.name()
            if name == "INPUT":
                if not _raw_inputs(parameters.get(name)):
                    return False, self.tr("no input raster given")
            elif self.value_problem(definition, parameters.get(name), context):
                return False, self.value_problem(definition, parameters.get(name), context)
        return True, ""

    def _input_paths(self, parameters, context):
        """The file of every INPUT entry, in order; an entry QGIS cannot load as a raster layer is
        passed on as a path, so that the engine reports it by name and the batch goes on."""
        raw = _raw_inputs(parameters.get("INPUT"))
        if not all(isinstance(v, (str, QgsMapLayer)) for v in raw):  # model values, properties, ...
            layers = self.parameterAsLayerList(parameters, "INPUT", context)
            return [raster_path(layer) for layer in layers]
        paths = []
        for value in raw:
            layer = value if isinstance(value, QgsMapLayer) else QgsProcessingUtils.mapLayerFromString(
                value, context, True, QgsProcessingUtils.LayerHint.Raster)
            if layer is not None and layer.isValid():
                paths.append(raster_path(layer))
            elif isinstance(value, str):
                paths.append(value.split("|")[0])
            else:
                raise QgsProcessingException(self.tr("an input raster layer could not be loaded"))
        return paths

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        require_opencv()
        paths = self._input_paths(parameters, context)
        if not paths:
            raise QgsProcessingException(self.tr("no input raster given"))
        template_src = self.parameterAsFile(parameters, "TEMPLATE", context)
        crs = self.parameterAsCrs(parameters, "TARGET_CRS", context)
        target_crs = None
        raw_crs = parameters.get("TARGET_CRS")
        if crs.isValid():
            target_crs = crs_text(crs)
        elif isinstance(raw_crs, str) and raw_crs.strip() and raw_crs.strip().lower() != "projectcrs":
            target_crs = raw_crs.strip()  # QGIS does not know it: the engine refuses it, by name
        audit_path = self.parameterAsFileOutput(parameters, "AUDIT_JSON", context)
        csv_path = self.parameterAsFileOutput(parameters, "CSV", context)
        project_id = self.parameterAsString(parameters, "PROJECT_ID", context) or "gcp"
        gcps = self.parameterAsFile(parameters, "GCPS", context)
        heights = HEIGHT_KINDS[self.enum_value(parameters, "HEIGHTS", context)]
        survey = survey_layer(self, parameters, context, feedback, gcps, heights)

        with engine_errors():
            params = DetectParams(
                chunk_size=self.parameterAsInt(parameters, "CHUNK_SIZE", context),
                overlap=None if parameters.get("OVERLAP") in (None, "") else
                self.parameterAsInt(parameters, "OVERLAP", context),
                max_workers=self.parameterAsInt(parameters, "MAX_WORKERS", context),
                min_threshold=self.parameterAsDouble(parameters, "MIN_THRESHOLD", context),
                k_sigma=self.parameterAsDouble(parameters, "K_SIGMA", context),
                scales=parse_scales(self.parameterAsString(parameters, "SCALES", context)),
                target_crs=target_crs, rotation=self.parameterAsBoolean(parameters, "ROTATION", context),
                scheduler=(self.parameterAsString(parameters, "SCHEDULER", context) or "").strip() or None,
            )
            params.check()
            size = None
            if parameters.get("TARGET_SIZE") not in (None, ""):
                unit = self.enum_value(parameters, "TARGET_SIZE_UNIT", context)
                size = f"{self.parameterAsDouble(parameters, 'TARGET_SIZE', context)}{unit}"
            kind = self.enum_value(parameters, "TARGET_TYPE", context)
            if kind in CODED_TYPES and not template_src:
                mapping = self.parameterAsFile(parameters, "ID_MAPPING", context)
                params.coded = kind
                params.gcp_pattern = self.parameterAsString(parameters, "GCP_PATTERN", context) or "GCP{id}"
                params.id_mapping = read_id_mapping(mapping) if mapping else None
                templates = []
            else:
                templates = resolve_templates([template_src] if template_src else [], kind, size)
            aoi = None
            source = self.parameterAsSource(parameters, "AOI", context)
            if source is not None:
                aoi = aoi_from_source(source)
                if not aoi.polygons:
                    raise QgsProcessingException(self.tr("the AOI layer holds no polygon"))
            result = run_detection(
                paths, templates, params, aoi=aoi, progress=progress_for(feedback),
                cancelled=feedback.isCanceled, on_warning=feedback.pushWarning,
            )

        if gcps or survey is not None:
            gcps_crs = self.parameterAsCrs(parameters, "GCPS_CRS", context)
            with engine_errors():
                tie_to_survey(result, ControlParams(
                    gcps or None, crs_text(gcps_crs) if gcps and gcps_crs.isValid() else None,
                    heights, self.parameterAsDouble(parameters, "MATCH_RADIUS_M", context),
                    self.parameterAsDouble(parameters, "RESIDUAL_BUDGET_M", context), survey=survey,
                ))
        failed = [i for i in result.inputs if i["status"] != "ok"]
        for item in failed:
            feedback.reportError(item["error"])
        if len(failed) == len(result.inputs):
            raise QgsProcessingException(
                failed[0]["error"] if len(failed) == 1 else self.tr("no input could be processed: ") +
                "; ".join(i["error"] for i in failed)
            )
        if feedback.isCanceled():  # cancelled after the last tile: write nothing rather than half of it
            raise QgsProcessingException(self.tr("cancelled"))

        sink_crs = QgsCoordinateReferenceSystem()
        if result.target_crs:
            sink_crs = QgsCoordinateReferenceSystem(result.target_crs) if result.target_crs.startswith("EPSG:") \
                else QgsCoordinateReferenceSystem.fromWkt(result.target_crs)
        fields = detection_fields()
        outputs = {}
        make_sink_folders(self, parameters, context, "VALIDATED", "REVIEW", "MISSING")
        for key, records in (("VALIDATED", result.exported), ("REVIEW", result.review)):
            sink, dest_id = self.parameterAsSink(parameters, key, context, fields, WKB_POINT, sink_crs)
            if sink is None:
                raise QgsProcessingException(self.invalidSinkError(parameters, key))
            pixel_space = result.target_crs is None
            for record in records:  # never stopped half-way: a layer holds every marker or none
                if not sink.addFeature(to_feature(record, fields, pixel_space), FAST_INSERT):
                    raise QgsProcessingException(
                        self.tr("could not write a marker to {key}: {error}").format(key=key, error=sink.lastError())
                    )
            outputs[key] = dest_id
            title = self.tr("Validated markers") if key == "VALIDATED" else self.tr("Markers for review")
            StylePostProcessor.attach(context, dest_id, "validated.qml" if key == "VALIDATED" else "review.qml",
                                      layer_name(title, project_id, paths))

        if result.association is not None:
            outputs.update(self._missing(parameters, context, result, sink_crs))
            if outputs.get("MISSING"):
                StylePostProcessor.attach(context, outputs["MISSING"], "missing.qml",
                                          layer_name(self.tr("Surveyed GCPs not found"), project_id, paths))
        make_folders(audit_path, csv_path)
        with engine_errors():
            write_outputs(
                result, project_id, audit_path, csv_path=csv_path, review_path=None,
                extra_versions={"qgis": Qgis.QGIS_VERSION}, on_warning=feedback.pushWarning,
            )
        feedback.pushInfo(
            self.tr("{v} validated, {r} for review; target CRS {crs}; audit {audit}").format(
                v=len(result.exported), r=len(result.review), crs=result.target_crs, audit=audit_path
            )
        )
        outputs.update(
            AUDIT_JSON=audit_path, CSV=csv_path, VALIDATED_COUNT=len(result.exported),
            REVIEW_COUNT=len(result.review), TARGET_CRS_USED=result.target_crs or "",
        )
        return outputs

    def _missing(self, parameters, context, result, crs):
        """The MISSING layer: surveyed points found in no raster, at their surveyed position."""
        fields = QgsFields()
        for name, kind in (("gcp_name", "str"), ("survey_x", "float"), ("survey_y", "float"), ("survey_z", "float"),
                           ("reason", "str")):
            fields.append(QgsField(name, FIELD_TYPES[kind]))
        sink, dest_id = self.parameterAsSink(parameters, "MISSING", context, fields, WKB_POINT, crs)
        if sink is None:
            return {}
        for p in result.association.missing:
            feat = QgsFeature(fields)
            feat.setAttributes([p.name, float(p.x), float(p.y), None if p.z is None else float(p.z), "not_found"])
            feat.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(p.x, p.y)))
            if not sink.addFeature(feat, FAST_INSERT):  # a layer holds every point or the run fails
                raise QgsProcessingException(self.tr("could not write a point to {key}: {error}").format(
                    key="MISSING", error=sink.lastError()))
        StylePostProcessor.attach(context, dest_id, "missing.qml")
        return {"MISSING": dest_id}
