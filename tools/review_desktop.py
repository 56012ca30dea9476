"""The review loop in the QGIS desktop under Xvfb, as an operator meets it; screenshots of the panel and the form.

    python3 tools/review_desktop.py [--out build/review-desktop]

Builds dist/gcp_detect.zip (tools/package.py) and unpacks it into OUT/plugins, makes a fresh profile in
OUT/profiles with the plugin enabled ([PythonPlugins] gcp_detect=true) and runs

    xvfb-run -a qgis --nologo --profiles-path OUT/profiles --code tools/review_desktop.py

(``GCP_REVIEW_DRIVE=OUT`` tells this file it runs inside QGIS). There, on a timer, it renders a 2 cm
orthophoto with six targets and a survey (two GCPs surveyed 20 cm off, one target nobody surveyed), runs
gcp:detecttargets with runAndLoadResults (so the plugin's styles are applied as in the Toolbox), opens the
review panel from the plugin's toolbar action, and acts through the panel as an operator does: keys,
clicks on the chip. It saves the layer's edits itself (the panel never does), runs gcp:exportmarkers and
quits. Written into OUT: 01_panel.png ... (``widget.grab()`` of the dock, the window, the form and the
attribute table), summary.json (what was checked) and drive.log. Needs xvfb (``make setup`` installs it).
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import traceback
import zipfile

# QGIS's --code runs this file without __file__; the launcher does not need ROOT there
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__))) if "__file__" in globals() else ""
PIXEL_M = 0.02
ORIGIN = (500000.0, 5000000.0)


def launch(out: str, timeout: int = 420) -> int:
    out = os.path.abspath(out)
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    archive = os.path.join(out, "gcp_detect.zip")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "package.py"), archive], check=True,
                   capture_output=True)
    with zipfile.ZipFile(archive) as zf:
        zf.extractall(os.path.join(out, "plugins"))
    ini = os.path.join(out, "profiles", "profiles", "default", "QGIS", "QGIS3.ini")
    os.makedirs(os.path.dirname(ini))
    with open(ini, "w", encoding="utf-8") as fh:
        fh.write("[PythonPlugins]\ngcp_detect=true\n\n[qgis]\nshowTips322=false\nshowTips340=false\n"
                 "checkVersion=false\n\n[core]\nNewsFeed\\httpsfeedqgisorg\\disabled=true\n")
    home = os.path.join(out, "home")
    os.makedirs(home)
    # QGIS's embedded Python finds its home through PATH: no pyenv or venv interpreter may come first there
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("QGIS_", "QT_QPA", "PYENV", "PYTHONHOME", "PYTHONPATH", "VIRTUAL_ENV"))}
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "/usr/bin:/bin").split(os.pathsep)
                                  if ".pyenv" not in p and not p.startswith(sys.prefix))
    os.chmod(home, 0o700)
    env.update(QGIS_PLUGINPATH=os.path.join(out, "plugins"), GCP_REVIEW_DRIVE=out, HOME=home,
               XDG_RUNTIME_DIR=home)
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", "qgis", "--nologo", "--profiles-path",
           os.path.join(out, "profiles"), "--code", os.path.abspath(__file__)]
    with open(os.path.join(out, "qgis.log"), "w", encoding="utf-8") as log:
        proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, 15)  # xvfb-run, its Xvfb and QGIS: the group this call started
            proc.wait()
            print(f"QGIS did not quit within {timeout} s; see {out}/drive.log and {out}/qgis.log", file=sys.stderr)
            return 1
    summary = os.path.join(out, "summary.json")
    if not os.path.exists(summary):
        print(f"no summary written; see {out}/drive.log and {out}/qgis.log", file=sys.stderr)
        return 1
    with open(summary, encoding="utf-8") as fh:
        doc = json.load(fh)
    print(json.dumps(doc, indent=1))
    return 0 if doc.get("ok") else 1


# ------------------------------------------------------------------------------ inside QGIS


class Driver:
    """Steps run one after another on a QTimer, so QGIS paints between them."""

    def __init__(self, iface, out):
        self.iface, self.out = iface, out
        self.summary = {"ok": False, "checks": {}}
        self.steps = [self.detect, self.open_panel, self.shoot_first, self.move_on_chip, self.accept_and_note,
                      self.reject_unsurveyed, self.shoot_form, self.shoot_table, self.save_and_export,
                      self.detect_frames, self.review_frames]
        self.log = open(os.path.join(out, "drive.log"), "w", encoding="utf-8")

    def say(self, text):
        self.log.write(text + "\n")
        self.log.flush()

    def check(self, name, ok, detail=""):
        self.summary["checks"][name] = {"ok": bool(ok), "detail": detail}
        self.say(f"{'ok  ' if ok else 'FAIL'} {name} {detail}")

    def grab(self, widget, name):
        from qgis.PyQt.QtWidgets import QApplication

        QApplication.processEvents()
        path = os.path.join(self.out, name)
        widget.grab().save(path)
        self.summary.setdefault("screenshots", []).append(path)
        self.say(f"screenshot {path}")

    def start(self):
        from qgis.PyQt.QtCore import QTimer

        QTimer.singleShot(1500, self.run_next)
        QTimer.singleShot(300000, self.give_up)  # never leave a QGIS behind

    def give_up(self):
        self.say("gave up after 300 s")
        self.steps = self.steps or [None]
        self.finish()

    def run_next(self):
        from qgis.PyQt.QtCore import QTimer

        if not self.steps:
            self.finish()
            return
        step = self.steps.pop(0)
        self.say(f"step {step.__name__}")
        try:
            step()
        except Exception:  # noqa: BLE001 (everything goes into the log, then QGIS quits)
            self.say(traceback.format_exc())
            self.finish()
            return
        QTimer.singleShot(700, self.run_next)

    def finish(self):
        from qgis.core import QgsApplication, QgsProject

        if self.log.closed:
            return
        checks = self.summary["checks"]
        self.summary["ok"] = bool(checks) and all(c["ok"] for c in checks.values()) and not self.steps
        with open(os.path.join(self.out, "summary.json"), "w", encoding="utf-8") as fh:
            json.dump(self.summary, fh, indent=1)
        self.log.close()
        for layer in QgsProject.instance().mapLayers().values():
            if hasattr(layer, "isEditable") and layer.isEditable():
                layer.rollBack()
        QgsProject.instance().setDirty(False)
        QgsApplication.instance().exit(0)

    # ---------------------------------------------------------------- steps

    def detect(self):
        self.iface.mainWindow().resize(1600, 1000)  # the Xvfb screen
        from gcp_detect.gcp_plugin import synthetic
        from gcp_detect.gcp_plugin.synthetic import Shape
        from qgis.core import QgsProject, QgsRasterLayer

        import processing

        px = 40
        self.targets = [Shape("checker", 140.4, 130.6, px, 10.0), Shape("checker", 600.3, 150.2, px, -25.0),
                        Shape("checker", 170.7, 470.4, px, 40.0), Shape("checker", 620.2, 520.8, px, 0.0),
                        Shape("checker", 380.6, 700.3, px, 15.0), Shape("checker", 400.2, 330.5, px, -5.0)]
        raster = os.path.join(self.out, "ortho.tif")
        synthetic.render_orthophoto(raster, 800, 800, self.targets, seed=4)
        template = os.path.join(self.out, "template.png")
        synthetic.write_template(template, px)
        rows = ["name,easting,northing,height"]
        for k, t in enumerate(self.targets[:5]):  # the sixth target is not surveyed
            e, n = ORIGIN[0] + t.x * PIXEL_M, ORIGIN[1] - t.y * PIXEL_M
            rows.append(f"GCP{k + 1},{e + (0.2 if k in (0, 3) else 0.0):.4f},{n:.4f},{210 + k}")
        survey = os.path.join(self.out, "gcps.csv")
        with open(survey, "w", encoding="utf-8") as fh:
            fh.write("\n".join(rows) + "\n")
        QgsProject.instance().addMapLayer(QgsRasterLayer(raster, "orthophoto"))
        self.paths = {k: os.path.join(self.out, f"{k.lower()}.gpkg") for k in ("VALIDATED", "REVIEW", "MISSING")}
        processing.runAndLoadResults("gcp:detecttargets", {
            "INPUT": [raster], "TEMPLATE": template, "GCPS": survey, "GCPS_CRS": "EPSG:32633", "HEIGHTS": 2,
            "AUDIT_JSON": os.path.join(self.out, "audit.json"), "CSV": os.path.join(self.out, "markers.csv"),
            **self.paths})
        self.layers = {}
        for key, path in self.paths.items():
            found = [lyr for lyr in QgsProject.instance().mapLayers().values()
                     if lyr.source().split("|")[0] == path]
            self.layers[key] = found[0] if found else None
        self.check("run loaded VALIDATED, REVIEW, MISSING", all(self.layers.values()),
                   ", ".join(f"{k}: {lyr.featureCount() if lyr else None}" for k, lyr in self.layers.items()))
        review = self.layers["REVIEW"]
        form = review.editFormConfig()
        self.check("REVIEW styled with the guiding form", review.editorWidgetSetup(
            review.fields().indexFromName("accept")).type() == "CheckBox" and form.readOnly(
            review.fields().indexFromName("score")))
        missing = self.layers["MISSING"]
        self.check("MISSING labelled", missing is not None and missing.labelsEnabled())

    def open_panel(self):
        from qgis.PyQt.QtWidgets import QAction

        review = self.layers["REVIEW"]
        self.iface.setActiveLayer(review)
        actions = [a for a in self.iface.mainWindow().findChildren(QAction) if a.objectName() == "GcpDetectReview"]
        self.check("toolbar action", len(actions) >= 1)
        actions[0].trigger()
        from qgis.utils import plugins

        self.dock = plugins["gcp_detect"].dock
        self.check("panel opened on REVIEW", self.dock is not None and self.dock.session.layer is review,
                   self.dock.progress.text())

    def shoot_first(self):
        dock = self.dock
        self.grab(dock, "01_panel_first_row.png")
        self.grab(self.iface.mainWindow(), "02_window.png")
        row = dock.session.row()
        self.check("first row shown", row is not None and row.gcp_name in dock.title.text(),
                   f"{row.gcp_name} {row.reason}")

    def _key(self, key):
        from qgis.PyQt.QtTest import QTest
        from qgis.PyQt.QtWidgets import QApplication

        self.dock.activateWindow()
        self.dock.setFocus()
        QApplication.processEvents()
        QTest.keyClick(QApplication.focusWidget() or self.dock, key)
        QApplication.processEvents()

    def move_on_chip(self):
        from qgis.PyQt.QtCore import Qt
        from qgis.PyQt.QtTest import QTest

        s = self.dock.session
        s.go(0)
        row = s.row()
        self.first = row.fid
        self._key(Qt.Key.Key_M)
        view = self.dock.chip_view
        target = view.to_widget(*row.predicted)  # the operator clicks the true centre: here the surveyed point
        QTest.mouseClick(view, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, target.toPoint())
        moved = s.row().moved_px
        self.check("move on the chip writes the geometry", moved is not None and moved > 5.0, f"{moved:.2f} px")
        self.grab(self.dock, "03_panel_moved.png")

    def accept_and_note(self):
        from qgis.PyQt.QtCore import Qt
        from qgis.PyQt.QtTest import QTest

        s = self.dock.session
        self._key(Qt.Key.Key_N)
        QTest.keyClicks(self.dock.note, "survey checked: target moved onto it")
        QTest.keyClick(self.dock.note, Qt.Key.Key_Return)
        self._key(Qt.Key.Key_A)
        self.check("A accepts and goes on", s.decision(self.first) == "accepted" and s.fid != self.first,
                   s.progress_text())
        self.grab(self.dock, "04_panel_after_accept.png")

    def reject_unsurveyed(self):
        from qgis.PyQt.QtCore import Qt

        s = self.dock.session
        for _ in range(len(s)):
            row = s.row()
            if row.reason == "unmatched_detection":
                self._key(Qt.Key.Key_R)
            elif row.decision == "undecided":
                self._key(Qt.Key.Key_A)
            if s.reviewed == len(s):
                break
        self.check("every row decided", s.reviewed == len(s), s.progress_text())
        self.grab(self.dock, "05_panel_all_reviewed.png")

    def shoot_form(self):
        review = self.layers["REVIEW"]
        feat = review.getFeature(self.first)
        dialog = self.iface.getFeatureForm(review, feat)
        dialog.resize(520, 760)
        dialog.show()
        self.grab(dialog, "06_form_review.png")
        dialog.reject()

    def shoot_table(self):
        table = self.iface.showAttributeTable(self.layers["REVIEW"])
        table.resize(1300, 320)
        self.grab(table, "07_attribute_table.png")
        table.close()

    def save_and_export(self):
        import processing

        review = self.layers["REVIEW"]
        self.check("edits not saved by the panel", review.isEditable() and review.isModified())
        self.iface.setActiveLayer(review)
        self.iface.actionSaveActiveLayerEdits().trigger()  # the operator saves
        self.check("operator saved", not review.isModified())
        out = os.path.join(self.out, "gcp_list.txt")
        processing.run("gcp:exportmarkers", {"VALIDATED": self.layers["VALIDATED"], "REVIEW": review, "FORMAT": 0,
                                             "OUTPUT": out, "AUDIT_JSON": os.path.join(self.out, "export.json")})
        with open(out, encoding="utf-8") as fh:
            names = sorted(line.split()[-1] for line in fh.read().splitlines()[1:])
        accepted = {f["gcp_name"] for f in review.getFeatures() if f["accept"]}
        validated = {f["gcp_name"] for f in self.layers["VALIDATED"].getFeatures()}
        self.check("export = validated + accepted", names == sorted(validated | accepted), ", ".join(names))


    def detect_frames(self):
        """A raw-frames run: three synthetic drone frames (EXIF/XMP poses, GNSS off by metres) over four GCPs and a
        decoy target; its REVIEW rows carry chips."""
        from gcp_detect.gcp_plugin import synthetic_frames as sf
        from qgis.core import QgsProject

        import processing

        crs, centre = "EPSG:32633", (650000.0, 5000000.0)
        folder = os.path.join(self.out, "frames")
        os.makedirs(folder)
        scene = sf.make_scene(crs, centre, n_gcps=4, spacing_m=10.0, size_m=0.6, n_decoys=1, n_distractors=8,
                              extent_m=30.0, seed=3)
        poses = sf.flight(scene, centre, 35.0, 1100.0, 800, 600, rows=1, cols=3, step_m=(6.0, 6.0), seed=3)
        error = sf.PoseError(2.0, -1.5, 1.0, 1.0, 0.5, -0.5)
        frames = [sf.write_frame(os.path.join(folder, f"DJI_{k:04d}.JPG"), scene, p, error)
                  for k, p in enumerate(poses)]
        survey = os.path.join(self.out, "frames_gcps.csv")
        sf.write_survey(survey, scene)
        self.frame_paths = {k: os.path.join(self.out, f"frames_{k.lower()}.gpkg")
                            for k in ("OBSERVATIONS", "REVIEW", "MISSING")}
        processing.runAndLoadResults("gcp:detectframes", {
            "FRAMES": [f.path for f in frames], "GCPS": survey, "GCPS_CRS": crs, "HEIGHTS": 2, "TARGET_TYPE": 0,
            "TARGET_SIZE": 0.6, "PROJECT_ID": "blk", "OUTPUT_FOLDER": os.path.join(self.out, "frames_out"),
            **self.frame_paths})
        self.frame_layers = {}
        for key, path in self.frame_paths.items():
            found = [lyr for lyr in QgsProject.instance().mapLayers().values()
                     if lyr.source().split("|")[0] == path]
            self.frame_layers[key] = found[0] if found else None
        review = self.frame_layers["REVIEW"]
        self.check("frames run loaded", review is not None and self.frame_layers["OBSERVATIONS"] is not None,
                   ", ".join(f"{k}: {lyr.featureCount() if lyr else None}" for k, lyr in self.frame_layers.items()))
        chip = review.editorWidgetSetup(review.fields().indexFromName("chip")).type() if review else ""
        self.check("frames REVIEW shows its chip as an image", chip == "ExternalResource", chip)

    def review_frames(self):
        review = self.frame_layers["REVIEW"]
        dock = self.dock
        dock.refresh_layers()
        dock.set_layer(review)
        row = dock.session.row()
        self.check("panel on the frames REVIEW", row is not None and dock.chip_view.chip is not None,
                   f"{dock.session.progress_text()}; {row.reason if row else None}")
        self.grab(dock, "08_panel_frames.png")
        with_chip = [f for f in review.getFeatures() if f["chip"]]
        if with_chip:
            dialog = self.iface.getFeatureForm(review, with_chip[0])
            dialog.resize(520, 900)
            dialog.show()
            self.grab(dialog, "09_form_frames_review.png")
            dialog.reject()
        self.check("a frames review row has a chip file", bool(with_chip) and os.path.isfile(with_chip[0]["chip"]))


def drive(out):
    from qgis.utils import iface

    driver = Driver(iface, out)
    globals()["_driver"] = driver  # kept alive while QGIS runs
    driver.start()


if os.environ.get("GCP_REVIEW_DRIVE") and "qgis.utils" in sys.modules:
    drive(os.environ["GCP_REVIEW_DRIVE"])
elif __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "review-desktop"))
    sys.exit(launch(ap.parse_args().out))
