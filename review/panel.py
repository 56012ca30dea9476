"""The review dock: shows a :class:`.session.ReviewSession` and turns the operator's keys and clicks
into its steps. Everything it writes goes through the session (into the layer's edit buffer); it
never saves the layer.

Keys (while the dock has the focus): A accept, R reject, C clear the decision, M move (then click
the true centre on the chip or on the map; Esc cancels), N note (Enter writes it), Right / Left
next / previous row, U next undecided row, Z zoom the map to the row, + / - zoom the chip.
"""

import os

from qgis.core import QgsProject, QgsVectorLayer
from qgis.gui import QgsMapToolEmitPoint, QgsVertexMarker
from qgis.PyQt.QtCore import QPointF, QRectF, Qt, pyqtSignal
from qgis.PyQt.QtGui import QColor, QImage, QKeySequence, QPainter, QPen
from qgis.PyQt.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDockWidget,
    QFrame,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QProgressBar,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from ..processing.base import tr

try:
    from qgis.PyQt.QtGui import QShortcut  # Qt6
except ImportError:
    from qgis.PyQt.QtWidgets import QShortcut  # Qt5
from .session import ACCEPTED, REJECTED, ReviewError, ReviewSession, why_not_reviewable

CHIP_HALVES = (6, 8, 12, 16, 24, 32, 48, 64, 96)  # chip half sizes (source pixels), + / - steps through them
DEFAULT_HALF = 24
DETECTED, PREDICTED, CURRENT = QColor("#d7191c"), QColor("#2b83ba"), QColor("#1a9641")


def _fmt(value, digits: int, unit: str = "") -> str:
    return "–" if value is None else f"{value:.{digits}f}{unit}"


class ChipView(QWidget):
    """The chip, magnified with square pixels, and its marks: the detected centre (red x), the prediction
    (blue circle) and, once moved, the current centre (green +). In move mode a click emits ``picked``
    with the source pixel position under the cursor (continuous, so the click's own sub-pixel place)."""

    picked = pyqtSignal(float, float)
    zoomed = pyqtSignal(int)  # +1 in, -1 out
    hovered = pyqtSignal(str)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.chip = None
        self.message = tr("No row")
        self.picking = False
        self.setMinimumSize(240, 240)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Expanding)
        self.setMouseTracking(True)
        self.setFocusPolicy(Qt.FocusPolicy.ClickFocus)

    def set_chip(self, chip, message: str = "") -> None:
        self.chip, self.message = chip, message
        self.update()

    def set_picking(self, on: bool) -> None:
        self.picking = on
        self.setCursor(Qt.CursorShape.CrossCursor if on else Qt.CursorShape.ArrowCursor)
        self.update()

    def _frame(self) -> QRectF:
        side = float(min(self.width(), self.height()))
        return QRectF((self.width() - side) / 2.0, (self.height() - side) / 2.0, side, side)

    def scale(self) -> float:
        return self._frame().width() / self.chip.size if self.chip is not None else 1.0

    def to_widget(self, x: float, y: float) -> QPointF:
        frame, s = self._frame(), self.scale()
        return QPointF(frame.left() + (x - self.chip.x0) * s, frame.top() + (y - self.chip.y0) * s)

    def to_source(self, pos) -> tuple:
        frame, s = self._frame(), self.scale()
        return self.chip.x0 + (pos.x() - frame.left()) / s, self.chip.y0 + (pos.y() - frame.top()) / s

    def paintEvent(self, event):  # noqa: N802 (Qt's name)
        painter = QPainter(self)
        painter.fillRect(self.rect(), QColor("#202020"))
        if self.chip is None:
            painter.setPen(QColor("#e0e0e0"))
            painter.drawText(self.rect(), int(Qt.AlignmentFlag.AlignCenter | Qt.TextFlag.TextWordWrap), self.message)
            painter.end()
            return
        img = self.chip.image
        data = img.tobytes()  # QImage does not copy: the bytes live until the image is drawn
        qimg = QImage(data, img.shape[1], img.shape[0], img.shape[1], QImage.Format.Format_Grayscale8)
        painter.setRenderHint(QPainter.RenderHint.SmoothPixmapTransform, False)
        painter.drawImage(self._frame(), qimg)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        r = max(6.0, self._frame().width() / 24.0)
        if self.chip.predicted is not None:
            painter.setPen(QPen(PREDICTED, 2))
            painter.drawEllipse(self.to_widget(*self.chip.predicted), r, r)
        if self.chip.detected is not None:
            c = self.to_widget(*self.chip.detected)
            painter.setPen(QPen(DETECTED, 2))
            painter.drawLine(QPointF(c.x() - r, c.y() - r), QPointF(c.x() + r, c.y() + r))
            painter.drawLine(QPointF(c.x() - r, c.y() + r), QPointF(c.x() + r, c.y() - r))
        cur, det = self.chip.current, self.chip.detected
        if cur is not None and (det is None or abs(cur[0] - det[0]) + abs(cur[1] - det[1]) > 1e-6):
            c = self.to_widget(*cur)
            painter.setPen(QPen(CURRENT, 2))
            painter.drawLine(QPointF(c.x() - 1.6 * r, c.y()), QPointF(c.x() + 1.6 * r, c.y()))
            painter.drawLine(QPointF(c.x(), c.y() - 1.6 * r), QPointF(c.x(), c.y() + 1.6 * r))
        if self.picking:
            painter.setPen(QPen(QColor("#ffd700"), 3))
            painter.drawRect(self._frame().adjusted(1, 1, -1, -1))
        painter.end()

    def mouseMoveEvent(self, event):  # noqa: N802 (Qt's name)
        if self.chip is not None:
            x, y = self.to_source(event.pos())
            self.hovered.emit(tr("pixel {x:.2f}, {y:.2f}").format(x=x, y=y))

    def mousePressEvent(self, event):  # noqa: N802 (Qt's name)
        if self.chip is not None and self.picking and event.button() == Qt.MouseButton.LeftButton:
            frame = self._frame()
            if frame.contains(QPointF(event.pos())):
                self.picked.emit(*self.to_source(event.pos()))

    def wheelEvent(self, event):  # noqa: N802 (Qt's name)
        self.zoomed.emit(1 if event.angleDelta().y() > 0 else -1)


class ReviewDock(QDockWidget):
    """The review panel of GCP Detect."""

    def __init__(self, iface, parent=None):  # noqa: QGS105 (the plugin hands its iface on; tests give qgis_iface)
        super().__init__(tr("GCP review"), parent)
        self.setObjectName("GcpDetectReviewDock")
        self.iface = iface
        self.session = None
        self.half = DEFAULT_HALF
        self.map_tool = None
        self.previous_tool = None
        self.marker = None
        self._build()
        self._shortcuts()
        project = QgsProject.instance()
        project.layersAdded.connect(self.refresh_layers)
        project.layersRemoved.connect(self.refresh_layers)
        self.refresh_layers()

    # ------------------------------------------------------------------ building

    def _build(self) -> None:
        body = QWidget()
        box = QVBoxLayout(body)
        top = QHBoxLayout()
        top.addWidget(QLabel(tr("Layer")))
        self.layer_box = QComboBox()
        self.layer_box.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.layer_box.setMinimumContentsLength(12)
        self.layer_box.currentIndexChanged.connect(self._layer_chosen)
        top.addWidget(self.layer_box, 1)
        box.addLayout(top)
        self.validated_box = QCheckBox(tr("Include validated rows"))
        self.validated_box.toggled.connect(self._include_validated)
        box.addWidget(self.validated_box)
        self.progress = QProgressBar()
        self.progress.setTextVisible(True)
        box.addWidget(self.progress)
        self.title = QLabel()
        self.title.setWordWrap(True)
        box.addWidget(self.title)
        self.reason = QLabel()
        self.reason.setWordWrap(True)
        box.addWidget(self.reason)
        grid = QGridLayout()
        self.values = {}
        for k, (key, label) in enumerate((("score", tr("Score")), ("sigma", tr("Sigma")), ("residual", tr("Residual")),
                                           ("moved", tr("Moved")))):
            grid.addWidget(QLabel(label), k // 2, 2 * (k % 2))
            value = QLabel("–")
            value.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
            self.values[key] = value
            grid.addWidget(value, k // 2, 2 * (k % 2) + 1)
        grid.addWidget(QLabel(tr("File")), 2, 0)
        self.source = QLabel("–")
        self.source.setMinimumWidth(40)  # a long file name is elided by the dock, not widening it
        grid.addWidget(self.source, 2, 1, 1, 3)
        box.addLayout(grid)
        self.chip_view = ChipView()
        self.chip_view.picked.connect(self._picked_on_chip)
        self.chip_view.zoomed.connect(self.zoom_chip)
        box.addWidget(self.chip_view, 1)
        self.legend = QLabel()
        self.legend.setWordWrap(True)
        box.addWidget(self.legend)
        self.hover = QLabel()
        self.chip_view.hovered.connect(self.hover.setText)
        box.addWidget(self.hover)
        steps = QHBoxLayout()
        self.buttons = {}
        for key, text, tip, slot in (
            ("previous", tr("◀ Previous"), tr("Previous row (Left)"), self.previous),
            ("next", tr("Next ▶"), tr("Next row (Right)"), self.next),
            ("undecided", tr("Undecided [U]"), tr("Next row without a decision (U)"), self.next_undecided),
        ):
            steps.addWidget(self._button(key, text, tip, slot))
        box.addLayout(steps)
        decide = QHBoxLayout()
        for key, text, tip, slot in (
            ("accept", tr("Accept [A]"), tr("Accept this marker as control: accept = true (A)"), self.accept),
            ("reject", tr("Reject [R]"), tr("Reject this marker: accept = false (R)"), self.reject),
            ("move", tr("Move [M]"), tr("Click the true centre on the chip or on the map (M; Esc cancels)"),
             self.toggle_move),
            ("reset", tr("Reset"), tr("Put the centre back where it was detected"), self.reset_position),
        ):
            decide.addWidget(self._button(key, text, tip, slot))
        self.buttons["move"].setCheckable(True)
        box.addLayout(decide)
        note = QHBoxLayout()
        note.addWidget(QLabel(tr("Note")))
        self.note = QLineEdit()
        self.note.setPlaceholderText(tr("why [N]; Enter writes it"))
        self.note.returnPressed.connect(self.write_note)
        note.addWidget(self.note, 1)
        box.addLayout(note)
        self.advance = QCheckBox(tr("Go to the next undecided row after a decision"))
        self.advance.setChecked(True)
        box.addWidget(self.advance)
        self.status = QLabel()
        self.status.setWordWrap(True)
        box.addWidget(self.status)
        scroll = QScrollArea(self)  # a short dock scrolls; nothing is drawn over the chip
        scroll.setWidgetResizable(True)
        scroll.setFrameShape(QFrame.Shape.NoFrame)
        scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        scroll.setWidget(body)
        # as wide as the content needs: only a short dock scrolls, and only up and down
        scroll.setMinimumWidth(body.minimumSizeHint().width() + scroll.verticalScrollBar().sizeHint().width())
        self.setWidget(scroll)

    def _button(self, key, text, tip, slot):
        button = QPushButton(text)
        button.setToolTip(tip)
        button.clicked.connect(lambda _checked=False: slot())
        self.buttons[key] = button
        return button

    def _shortcuts(self) -> None:
        self._keys = []
        for keys, slot in ((("A",), self.accept), (("R",), self.reject), (("C",), self.clear_decision),
                           (("M",), self.toggle_move), (("Esc",), self.cancel_move), (("N",), self.focus_note),
                           (("Right", "PgDown"), self.next), (("Left", "PgUp"), self.previous),
                           (("U",), self.next_undecided), (("Z",), self.zoom_map),
                           (("+", "="), lambda: self.zoom_chip(1)), (("-",), lambda: self.zoom_chip(-1))):
            for key in keys:
                shortcut = QShortcut(QKeySequence(key), self)
                shortcut.setContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
                shortcut.activated.connect(slot)
                self._keys.append(shortcut)

    # ------------------------------------------------------------------ layers

    def refresh_layers(self, *args) -> None:
        current = self.layer_box.currentData()
        self.layer_box.blockSignals(True)
        self.layer_box.clear()
        for layer in QgsProject.instance().mapLayers().values():
            if isinstance(layer, QgsVectorLayer) and why_not_reviewable(layer) is None:
                self.layer_box.addItem(layer.name(), layer.id())
        index = self.layer_box.findData(current)
        self.layer_box.setCurrentIndex(index if index >= 0 else (0 if self.layer_box.count() else -1))
        self.layer_box.blockSignals(False)
        if self.layer_box.currentData() != (self.session.layer.id() if self.session else None):
            self._layer_chosen()

    def _layer_chosen(self, *args) -> None:
        layer = QgsProject.instance().mapLayer(self.layer_box.currentData()) if self.layer_box.currentData() else None
        self.set_layer(layer)

    def set_layer(self, layer, fid=None) -> None:
        """Review ``layer`` (None: nothing), at row ``fid`` when given."""
        self.cancel_move()
        if self.session is not None:
            self.session.close()
            self.session = None
        if layer is not None:
            try:
                self.session = ReviewSession(layer, self.validated_box.isChecked())
            except ReviewError as exc:
                self.status.setText(str(exc))
            else:
                self.session.changed.connect(self.show_row)
                index = self.layer_box.findData(layer.id())
                if index >= 0 and index != self.layer_box.currentIndex():
                    self.layer_box.blockSignals(True)
                    self.layer_box.setCurrentIndex(index)
                    self.layer_box.blockSignals(False)
                if fid is not None and not self.session.go_to_fid(fid):
                    feat = layer.getFeature(fid)
                    status = feat.attribute("status") if feat.fields().indexFromName("status") >= 0 else None
                    if feat.isValid() and status == "validated" and not self.validated_box.isChecked():
                        self.validated_box.setChecked(True)  # asked for a validated row: show them
                        self.session.go_to_fid(fid)
        self.show_row()
        if self.session is not None:
            self.zoom_map()

    def _include_validated(self, on: bool) -> None:
        if self.session is not None:
            self.session.set_include_validated(on)

    # ------------------------------------------------------------------ showing

    def show_row(self) -> None:
        s = self.session
        row = s.row() if s is not None else None
        for button in self.buttons.values():
            button.setEnabled(row is not None)
        self.note.setEnabled(row is not None)
        if s is None:
            self.progress.setRange(0, 1)
            self.progress.setValue(0)
            self.progress.setFormat(tr("no layer"))
            self.title.setText(tr("Choose a REVIEW, VALIDATED or OBSERVATIONS layer of GCP Detect."))
            self.reason.setText("")
            self.chip_view.set_chip(None, tr("No layer to review"))
            self._show_marker(None)
            return
        self.progress.setRange(0, max(1, len(s.to_decide())))
        self.progress.setValue(s.reviewed)
        self.progress.setFormat(s.progress_text())
        if row is None:
            self.title.setText(tr("{layer}: no row to review").format(layer=s.layer.name()))
            self.reason.setText(tr("Tick 'Include validated rows' to step through the validated markers."))
            self.chip_view.set_chip(None, tr("No row"))
            for value in self.values.values():
                value.setText("–")
            self._show_marker(None)
            self._show_status()
            return
        decision = {ACCEPTED: tr("accepted"), REJECTED: tr("rejected")}.get(row.decision, tr("undecided"))
        colour = {ACCEPTED: "#1a9641", REJECTED: "#d7191c"}.get(row.decision, "#7f7f7f")
        validated = row.status == "validated"
        if validated:  # control already: no decision to take (Export markers takes it whatever accept says)
            decision, colour = tr("control"), "#1a9641"
        for key in ("accept", "reject"):
            self.buttons[key].setEnabled(not validated)
        name = row.gcp_name or tr("no GCP name")
        self.title.setText(tr("<b>{n} of {total}</b> · <b>{name}</b> · {status} · "
                              "<span style='color:{colour}'><b>{decision}</b></span>").format(
            n=row.position + 1, total=len(s), name=name, status=row.status or "", colour=colour, decision=decision))
        self.reason.setText(f"<b>{row.reason_title}</b>" + (f"<br>{row.reason_help}" if row.reason_help else ""))
        self.values["score"].setText(_fmt(row.score, 3))
        self.values["sigma"].setText(_fmt(row.sigma_px, 3, " px"))
        residual = _fmt(row.residual_m, 3, " m")
        if row.residual_now_m is not None and row.moved_px and row.moved_px > 1e-6:
            residual = tr("{was} → {now} moved").format(was=_fmt(row.residual_m, 3), now=_fmt(row.residual_now_m, 3, " m"))
        self.values["residual"].setText(residual)
        self.values["moved"].setText(_fmt(row.moved_px, 2, " px"))
        self.source.setText(os.path.basename(row.file or "") or "–")
        self.source.setToolTip(row.file or "")
        predicted = tr("predicted (pose)") if s.frames else tr("surveyed point")
        self.legend.setText(tr("<span style='color:#d7191c'>✕ detected</span> &nbsp; "
                               "<span style='color:#2b83ba'>○ {predicted}</span> &nbsp; "
                               "<span style='color:#1a9641'>✛ moved</span> &nbsp; (chip {size} px)").format(
            predicted=predicted, size=2 * self.half))
        if not self.note.hasFocus():
            self.note.setText(row.note or "")
        try:
            self.chip_view.set_chip(s.chip(self.half))
        except ReviewError as exc:
            self.chip_view.set_chip(None, tr("No chip: {error}").format(error=exc))
        self._show_marker(s)
        self._show_status()

    def _show_status(self) -> None:
        s = self.session
        text = s.last_action if s is not None else ""
        if s is not None and s.layer.isEditable() and s.layer.isModified():
            text = (text + "<br>" if text else "") + tr(
                "<b>Unsaved edits</b> in {layer}: save the layer's edits (Layer ▸ Save Layer Edits) to keep them."
            ).format(layer=s.layer.name())
        self.status.setText(text)

    def _show_marker(self, session) -> None:
        canvas = self.iface.mapCanvas() if self.iface is not None else None
        if canvas is None:
            return
        if self.marker is None:
            self.marker = QgsVertexMarker(canvas)
            self.marker.setColor(QColor("#ffd700"))
            self.marker.setIconType(QgsVertexMarker.IconType.ICON_BOX)
            self.marker.setIconSize(18)
            self.marker.setPenWidth(3)
        extent = session.focus_extent(canvas.mapSettings().destinationCrs(), 0.0) if session is not None else None
        if extent is None:
            self.marker.hide()
            return
        self.marker.setCenter(extent.center())
        self.marker.show()

    # ------------------------------------------------------------------ steps

    def _do(self, step) -> bool:
        if self.session is None or self.session.row() is None:
            return False
        try:
            step()
        except ReviewError as exc:
            self.status.setText(str(exc))
            return False
        return True

    def next(self) -> None:
        if self._do(self.session.next if self.session else None):
            self.zoom_map()

    def previous(self) -> None:
        if self._do(self.session.previous if self.session else None):
            self.zoom_map()

    def next_undecided(self) -> None:
        if self.session is not None and self.session.row() is not None:
            if self.session.next_undecided():
                self.zoom_map()
            else:
                self.status.setText(tr("Every row has a decision."))

    def _decide(self, step) -> None:
        if self._do(step) and self.advance.isChecked():
            before = self.session.index
            self.session.next_undecided()
            if self.session.index != before:
                self.zoom_map()

    def accept(self) -> None:
        self._decide(self.session.accept if self.session else None)

    def reject(self) -> None:
        self._decide(self.session.reject if self.session else None)

    def clear_decision(self) -> None:
        self._do(self.session.clear_decision if self.session else None)

    def write_note(self) -> None:
        if self.session is not None and self.session.row() is not None:
            self._do(lambda: self.session.set_note(self.note.text()))
            self.setFocus()

    def focus_note(self) -> None:
        self.note.setFocus()
        self.note.selectAll()

    def reset_position(self) -> None:
        self._do(self.session.reset_position if self.session else None)

    def zoom_chip(self, step: int) -> None:
        halves = list(CHIP_HALVES)
        k = halves.index(self.half) if self.half in halves else halves.index(DEFAULT_HALF)
        self.half = halves[max(0, min(len(halves) - 1, k - step))]  # zoom in: a smaller chip
        self.show_row()

    def zoom_map(self) -> None:
        if self.session is not None and self.iface is not None and self.session.row() is not None:
            canvas = self.iface.mapCanvas()
            if canvas is not None and not self.session.zoom(canvas):
                self.status.setText(tr("This row has no position on the map."))

    # ------------------------------------------------------------------ moving

    def toggle_move(self) -> None:
        if self.chip_view.picking:
            self.cancel_move()
            return
        if self.session is None or self.session.row() is None:
            return
        self.chip_view.set_picking(True)
        self.buttons["move"].setChecked(True)
        canvas = self.iface.mapCanvas() if self.iface is not None else None
        if canvas is not None and not self.session.frames:
            self.previous_tool = canvas.mapTool()
            self.map_tool = QgsMapToolEmitPoint(canvas)
            self.map_tool.canvasClicked.connect(self._picked_on_map)
            canvas.setMapTool(self.map_tool)
            self.status.setText(tr("Click the true centre on the chip or on the map (Esc cancels)."))
        else:
            self.status.setText(tr("Click the true centre on the chip (Esc cancels)."))

    def cancel_move(self) -> None:
        self.chip_view.set_picking(False)
        if "move" in self.buttons:
            self.buttons["move"].setChecked(False)
        if self.map_tool is not None:
            canvas = self.iface.mapCanvas()
            if canvas.mapTool() is self.map_tool:
                if self.previous_tool is not None:
                    canvas.setMapTool(self.previous_tool)
                else:
                    canvas.unsetMapTool(self.map_tool)
            self.map_tool = None
            self.previous_tool = None

    def _picked_on_chip(self, x: float, y: float) -> None:
        self.cancel_move()
        self._do(lambda: self.session.move_to_pixel(x, y))

    def _picked_on_map(self, point, button=None) -> None:
        crs = self.iface.mapCanvas().mapSettings().destinationCrs()
        self.cancel_move()
        self._do(lambda: self.session.move_to_map(point, crs))

    # ------------------------------------------------------------------ closing

    def shutdown(self) -> None:
        """Leave the layer's edits as they are; remove the canvas marker and the map tool."""
        self.cancel_move()
        if self.session is not None:
            self.session.close()
            self.session = None
        if self.marker is not None:
            canvas = self.iface.mapCanvas()
            if canvas is not None and canvas.scene() is not None:
                canvas.scene().removeItem(self.marker)
            self.marker = None
        project = QgsProject.instance()
        for signal in (project.layersAdded, project.layersRemoved):
            try:
                signal.disconnect(self.refresh_layers)
            except (TypeError, RuntimeError):
                pass
