"""The provider, its frozen algorithm ids, and a help string for every parameter."""

import pytest

FROZEN_IDS = {"gcp:detecttargets", "gcp:verifyrun", "gcp:maketarget", "gcp:exportmarkers", "gcp:accuracyreport",
              "gcp:detectframes"}
MODEL_IDS = {"gcp:detectandverify"}  # resources/models/detect_and_verify.model3


def test_provider_identity(gcp_provider):
    assert gcp_provider.id() == "gcp"
    assert gcp_provider.name() == "GCP Detect"
    assert {a.id() for a in gcp_provider.algorithms()} == FROZEN_IDS | MODEL_IDS


@pytest.mark.parametrize("alg_id", sorted(FROZEN_IDS))
def test_every_parameter_has_help(gcp_provider, alg_id):
    from qgis.core import QgsApplication

    alg = QgsApplication.processingRegistry().algorithmById(alg_id)
    assert alg is not None
    assert alg.shortHelpString()
    missing = [p.name() for p in alg.parameterDefinitions() if not p.help()]
    assert not missing, f"{alg_id}: parameters without help: {missing}"


def test_detect_parameters_and_defaults(gcp_provider):
    from qgis.core import QgsApplication

    alg = QgsApplication.processingRegistry().algorithmById("gcp:detecttargets")
    defaults = {p.name(): p.defaultValue() for p in alg.parameterDefinitions()}
    assert {"INPUT", "TEMPLATE", "TARGET_CRS", "AOI", "VALIDATED", "REVIEW", "AUDIT_JSON", "CSV"} <= set(defaults)
    assert (defaults["CHUNK_SIZE"], defaults["OVERLAP"], defaults["MAX_WORKERS"]) == (2048, None, 4)
    assert (defaults["MIN_THRESHOLD"], defaults["K_SIGMA"], defaults["SCALES"]) == (0.75, 1.5, "1.0,0.75,0.5")


@pytest.mark.parametrize("alg_id", sorted(FROZEN_IDS | MODEL_IDS))
def test_enums_take_their_option_strings(gcp_provider, alg_id):
    """Every enum parameter has static strings (TARGET_TYPE=cross): an inserted option renumbers nothing."""
    from qgis.core import QgsApplication, QgsProcessingParameterEnum

    alg = QgsApplication.processingRegistry().algorithmById(alg_id)
    for p in alg.parameterDefinitions():
        if isinstance(p, QgsProcessingParameterEnum):
            assert p.usesStaticStrings(), f"{alg_id} {p.name()}"
            default = p.defaultValue()
            for value in default if isinstance(default, list) else [default]:
                assert value in p.options(), f"{alg_id} {p.name()}: default {value!r}"


def test_enum_values_by_name_index_and_case(gcp_provider):
    from qgis.core import QgsApplication, QgsProcessingContext, QgsProcessingException

    frames = QgsApplication.processingRegistry().algorithmById("gcp:detectframes")
    context = QgsProcessingContext()
    assert frames.enum_value({"TARGET_TYPE": "cross"}, "TARGET_TYPE", context) == "cross"
    assert frames.enum_value({"TARGET_TYPE": 3}, "TARGET_TYPE", context) == "cross"
    assert frames.enum_value({"TARGET_TYPE": "Ring"}, "TARGET_TYPE", context) == "ring"
    assert frames.enum_value({}, "ALTITUDE", context) == "auto"
    assert frames.enum_values({"EXPORTS": "odm,pix4d"}, "EXPORTS", context) == ["odm", "pix4d"]
    assert frames.enum_values({"EXPORTS": [2, "odm"]}, "EXPORTS", context) == ["pix4d", "odm"]
    assert frames.enum_values({}, "EXPORTS", context) == ["odm"]
    with pytest.raises(QgsProcessingException, match="ALTITUDE: 'sea' is not one of auto, relative, absolute"):
        frames.enum_value({"ALTITUDE": "sea"}, "ALTITUDE", context)
    with pytest.raises(QgsProcessingException, match="TARGET_TYPE: '11' is not one of"):
        frames.enum_value({"TARGET_TYPE": 11}, "TARGET_TYPE", context)
    ok, message = frames.checkParameterValues({"FRAMES": ["a.jpg"], "HEIGHTS": "geoid"}, context)
    assert not ok and message.startswith("HEIGHTS: 'geoid' is not one of undeclared, ellipsoidal, orthometric")


@pytest.mark.parametrize("word", ["ground control", "OpenDroneMap", "orthophoto", "Metashape", "Pix4D", "GCP"])
def test_toolbox_search_words_find_every_algorithm(gcp_provider, word):
    """The toolbox filter matches names and tags: each search word finds every algorithm and model."""
    for alg in gcp_provider.algorithms():
        assert word.lower() in [t.lower() for t in alg.tags()], alg.id()


def test_every_algorithm_has_its_own_icon(gcp_provider):
    import os
    import xml.etree.ElementTree as ET

    paths = {alg.id(): alg.svgIconPath() for alg in gcp_provider.algorithms()}
    assert len(set(paths.values())) == len(paths), paths
    for alg_id, path in paths.items():
        assert os.path.isfile(path) and ET.parse(path).getroot().tag.endswith("svg"), alg_id
    folder = os.path.dirname(next(iter(paths.values())))
    assert sum(os.path.getsize(os.path.join(folder, f)) for f in os.listdir(folder)) < 1_000_000


@pytest.mark.parametrize("alg_id", ["gcp:detecttargets", "gcp:detectframes", "gcp:exportmarkers", "gcp:accuracyreport"])
def test_help_lists_every_review_reason(gcp_provider, alg_id):
    from gcp_detect.gcp_plugin.records import REASONS
    from qgis.core import QgsApplication

    text = QgsApplication.processingRegistry().algorithmById(alg_id).shortHelpString()
    import html

    for code, meaning in REASONS.items():
        assert f"<b>{code}</b>: {html.escape(meaning)}" in text, code
    assert "residual_exceeds_budget" in text and len(REASONS) >= 15


@pytest.mark.parametrize("numpy_version, command", [
    ("1.24.2", 'python -m pip install "opencv-python-headless>=4.8,<4.11" "numpy==1.24.2"'),
    ("1.26.4", 'python -m pip install "opencv-python-headless>=4.8,<4.11" "numpy==1.26.4"'),
    ("2.2.6", 'python -m pip install "opencv-python-headless>=4.10,<5" "numpy==2.2.6"'),
    (None, 'python -m pip install "opencv-python-headless>=4.8,<4.11" "numpy<2"'),
])
def test_opencv_advice_keeps_the_numpy_of_qgis(numpy_version, command):
    from gcp_detect.processing.base import opencv_pip_command

    assert opencv_pip_command(numpy_version) == command


def test_missing_opencv_is_one_message_with_the_command(gcp_provider, monkeypatch):
    import sys

    import numpy
    from gcp_detect.processing.base import require_opencv
    from qgis.core import QgsProcessingException

    monkeypatch.setitem(sys.modules, "cv2", None)  # import cv2 now raises ImportError
    with pytest.raises(QgsProcessingException) as err:
        require_opencv()
    message = str(err.value)
    assert "apt install python3-opencv" in message and f'"numpy=={numpy.__version__}"' in message
    assert "opencv-python-headless" in message and "\n" not in message


LOAD_WITHOUT_OPENCV = """
import sys
sys.path.insert(0, sys.argv[1])
sys.modules["cv2"] = None  # import cv2 raises ImportError, as in a QGIS without OpenCV
from qgis.core import QgsApplication
app = QgsApplication([], False)
app.initQgis()
from gcp_detect.processing.provider import GcpProvider
provider = GcpProvider()
assert QgsApplication.processingRegistry().addProvider(provider)
print(len(provider.algorithms()), "cv2" in sys.modules and sys.modules["cv2"] is None)
"""


def test_the_plugin_loads_without_opencv_to_say_how_to_install_it(tmp_path):
    """QGIS does not bring OpenCV: the provider and every engine module it imports load without it
    (no module imports cv2 at its top; gcp_plugin.opencv defers it), and running an algorithm then
    says how to install it (see test_missing_opencv_is_one_message_with_the_command)."""
    import os
    import subprocess
    import sys

    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    script = tmp_path / "load.py"
    script.write_text(LOAD_WITHOUT_OPENCV, encoding="utf-8")
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    proc = subprocess.run([sys.executable, str(script), os.path.join(root, "build", "pkgroot")],
                          capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.split()[-2:] == [str(len(FROZEN_IDS | MODEL_IDS)), "True"]
