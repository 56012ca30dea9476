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
    QgsProcessingParameterCrs,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsProcessingUtils,
)

from ..gcp_plugin.outputs import write_outputs
from ..gcp_plugin.params import DetectParams, parse_scales
from ..gcp_plugin.pipeline import run_detection, tie_to_survey
from .base import (
    FAST_INSERT,
    NUMBER_INTEGER,
    SOURCE_POINT,
    SOURCE_POLYGON,
    SOURCE_RASTER,
    WKB_POINT,
    GcpAlgorithm,
    engine_bounds,
    engine_errors,
    make_folders,
    make_sink_folders,
    progress_for,
    raster_path,
    require_opencv,
)
from .features import FIELD_TYPES, aoi_from_source, detection_fields, to_feature
from .params import LEGACY_SIZE_UNITS, DetectionParameters, crs_parameter, raw_values
from .styles import StylePostProcessor, layer_name


class DetectTargetsAlgorithm(DetectionParameters, GcpAlgorithm):
    ALG_ID = "detecttargets"
    ICON = "detecttargets.svg"
    LISTS_REASONS = True
    TAGS = ("detect", "find", "template matching", "checkerboard", "ArUco", "AprilTag", "residual")
    NAME = "Detect GCP targets"
    # Parameter and output names (frozen); the shared ones come with the groups of processing/params.py.
    INPUT = "INPUT"
    TARGET_CRS = "TARGET_CRS"
    AOI = "AOI"
    CHUNK_SIZE = "CHUNK_SIZE"
    OVERLAP = "OVERLAP"
    SCALES = "SCALES"
    VALIDATED = "VALIDATED"
    AUDIT_JSON = "AUDIT_JSON"
    CSV = "CSV"
    VALIDATED_COUNT = "VALIDATED_COUNT"
    REVIEW_COUNT = "REVIEW_COUNT"
    TARGET_CRS_USED = "TARGET_CRS_USED"
    RAW_INPUTS = (INPUT,)
    ENGINE_DEFAULTS = DetectParams()
    LEGACY_ENUMS = {**DetectionParameters.LEGACY_ENUMS, DetectionParameters.TARGET_SIZE_UNIT: LEGACY_SIZE_UNITS}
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
        defaults = self.ENGINE_DEFAULTS
        self.add(
            QgsProcessingParameterMultipleLayers(self.INPUT, self.tr("Input rasters"), SOURCE_RASTER),
            "One or more orthophotos (GeoTIFF or any GDAL raster file). A raster without CRS is still "
            "searched; its hits go to REVIEW with reason no_georeference.",
        )
        self.add_target_parameters()
        self.add(
            QgsProcessingParameterCrs(self.TARGET_CRS, self.tr("Target CRS"), optional=True),
            "Projected CRS of the markers. Default: the raster's CRS when it is projected, else the UTM "
            "zone at the raster's centre. Geographic CRSs are refused.",
        )
        self.add(
            QgsProcessingParameterFeatureSource(self.AOI, self.tr("Area of interest"), [SOURCE_POLYGON],
                                                optional=True),
            "Optional polygons; markers outside them go to REVIEW with reason outside_aoi.",
        )
        self.add(
            QgsProcessingParameterNumber(self.CHUNK_SIZE, self.tr("Tile size (px)"), NUMBER_INTEGER,
                                         defaults.chunk_size, **engine_bounds(DetectParams.LIMITS, "chunk_size")),
            "Side of the square tiles read at once. Peak memory grows with its square.", True,
        )
        self.add(
            QgsProcessingParameterNumber(self.OVERLAP, self.tr("Tile overlap (px)"), NUMBER_INTEGER,
                                         defaults.overlap, optional=True, **engine_bounds(DetectParams.LIMITS, "overlap")),
            "Overlap between neighbouring tiles, so no target is cut at a seam. Empty: what the largest "
            "template footprint needs with its verification window (at least 64 px; 256 px for coded "
            "targets). A value that is too small is refused.", True,
        )
        self.add_worker_parameters()
        self.add_matching_parameters()
        self.add(
            QgsProcessingParameterString(self.SCALES, self.tr("Template scales"),
                                         ",".join(str(s) for s in defaults.scales)),
            "Scale factors of the template, comma separated (1.0,0.75,0.5), or a range MIN:MAX (0.6:1.6) "
            "searched in steps of about 1.3x.", True,
        )
        self.add_project_id()
        self.add_survey_parameters(gates=True)
        self.add(
            QgsProcessingParameterFeatureSink(self.VALIDATED, self.tr("Validated markers"), SOURCE_POINT),
            "Markers that passed every check, in the target CRS.",
        )
        self.add_review_layers()
        self.add(
            QgsProcessingParameterFileDestination(self.AUDIT_JSON, self.tr("Audit log"),
                                                  self.tr("JSON files (*.json)")),
            "Audit JSON: summary, parameters, inputs with SHA-256, versions, every detection.",
        )
        self.add(
            QgsProcessingParameterFileDestination(self.CSV, self.tr("Export CSV"), self.tr("CSV files (*.csv)")),
            "Validated markers as CSV (image_path, pixel_x, pixel_y, projected_x, projected_y, confidence, ...).",
        )
        self.addOutput(QgsProcessingOutputNumber(self.VALIDATED_COUNT, self.tr("Validated markers")))
        self.addOutput(QgsProcessingOutputNumber(self.REVIEW_COUNT, self.tr(self.REVIEW_LABEL)))
        self.addOutput(QgsProcessingOutputString(self.TARGET_CRS_USED, self.tr("Target CRS used")))

    def checkParameterValues(self, parameters, context):  # noqa: N802 (QGIS's name)
        # QGIS refuses a whole batch with "Incorrect parameter value for INPUT" when one raster cannot
        # be loaded as a layer (missing, empty, not a raster). Those are left to the engine instead
        # (RAW_INPUTS), which names each bad file and its problem and processes the others.
        if not raw_values(parameters.get(self.INPUT)):
            return False, self.tr("no input raster given")
        return super().checkParameterValues(parameters, context)

    def _input_paths(self, parameters, context):
        """The file of every INPUT entry, in order; an entry QGIS cannot load as a raster layer is
        passed on as a path, so that the engine reports it by name and the batch goes on."""
        raw = raw_values(parameters.get(self.INPUT))
        if not all(isinstance(v, (str, QgsMapLayer)) for v in raw):  # model values, properties, ...
            layers = self.parameterAsLayerList(parameters, self.INPUT, context)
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
        target_crs = crs_parameter(self, parameters, self.TARGET_CRS, context)
        audit_path = self.parameterAsFileOutput(parameters, self.AUDIT_JSON, context)
        csv_path = self.parameterAsFileOutput(parameters, self.CSV, context)
        project_id = self.project_id(parameters, context)
        control = self.read_control(parameters, context, feedback)

        with engine_errors():
            params = DetectParams(
                chunk_size=self.parameterAsInt(parameters, self.CHUNK_SIZE, context),
                overlap=None if parameters.get(self.OVERLAP) in (None, "") else
                self.parameterAsInt(parameters, self.OVERLAP, context),
                scales=parse_scales(self.parameterAsString(parameters, self.SCALES, context)),
                target_crs=target_crs, **self.matching_values(parameters, context),
            )
            params.check()
            templates = self.read_targets(parameters, context, params)
            aoi = None
            source = self.parameterAsSource(parameters, self.AOI, context)
            if source is not None:
                aoi = aoi_from_source(source)
                if not aoi.polygons:
                    raise QgsProcessingException(self.tr("the AOI layer holds no polygon"))
            result = run_detection(
                paths, templates, params, aoi=aoi, progress=progress_for(feedback),
                cancelled=feedback.isCanceled, on_warning=feedback.pushWarning,
            )

        if control.gcps or control.survey is not None:
            with engine_errors():
                tie_to_survey(result, control)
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
        make_sink_folders(self, parameters, context, self.VALIDATED, self.REVIEW, self.MISSING)
        for key, records in ((self.VALIDATED, result.exported), (self.REVIEW, result.review)):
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
            title = self.tr("Validated markers") if key == self.VALIDATED else self.tr(self.REVIEW_LABEL)
            StylePostProcessor.attach(context, dest_id, "validated.qml" if key == self.VALIDATED else "review.qml",
                                      layer_name(title, project_id, paths))

        if result.association is not None:
            outputs.update(self._missing(parameters, context, result, sink_crs))
            if outputs.get(self.MISSING):
                StylePostProcessor.attach(context, outputs[self.MISSING], "missing.qml",
                                          layer_name(self.tr(self.MISSING_LABEL), project_id, paths))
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
        outputs.update({
            self.AUDIT_JSON: audit_path, self.CSV: csv_path, self.VALIDATED_COUNT: len(result.exported),
            self.REVIEW_COUNT: len(result.review), self.TARGET_CRS_USED: result.target_crs or "",
        })
        return outputs

    def _missing(self, parameters, context, result, crs):
        """The MISSING layer: surveyed points found in no raster, at their surveyed position."""
        fields = QgsFields()
        for name, kind in (("gcp_name", "str"), ("survey_x", "float"), ("survey_y", "float"), ("survey_z", "float"),
                           ("reason", "str")):
            fields.append(QgsField(name, FIELD_TYPES[kind]))
        sink, dest_id = self.parameterAsSink(parameters, self.MISSING, context, fields, WKB_POINT, crs)
        if sink is None:
            return {}
        for p in result.association.missing:
            feat = QgsFeature(fields)
            feat.setAttributes([p.name, float(p.x), float(p.y), None if p.z is None else float(p.z), "not_found"])
            feat.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(p.x, p.y)))
            if not sink.addFeature(feat, FAST_INSERT):  # a layer holds every point or the run fails
                raise QgsProcessingException(self.tr("could not write a point to {key}: {error}").format(
                    key=self.MISSING, error=sink.lastError()))
        StylePostProcessor.attach(context, dest_id, "missing.qml")
        return {self.MISSING: dest_id}
