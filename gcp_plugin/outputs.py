"""What a detection run writes: its file names (project id), the audit, the CSV and the review
table, and the control exports (ODM, Metashape, Pix4D, QGIS .points) with their format dispatch;
all or nothing. The raw-frames pipeline writes its exports through here too."""

import os
import re
from typing import Callable, Dict, Optional, Sequence, Tuple

from . import export as ex
from .atomic import atomic_group
from .audit import build_audit, control_section, export_entry, write_audit
from .errors import InputError
from .export import write_csv
from .report import write_report

EXPORT_FORMATS = ("odm", "metashape", "pix4d", "points")


def parse_exports(text: Optional[str], allowed: Sequence[str] = EXPORT_FORMATS, what: str = "export") -> Tuple[str, ...]:
    """'odm,metashape' -> ('odm', 'metashape'); names are checked against ``allowed``."""
    names = tuple(dict.fromkeys(v.strip().lower() for v in (text or "").split(",") if v.strip()))
    unknown = [n for n in names if n not in allowed]
    if unknown:
        raise InputError(f"unknown {what} format(s) {', '.join(unknown)}; choose from {', '.join(allowed)}")
    return names


def export_paths(out_dir: str, project_id: str, fmt: str) -> Dict[str, str]:
    """The file(s) one export format writes in ``out_dir``."""
    check_project_id(project_id)
    names = {
        "odm": {"odm": f"{project_id}_gcp_list.txt"},
        "metashape": {"metashape_reference": f"{project_id}_metashape_reference.csv",
                      "metashape_projections": f"{project_id}_metashape_projections.csv"},
        "pix4d": {"pix4d_gcps": f"{project_id}_pix4d_gcps.csv", "pix4d_marks": f"{project_id}_pix4d_marks.csv"},
        "points": {"points": f"{project_id}.points"},
    }[fmt]
    return {k: os.path.join(out_dir, v) for k, v in names.items()}


def write_control_exports(association, fmt: str, paths: Dict[str, str], height_kind: Optional[str] = None) -> list:
    """Write one export format for the exportable matches; returns [(kind, Written)]."""
    matches = association.exportable
    if not matches:
        raise InputError(f"no validated marker is tied to a surveyed point: nothing to write as {fmt}")
    crs = association.crs
    if fmt == "odm":
        return [("odm", ex.write_odm_gcp_list(paths["odm"], matches, crs))]
    if fmt == "metashape":
        return [("metashape_reference", ex.write_metashape_reference(paths["metashape_reference"], matches, crs,
                                                                     height_kind=height_kind)),
                ("metashape_projections", ex.write_metashape_projections(paths["metashape_projections"], matches))]
    if fmt == "pix4d":
        return [("pix4d_gcps", ex.write_pix4d_gcps(paths["pix4d_gcps"], matches, crs)),
                ("pix4d_marks", ex.write_pix4d_marks(paths["pix4d_marks"], matches))]
    images = sorted({m.image for m in matches})
    if len(images) != 1:
        raise InputError(f"QGIS .points files are per raster; this run ties markers in {len(images)} rasters")
    return [("points", ex.write_qgis_points(paths["points"], matches, crs))]


PROJECT_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,99}$")


def check_project_id(project_id: str) -> str:
    if not PROJECT_ID.match(project_id or ""):
        raise InputError(
            f"project id '{project_id}' must start with a letter or digit and hold only letters, digits, '.', '_' or '-'"
        )
    return project_id


def output_paths(out_dir: str, project_id: str) -> Dict[str, str]:
    check_project_id(project_id)
    return {
        "audit": os.path.join(out_dir, f"{project_id}_gcp_audit.json"),
        "csv": os.path.join(out_dir, f"{project_id}_gcp_export.csv"),
        "review": os.path.join(out_dir, f"{project_id}_gcp_review.csv"),
    }


def write_outputs(
    result,
    project_id: str,
    audit_path: str,
    csv_path: Optional[str] = None,
    review_path: Optional[str] = None,
    extra_versions: Optional[dict] = None,
    control_exports: Optional[Dict[str, Dict[str, str]]] = None,
    report_path: Optional[str] = None,
    on_warning: Optional[Callable[[str], None]] = None,
) -> dict:
    """Write the export CSV (validated markers), the review CSV, the control exports
    (``{format: export_paths(...)}``) and the accuracy report of ``result`` (a
    :class:`pipeline.RunResult`), then the audit that lists them all."""
    with atomic_group():  # all or nothing: when one output fails, every previous output is put back
        return _write_outputs(result, project_id, audit_path, csv_path, review_path, extra_versions,
                              control_exports, report_path, on_warning)


def _write_outputs(result, project_id, audit_path, csv_path, review_path, extra_versions, control_exports,
                   report_path, on_warning) -> dict:
    exports = []
    if csv_path:
        n = write_csv(result.exported, csv_path)
        exports.append(export_entry("csv", csv_path, n, audit_path))
    if review_path:
        n = write_csv(result.review, review_path)
        exports.append(export_entry("review_csv", review_path, n, audit_path))
    report = None
    if result.association is not None:
        height_kind = result.survey.height_kind if result.survey is not None else None
        for fmt, paths in (control_exports or {}).items():
            for kind, written in write_control_exports(result.association, fmt, paths, height_kind):
                exports.append(export_entry(kind, written.path, written.rows, audit_path))
                for message in written.warnings:
                    result.warnings.append(message)
                    if on_warning is not None:
                        on_warning(message)
        if report_path:
            report = write_report(report_path, result.association)
            exports.append(export_entry("accuracy_report", report_path, len(result.association.matches), audit_path))
    doc = build_audit(result, project_id, exports, extra_versions)
    if result.association is not None:
        doc["control"] = control_section(result.survey, result.association, report)
    write_audit(doc, audit_path)
    return doc
