"""Fixtures of the Processing tests: rendered scenes with known truth and a qgis_process runner."""

import json
import os
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TARGET_PX = 40
# Small tiles so that a 1280 px scene is searched in several overlapping tiles.
TILING = {"CHUNK_SIZE": 512, "OVERLAP": 128}


class Scene:
    def __init__(self, path, targets, distractors):
        self.path, self.targets, self.distractors = path, targets, distractors
        self.truth = np.array([(s.x, s.y) for s in targets])

    def score(self, pixels, tol=3.0):
        """(recall, false hits, RMSE px) of found pixel positions against the true centres."""
        pixels = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
        if not len(pixels):
            return 0.0, 0, None
        d = np.hypot(pixels[:, None, 0] - self.truth[None, :, 0], pixels[:, None, 1] - self.truth[None, :, 1])
        nearest, which = d.min(axis=1), d.argmin(axis=1)
        ok = nearest <= tol
        recall = len(set(which[ok].tolist())) / len(self.truth)
        rmse = float(np.sqrt(np.mean(nearest[ok] ** 2))) if ok.any() else None
        return recall, int((~ok).sum()), rmse


@pytest.fixture(scope="session")
def scenes(tmp_path_factory):
    folder = tmp_path_factory.mktemp("scenes")
    targets, distractors = synthetic.layout(1280, 1280, 8, 12, TARGET_PX, seed=11)
    made = {}
    for name, kwargs in {
        "utm": {"crs": "EPSG:32633"},
        "wgs84": {"crs": "EPSG:4326", "origin": (15.2, 45.3), "pixel_size": (0.02 / 78600.0, 0.02 / 111130.0)},
        "plain": {"crs": None},
    }.items():
        path = str(folder / f"{name}.tif")
        synthetic.render_orthophoto(path, 1280, 1280, targets + distractors, seed=11, **kwargs)
        made[name] = Scene(path, targets, distractors)
    template = str(folder / "template.png")
    synthetic.write_template(template, TARGET_PX)
    made["template"] = template
    return made


def layer_pixels(layer):
    return [(f["pixel_x"], f["pixel_y"]) for f in layer.getFeatures()]


def find_qgis_process() -> str:
    """qgis_process.bin: Debian's /usr/bin/qgis_process wrapper adds a flag 3.22 rejects."""
    exe = shutil.which("qgis_process.bin") or shutil.which("qgis_process")
    assert exe, "qgis_process not found"
    return exe


class QgisProcess:
    """qgis_process with the packaged plugin unzipped into a fresh plugin folder and a fresh HOME."""

    def __init__(self, base):
        self.zip = str(base / "gcp_detect.zip")
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "package.py"), self.zip], check=True,
                       capture_output=True)
        self.plugins = base / "plugins"
        with zipfile.ZipFile(self.zip) as zf:
            zf.extractall(self.plugins)
        home = base / "home"
        home.mkdir()
        self.env = {k: v for k, v in os.environ.items() if not k.startswith(("QGIS_", "PYTHONPATH"))}
        self.env.update(HOME=str(home), QGIS_PLUGINPATH=str(self.plugins), QT_QPA_PLATFORM="offscreen",
                        XDG_RUNTIME_DIR=str(home))
        self.exe = find_qgis_process()
        self.call("plugins", "enable", "gcp_detect")

    def call(self, *args):
        return subprocess.run([self.exe, *args], env=self.env, capture_output=True, text=True, timeout=600)

    def run(self, alg, **params):
        args = ["run", alg, "--json", "--"] + [f"{k}={v}" for k, v in params.items()]
        proc = self.call(*args)
        payload = json.loads(proc.stdout[proc.stdout.index("{"):]) if "{" in proc.stdout else None
        return proc, payload


@pytest.fixture(scope="session")
def qgis_process_runner(tmp_path_factory):
    return QgisProcess(tmp_path_factory.mktemp("qgis_process"))


SURVEY_PIXEL_M = 0.02
SURVEY_ORIGIN = (500000.0, 5000000.0)


def write_survey(scene, path, extra_rows=()):
    """The survey CSV of a projected test scene's targets (P0, P1, ...; heights 200, 201, ...), P0
    displaced 20 cm east so its residual exceeds the default budget; ``extra_rows`` appended as given."""
    rows = ["name,easting,northing,height"]
    for k, t in enumerate(scene.targets):
        e, n = SURVEY_ORIGIN[0] + t.x * SURVEY_PIXEL_M, SURVEY_ORIGIN[1] - t.y * SURVEY_PIXEL_M
        rows.append(f"P{k},{e + (0.2 if k == 0 else 0.0):.4f},{n:.4f},{200 + k}")
    rows.extend(extra_rows)
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path
