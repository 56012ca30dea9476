"""The review session without a window: rows, stepping, decisions and moves written into the layer's edit
buffer (never committed), chips cut from the raster, the canvas zoom; then Export markers on the result."""

import json
import math

import numpy as np
import pytest

from .conftest import ORIGIN, PIXEL_M


def _session(layer, **kwargs):
    from gcp_detect.review.session import ReviewSession

    return ReviewSession(layer, **kwargs)


def _committed(layer, fid, name):
    """The value the layer's file holds (its provider), not the edit buffer's."""
    feat = next(layer.dataProvider().getFeatures(_request(fid)))
    value = feat[name]
    return None if value is None or (hasattr(value, "isNull") and value.isNull()) else value


def _request(fid):
    from qgis.core import QgsFeatureRequest

    return QgsFeatureRequest(fid)


def test_reasons_have_plain_words_for_every_engine_reason(qgis_app):
    from gcp_detect.gcp_plugin.records import REASONS
    from gcp_detect.review.reasons import reason_help, reason_texts, reason_title, reasons_in_step

    texts = reason_texts()
    assert reasons_in_step() and set(texts) == set(REASONS)
    for code, (title, what) in texts.items():
        assert title and what and "_" not in title and title != code
        assert len(title) <= 40, title  # fits a form's value map and the panel's heading
    assert reason_title("residual_exceeds_budget") == "Too far from its surveyed point"
    assert reason_title(None) == "Validated" and reason_help(None) == ""
    assert reason_title("new_reason_code") == "new_reason_code"


def test_rows_are_the_review_rows_in_engine_order(ortho_run, tmp_path):
    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    assert len(session) == 2
    rows = []
    for k in range(len(session)):
        session.go(k)
        rows.append(session.row())
    assert [r.reason for r in rows] == ["residual_exceeds_budget", "unmatched_detection"]  # y down
    assert rows[0].gcp_name == "P0" and rows[0].reason_title == "Too far from its surveyed point"
    assert rows[0].score > 0.5 and 0 < rows[0].sigma_px < 0.5 and rows[0].residual_m == pytest.approx(0.2, abs=0.01)
    assert rows[0].decision == "undecided" and rows[0].moved_px == pytest.approx(0.0, abs=1e-6)
    # the prediction of an orthophoto row is its surveyed point: 20 cm = 10 px east of the target
    t = ortho_run.targets[0]
    assert rows[0].predicted == pytest.approx((t.x + 10.0, t.y), abs=0.01)
    assert rows[1].predicted is None  # not tied to any surveyed point
    session.go(99)
    assert session.index == 1
    session.go(-5)
    assert session.index == 0
    assert session.progress_text() == "0 of 2 reviewed (0 accepted, 0 rejected)"
    assert not review.isEditable()  # stepping writes nothing


def test_validated_rows_only_when_asked(ortho_run, tmp_path):
    from gcp_detect.review.session import ReviewError

    validated = ortho_run.layer("VALIDATED", tmp_path)
    assert len(_session(validated)) == 0
    session = _session(validated, include_validated=True)
    assert len(session) == 2 and session.row().status == "validated" and session.row().reason_title == "Validated"
    # control already: a decision would change nothing, so none is written; inspected, noted and moved it can be
    with pytest.raises(ReviewError, match="is validated: it is control whatever accept says"):
        session.reject()
    assert not validated.isEditable() and session.progress_text() == "0 of 0 reviewed (0 accepted, 0 rejected)"
    assert session.set_note("checked") and session.row().note == "checked"
    session.set_include_validated(False)
    assert len(session) == 0


def test_decisions_go_into_the_edit_buffer_and_are_never_saved(ortho_run, tmp_path):
    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    seen = []
    session.changed.connect(lambda: seen.append(session.progress_text()))
    p0 = session.fid
    session.accept()
    assert review.isEditable() and session.started_editing
    assert session.row().accept is True and session.decision() == "accepted"
    assert session.last_action == "P0: accepted (accept = true)"
    assert seen[-1] == "1 of 2 reviewed (1 accepted, 0 rejected)"
    session.next()
    session.reject()
    assert session.decision() == "rejected" and session.row().accept is False
    assert session.set_note("  a look-alike on the path ") is True
    assert session.row().note == "a look-alike on the path"
    assert session.set_note("a look-alike on the path") is False  # unchanged: nothing written
    assert session.progress_text() == "2 of 2 reviewed (1 accepted, 1 rejected)"
    assert not session.next_undecided()
    # nothing reached the file: the operator saves
    assert review.isEditable() and review.editBuffer().isModified()
    assert _committed(review, p0, "accept") is None and _committed(review, session.fid, "note") is None
    # each write is one undoable command
    review.undoStack().undo()  # the note
    assert session.row().note is None
    review.undoStack().undo()  # the rejection
    assert session.decision() == "undecided"
    assert session.next_undecided() and session.index == 1
    session.go(0)
    session.clear_decision()
    assert session.decision() == "undecided" and session.reviewed == 0
    # the operator saves: now the file holds the decisions
    session.accept()
    assert review.commitChanges()
    assert _committed(review, p0, "accept") in (True, 1)


def test_edits_made_elsewhere_show_in_the_session(ortho_run, tmp_path):
    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    seen = []
    session.changed.connect(lambda: seen.append(1))
    review.startEditing()
    review.changeAttributeValue(session.fid, review.fields().indexFromName("accept"), True)
    assert seen and session.decision() == "accepted" and not session.started_editing
    review.rollBack()
    assert session.decision() == "undecided"


def test_move_on_the_chip_writes_the_geometry_of_an_orthophoto_row(ortho_run, tmp_path):
    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    detected = session.row().detected
    session.move_to_pixel(detected[0] + 2.25, detected[1] - 1.5)
    row = session.row()
    assert row.detected == detected  # pixel_x / pixel_y keep the engine's measurement
    assert row.current == pytest.approx((detected[0] + 2.25, detected[1] - 1.5), abs=1e-6)
    assert row.moved_px == pytest.approx(math.hypot(2.25, 1.5), abs=1e-6)
    point = review.getFeature(session.fid).geometry().asPoint()
    assert (point.x(), point.y()) == pytest.approx(
        (ORIGIN[0] + (detected[0] + 2.25) * PIXEL_M, ORIGIN[1] - (detected[1] - 1.5) * PIXEL_M), abs=1e-6)
    assert session.decision() == "undecided"  # moving is not accepting
    session.reset_position()
    assert session.row().moved_px == pytest.approx(0.0, abs=1e-6)


def test_move_on_the_canvas_in_another_crs(ortho_run, tmp_path):
    from qgis.core import QgsCoordinateReferenceSystem, QgsCoordinateTransform, QgsPointXY, QgsProject

    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    want = (ORIGIN[0] + 100.5 * PIXEL_M, ORIGIN[1] - 120.25 * PIXEL_M)
    wgs84 = QgsCoordinateReferenceSystem("EPSG:4326")
    lonlat = QgsCoordinateTransform(review.crs(), wgs84, QgsProject.instance()).transform(QgsPointXY(*want))
    session.move_to_map(lonlat, wgs84)
    assert session.row().current == pytest.approx((100.5, 120.25), abs=1e-3)


def test_the_chip_is_cut_from_the_raster_around_the_centre(ortho_run, tmp_path):
    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    chip = session.chip(half=24)
    row = session.row()
    assert chip.image.shape == (48, 48) and chip.image.dtype == np.uint8 and chip.path == ortho_run.raster
    assert chip.x0 == math.floor(row.current[0]) - 24 and chip.y0 == math.floor(row.current[1]) - 24
    # a checkerboard target: both dark and bright quadrants around the centre, stretched to the full range
    c = chip.image[14:34, 14:34]
    assert c.min() < 60 and c.max() > 200
    assert chip.detected == row.detected and chip.predicted == row.predicted
    # a chip past the raster's edge is padded black, not refused
    session.move_to_pixel(3.0, 4.0)
    edge = session.chip(half=24)
    assert edge.x0 < 0 and (edge.image[:, :10] == 0).all() and edge.image[30:, 30:].std() > 0


def test_a_missing_raster_is_named(ortho_run, tmp_path):
    from gcp_detect.review.session import ReviewError

    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    review.startEditing()
    review.changeAttributeValue(session.fid, review.fields().indexFromName("file"), str(tmp_path / "gone.tif"))
    with pytest.raises(ReviewError, match="gone.tif: file not found"):
        session.chip()


def test_a_layer_that_is_not_a_marker_layer_is_refused(ortho_run, tmp_path, qgis_app):
    from gcp_detect.review.session import ReviewError
    from qgis.core import QgsVectorLayer

    with pytest.raises(ReviewError, match="MISSING: not a GCP Detect marker layer"):
        _session(ortho_run.layer("MISSING", tmp_path))
    with pytest.raises(ReviewError, match="not a vector layer"):
        _session(QgsVectorLayer("nowhere.gpkg", "x", "ogr"))


def test_zoom_centres_the_canvas_on_the_row(ortho_run, tmp_path, qgis_iface):
    from qgis.core import QgsCoordinateReferenceSystem

    canvas = qgis_iface.mapCanvas()
    canvas.setDestinationCrs(QgsCoordinateReferenceSystem("EPSG:32633"))
    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    assert session.zoom(canvas)
    point = review.getFeature(session.fid).geometry().asPoint()
    extent = canvas.extent()
    assert extent.center().x() == pytest.approx(point.x(), abs=0.05)
    assert extent.center().y() == pytest.approx(point.y(), abs=0.05)
    assert min(extent.width(), extent.height()) == pytest.approx(2 * 96 * PIXEL_M, rel=0.01)  # 2 x 96 px of 2 cm


def test_accepted_and_moved_in_the_session_then_exported(ortho_run, tmp_path, gcp_provider):
    """The review loop end to end: the operator moves P0 onto its surveyed point and accepts it, rejects the
    unsurveyed hit, saves; Export markers writes P1, P2 (validated) and P0 at the moved pixel."""
    import processing

    review = ortho_run.layer("REVIEW", tmp_path)
    session = _session(review)
    row = session.row()
    session.move_to_pixel(*row.predicted)
    assert session.row().residual_now_m == pytest.approx(0.0, abs=1e-3) and session.row().residual_m > 0.19
    session.accept()
    session.set_note("survey checked on site")
    session.next()
    session.reject()
    assert review.commitChanges()
    out, audit = tmp_path / "gcp_list.txt", tmp_path / "export.json"
    processing.run("gcp:exportmarkers", {"VALIDATED": ortho_run.layer("VALIDATED", tmp_path), "REVIEW": review,
                                         "FORMAT": 0, "OUTPUT": str(out), "AUDIT_JSON": str(audit)})
    lines = out.read_text().splitlines()[1:]
    names = sorted(line.split()[-1] for line in lines)
    assert names == ["P0", "P1", "P2"]
    decisions = {d["gcp_name"]: d for d in json.loads(audit.read_text())["decisions"]}
    assert decisions["P0"]["note"] == "survey checked on site" and decisions["P0"]["moved_m"] == pytest.approx(0.2, abs=0.01)
    assert decisions["P0"]["pixel"] == pytest.approx(list(row.predicted), abs=1e-3)
    assert decisions["P0"]["residual_m"] == pytest.approx(0.0, abs=1e-3)


@pytest.fixture
def frames_review(tmp_path, qgis_app):
    """A raw-frames REVIEW layer (memory) of one JPEG frame with a checkerboard at (300.4, 200.6)."""
    import cv2
    from gcp_detect.gcp_plugin import synthetic
    from gcp_detect.gcp_plugin.synthetic import Shape
    from gcp_detect.processing.features import frame_fields
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer

    grey = synthetic.render_array(640, 480, [Shape("checker", 300.4, 200.6, 36, 20.0)], seed=2)
    path = str(tmp_path / "DJI_0001.JPG")
    cv2.imwrite(path, np.clip(np.round(grey), 0, 255).astype(np.uint8), [cv2.IMWRITE_JPEG_QUALITY, 95])
    layer = QgsVectorLayer("Point?crs=EPSG:32633", "REVIEW", "memory")
    layer.dataProvider().addAttributes(frame_fields().toList())
    layer.updateFields()
    feat = QgsFeature(layer.fields())
    values = {"image": path, "gcp_name": "G7", "pixel_x": 300.4, "pixel_y": 200.6, "detected_x": 300.4,
              "detected_y": 200.6, "predicted_x": 310.0, "predicted_y": 195.0, "score": 0.71, "sigma_px": 0.08,
              "status": "review", "reason": "frame_fit_outlier"}
    for name, value in values.items():
        feat[name] = value
    feat.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(500010.0, 4999990.0)))
    assert layer.dataProvider().addFeatures([feat])[0]
    return layer, path


def test_a_frame_row_is_moved_in_its_pixel_fields(frames_review):
    from gcp_detect.review.session import ReviewError

    layer, path = frames_review
    session = _session(layer)
    assert session.frames and len(session) == 1
    row = session.row()
    assert row.file == path and row.reason_title == "Disagrees with the frame's other GCPs"
    assert row.detected == (300.4, 200.6) and row.predicted == (310.0, 195.0) and row.current == (300.4, 200.6)
    chip = session.chip(half=20)
    assert chip.image.shape == (40, 40) and chip.x0 == 280 and chip.y0 == 180
    assert chip.image[12:28, 12:28].min() < 60 and chip.image[12:28, 12:28].max() > 200
    session.move_to_pixel(301.125, 199.875)
    feat = layer.getFeature(session.fid)
    assert (feat["pixel_x"], feat["pixel_y"]) == (301.125, 199.875)
    assert (feat["detected_x"], feat["detected_y"]) == (300.4, 200.6)  # the engine's measurement is kept
    assert feat.geometry().asPoint().x() == 500010.0  # the display position is not touched
    assert session.row().moved_px == pytest.approx(math.hypot(0.725, 0.725), abs=1e-9)
    with pytest.raises(ReviewError, match="moved on its chip"):
        session.move_to_map(feat.geometry().asPoint())
    session.reset_position()
    assert session.row().current == (300.4, 200.6)
