"""gcp:exportmarkers — the operator's control (validated + accepted review markers) to ODM, Metashape,
Pix4D or QGIS Georeferencer files, with every operator decision in an audit log."""

import os

from qgis.core import (
    QgsProcessingException,
    QgsProcessingParameterFileDestination,
)

from ..gcp_plugin.audit import export_entry, library_versions, write_audit
from ..gcp_plugin.outputs import EXPORT_FORMATS, export_paths, write_control_exports
from .base import (
    GcpAlgorithm,
    engine_errors,
    enum_parameter,
    make_folders,
)
from .features import control_from_layers, frame_control_from_layers, is_frame_layer, operator_control
from .params import ControlLayers, ProjectParameter


class ExportMarkersAlgorithm(ControlLayers, ProjectParameter, GcpAlgorithm):
    ALG_ID = "exportmarkers"
    ICON = "exportmarkers.svg"
    LISTS_REASONS = True
    TAGS = ("export", "gcp_list.txt", "control", "review", "accept", "Georeferencer", ".points")
    NAME = "Export markers"
    LEGACY_ENUMS = {"FORMAT": ("odm", "metashape", "pix4d", "points")}  # the index order released in 0.1.0
    GROUP = "Control"
    GROUP_ID = "control"
    HELP = (
        "Writes the control for the photogrammetry engine from VALIDATED and the operator's edited REVIEW "
        "layer: review markers ticked <b>accept</b> are included, moved points are turned back into pixel "
        "coordinates through the raster's inverse geotransform and their residuals re-measured. Every "
        "operator decision (accept, note, move, who, when) goes into the audit log written beside it. "
        "For an orthophoto run the image coordinates refer to the orthophoto.<br><br>"
        "<b>Raw frames</b> (the OBSERVATIONS and REVIEW layers of Detect GCPs in raw frames): the pixel_x / "
        "pixel_y attributes are authoritative and the geometry is never read. Every observation is exported; a "
        "review row only when accept is ticked (with its pixel_x / pixel_y as the operator left them). One GCP "
        "twice in one frame is refused."
    )

    VALIDATED_HELP = (
        "The VALIDATED layer of Detect GCP targets, or the OBSERVATIONS layer of Detect GCPs in raw frames; "
        "required. A layer holding review rows nobody accepted (such as REVIEW) is refused."
    )
    REVIEW_HELP = (
        "The REVIEW layer after the operator's edits: markers ticked 'accept' are exported (for raw frames "
        "with their pixel_x / pixel_y as corrected)."
    )
    PROJECT_ID_HELP = "Prefix of the file names when OUTPUT is a folder."

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS's name)
        self.add_control_layers()
        self.add(enum_parameter("FORMAT", self.tr("Format"), EXPORT_FORMATS, "odm"),
                 "The photogrammetry engine to write for: odm (OpenDroneMap gcp_list.txt), metashape (Agisoft "
                 "Metashape reference + marker projections), pix4d (Pix4D GCPs + image marks) or points (QGIS "
                 "Georeferencer .points).")
        self.add_project_id()
        self.add(QgsProcessingParameterFileDestination("OUTPUT", self.tr("Output file, or folder for two-file formats")),
                 "The file to write (ODM, .points); Metashape and Pix4D write two files into this folder.")
        self.add(QgsProcessingParameterFileDestination("AUDIT_JSON", self.tr("Export audit log"),
                                                       self.tr("JSON files (*.json)")),
                 "What was exported, from which decisions, with the files' SHA-256.")

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        (validated, validated_label), (review, review_label) = self.control_layers(parameters, context)
        fmt = self.enum_value(parameters, "FORMAT", context)
        out = self.parameterAsFileOutput(parameters, "OUTPUT", context)
        audit_path = self.parameterAsFileOutput(parameters, "AUDIT_JSON", context)
        project = self.project_id(parameters, context)
        frames = is_frame_layer(validated)
        if review is not None and is_frame_layer(review) != frames:
            raise QgsProcessingException(self.tr(
                "VALIDATED and REVIEW come from different runs: one is a raw-frames layer, the other an orthophoto "
                "layer; give the two layers of one run"))
        # Raw frames: the pixel attributes are the control; orthophotos: moved points go back through the geotransform.
        read_control = frame_control_from_layers if frames else control_from_layers
        with engine_errors():
            matches, decisions, crs = read_control(validated, review, feedback, (validated_label, review_label))
            if not matches:  # before any folder is made or file written
                raise QgsProcessingException(self.tr(
                    "no marker to export: {label} holds no validated marker and no REVIEW row is accepted").format(
                    label=validated_label))
            if fmt in ("metashape", "pix4d"):
                make_folders(os.path.join(out, "x"))
                paths = export_paths(out, project, fmt)
            else:
                paths = {fmt: out}
            make_folders(*paths.values(), audit_path)
            written = write_control_exports(operator_control(matches, crs), fmt, paths)
            entries = [export_entry(kind, w.path, w.rows, audit_path) for kind, w in written]
            for _, w in written:
                for message in w.warnings:
                    feedback.pushWarning(message)
            doc = {
                "format": 1,
                "summary": {"kind": "operator export", "exported": len(matches),
                            "accepted_from_review": sum(1 for d in decisions if d["was"] != "validated")},
                "versions": library_versions(),
                "decisions": decisions,
                **({"layers": "frames"} if frames else {}),
                "detections": [dict(m.detection.to_dict(), exported=True) for m in matches],
                "exports": entries,
            }
            write_audit(doc, audit_path)
        feedback.pushInfo(self.tr("{n} markers written as {fmt}").format(n=len(matches), fmt=fmt))
        return {"OUTPUT": out, "AUDIT_JSON": audit_path}
