"""What a frames run writes: observations, review (with chips), missing, the exports and the
audit, all or nothing; and which exports the data cannot fill."""

import contextlib
import os
import secrets
import shutil
import tempfile
from typing import Callable, Dict, Optional, Sequence, Tuple

from ..atomic import atomic_group, atomic_open
from ..audit import build_audit, control_section, export_entry, write_audit
from ..errors import InputError, OutputError
from ..export import dry_run, write_frame_csv, write_missing_csv
from ..outputs import check_project_id, export_paths, parse_exports, write_control_exports
from .model import FRAME_EXPORTS, FramesResult, chip_key, chip_name


def frame_output_paths(out_dir: str, project_id: str) -> Dict[str, str]:
    check_project_id(project_id)
    return {
        "audit": os.path.join(out_dir, f"{project_id}_frames_audit.json"),
        "observations": os.path.join(out_dir, f"{project_id}_frames_observations.csv"),
        "review": os.path.join(out_dir, f"{project_id}_frames_review.csv"),
        "missing": os.path.join(out_dir, f"{project_id}_frames_missing.csv"),
        "chips": os.path.join(out_dir, f"{project_id}_chips"),
    }


def parse_frame_exports(text: Optional[str]) -> Tuple[str, ...]:
    """'odm,pix4d' -> ('odm', 'pix4d'): the export formats of raw frames (no QGIS .points)."""
    return parse_exports(text, FRAME_EXPORTS, "frame export")


def export_refusal(result: FramesResult, project_id: str, fmt: str) -> Optional[str]:
    """Why the data of ``result`` cannot be written as ``fmt`` (None when it can).

    Decided from the data: the real writers check the observations and build the files inside
    :func:`export.dry_run`, which writes nothing, so the reasons are theirs (nothing validated,
    Pix4D without surveyed heights, an image name the format refuses...)."""
    association = result.association
    if not association.exportable:
        return "no observation is validated: nothing to write; review the run, then export the markers"
    try:
        with dry_run():
            write_control_exports(association, fmt, export_paths("", project_id, fmt), result.survey.height_kind)
    except (InputError, OutputError) as exc:
        return str(exc)
    return None


def write_frame_outputs(result: FramesResult, out_dir: str, project_id: str, formats: Sequence[str] = (),
                        extra_versions: Optional[dict] = None, on_warning: Optional[Callable[[str], None]] = None) -> dict:
    """Write observations, review (with chips), missing, the exports and the audit, all or nothing.

    An export that the data cannot fill (:func:`export_refusal`: nothing validated, Pix4D
    without heights...) is not written: a warning says why and the audit lists it under
    ``exports_skipped``; the CSVs, chips and audit are written all the same, since the operator
    needs them to review the run. The chips are written into a new folder, which replaces the
    project's chips folder (a previous run's chips are removed) as the last step, once every
    other output is written; when anything fails, the outputs and the chips folder are left as
    they were. Returns the audit document; its ``exports`` names every file written.
    """

    formats = parse_frame_exports(",".join(formats))
    paths = frame_output_paths(out_dir, project_id)
    if not os.path.isdir(out_dir):
        raise InputError(f"{out_dir}: output folder does not exist")
    refused = {}
    for fmt in formats:
        reason = export_refusal(result, project_id, fmt)
        if reason is not None:
            refused[fmt] = reason
    try:
        staging = tempfile.mkdtemp(prefix=f".{project_id}_chips.", suffix=".part", dir=out_dir)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(staging, 0o777 & ~umask)  # mkdtemp makes 0700; the chips folder gets the usual permissions
    except OSError as exc:
        raise OutputError(f"{out_dir}: cannot write in the output folder ({exc.strerror})") from None
    old = None
    try:
        with atomic_group():
            doc = _write_frame_outputs(result, out_dir, project_id, formats, refused, staging, extra_versions,
                                       on_warning)
            old = _swap_chips(staging, paths["chips"], bool(os.listdir(staging)))
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
    return doc


def _swap_chips(staging: str, final: str, keep: bool) -> Optional[str]:
    """Put the new chips folder ``staging`` in place of ``final`` (none when ``keep`` is False);
    returns where the previous folder was moved (to be removed once the outputs are committed)."""
    old = None
    if os.path.lexists(final):
        old = os.path.join(os.path.dirname(final), f".{os.path.basename(final)}.{secrets.token_hex(6)}.old")
        try:
            os.rename(final, old)
        except OSError as exc:
            raise OutputError(f"{final}: the previous chips cannot be replaced ({exc.strerror})") from None
    if not keep:
        shutil.rmtree(staging, ignore_errors=True)
        return old
    try:
        os.rename(staging, final)
    except OSError as exc:
        if old is not None:
            with contextlib.suppress(OSError):
                os.rename(old, final)
        raise OutputError(f"{final}: the chips folder cannot be written ({exc.strerror})") from None
    return old


def _write_frame_outputs(result, out_dir, project_id, formats, refused, staging, extra_versions, on_warning) -> dict:
    paths = frame_output_paths(out_dir, project_id)

    def warn(message: str) -> None:
        result.warnings.append(message)
        if on_warning is not None:
            on_warning(message)

    review = result.review
    chip_paths = {}
    for d in review:
        png = result.chip(d)
        if png:
            name = chip_name(d)
            with atomic_open(os.path.join(staging, name), "wb") as fh:
                fh.write(png)
            chip_paths[chip_key(d)] = os.path.relpath(os.path.join(paths["chips"], name), out_dir)
    exports = []
    n = write_frame_csv(result.exported, paths["observations"], result.orientations)
    exports.append(export_entry("frames_observations", paths["observations"], n, paths["audit"]))
    n = write_frame_csv(review, paths["review"], result.orientations, lambda d: chip_paths.get(chip_key(d)))
    exports.append(export_entry("frames_review", paths["review"], n, paths["audit"]))
    n = write_missing_csv(result.missing, paths["missing"])
    exports.append(export_entry("frames_missing", paths["missing"], n, paths["audit"]))
    association = result.association
    height_kind = result.survey.height_kind
    skipped = []
    for fmt in formats:
        if fmt in refused:
            skipped.append({"format": fmt, "reason": refused[fmt]})
            warn(f"{fmt} export not written: {refused[fmt]}")
            continue
        for kind, written in write_control_exports(association, fmt, export_paths(out_dir, project_id, fmt), height_kind):
            exports.append(export_entry(kind, written.path, written.rows, paths["audit"]))
            for message in written.warnings:
                warn(message)
    doc = build_audit(result, project_id, exports, extra_versions)
    doc["kind"] = "frames"
    doc["frames"] = result.frames
    if result.naming is not None:  # frames without pose: the links between them and the block fits
        doc["naming"] = result.naming
    doc["missing"] = result.missing
    doc["exports_skipped"] = skipped
    doc["chips"] = {"folder": os.path.relpath(paths["chips"], out_dir) if chip_paths else None, "count": len(chip_paths)}
    doc["control"] = control_section(result.survey, association)
    write_audit(doc, paths["audit"])
    return doc
