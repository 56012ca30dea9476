"""The review dock offscreen: opened by the plugin (toolbar action, open_review as the layer action calls it),
keys turned into the session's steps, and a grab that shows the row, the reason and the chip."""

import pytest


@pytest.fixture
def plugin(qgis_iface, qgis_new_project, gcp_provider):
    import gcp_detect
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    registry.removeProvider(gcp_provider)  # the plugin registers its own
    plugin = gcp_detect.classFactory(qgis_iface)
    plugin.initGui()
    yield plugin
    plugin.unload()


def _key(dock, key):
    """Press ``key`` in the dock as the operator does (the dock has the focus)."""
    from qgis.PyQt.QtTest import QTest
    from qgis.PyQt.QtWidgets import QApplication

    dock.activateWindow()
    dock.setFocus()
    QApplication.processEvents()
    QTest.keyClick(QApplication.focusWidget() or dock, key)
    QApplication.processEvents()


def test_the_toolbar_action_opens_the_panel_on_the_active_review_layer(plugin, qgis_iface, ortho_run, tmp_path):
    from qgis.core import QgsProject

    review = ortho_run.layer("REVIEW", tmp_path)
    QgsProject.instance().addMapLayer(review)
    qgis_iface.setActiveLayer(review)
    assert plugin.review_action.text() == "Review GCP markers"
    plugin.review_action.trigger()
    dock = plugin.dock
    assert dock is not None and dock.session.layer is review
    assert dock.progress.text() == "0 of 2 reviewed (0 accepted, 0 rejected)"
    assert "P0" in dock.title.text() and "1 of 2" in dock.title.text()
    assert "Too far from its surveyed point" in dock.reason.text()
    assert dock.values["residual"].text() == "0.200 m"
    assert dock.chip_view.chip is not None and dock.chip_view.chip.size == 48


def test_keys_decide_move_and_write_notes(plugin, ortho_run, tmp_path):
    from qgis.core import QgsProject
    from qgis.PyQt.QtCore import Qt

    review = ortho_run.layer("REVIEW", tmp_path)
    QgsProject.instance().addMapLayer(review)
    dock = plugin.open_review(review.id())
    dock.setFloating(True)
    dock.show()
    s = dock.session
    first = s.fid
    _key(dock, Qt.Key.Key_A)
    assert s.decision(first) == "accepted"
    assert s.index == 1  # went on to the next undecided row
    assert "Unsaved edits" in dock.status.text() and review.isEditable()
    _key(dock, Qt.Key.Key_R)
    assert s.decision() == "rejected"
    assert dock.progress.text() == "2 of 2 reviewed (1 accepted, 1 rejected)"
    _key(dock, Qt.Key.Key_Left)
    assert s.index == 0
    _key(dock, Qt.Key.Key_N)
    assert dock.note.hasFocus()
    from qgis.PyQt.QtTest import QTest

    QTest.keyClicks(dock.note, "centre checked")
    QTest.keyClick(dock.note, Qt.Key.Key_Return)
    assert s.row().note == "centre checked" and s.decision() == "accepted"  # typing an "a" decided nothing
    # move: M, then a click on the chip a quarter of the chip right of the detected centre
    _key(dock, Qt.Key.Key_M)
    assert dock.chip_view.picking
    view = dock.chip_view
    det = s.row().detected
    target = view.to_widget(det[0] + 6.0, det[1])
    QTest.mouseClick(view, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, target.toPoint())
    assert not view.picking
    assert s.row().moved_px == pytest.approx(6.0, abs=view.chip.size / view.width() + 1e-6)
    _key(dock, Qt.Key.Key_C)
    assert s.decision() == "undecided"
    # nothing was saved: every decision is still in the edit buffer
    assert review.isEditable() and review.isModified()
    saved = {f.id(): f["accept"] for f in review.dataProvider().getFeatures()}
    assert all(v is None or (hasattr(v, "isNull") and v.isNull()) for v in saved.values())


def test_the_layer_action_call_opens_the_row_it_names(plugin, ortho_run, tmp_path):
    from qgis.core import QgsProject

    validated = ortho_run.layer("VALIDATED", tmp_path)
    QgsProject.instance().addMapLayer(validated)
    fid = max(f.id() for f in validated.getFeatures())
    dock = plugin.open_review(validated.id(), fid)
    assert dock.validated_box.isChecked()  # a validated row was asked for: validated rows are shown
    assert dock.session.fid == fid and "validated" in dock.title.text()


def test_the_grabbed_dock_shows_the_row(plugin, ortho_run, tmp_path):
    import numpy as np
    from qgis.core import QgsProject
    from qgis.PyQt.QtWidgets import QApplication

    review = ortho_run.layer("REVIEW", tmp_path)
    QgsProject.instance().addMapLayer(review)
    dock = plugin.open_review(review.id())
    dock.setFloating(True)
    dock.resize(380, 760)
    dock.show()
    QApplication.processEvents()
    image = dock.grab().toImage()
    assert image.width() >= 300 and image.height() >= 600
    view = dock.chip_view
    chip = view.grab().toImage()
    ptr = chip.constBits()
    ptr.setsize(chip.sizeInBytes())
    pixels = np.frombuffer(ptr, np.uint8).reshape(chip.height(), chip.bytesPerLine())[:, :chip.width() * 4]
    rgba = pixels.reshape(chip.height(), chip.width(), 4)
    grey_levels = len(np.unique(rgba[..., :3].reshape(-1, 3), axis=0))
    assert grey_levels > 50  # the target and its ground, not an empty box
    red = (rgba[..., 2] > 180) & (rgba[..., 1] < 60) & (rgba[..., 0] < 60)  # BGRA: the detected centre's mark
    assert red.sum() > 20
    image.save(str(tmp_path / "dock.png"))


def test_move_on_the_map_canvas(plugin, qgis_iface, ortho_run, tmp_path):
    from qgis.core import QgsCoordinateReferenceSystem, QgsPointXY, QgsProject
    from qgis.PyQt.QtCore import Qt

    from .conftest import ORIGIN, PIXEL_M

    canvas = qgis_iface.mapCanvas()
    canvas.setDestinationCrs(QgsCoordinateReferenceSystem("EPSG:32633"))
    review = ortho_run.layer("REVIEW", tmp_path)
    QgsProject.instance().addMapLayer(review)
    dock = plugin.open_review(review.id())
    before = canvas.mapTool()
    dock.toggle_move()
    tool = dock.map_tool
    assert tool is not None and canvas.mapTool() is tool  # the operator may click on the map
    tool.canvasClicked.emit(QgsPointXY(ORIGIN[0] + 111.25 * PIXEL_M, ORIGIN[1] - 131.5 * PIXEL_M),
                            Qt.MouseButton.LeftButton)
    assert dock.session.row().current == pytest.approx((111.25, 131.5), abs=1e-6)
    assert canvas.mapTool() is before and dock.map_tool is None  # the operator's own tool is back
