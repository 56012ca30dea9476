"""gcp:detectframes — find the surveyed GCPs in raw drone frames from each frame's own pose (EXIF/XMP):
OBSERVATIONS, REVIEW (with chips) and MISSING layers; the audit JSON and the exports in one folder.

Thin: parameters -> :func:`frames.run_frames` -> :func:`frames.write_frame_outputs` and features
(:func:`features.frame_feature`). The engine writes every file of a run into OUTPUT_FOLDER, all or
nothing, under names from PROJECT_ID; the algorithm returns their paths as outputs.
"""

import os

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsProcessingException,
    QgsProcessingOutputFile,
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFile,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from ..gcp_plugin.camera import ALTITUDE_MODES, PoseUncertainty
from ..gcp_plugin.coded import CODED_TYPES, read_id_mapping
from ..gcp_plugin.frames import (
    FRAME_EXPORTS,
    FramesParams,
    chip_name,
    frame_output_paths,
    run_frames,
    write_frame_outputs,
)
from ..gcp_plugin.pipeline import export_paths
from ..gcp_plugin.survey import read_survey
from ..gcp_plugin.targets import resolve_templates
from .base import (
    FAST_INSERT,
    FILE_BEHAVIOR_FILE,
    FILE_BEHAVIOR_FOLDER,
    NUMBER_DOUBLE,
    NUMBER_INTEGER,
    SOURCE_FILE,
    SOURCE_POINT,
    WKB_POINT,
    GcpAlgorithm,
    crs_text,
    engine_errors,
    enum_parameter,
    make_sink_folders,
    progress_for,
    require_opencv,
    survey_layer,
)
from .detect_targets import (
    FIELD_ANY,
    FIELD_NUMERIC,
    HEIGHT_KINDS,
    HEIGHT_OPTIONS,
    LEGACY_HEIGHTS,
    LEGACY_TARGET_TYPES,
    TARGET_TYPES,
)
from .features import frame_feature, frame_fields, missing_frame_feature, missing_frame_fields
from .styles import StylePostProcessor, layer_name

_DEFAULTS = FramesParams()
_UNCERTAINTY = PoseUncertainty()
# Output name -> (export format, the engine's kind of file)
EXPORT_OUTPUTS = {
    "ODM_GCP_LIST": ("odm", "odm"),
    "METASHAPE_REFERENCE": ("metashape", "metashape_reference"),
    "METASHAPE_PROJECTIONS": ("metashape", "metashape_projections"),
    "PIX4D_GCPS": ("pix4d", "pix4d_gcps"),
    "PIX4D_MARKS": ("pix4d", "pix4d_marks"),
}


def _values(value):
    if value is None or value == "":
        return []
    return [v for v in (value if isinstance(value, (list, tuple)) else [value]) if v not in (None, "")]


class DetectFramesAlgorithm(GcpAlgorithm):
    ALG_ID = "detectframes"
    ICON = "detectframes.svg"
    LISTS_REASONS = True
    TAGS = ("raw frames", "images", "EXIF", "XMP", "DJI", "camera pose", "gcp_list.txt", "observations")
    NAME = "Detect GCPs in raw frames"
    # the index order released in 0.1.0 (an old script's or model's index still means the same option)
    LEGACY_ENUMS = {"TARGET_TYPE": LEGACY_TARGET_TYPES, "HEIGHTS": LEGACY_HEIGHTS,
                    "ALTITUDE": ("auto", "relative", "absolute"), "EXPORTS": ("odm", "metashape", "pix4d")}
    HELP = (
        "Finds every surveyed GCP in every raw drone frame (JPEG, TIFF) that sees it, without an orthophoto: "
        "each frame's camera pose is read from its EXIF GPS and DJI XMP tags, every GCP is projected into it and "
        "searched only in the window the pose uncertainties allow; a robust fit per frame ties detections to "
        "GCPs.<br><br>"
        "<b>OBSERVATIONS</b>: validated observations, one row per GCP per frame. <b>REVIEW</b>: doubtful ones, "
        "with the predicted position, the reason and a chip image. <b>MISSING</b>: surveyed GCPs with no "
        "validated observation in any frame. Pixel positions refer to the stored pixel grid, (0, 0) the top-left "
        "corner of the top-left pixel (the EXIF orientation is reported, never applied). The point geometry is "
        "where the raw pose puts the observation on the ground: for display only, off by the frame's GNSS error; "
        "the pixel attributes are the measurement.<br><br>"
        "The audit JSON, the CSVs, the chips and the exports (OpenDroneMap gcp_list.txt with several "
        "observations per GCP, Metashape, Pix4D) are written together into the output folder, named after the "
        "project id. A frame that cannot be used (no GPS, no focal length, damaged) is reported and listed in the "
        "audit; the other frames go on. In REVIEW, correct pixel_x / pixel_y where needed and tick "
        "accept, then run Export markers with OBSERVATIONS and REVIEW."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS's name)
        self.add(
            QgsProcessingParameterMultipleLayers("FRAMES", self.tr("Raw frames (JPEG, TIFF)"), SOURCE_FILE,
                                                 optional=True),
            "The frame files. Give these, a folder below, or both (a frame listed twice is searched once). A frame "
            "that cannot be used is reported and the others go on.",
        )
        self.add(
            QgsProcessingParameterFile("FRAMES_FOLDER", self.tr("Folder of raw frames"), FILE_BEHAVIOR_FOLDER,
                                       optional=True),
            "A folder whose JPEG and TIFF files (one level, not sub-folders) are all searched, with the files above.",
        )
        self.add(
            QgsProcessingParameterFile("GCPS", self.tr("Surveyed GCPs (CSV)"), FILE_BEHAVIOR_FILE, optional=True),
            "CSV of surveyed points: name, easting/northing (or lon/lat), height. Needed (or the point layer below): "
            "the GCPs are what is searched for.",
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
            QgsProcessingParameterFeatureSource("GCPS_LAYER", self.tr("Surveyed GCPs (point layer)"), [SOURCE_POINT],
                                                optional=True),
            "Surveyed points as a point layer, instead of the CSV (give one of the two); its own CRS is the survey's.",
        )
        self.add(
            QgsProcessingParameterField("GCPS_NAME_FIELD", self.tr("GCP name field"), "name", "GCPS_LAYER",
                                        FIELD_ANY, optional=True),
            "Field of the GCP layer holding the point names. Default 'name'; else a field called label, point, "
            "gcp, id, ... is taken.",
        )
        self.add(
            QgsProcessingParameterField("GCPS_HEIGHT_FIELD", self.tr("GCP height field"), None, "GCPS_LAYER",
                                        FIELD_NUMERIC, optional=True),
            "Numeric field of the GCP layer holding the heights. Empty: the geometry's Z when the layer has Z.",
        )
        self.add(
            QgsProcessingParameterFile("TEMPLATE", self.tr("Target template (image or folder)"), FILE_BEHAVIOR_FILE,
                                       optional=True),
            "An image of one target, centred; or a folder of such images. Wins over the built-in target type; "
            "the target size below is still needed.",
        )
        self.add(
            enum_parameter("TARGET_TYPE", self.tr("Built-in target type"), TARGET_TYPES, "checkerboard"),
            "The built-in target searched when no template is given: checkerboard, checkerboard_border, "
            "cross_square, cross, ring; the coded types (aruco_4x4_50, aruco_4x4_100, aruco_5x5_100, aruco_6x6_250, "
            "aruco_original, apriltag_36h11) read each marker's ID as the GCP name. Give the name (TARGET_TYPE=cross).",
        )
        self.add(
            QgsProcessingParameterNumber("TARGET_SIZE", self.tr("Target size (m)"), NUMBER_DOUBLE, optional=True,
                                         minValue=0.0),
            "Side of the target on the ground, in metres: the camera height and focal length turn it into pixels "
            "per frame. Needed except for coded targets.",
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
            "Find targets at any heading in the image; off searches axis-aligned targets only.",
        )
        self.add(
            enum_parameter("ALTITUDE", self.tr("Camera height from"), ALTITUDE_MODES, "auto"),
            "auto prefers DJI's RelativeAltitude plus the take-off height (absolute altitudes are often in another "
            "vertical datum than the survey); relative uses XMP RelativeAltitude plus the take-off height; absolute "
            "uses XMP AbsoluteAltitude, else EXIF GPSAltitude.",
        )
        self.add(
            QgsProcessingParameterNumber("TAKEOFF_HEIGHT", self.tr("Take-off height (m)"), NUMBER_DOUBLE,
                                         optional=True),
            "Ground height of the take-off point, in the survey's heights, for relative altitudes. Empty: the "
            "survey's median height.",
        )
        self.add(
            QgsProcessingParameterCrs("LOCAL_CRS", self.tr("Local CRS"), optional=True),
            "Projected CRS to work in and of the output layers. Default: the survey's CRS when projected, else "
            "its UTM zone.",
        )
        self.add(
            QgsProcessingParameterNumber("HORIZONTAL_M", self.tr("GNSS horizontal uncertainty (m)"), NUMBER_DOUBLE,
                                         _UNCERTAINTY.horizontal_m, minValue=0.0, maxValue=1000.0),
            "How far the camera position in the tags may be off horizontally; it widens every search window.", True,
        )
        self.add(
            QgsProcessingParameterNumber("VERTICAL_M", self.tr("Altitude uncertainty (m)"), NUMBER_DOUBLE,
                                         _UNCERTAINTY.vertical_m, minValue=0.0, maxValue=1000.0),
            "How far the camera height may be off; it widens the windows and the range of target sizes.", True,
        )
        self.add(
            QgsProcessingParameterNumber("YAW_DEG", self.tr("Yaw uncertainty (deg)"), NUMBER_DOUBLE,
                                         _UNCERTAINTY.yaw_deg, minValue=0.0, maxValue=180.0),
            "How far the heading may be off (gimbal yaw). Frames with a heading only (no gimbal angles) use at "
            "least 15 deg.", True,
        )
        self.add(
            QgsProcessingParameterNumber("TILT_DEG", self.tr("Pitch/roll uncertainty (deg)"), NUMBER_DOUBLE,
                                         _UNCERTAINTY.tilt_deg, minValue=0.0, maxValue=90.0),
            "How far the gimbal pitch and roll may be off. Frames without gimbal angles use at least 10 deg.", True,
        )
        self.add(
            QgsProcessingParameterNumber("MIN_THRESHOLD", self.tr("Minimum correlation"), NUMBER_DOUBLE,
                                         _DEFAULTS.min_threshold, minValue=0.0, maxValue=1.0),
            "Floor of the cut-off on the correlation score. Raising it cuts false positives, risks misses.", True,
        )
        self.add(
            QgsProcessingParameterNumber("K_SIGMA", self.tr("Adaptive cut-off k (sigma)"), NUMBER_DOUBLE,
                                         _DEFAULTS.k_sigma, minValue=0.0, maxValue=10.0),
            "Cut-off = max(minimum correlation, mean + k x std of the correlation surface) per window.", True,
        )
        self.add(
            QgsProcessingParameterNumber("MAX_WORKERS", self.tr("Parallel frames"), NUMBER_INTEGER,
                                         _DEFAULTS.max_workers, minValue=1, maxValue=64),
            "Frames processed at once (each is decoded once, in full: memory grows with it). Results do not "
            "depend on it.", True,
        )
        self.add(
            QgsProcessingParameterString("SCHEDULER", self.tr("Dask scheduler"), "", optional=True),
            "Address of a Dask scheduler: tls://host:8786 (certificates from Dask's security configuration), or "
            "tcp://host:8786 on a trusted network only. The frames run on its workers, which need the engine "
            "and the frames under the same paths. Empty: run here.", True,
        )
        self.add(
            QgsProcessingParameterString("PROJECT_ID", self.tr("Project id"), "gcp"),
            "Prefix of every file written into the output folder, and written into the audit log.", True,
        )
        self.add(
            enum_parameter("EXPORTS", self.tr("Exports"), FRAME_EXPORTS, ["odm"], allow_multiple=True, optional=True),
            "Control files written with the run, from the validated observations: odm (OpenDroneMap gcp_list.txt, "
            "one line per observation), metashape (reference + marker projections), pix4d (GCPs + image marks); "
            "several allowed (EXPORTS=odm,pix4d). Skipped, with a warning, when no observation is validated (review "
            "the run and use Export markers).",
        )
        self.add(
            QgsProcessingParameterFeatureSink("OBSERVATIONS", self.tr("Observations"), SOURCE_POINT),
            "Validated observations, one row per GCP per frame: pixel_x/pixel_y in the frame, the tied GCP, "
            "score, sigma_px. The point is the raw pose's ground position: display only.",
        )
        self.add(
            QgsProcessingParameterFeatureSink("REVIEW", self.tr("Observations for review"), SOURCE_POINT),
            "Doubtful observations and unassigned detections: predicted_x/predicted_y, reason, chip (a PNG around "
            "the detection). Correct pixel_x/pixel_y where needed and tick accept, then run Export markers.",
        )
        self.add(
            QgsProcessingParameterFeatureSink("MISSING", self.tr("Surveyed GCPs not observed"), SOURCE_POINT,
                                              optional=True, createByDefault=True),
            "Surveyed GCPs without a validated observation in any frame, at their surveyed position.",
        )
        self.add(
            QgsProcessingParameterFolderDestination("OUTPUT_FOLDER", self.tr("Output folder")),
            "Receives PROJECT_ID_frames_audit.json, the observation, review and missing CSVs, the chips folder and "
            "the exports; a failed or cancelled run leaves earlier files as they were.",
        )
        self.addOutput(QgsProcessingOutputFile("AUDIT_JSON", self.tr("Audit log")))
        self.addOutput(QgsProcessingOutputFile("ODM_GCP_LIST", self.tr("OpenDroneMap gcp_list.txt")))
        self.addOutput(QgsProcessingOutputFile("METASHAPE_REFERENCE", self.tr("Metashape reference")))
        self.addOutput(QgsProcessingOutputFile("METASHAPE_PROJECTIONS", self.tr("Metashape marker projections")))
        self.addOutput(QgsProcessingOutputFile("PIX4D_GCPS", self.tr("Pix4D GCPs")))
        self.addOutput(QgsProcessingOutputFile("PIX4D_MARKS", self.tr("Pix4D image marks")))
        self.addOutput(QgsProcessingOutputNumber("OBSERVATION_COUNT", self.tr("Validated observations")))
        self.addOutput(QgsProcessingOutputNumber("REVIEW_COUNT", self.tr("Observations for review")))
        self.addOutput(QgsProcessingOutputNumber("MISSING_COUNT", self.tr("Surveyed GCPs not observed")))
        self.addOutput(QgsProcessingOutputNumber("SKIPPED_FRAMES", self.tr("Frames that could not be used")))
        self.addOutput(QgsProcessingOutputString("LOCAL_CRS_USED", self.tr("Local CRS used")))

    def checkParameterValues(self, parameters, context):  # noqa: N802 (QGIS's name)
        # Frames are files: a missing or damaged one is left to the engine, which names it and goes on.
        if not _values(parameters.get("FRAMES")) and not parameters.get("FRAMES_FOLDER"):
            return False, self.tr("no frame given: give FRAMES (files) or FRAMES_FOLDER")
        for definition in self.parameterDefinitions():
            name = definition.name()
            problem = None if name == "FRAMES" else self.value_problem(definition, parameters.get(name), context)
            if problem:
                return False, problem
        return True, ""

    def _frames(self, parameters, context):
        """FRAMES (files; a model may give layers) and FRAMES_FOLDER, as the engine's sources."""
        values = _values(parameters.get("FRAMES"))
        if all(isinstance(v, str) for v in values):
            sources = [v.split("|")[0] for v in values]
        else:  # layers or model values: QGIS resolves them
            sources = list(self.parameterAsFileList(parameters, "FRAMES", context))
        folder = self.parameterAsFile(parameters, "FRAMES_FOLDER", context)
        if folder:
            if not os.path.isdir(folder):
                raise QgsProcessingException(self.tr("{folder}: frames folder not found").format(folder=folder))
            sources.append(folder)
        if not sources:
            raise QgsProcessingException(self.tr("no frame given: give FRAMES (files) or FRAMES_FOLDER"))
        return sources

    def _params(self, parameters, context):
        """FramesParams and the templates from the parameters (engine errors propagate)."""
        size = None
        if parameters.get("TARGET_SIZE") not in (None, ""):
            size = self.parameterAsDouble(parameters, "TARGET_SIZE", context)
        local = self.parameterAsCrs(parameters, "LOCAL_CRS", context)
        raw_local = parameters.get("LOCAL_CRS")
        local_crs = crs_text(local) if local.isValid() else (
            raw_local.strip() if isinstance(raw_local, str) and raw_local.strip()
            and raw_local.strip().lower() != "projectcrs" else None)  # unknown to QGIS: the engine names it
        takeoff = None
        if parameters.get("TAKEOFF_HEIGHT") not in (None, ""):
            takeoff = self.parameterAsDouble(parameters, "TAKEOFF_HEIGHT", context)
        params = FramesParams(
            uncertainty=PoseUncertainty(
                horizontal_m=self.parameterAsDouble(parameters, "HORIZONTAL_M", context),
                vertical_m=self.parameterAsDouble(parameters, "VERTICAL_M", context),
                yaw_deg=self.parameterAsDouble(parameters, "YAW_DEG", context),
                tilt_deg=self.parameterAsDouble(parameters, "TILT_DEG", context)),
            altitude=self.enum_value(parameters, "ALTITUDE", context),
            takeoff_z=takeoff, target_size_m=size,
            min_threshold=self.parameterAsDouble(parameters, "MIN_THRESHOLD", context),
            k_sigma=self.parameterAsDouble(parameters, "K_SIGMA", context),
            rotation=self.parameterAsBoolean(parameters, "ROTATION", context),
            max_workers=self.parameterAsInt(parameters, "MAX_WORKERS", context),
            scheduler=(self.parameterAsString(parameters, "SCHEDULER", context) or "").strip() or None,
            local_crs=local_crs,
        )
        template = self.parameterAsFile(parameters, "TEMPLATE", context)
        kind = self.enum_value(parameters, "TARGET_TYPE", context)
        if kind in CODED_TYPES and not template:
            mapping = self.parameterAsFile(parameters, "ID_MAPPING", context)
            params.coded = kind
            params.gcp_pattern = self.parameterAsString(parameters, "GCP_PATTERN", context) or "GCP{id}"
            params.id_mapping = read_id_mapping(mapping) if mapping else None
            templates = []
        else:
            if size is None:
                raise QgsProcessingException(self.tr(
                    "raw frames need the target side in metres (TARGET_SIZE): the camera height and focal length "
                    "turn it into pixels per frame"))
            templates = resolve_templates([template] if template else [], kind, f"{size}m")
        params.check()
        return params, templates

    def _survey(self, parameters, context, feedback):
        gcps = self.parameterAsFile(parameters, "GCPS", context)
        heights = HEIGHT_KINDS[self.enum_value(parameters, "HEIGHTS", context)]
        survey = survey_layer(self, parameters, context, feedback, gcps, heights)
        if survey is not None:
            return survey
        if not gcps:
            raise QgsProcessingException(self.tr(
                "raw frames need the surveyed GCPs: give GCPS (a CSV) or GCPS_LAYER (a point layer)"))
        crs = self.parameterAsCrs(parameters, "GCPS_CRS", context)
        return read_survey(gcps, crs_text(crs) if crs.isValid() else None, heights)

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        require_opencv()
        sources = self._frames(parameters, context)
        out_dir = self.parameterAsFileOutput(parameters, "OUTPUT_FOLDER", context)
        project_id = self.parameterAsString(parameters, "PROJECT_ID", context) or "gcp"
        formats = self.enum_values(parameters, "EXPORTS", context)
        with engine_errors():
            paths = frame_output_paths(out_dir, project_id)  # checks the project id before the run
            params, templates = self._params(parameters, context)
            survey = self._survey(parameters, context, feedback)
            result = run_frames(sources, templates, survey, params, progress=progress_for(feedback),
                                cancelled=feedback.isCanceled, on_warning=feedback.pushWarning)

        skipped = [f for f in result.frames if f["status"] != "ok"]
        for frame in skipped:
            feedback.reportError(frame["reason"])
        if len(skipped) == len(result.frames):
            raise QgsProcessingException(skipped[0]["reason"] if len(skipped) == 1 else self.tr(
                "none of the {n} frames could be used; first reason: {reason}").format(
                n=len(skipped), reason=skipped[0]["reason"]))
        if feedback.isCanceled():  # cancelled after the last frame: write nothing rather than half of it
            raise QgsProcessingException(self.tr("cancelled"))
        if formats and not result.exported:
            feedback.pushWarning(self.tr(
                "no observation is validated: exports not written; review the run, then use Export markers"))
            formats = []

        crs = QgsCoordinateReferenceSystem(result.crs) if result.crs.startswith("EPSG:") else \
            QgsCoordinateReferenceSystem.fromWkt(result.crs)
        make_sink_folders(self, parameters, context, "OBSERVATIONS", "REVIEW", "MISSING")
        outputs = self._layers(parameters, context, result, paths, crs,
                               lambda title: layer_name(title, project_id, sources))
        try:
            os.makedirs(out_dir, exist_ok=True)
        except OSError as exc:
            raise QgsProcessingException(self.tr("{folder}: output folder cannot be created ({error})").format(
                folder=out_dir, error=exc.strerror)) from None
        with engine_errors():
            write_frame_outputs(result, out_dir, project_id, formats, extra_versions={"qgis": Qgis.QGIS_VERSION},
                                on_warning=feedback.pushWarning)
        for key, (fmt, kind) in EXPORT_OUTPUTS.items():
            outputs[key] = export_paths(out_dir, project_id, fmt)[kind] if fmt in formats else None
        gcps = len({d.gcp_name for d in result.exported})
        feedback.pushInfo(self.tr(
            "{v} observations of {g} GCPs validated, {r} for review, {m} GCPs not observed, in {ok} of {n} frames; "
            "local CRS {crs}; audit {audit}").format(
            v=len(result.exported), g=gcps, r=len(result.review), m=outputs["MISSING_COUNT"],
            ok=len(result.frames) - len(skipped), n=len(result.frames), crs=result.crs, audit=paths["audit"]))
        outputs.update(OUTPUT_FOLDER=out_dir, AUDIT_JSON=paths["audit"], OBSERVATION_COUNT=len(result.exported),
                       REVIEW_COUNT=len(result.review), SKIPPED_FRAMES=len(skipped), LOCAL_CRS_USED=result.crs)
        return outputs

    def _layers(self, parameters, context, result, paths, crs, name):
        """OBSERVATIONS, REVIEW and MISSING, each whole or not at all."""
        points = result.local_survey.by_name()
        outputs = {}
        fields = frame_fields()
        for key, records, qml, title in (
                ("OBSERVATIONS", result.exported, "observations.qml", self.tr("Observations")),
                ("REVIEW", result.review, "frames_review.qml", self.tr("Observations for review"))):
            sink, dest_id = self.parameterAsSink(parameters, key, context, fields, WKB_POINT, crs)
            if sink is None:
                raise QgsProcessingException(self.invalidSinkError(parameters, key))
            for d in records:
                chip = os.path.join(paths["chips"], chip_name(d)) if key == "REVIEW" and result.chip(d) \
                    else None
                feat = frame_feature(d, fields, points.get(d.gcp_name), result.orientations.get(d.file), chip)
                if not sink.addFeature(feat, FAST_INSERT):
                    raise QgsProcessingException(self.tr("could not write a row to {key}: {error}").format(
                        key=key, error=sink.lastError()))
            outputs[key] = dest_id
            StylePostProcessor.attach(context, dest_id, qml, name(title))
        missing = [m for m in result.missing if m.get("image_path") is None]
        outputs["MISSING_COUNT"] = len(missing)
        fields = missing_frame_fields()
        sink, dest_id = self.parameterAsSink(parameters, "MISSING", context, fields, WKB_POINT, crs)
        if sink is not None:
            predicted = {}
            for m in result.missing:
                if m.get("image_path") is not None:
                    predicted[m["gcp_name"]] = predicted.get(m["gcp_name"], 0) + 1
            for m in missing:
                feat = missing_frame_feature(m, points[m["gcp_name"]], predicted.get(m["gcp_name"], 0), fields)
                if not sink.addFeature(feat, FAST_INSERT):  # a layer holds every point or the run fails
                    raise QgsProcessingException(self.tr("could not write a row to {key}: {error}").format(
                        key="MISSING", error=sink.lastError()))
            outputs["MISSING"] = dest_id
            StylePostProcessor.attach(context, dest_id, "missing.qml", name(self.tr("Surveyed GCPs not observed")))
        return outputs
