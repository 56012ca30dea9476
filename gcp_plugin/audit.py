"""The audit log: what ran, on what, with which versions, and what became of every detection.

``verify_run`` reads an audit log back and fails loudly when the run must not be trusted.
"""

import json
import math
import os
from datetime import datetime, timezone
from typing import Dict, List, Optional

import numpy as np
import pyproj
import rasterio

from . import __version__
from .atomic import atomic_open
from .errors import VerifyError
from .io import file_sha256
from .opencv import cv2
from .records import VALIDATED

AUDIT_FORMAT = 1


def library_versions(extra: Optional[Dict[str, str]] = None) -> Dict[str, Optional[str]]:
    versions: Dict[str, Optional[str]] = {"engine": __version__}
    versions["rasterio"] = rasterio.__version__
    versions["gdal"] = rasterio.__gdal_version__
    versions["pyproj"] = pyproj.__version__
    versions["proj"] = pyproj.proj_version_str
    try:
        versions["opencv"] = cv2.__version__
    except ImportError:  # OpenCV is deferred (gcp_plugin.opencv): a Processing run without it still writes its audit
        versions["opencv"] = None
    versions["numpy"] = np.__version__
    versions.update(extra or {})
    return versions


def _stats(values: List[float]) -> Dict[str, Optional[float]]:
    if not values:
        return {"count": 0, "mean_m": None, "max_m": None, "rmse_m": None}
    return {
        "count": len(values),
        "mean_m": sum(values) / len(values),
        "max_m": max(values),
        "rmse_m": math.sqrt(sum(v * v for v in values) / len(values)),
    }


def build_audit(result, project_id: str, exports: List[dict], extra_versions=None) -> dict:
    """The audit document of a finished run: ``result`` is a :class:`pipeline.RunResult` or a
    :class:`frames.FramesResult` (what is read: ``records``, ``exported``, ``inputs``, ``parameters``,
    ``warnings``, ``proj_data_dir``); ``exports`` are :func:`export_entry` dicts."""
    records = result.records
    exported_ids = {id(r) for r in result.exported}
    counts: Dict[str, int] = {}
    reasons: Dict[str, int] = {}
    for r in records:
        counts[r.status] = counts.get(r.status, 0) + 1
        if r.reason:
            reasons[r.reason] = reasons.get(r.reason, 0) + 1
    scores = [r.score for r in records if r.score is not None]
    residuals = [r.residual_m for r in records if r.residual_m is not None]
    detections = []
    for r in records:
        d = r.to_dict()
        d["exported"] = id(r) in exported_ids
        detections.append(d)
    return {
        "format": AUDIT_FORMAT,
        "summary": {
            "project_id": project_id,
            "timestamp": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "total_detections": len(records),
            "counts": {k: counts[k] for k in sorted(counts)},
            "review_reasons": {k: reasons[k] for k in sorted(reasons)},
            "exported": len(exported_ids),
            "mean_confidence": (sum(scores) / len(scores)) if scores else None,
            "residuals": _stats(residuals),
            "inputs_ok": sum(1 for i in result.inputs if i["status"] == "ok"),
            "inputs_failed": sum(1 for i in result.inputs if i["status"] != "ok"),
        },
        "parameters": result.parameters,
        "environment": {"proj_data_dir": result.proj_data_dir},
        "versions": library_versions(extra_versions),
        "inputs": result.inputs,
        "warnings": result.warnings,
        "detections": detections,
        "exports": exports,
    }


def write_audit(doc: dict, path: str) -> None:
    with atomic_open(path, "w") as fh:
        json.dump(doc, fh, indent=2, sort_keys=False, allow_nan=False)
        fh.write("\n")


def export_entry(fmt: str, path: str, rows: int, audit_path: str) -> dict:
    """How an export file is recorded in the audit: relative to the audit's folder, with its hash."""
    base = os.path.dirname(os.path.abspath(audit_path))
    try:
        rel = os.path.relpath(os.path.abspath(path), base)
    except ValueError:  # another drive on Windows
        rel = os.path.abspath(path)
    return {"format": fmt, "path": rel, "rows": rows, "sha256": file_sha256(path)}


def verify_run(audit_json: str, max_residual_m: float = 0.05) -> str:
    """Check an audit log; return a one-line summary, or raise :class:`VerifyError` with the reason.

    Fails when the log is missing or unreadable, holds no detection, exports a marker that is
    not validated, exports a residual above ``max_residual_m``, mixes target CRSs among the
    exported markers, or when an export it lists is missing or no longer matches its hash.
    Unknown residuals (no survey) do not break the budget; the summary counts them.
    """
    path = str(audit_json)
    if not os.path.isfile(path):
        raise VerifyError(f"{path}: audit log missing")
    try:
        with open(path, encoding="utf-8") as fh:
            doc = json.load(fh)
        detections = doc["detections"]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise VerifyError(f"{path}: not a GCP Detect audit log ({exc.__class__.__name__}: {exc})") from None
    if not detections:
        raise VerifyError(f"{path}: no detection in the run; check the template, thresholds and inputs")
    exported = [d for d in detections if d.get("exported")]
    if not exported:
        raise VerifyError(f"{path}: no marker was exported ({len(detections)} detections, none validated)")
    for d in exported:
        where = f"{d.get('file')} pixel {d.get('pixel')}"
        if d.get("status") != VALIDATED:
            raise VerifyError(f"{path}: exported marker at {where} is not validated ({d.get('status')}, {d.get('reason')})")
        res = d.get("residual_m")
        if res is not None and not (res <= max_residual_m):
            raise VerifyError(f"{path}: marker at {where} has residual {res:.4f} m over the {max_residual_m} m budget")
    crss = sorted({str(d.get("target_crs")) for d in exported})
    if len(crss) != 1 or crss[0] == "None":
        raise VerifyError(f"{path}: exported markers mix target CRSs: {', '.join(crss)}")
    base = os.path.dirname(os.path.abspath(path))
    for e in doc.get("exports", []):
        target = e["path"] if os.path.isabs(e["path"]) else os.path.join(base, e["path"])
        if not os.path.isfile(target):
            raise VerifyError(f"{path}: listed export {e['path']} is missing")
        if file_sha256(target) != e.get("sha256"):
            raise VerifyError(f"{path}: export {e['path']} changed since the run (SHA-256 differs)")
    unknown = sum(1 for d in exported if d.get("residual_m") is None)
    note = f", {unknown} without a measured residual" if unknown else ""
    return f"OK: {len(exported)} validated markers in {crss[0]}{note}"


def control_section(survey, association, report: Optional[dict] = None) -> dict:
    """The audit's record of the survey and of the association with it (JSON-ready).

    ``survey`` is the :class:`survey.Survey` as read (its file, CRS, height kind, columns),
    ``association`` the :class:`associate.Association`, ``report`` the optional
    :func:`report.build_report` / :func:`report.write_report` dict, whose statistics are kept.
    Unknown values stay None. The callers add it to the audit document as ``doc["control"]``
    (:func:`outputs.write_outputs`, :func:`frames.write_frame_outputs`).
    """
    section = {
        "survey": {
            "path": survey.path,
            "sha256": file_sha256(survey.path) if getattr(survey, "item", "row") == "row" and os.path.isfile(survey.path) else None,
            "crs": survey.source_crs,
            "points": len(survey.points),
            "height_kind": survey.height_kind,
            "columns": dict(survey.columns),
        },
        "association": association.to_dict(),
        "accuracy": report["stats"] if report is not None else None,
    }
    return section
