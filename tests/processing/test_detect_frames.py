"""gcp:detectframes through processing.run and qgis_process, and the frames review loop through
gcp:exportmarkers: synthetic frames with EXIF/XMP, GNSS errors and known truth (the renderer's own camera)."""

import io
import json
import math
import os

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf

CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)
FAR = ("FAR", CENTRE[0] + 300.0, CENTRE[1] + 200.0)  # surveyed, in no frame: MISSING
SHADOWED = (0, "GCP1")  # a shadow edge across this target in this frame: REVIEW (low_confidence)


class Block:
    def __init__(self, folder, scene, frames, survey):
        self.folder, self.scene, self.frames, self.survey = folder, scene, frames, survey

    def true_pixel(self, frame, name):
        """The GCP's exact projection in the renderer's true camera."""
        s = next(g for g in self.scene.gcps if g.name == name)
        yaw = sf.grid_yaw(CRS, frame.pose.x, frame.pose.y, frame.pose.yaw_deg)
        return tuple(sf.project(frame.pose, yaw, np.array([[s.x, s.y, self.scene.ground_z]]))[0])

    def frame(self, image):
        return next(f for f in self.frames if os.path.basename(f.path) == os.path.basename(image))


def _shadow(path, cx, cy, half=20, offset=3.0, gain=0.55):
    """Darken one side of a line 3 px off the target centre (a shadow edge), keeping EXIF and XMP."""
    from gcp_detect.gcp_plugin.frame_tags import _xmp_packet
    from PIL import Image

    with Image.open(path) as img:
        exif, xmp = img.info["exif"], _xmp_packet(img)
        a = np.asarray(img.convert("RGB")).astype(np.float64)
    ys, xs = np.mgrid[0:a.shape[0], 0:a.shape[1]]
    a[(xs > cx + offset) & (np.abs(xs - cx) < half) & (np.abs(ys - cy) < half)] *= gain
    buf = io.BytesIO()
    Image.fromarray(np.clip(a, 0, 255).astype(np.uint8)).save(buf, "JPEG", quality=92, exif=exif)
    with open(path, "wb") as fh:
        fh.write(sf.insert_xmp(buf.getvalue(), xmp))


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    """Three nadir frames (GNSS off by 2.5 m, 1 m in height, 1 deg in yaw) over four GCPs, a decoy target
    and distractors; GCP1 shadowed in the first frame; a fifth surveyed GCP far away."""
    base = tmp_path_factory.mktemp("frames_block")
    folder = base / "frames"
    folder.mkdir()
    scene = sf.make_scene(CRS, CENTRE, n_gcps=4, spacing_m=10.0, size_m=0.6, n_decoys=1, n_distractors=8,
                          extent_m=30.0, seed=3)
    poses = sf.flight(scene, CENTRE, 35.0, 1100.0, 800, 600, rows=1, cols=3, step_m=(6.0, 6.0), seed=3)
    error = sf.PoseError(2.0, -1.5, 1.0, 1.0, 0.5, -0.5)
    frames = [sf.write_frame(str(folder / f"DJI_{k:04d}.JPG"), scene, p, error) for k, p in enumerate(poses)]
    k, name = SHADOWED
    _shadow(frames[k].path, *frames[k].truth[name])
    survey = base / "gcps.csv"
    sf.write_survey(str(survey), scene)
    with open(survey, "a", encoding="utf-8") as fh:
        fh.write(f"{FAR[0]},{FAR[1]:.4f},{FAR[2]:.4f},{scene.ground_z:.4f}\n")
    bad = base / "bad"
    bad.mkdir()
    sf.write_frame(str(bad / "NOGPS.JPG"), scene, poses[1], tags=sf.TagOptions(gps=False))
    return Block(folder, scene, frames, survey)


def params(block, out, **extra):
    p = {
        "FRAMES": [f.path for f in block.frames], "GCPS": str(block.survey), "GCPS_CRS": CRS, "HEIGHTS": 2,
        "TARGET_TYPE": 0, "TARGET_SIZE": 0.6, "EXPORTS": [0, 1, 2], "PROJECT_ID": "blk",
        "OBSERVATIONS": "TEMPORARY_OUTPUT", "REVIEW": "TEMPORARY_OUTPUT", "MISSING": "TEMPORARY_OUTPUT",
        "OUTPUT_FOLDER": str(out),
    }
    p.update(extra)
    return p


def run(p, feedback=None):
    import processing

    return processing.run("gcp:detectframes", p, feedback=feedback)


@pytest.fixture
def frames_run(gcp_provider, block, tmp_path):
    out = tmp_path / "out"
    return run(params(block, out)), out


def _rows(layer):
    return list(layer.getFeatures())


def test_observations_are_the_truth(frames_run, block):
    res, out = frames_run
    obs = res["OBSERVATIONS"]
    assert obs.crs().authid() == CRS == res["LOCAL_CRS_USED"]
    rows = _rows(obs)
    assert res["OBSERVATION_COUNT"] == len(rows) and res["SKIPPED_FRAMES"] == 0
    for f in rows:  # every observation is its GCP's target, within half a pixel
        frame = block.frame(f["image"])
        tx, ty = block.true_pixel(frame, f["gcp_name"])
        assert math.hypot(f["pixel_x"] - tx, f["pixel_y"] - ty) < 0.5, (f["image"], f["gcp_name"])
        assert (f["detected_x"], f["detected_y"]) == (f["pixel_x"], f["pixel_y"]) and f["status"] == "validated"
        assert f["predicted_x"] is not None and f["offset_px"] > 5  # the GNSS error moved the prediction
        assert f["survey_z"] == pytest.approx(block.scene.ground_z) and f["local_crs"] == CRS
        # the geometry is the raw pose's ground position: near the GCP, off by about the GNSS error
        p = f.geometry().asPoint()
        assert 0.5 < math.hypot(p.x() - f["survey_x"], p.y() - f["survey_y"]) < 6.0
    seen = {(os.path.basename(f["image"]), f["gcp_name"]) for f in rows}
    assert len(seen) == len(rows)  # one row per GCP per frame
    shadowed = (os.path.basename(block.frames[SHADOWED[0]].path), SHADOWED[1])
    expected = {(os.path.basename(fr.path), n) for fr in block.frames for n in fr.truth} - {shadowed}
    assert expected <= seen and shadowed not in seen
    assert {n for _, n in seen} == {"GCP1", "GCP2", "GCP3", "GCP4"}


def test_review_rows_carry_prediction_reason_and_chip(frames_run, block):
    from gcp_detect.gcp_plugin.records import REASONS

    res, out = frames_run
    rows = _rows(res["REVIEW"])
    assert res["REVIEW_COUNT"] == len(rows) > 0
    for f in rows:
        assert f["status"] == "review" and f["reason"] in REASONS
        assert all(code in REASONS for code in f["reasons"].split(";")) and f["reason"] in f["reasons"].split(";")
        assert os.path.isfile(f["chip"]) and f["chip"].startswith(str(out))
        with open(f["chip"], "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n"
        if f["gcp_name"] is not None:
            assert f["predicted_x"] is not None and f["survey_x"] is not None
    frame = block.frames[SHADOWED[0]]
    (row,) = [f for f in rows if f["gcp_name"] == SHADOWED[1] and os.path.basename(f["image"]) ==
              os.path.basename(frame.path)]
    assert row["reason"] == "low_confidence" and row["predicted_x"] is not None
    tx, ty = frame.truth[SHADOWED[1]]
    assert math.hypot(row["pixel_x"] - tx, row["pixel_y"] - ty) < 3.0
    # the decoy (an unsurveyed target) is in REVIEW in every frame that sees it, never an observation
    observations = _rows(res["OBSERVATIONS"])
    decoys = [(fr, d) for fr in block.frames for d in fr.decoys if 40 < d[0] < 760 and 40 < d[1] < 560]
    assert decoys
    for fr, (dx, dy) in decoys:
        same = os.path.basename(fr.path)
        assert any(os.path.basename(f["image"]) == same and math.hypot(f["pixel_x"] - dx, f["pixel_y"] - dy) < 1.0
                   for f in rows)
        assert not any(os.path.basename(f["image"]) == same and math.hypot(f["pixel_x"] - dx, f["pixel_y"] - dy) < 3
                       for f in observations)


def test_missing_audit_and_exports(frames_run, block):
    import processing

    res, out = frames_run
    (gone,) = _rows(res["MISSING"])
    assert gone["gcp_name"] == FAR[0] and gone["reason"] == "in_no_frame" and gone["frames_predicted"] == 0
    p = gone.geometry().asPoint()
    assert (p.x(), p.y()) == pytest.approx(FAR[1:], abs=1e-3) and res["MISSING_COUNT"] == 1
    audit = json.loads((out / "blk_frames_audit.json").read_text())
    assert res["AUDIT_JSON"] == str(out / "blk_frames_audit.json")
    assert audit["kind"] == "frames" and audit["versions"]["qgis"]
    assert [os.path.basename(f["path"]) for f in audit["frames"]] == [os.path.basename(f.path) for f in block.frames]
    assert all(f["status"] == "ok" and f["pose"]["attitude_source"] == "xmp_gimbal" for f in audit["frames"])
    assert {m["gcp_name"] for m in audit["missing"] if m["image_path"] is None} == {FAR[0]}
    assert sum(1 for d in audit["detections"] if d["exported"]) == res["OBSERVATION_COUNT"]
    assert {e["format"] for e in audit["exports"]} >= {"odm", "metashape_projections", "pix4d_marks"}
    assert processing.run("gcp:verifyrun", {"AUDIT_JSON": res["AUDIT_JSON"]})["SUMMARY"].startswith(
        f"OK: {res['OBSERVATION_COUNT']} validated markers in {CRS}")
    # OpenDroneMap: one line per observation, several observations per GCP, pixel centres at whole numbers
    assert res["ODM_GCP_LIST"] == str(out / "blk_gcp_list.txt")
    lines = (out / "blk_gcp_list.txt").read_text().splitlines()
    assert lines[0] == CRS and len(lines) == 1 + res["OBSERVATION_COUNT"]
    layer = {(os.path.basename(f["image"]), f["gcp_name"]): f for f in _rows(res["OBSERVATIONS"])}
    per_gcp = {}
    for line in lines[1:]:
        x, y, z, px, py, image, name = line.split()
        f = layer[(image, name)]
        assert (float(px) + 0.5, float(py) + 0.5) == pytest.approx((f["pixel_x"], f["pixel_y"]), abs=1e-3)
        assert (float(x), float(y), float(z)) == pytest.approx((f["survey_x"], f["survey_y"], f["survey_z"]), abs=1e-3)
        per_gcp.setdefault(name, set()).add(image)
    assert max(len(v) for v in per_gcp.values()) == 3 and sum(len(v) >= 2 for v in per_gcp.values()) >= 3
    for key in ("METASHAPE_REFERENCE", "METASHAPE_PROJECTIONS", "PIX4D_GCPS", "PIX4D_MARKS"):
        assert os.path.isfile(res[key]) and os.path.dirname(res[key]) == str(out)
    assert (out / "blk_frames_observations.csv").is_file() and (out / "blk_frames_review.csv").is_file()


def test_frames_folder_and_a_bad_frame_goes_on(gcp_provider, block, tmp_path):
    from qgis.core import QgsProcessingFeedback

    class Collect(QgsProcessingFeedback):
        errors = []

        def reportError(self, error, fatalError=False):  # noqa: N802, N803 (QGIS's names)
            self.errors.append(error)

    nogps = str(block.folder.parent / "bad" / "NOGPS.JPG")
    feedback = Collect()
    res = run(params(block, tmp_path / "o", FRAMES=[nogps, str(tmp_path / "nowhere.jpg")],
                     FRAMES_FOLDER=str(block.folder), EXPORTS=[]), feedback)
    assert res["SKIPPED_FRAMES"] == 2 and res["ODM_GCP_LIST"] is None
    assert any("NOGPS.JPG: no GPS position" in e for e in feedback.errors)
    assert any("nowhere.jpg: frame not found" in e for e in feedback.errors)
    audit = json.loads((tmp_path / "o" / "blk_frames_audit.json").read_text())
    status = {os.path.basename(f["path"]): f["status"] for f in audit["frames"]}
    assert status == {"NOGPS.JPG": "skipped", "nowhere.jpg": "skipped", "DJI_0000.JPG": "ok", "DJI_0001.JPG": "ok",
                      "DJI_0002.JPG": "ok"}
    assert res["OBSERVATION_COUNT"] == res["OBSERVATIONS"].featureCount() >= 8


@pytest.mark.parametrize("change, words", [
    ({"FRAMES": "NOGPS"}, ["NOGPS.JPG: no GPS position"]),
    ({"GCPS": None}, ["surveyed GCPs", "GCPS_LAYER"]),
    ({"TARGET_SIZE": None}, ["target side in metres (TARGET_SIZE)"]),
    ({"PROJECT_ID": "a b"}, ["project id 'a b'"]),
    ({"LOCAL_CRS": "EPSG:4326"}, ["not projected"]),
])
def test_bad_input_is_one_message_and_writes_nothing(gcp_provider, block, tmp_path, change, words):
    from qgis.core import QgsProcessingException

    if change.get("FRAMES") == "NOGPS":
        change = {"FRAMES": [str(block.folder.parent / "bad" / "NOGPS.JPG")]}
    with pytest.raises(QgsProcessingException) as err:
        run(params(block, tmp_path / "o", **change))
    assert all(w in str(err.value) for w in words), str(err.value)
    assert "Traceback" not in str(err.value)
    assert not (tmp_path / "o" / "blk_frames_audit.json").exists()


def test_review_loop_through_export_markers(frames_run, block, tmp_path):
    from qgis.core import QgsProcessingException

    import processing

    res, _ = frames_run
    obs, review = res["OBSERVATIONS"], res["REVIEW"]
    # REVIEW given as the validated observations is refused whole, naming it, and nothing is written
    with pytest.raises(QgsProcessingException, match=r"layer '.*' \(VALIDATED\) is given as the validated markers "
                                                     r"but holds \d+ review rows? nobody accepted"):
        processing.run("gcp:exportmarkers", {"VALIDATED": review, "FORMAT": 0, "OUTPUT": str(tmp_path / "wrong.txt"),
                                             "AUDIT_JSON": str(tmp_path / "wrong.json")})
    assert not list(tmp_path.glob("wrong*"))
    frame = block.frames[SHADOWED[0]]
    shadowed_image = os.path.basename(frame.path)
    (row,) = [f for f in review.getFeatures()
              if f["gcp_name"] == SHADOWED[1] and os.path.basename(f["image"]) == shadowed_image]
    truth = frame.truth[SHADOWED[1]]
    # the operator accepts the shadowed target, measuring its centre by hand (here: the truth)
    review.startEditing()
    review.changeAttributeValue(row.id(), review.fields().indexFromName("pixel_x"), truth[0])
    review.changeAttributeValue(row.id(), review.fields().indexFromName("pixel_y"), truth[1])
    review.changeAttributeValue(row.id(), review.fields().indexFromName("accept"), True)
    review.changeAttributeValue(row.id(), review.fields().indexFromName("note"), "shadow edge, centre clicked")
    assert review.commitChanges()
    # ... and corrects one validated observation by 0.8 / -0.6 px; the geometry stays where it was
    (fixed,) = [f for f in obs.getFeatures() if f["gcp_name"] == "GCP2" and f["image"].endswith("DJI_0001.JPG")]
    corrected = (fixed["pixel_x"] + 0.8, fixed["pixel_y"] - 0.6)
    obs.startEditing()
    obs.changeAttributeValue(fixed.id(), obs.fields().indexFromName("pixel_x"), corrected[0])
    obs.changeAttributeValue(fixed.id(), obs.fields().indexFromName("pixel_y"), corrected[1])
    assert obs.commitChanges()
    out, audit = tmp_path / "gcp_list.txt", tmp_path / "export.json"
    processing.run("gcp:exportmarkers", {"VALIDATED": obs, "REVIEW": review, "FORMAT": 0, "OUTPUT": str(out),
                                         "AUDIT_JSON": str(audit)})
    lines = out.read_text().splitlines()
    assert lines[0] == CRS and len(lines) == 1 + obs.featureCount() + 1  # + the accepted review row
    written = {(p[5], p[6]): (float(p[3]) + 0.5, float(p[4]) + 0.5) for p in (line.split() for line in lines[1:])}
    assert written[(shadowed_image, SHADOWED[1])] == pytest.approx(truth, abs=1e-3)
    assert written[("DJI_0001.JPG", "GCP2")] == pytest.approx(corrected, abs=1e-3)
    doc = json.loads(audit.read_text())
    assert doc["layers"] == "frames" and doc["summary"]["accepted_from_review"] == 1
    (d,) = [d for d in doc["decisions"] if d["was"] == "review"]
    assert d["accept"] is True and d["note"] == "shadow edge, centre clicked" and d["gcp_name"] == SHADOWED[1]
    assert d["corrected_px"] == pytest.approx(math.hypot(truth[0] - row["pixel_x"], truth[1] - row["pixel_y"]))
    (c,) = [d for d in doc["decisions"] if d["gcp_name"] == "GCP2" and d["file"].endswith("DJI_0001.JPG")]
    assert c["corrected_px"] == pytest.approx(1.0) and c["pixel"] == pytest.approx(list(corrected)) and c["by"]
    assert processing.run("gcp:verifyrun", {"AUDIT_JSON": str(audit)})["SUMMARY"].startswith(
        f"OK: {obs.featureCount() + 1} validated markers in {CRS}")
    # accepting the decoy the engine tied to GCP4 (GCP4 is already observed in that frame) is refused
    (decoy,) = [f for f in review.getFeatures() if f["gcp_name"] == "GCP4" and f["reason"] == "frame_fit_outlier"
                and os.path.basename(f["image"]) == shadowed_image]
    review.startEditing()
    review.changeAttributeValue(decoy.id(), review.fields().indexFromName("accept"), True)
    assert review.commitChanges()
    with pytest.raises(QgsProcessingException, match=f"GCP4 is exported twice in {shadowed_image}"):
        processing.run("gcp:exportmarkers", {"VALIDATED": obs, "REVIEW": review, "FORMAT": 0,
                                             "OUTPUT": str(tmp_path / "again.txt"),
                                             "AUDIT_JSON": str(tmp_path / "again.json")})
    assert not (tmp_path / "again.txt").exists()


def test_loaded_layers_are_styled(gcp_provider, block, tmp_path, qgis_iface):
    from qgis.core import QgsProject

    import processing

    res = processing.runAndLoadResults("gcp:detectframes", params(block, tmp_path / "o", EXPORTS=[]))
    project = QgsProject.instance()
    try:
        obs, review, missing = (project.mapLayer(res[k]) for k in ("OBSERVATIONS", "REVIEW", "MISSING"))
        assert obs.renderer().symbol().symbolLayer(0).strokeColor().name() == "#1a9641"
        assert review.renderer().symbol().symbolLayer(0).strokeColor().name() == "#d7191c"
        assert missing.renderer().symbol().symbolLayer(0).strokeColor().name() == "#fdae61"
        chip = review.fields().indexFromName("chip")
        assert review.editorWidgetSetup(chip).type() == "ExternalResource"
    finally:
        project.removeAllMapLayers()


def test_detect_frames_through_qgis_process(qgis_process_runner, block, tmp_path):
    from qgis.core import QgsVectorLayer

    proc, payload = qgis_process_runner.run(
        "gcp:detectframes", FRAMES_FOLDER=block.folder, GCPS=block.survey, GCPS_CRS=CRS, TARGET_SIZE=0.6,
        OBSERVATIONS=tmp_path / "obs.gpkg", REVIEW=tmp_path / "review.gpkg", MISSING=tmp_path / "missing.gpkg",
        OUTPUT_FOLDER=tmp_path / "out", EXPORTS=0,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    results = payload["results"]
    layer = QgsVectorLayer(str(tmp_path / "obs.gpkg"), "obs", "ogr")
    assert layer.isValid() and layer.featureCount() == results["OBSERVATION_COUNT"] > 0
    for f in layer.getFeatures():
        tx, ty = block.true_pixel(block.frame(f["image"]), f["gcp_name"])
        assert math.hypot(f["pixel_x"] - tx, f["pixel_y"] - ty) < 0.5
    lines = open(results["ODM_GCP_LIST"], encoding="utf-8").read().splitlines()
    assert len(lines) == 1 + layer.featureCount()
    assert json.loads(open(results["AUDIT_JSON"], encoding="utf-8").read())["versions"]["qgis"].startswith("3.")


def test_missing_layer_write_failure_fails_the_run(gcp_provider, block, tmp_path, monkeypatch):
    """A MISSING row the sink refuses stops the run with a message, as for OBSERVATIONS and REVIEW."""
    from gcp_detect.processing.detect_frames import DetectFramesAlgorithm
    from qgis.core import QgsProcessingException

    real = DetectFramesAlgorithm.parameterAsSink

    class Refusing:
        def addFeature(self, feature, flags=None):  # noqa: N802 (QGIS's name)
            return False

        def lastError(self):  # noqa: N802 (QGIS's name)
            return "disk full (test)"

    def sink_for(self, parameters, name, *args):
        sink, dest = real(self, parameters, name, *args)
        return (Refusing() if name == "MISSING" else sink), dest

    monkeypatch.setattr(DetectFramesAlgorithm, "parameterAsSink", sink_for)
    with pytest.raises(QgsProcessingException, match="could not write a row to MISSING: disk full"):
        run(params(block, tmp_path / "out"))
