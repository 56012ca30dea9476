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
    QgsProcessingParameterCrs,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFile,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
)

from ..gcp_plugin.camera import ALTITUDE_MODES, PoseUncertainty
from ..gcp_plugin.frames import (
    FRAME_EXPORTS,
    POSE_MODES,
    FramesParams,
    chip_name,
    frame_output_paths,
    run_frames,
    write_frame_outputs,
)
from ..gcp_plugin.outputs import export_paths
from ..gcp_plugin.survey import read_survey
from .base import (
    FAST_INSERT,
    FILE_BEHAVIOR_FOLDER,
    NUMBER_DOUBLE,
    SOURCE_FILE,
    SOURCE_POINT,
    WKB_POINT,
    GcpAlgorithm,
    engine_errors,
    enum_parameter,
    make_sink_folders,
    progress_for,
    require_opencv,
)
from .features import frame_feature, frame_fields, missing_frame_feature, missing_frame_fields
from .params import DetectionParameters, PoseFreeParameters, crs_parameter, raw_values
from .styles import StylePostProcessor, layer_name

# Output name -> (export format, the engine's kind of file)
EXPORT_OUTPUTS = {
    "ODM_GCP_LIST": ("odm", "odm"),
    "METASHAPE_REFERENCE": ("metashape", "metashape_reference"),
    "METASHAPE_PROJECTIONS": ("metashape", "metashape_projections"),
    "PIX4D_GCPS": ("pix4d", "pix4d_gcps"),
    "PIX4D_MARKS": ("pix4d", "pix4d_marks"),
}


class DetectFramesAlgorithm(DetectionParameters, PoseFreeParameters, GcpAlgorithm):
    ALG_ID = "detectframes"
    ICON = "detectframes.svg"
    LISTS_REASONS = True
    TAGS = ("raw frames", "images", "EXIF", "XMP", "DJI", "camera pose", "gcp_list.txt", "observations")
    NAME = "Detect GCPs in raw frames"
    # Parameter and output names (frozen); the shared ones come with the groups of processing/params.py.
    FRAMES = "FRAMES"
    FRAMES_FOLDER = "FRAMES_FOLDER"
    ALTITUDE = "ALTITUDE"
    TAKEOFF_HEIGHT = "TAKEOFF_HEIGHT"
    LOCAL_CRS = "LOCAL_CRS"
    HORIZONTAL_M = "HORIZONTAL_M"
    VERTICAL_M = "VERTICAL_M"
    YAW_DEG = "YAW_DEG"
    TILT_DEG = "TILT_DEG"
    EXPORTS = "EXPORTS"
    OBSERVATIONS = "OBSERVATIONS"
    OUTPUT_FOLDER = "OUTPUT_FOLDER"
    AUDIT_JSON = "AUDIT_JSON"
    OBSERVATION_COUNT = "OBSERVATION_COUNT"
    REVIEW_COUNT = "REVIEW_COUNT"
    MISSING_COUNT = "MISSING_COUNT"
    SKIPPED_FRAMES = "SKIPPED_FRAMES"
    LOCAL_CRS_USED = "LOCAL_CRS_USED"
    RAW_INPUTS = (FRAMES,)
    ENGINE_DEFAULTS = FramesParams()
    # metres for frames with poses (the camera height and focal length turn it into pixels per frame); pixels
    # (with SCALES) only for frames without poses
    TARGET_SIZE_UNITS = ("m", "px")
    # the index order released in 0.1.0 (an old script's or model's index still means the same option)
    LEGACY_ENUMS = {**DetectionParameters.LEGACY_ENUMS, ALTITUDE: ("auto", "relative", "absolute"),
                    EXPORTS: ("odm", "metashape", "pix4d")}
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
        "accept, then run Export markers with OBSERVATIONS and REVIEW.<br><br>"
        "<b>Frames without poses</b> (no GPS tags: older cameras, kites, poles; POSES auto or no): each frame is "
        "searched whole, and its targets are named by the layout of the survey alone, a frame with three or more "
        "targets on its own, the others through the frames they overlap (features matched between frames). A "
        "name is given only when the fit that gives it is unique and its residuals are small; the others go to "
        "REVIEW with the reason (ambiguous_match, not_enough_geometry, frame_not_connected, ...) and the candidate "
        "names. Give the target size in metres with a rough GSD (or the flight height and camera), or a size in "
        "pixels with SCALES. The point geometry is then where the frame's fit puts the detection on the ground."
    )
    # The help of the shared parameters where it reads differently for raw frames (processing/params.py).
    GCPS_HELP = (
        "CSV of surveyed points: name, easting/northing (or lon/lat), height. Needed (or the point layer below): "
        "the GCPs are what is searched for."
    )
    GCPS_LAYER_HELP = (
        "Surveyed points as a point layer, instead of the CSV (give one of the two); its own CRS is the survey's."
    )
    GCPS_NAME_FIELD_HELP = (
        "Field of the GCP layer holding the point names. Default 'name'; else a field called label, point, "
        "gcp, id, ... is taken."
    )
    GCPS_HEIGHT_FIELD_HELP = "Numeric field of the GCP layer holding the heights. Empty: the geometry's Z when the layer has Z."
    TEMPLATE_HELP = (
        "An image of one target, centred; or a folder of such images. Wins over the built-in target type; "
        "the target size below is still needed."
    )
    TARGET_TYPE_HELP = (
        "The built-in target searched when no template is given: checkerboard, checkerboard_border, "
        "cross_square, cross, ring; the coded types (aruco_4x4_50, aruco_4x4_100, aruco_5x5_100, aruco_6x6_250, "
        "aruco_original, apriltag_36h11) read each marker's ID as the GCP name. Give the name (TARGET_TYPE=cross)."
    )
    TARGET_SIZE_LABEL = "Target size"
    TARGET_SIZE_HELP = (
        "Side of the target on the ground, in metres: the camera height and focal length turn it into pixels "
        "per frame. Needed except for coded targets. Frames without poses also take pixels (with SCALES)."
    )
    TARGET_SIZE_UNIT_HELP = "m (metres on the ground: needed for frames with poses) or px (frames without poses only)."
    ROTATION_HELP = "Find targets at any heading in the image; off searches axis-aligned targets only."
    MAX_WORKERS_LABEL = "Parallel frames"
    MAX_WORKERS_HELP = (
        "Frames processed at once (each is decoded once, in full: memory grows with it). Results do not "
        "depend on it."
    )
    SCHEDULER_HELP = (
        "Address of a Dask scheduler: tls://host:8786 (certificates from Dask's security configuration), or "
        "tcp://host:8786 on a trusted network only. The frames run on its workers, which need the engine "
        "and the frames under the same paths. Empty: run here."
    )
    REVIEW_LABEL = "Observations for review"
    REVIEW_HELP = (
        "Doubtful observations and unassigned detections: predicted_x/predicted_y, reason, chip (a PNG around "
        "the detection). Correct pixel_x/pixel_y where needed and tick accept, then run Export markers."
    )
    MISSING_LABEL = "Surveyed GCPs not observed"
    MISSING_HELP = "Surveyed GCPs without a validated observation in any frame, at their surveyed position."
    PROJECT_ID_HELP = "Prefix of every file written into the output folder, and written into the audit log."
    HORIZONTAL_M_HELP = "How far the camera position in the tags may be off horizontally; it widens every search window."
    VERTICAL_M_HELP = "How far the camera height may be off; it widens the windows and the range of target sizes."
    YAW_DEG_HELP = (
        "How far the heading may be off (gimbal yaw). Frames with a heading only (no gimbal angles) use at least 15 deg."
    )
    TILT_DEG_HELP = "How far the gimbal pitch and roll may be off. Frames without gimbal angles use at least 10 deg."

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS's name)
        uncertainty = self.ENGINE_DEFAULTS.uncertainty
        self.add(
            QgsProcessingParameterMultipleLayers(self.FRAMES, self.tr("Raw frames (JPEG, TIFF)"), SOURCE_FILE,
                                                 optional=True),
            "The frame files. Give these, a folder below, or both (a frame listed twice is searched once). A frame "
            "that cannot be used is reported and the others go on.",
        )
        self.add(
            QgsProcessingParameterFile(self.FRAMES_FOLDER, self.tr("Folder of raw frames"), FILE_BEHAVIOR_FOLDER,
                                       optional=True),
            "A folder whose JPEG and TIFF files (one level, not sub-folders) are all searched, with the files above.",
        )
        self.add_survey_parameters()
        self.add_target_parameters()
        self.add(
            enum_parameter(self.ALTITUDE, self.tr("Camera height from"), ALTITUDE_MODES, self.ENGINE_DEFAULTS.altitude),
            "auto prefers DJI's RelativeAltitude plus the take-off height (absolute altitudes are often in another "
            "vertical datum than the survey); relative uses XMP RelativeAltitude plus the take-off height; absolute "
            "uses XMP AbsoluteAltitude, else EXIF GPSAltitude.",
        )
        self.add(
            QgsProcessingParameterNumber(self.TAKEOFF_HEIGHT, self.tr("Take-off height (m)"), NUMBER_DOUBLE,
                                         self.ENGINE_DEFAULTS.takeoff_z, optional=True),
            "Ground height of the take-off point, in the survey's heights, for relative altitudes. Empty: the "
            "survey's median height.",
        )
        self.add(
            QgsProcessingParameterCrs(self.LOCAL_CRS, self.tr("Local CRS"), optional=True),
            "Projected CRS to work in and of the output layers. Default: the survey's CRS when projected, else "
            "its UTM zone.",
        )
        for name, label, default, maximum, help_text in (
            (self.HORIZONTAL_M, self.tr("GNSS horizontal uncertainty (m)"), uncertainty.horizontal_m, 1000.0,
             self.HORIZONTAL_M_HELP),
            (self.VERTICAL_M, self.tr("Altitude uncertainty (m)"), uncertainty.vertical_m, 1000.0, self.VERTICAL_M_HELP),
            (self.YAW_DEG, self.tr("Yaw uncertainty (deg)"), uncertainty.yaw_deg, 180.0, self.YAW_DEG_HELP),
            (self.TILT_DEG, self.tr("Pitch/roll uncertainty (deg)"), uncertainty.tilt_deg, 90.0, self.TILT_DEG_HELP),
        ):
            self.add(QgsProcessingParameterNumber(name, label, NUMBER_DOUBLE, default, minValue=0.0, maxValue=maximum),
                     help_text, True)
        self.add_posefree_parameters(POSE_MODES)
        self.add_matching_parameters()
        self.add_worker_parameters()
        self.add_project_id()
        self.add(
            enum_parameter(self.EXPORTS, self.tr("Exports"), FRAME_EXPORTS, ["odm"], allow_multiple=True, optional=True),
            "Control files written with the run, from the validated observations: odm (OpenDroneMap gcp_list.txt, "
            "one line per observation), metashape (reference + marker projections), pix4d (GCPs + image marks); "
            "several allowed (EXPORTS=odm,pix4d). Skipped, with a warning, when no observation is validated (review "
            "the run and use Export markers).",
        )
        self.add(
            QgsProcessingParameterFeatureSink(self.OBSERVATIONS, self.tr("Observations"), SOURCE_POINT),
            "Validated observations, one row per GCP per frame: pixel_x/pixel_y in the frame, the tied GCP, "
            "score, sigma_px. The point is the raw pose's ground position: display only.",
        )
        self.add_review_layers()
        self.add(
            QgsProcessingParameterFolderDestination(self.OUTPUT_FOLDER, self.tr("Output folder")),
            "Receives PROJECT_ID_frames_audit.json, the observation, review and missing CSVs, the chips folder and "
            "the exports; a failed or cancelled run leaves earlier files as they were.",
        )
        self.addOutput(QgsProcessingOutputFile(self.AUDIT_JSON, self.tr("Audit log")))
        self.addOutput(QgsProcessingOutputFile("ODM_GCP_LIST", self.tr("OpenDroneMap gcp_list.txt")))
        self.addOutput(QgsProcessingOutputFile("METASHAPE_REFERENCE", self.tr("Metashape reference")))
        self.addOutput(QgsProcessingOutputFile("METASHAPE_PROJECTIONS", self.tr("Metashape marker projections")))
        self.addOutput(QgsProcessingOutputFile("PIX4D_GCPS", self.tr("Pix4D GCPs")))
        self.addOutput(QgsProcessingOutputFile("PIX4D_MARKS", self.tr("Pix4D image marks")))
        self.addOutput(QgsProcessingOutputNumber(self.OBSERVATION_COUNT, self.tr("Validated observations")))
        self.addOutput(QgsProcessingOutputNumber(self.REVIEW_COUNT, self.tr(self.REVIEW_LABEL)))
        self.addOutput(QgsProcessingOutputNumber(self.MISSING_COUNT, self.tr(self.MISSING_LABEL)))
        self.addOutput(QgsProcessingOutputNumber(self.SKIPPED_FRAMES, self.tr("Frames that could not be used")))
        self.addOutput(QgsProcessingOutputString(self.LOCAL_CRS_USED, self.tr("Local CRS used")))

    def checkParameterValues(self, parameters, context):  # noqa: N802 (QGIS's name)
        # Frames are files (RAW_INPUTS): a missing or damaged one is left to the engine, which names it and goes on.
        if not raw_values(parameters.get(self.FRAMES)) and not parameters.get(self.FRAMES_FOLDER):
            return False, self.tr("no frame given: give FRAMES (files) or FRAMES_FOLDER")
        return super().checkParameterValues(parameters, context)

    def _frames(self, parameters, context):
        """FRAMES (files; a model may give layers) and FRAMES_FOLDER, as the engine's sources."""
        values = raw_values(parameters.get(self.FRAMES))
        if all(isinstance(v, str) for v in values):
            sources = [v.split("|")[0] for v in values]
        else:  # layers or model values: QGIS resolves them
            sources = list(self.parameterAsFileList(parameters, self.FRAMES, context))
        folder = self.parameterAsFile(parameters, self.FRAMES_FOLDER, context)
        if folder:
            if not os.path.isdir(folder):
                raise QgsProcessingException(self.tr("{folder}: frames folder not found").format(folder=folder))
            sources.append(folder)
        if not sources:
            raise QgsProcessingException(self.tr("no frame given: give FRAMES (files) or FRAMES_FOLDER"))
        return sources

    def check_target_size(self, size_text):
        if size_text is None and getattr(self, "_poses", None) != "no":
            raise QgsProcessingException(self.tr(
                "raw frames need the target side in metres (TARGET_SIZE): the camera height and focal length "
                "turn it into pixels per frame"))

    def _params(self, parameters, context):
        """FramesParams and the templates from the parameters (engine errors propagate)."""
        takeoff = None
        posefree = self.posefree_values(parameters, context)
        self._poses = posefree["poses"]  # a template in pixels needs no size (check_target_size)
        if parameters.get(self.TAKEOFF_HEIGHT) not in (None, ""):
            takeoff = self.parameterAsDouble(parameters, self.TAKEOFF_HEIGHT, context)
        params = FramesParams(
            uncertainty=PoseUncertainty(
                horizontal_m=self.parameterAsDouble(parameters, self.HORIZONTAL_M, context),
                vertical_m=self.parameterAsDouble(parameters, self.VERTICAL_M, context),
                yaw_deg=self.parameterAsDouble(parameters, self.YAW_DEG, context),
                tilt_deg=self.parameterAsDouble(parameters, self.TILT_DEG, context)),
            altitude=self.enum_value(parameters, self.ALTITUDE, context),
            takeoff_z=takeoff, target_size_m=self._size_m(parameters, context),
            local_crs=crs_parameter(self, parameters, self.LOCAL_CRS, context),
            **posefree, **self.matching_values(parameters, context),
        )
        templates = self.read_targets(parameters, context, params)
        params.check()
        return params, templates

    def _size_m(self, parameters, context):
        """TARGET_SIZE in metres (None when not given or in pixels: the template then says the size)."""
        size = self.target_size(parameters, context)
        if size is None or self.enum_value(parameters, self.TARGET_SIZE_UNIT, context) != "m":
            return None
        return size

    def _survey(self, parameters, context, feedback):
        control = self.read_control(parameters, context, feedback)
        if control.survey is not None:
            return control.survey
        if not control.gcps:
            raise QgsProcessingException(self.tr(
                "raw frames need the surveyed GCPs: give GCPS (a CSV) or GCPS_LAYER (a point layer)"))
        return read_survey(control.gcps, control.gcps_crs, control.heights)

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        require_opencv()
        sources = self._frames(parameters, context)
        out_dir = self.parameterAsFileOutput(parameters, self.OUTPUT_FOLDER, context)
        project_id = self.project_id(parameters, context)
        formats = self.enum_values(parameters, self.EXPORTS, context)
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
        make_sink_folders(self, parameters, context, self.OBSERVATIONS, self.REVIEW, self.MISSING)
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
            v=len(result.exported), g=gcps, r=len(result.review), m=outputs[self.MISSING_COUNT],
            ok=len(result.frames) - len(skipped), n=len(result.frames), crs=result.crs, audit=paths["audit"]))
        outputs.update({self.OUTPUT_FOLDER: out_dir, self.AUDIT_JSON: paths["audit"],
                        self.OBSERVATION_COUNT: len(result.exported), self.REVIEW_COUNT: len(result.review),
                        self.SKIPPED_FRAMES: len(skipped), self.LOCAL_CRS_USED: result.crs})
        return outputs

    def _layers(self, parameters, context, result, paths, crs, name):
        """OBSERVATIONS, REVIEW and MISSING, each whole or not at all."""
        points = result.local_survey.by_name()
        outputs = {}
        fields = frame_fields()
        for key, records, qml, title in (
                (self.OBSERVATIONS, result.exported, "observations.qml", self.tr("Observations")),
                (self.REVIEW, result.review, "frames_review.qml", self.tr(self.REVIEW_LABEL))):
            sink, dest_id = self.parameterAsSink(parameters, key, context, fields, WKB_POINT, crs)
            if sink is None:
                raise QgsProcessingException(self.invalidSinkError(parameters, key))
            for d in records:
                chip = os.path.join(paths["chips"], chip_name(d)) if key == self.REVIEW and result.chip(d) \
                    else None
                feat = frame_feature(d, fields, points.get(d.gcp_name), result.orientations.get(d.file), chip)
                if not sink.addFeature(feat, FAST_INSERT):
                    raise QgsProcessingException(self.tr("could not write a row to {key}: {error}").format(
                        key=key, error=sink.lastError()))
            outputs[key] = dest_id
            StylePostProcessor.attach(context, dest_id, qml, name(title))
        missing = [m for m in result.missing if m.get("image_path") is None]
        outputs[self.MISSING_COUNT] = len(missing)
        fields = missing_frame_fields()
        sink, dest_id = self.parameterAsSink(parameters, self.MISSING, context, fields, WKB_POINT, crs)
        if sink is not None:
            predicted = {}
            for m in result.missing:
                if m.get("image_path") is not None:
                    predicted[m["gcp_name"]] = predicted.get(m["gcp_name"], 0) + 1
            for m in missing:
                feat = missing_frame_feature(m, points[m["gcp_name"]], predicted.get(m["gcp_name"], 0), fields)
                if not sink.addFeature(feat, FAST_INSERT):  # a layer holds every point or the run fails
                    raise QgsProcessingException(self.tr("could not write a row to {key}: {error}").format(
                        key=self.MISSING, error=sink.lastError()))
            outputs[self.MISSING] = dest_id
            StylePostProcessor.attach(context, dest_id, "missing.qml", name(self.tr(self.MISSING_LABEL)))
        return outputs
