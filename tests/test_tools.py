"""The developer tools: string extraction (.ts), the plugin-repository package check, the Qt6 check."""

import importlib.util
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _tool(name):
    spec = importlib.util.spec_from_file_location(f"_tool_{name}", os.path.join(ROOT, "tools", f"{name}.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _messages(ts_path):
    root = ET.parse(ts_path).getroot()
    assert root.tag == "TS"
    return {ctx.findtext("name"): [m.findtext("source") for m in ctx.iter("message")] for ctx in root.iter("context")}


def test_extract_strings_writes_a_ts_with_names_help_and_options(tmp_path):
    out = tmp_path / "gcp_detect_en.ts"
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "extract_strings.py"), "-o", str(out)], check=True,
                   capture_output=True)
    msgs = _messages(out)
    # display names and groups (class attributes, inherited GROUP too), in GcpAlgorithm.tr's context
    assert "Detect GCP targets" in msgs["DetectTargetsAlgorithm"]
    assert "Detection" in msgs["DetectTargetsAlgorithm"]
    assert "Verify detection run" in msgs["VerifyRunAlgorithm"]
    assert "Quality control" in msgs["VerifyRunAlgorithm"]
    assert "Make target image" in msgs["MakeTargetAlgorithm"]
    assert any(s.startswith("Reads the audit JSON of a detection run") for s in msgs["VerifyRunAlgorithm"])  # HELP
    # parameter labels (self.tr) and help texts (second argument of self.add)
    assert "Residual budget (m)" in msgs["VerifyRunAlgorithm"]
    assert any(s.startswith("Which built-in target to draw: checkerboard") for s in msgs["MakeTargetAlgorithm"])
    assert any(s.startswith("The photogrammetry engine to write for: odm") for s in msgs["ExportMarkersAlgorithm"])
    # enum options are values (static strings, TARGET_TYPE=cross): never translated
    assert not {"odm", "cross", "checkerboard", "px", "auto"} & set(sum(msgs.values(), []))
    # module-level tr() of processing.base
    assert "an input raster layer could not be loaded" in msgs["GcpDetect"]
    # every message has a location and an unfinished translation
    for msg in ET.parse(out).getroot().iter("message"):
        assert msg.find("location") is not None and msg.find("translation").get("type") == "unfinished"


def test_extracted_contexts_are_the_runtime_contexts(gcp_provider):
    """GcpAlgorithm.tr translates in type(self).__name__: the .ts must use the same names."""
    msgs = _tool("extract_strings").extract()
    for alg in gcp_provider.algorithms():
        if alg.groupId() == "models":  # the shipped models: their names are the models' own
            continue
        context = type(alg).__name__
        assert context in msgs, context
        assert alg.displayName() in msgs[context]


def test_every_parameter_string_is_extracted_in_its_runtime_context(gcp_provider):
    """Each label and help text an algorithm shows, its outputs' too, is in the .ts under the context it is
    translated in at run time, also where it comes from a shared parameter group (processing/params.py)."""
    msgs = {ctx: set(texts) for ctx, texts in _tool("extract_strings").extract().items()}
    for alg in gcp_provider.algorithms():
        if alg.groupId() == "models":
            continue
        context = type(alg).__name__
        shown = [p.description() for p in alg.parameterDefinitions()] + [p.help() for p in alg.parameterDefinitions()]
        shown += [o.description() for o in alg.outputDefinitions()]
        missing = [text for text in shown if text and text not in msgs[context]]
        assert not missing, f"{alg.id()}: not extracted: {missing}"


def test_extractor_follows_mixins_and_help_attributes(tmp_path):
    """A string written in a mixin is collected for each algorithm inheriting it, never under the mixin's name;
    ``*_HELP`` and ``*_LABEL`` attributes are collected, an algorithm's own one instead of the inherited one."""
    (tmp_path / "base.py").write_text("class GcpAlgorithm(object):\n    GROUP = 'Detection'\n")
    (tmp_path / "groups.py").write_text(
        "class Group:\n"
        "    THING_HELP = 'shared help'\n"
        "    THING_LABEL = 'Shared label'\n"
        "    def add_group(self):\n"
        "        self.add(Param('THING', self.tr('Thing')), self.THING_HELP)\n")
    (tmp_path / "algs.py").write_text(
        "class One(Group, GcpAlgorithm):\n"
        "    NAME = 'One'\n"
        "class Two(Group, GcpAlgorithm):\n"
        "    NAME = 'Two'\n"
        "    THING_HELP = 'own help'\n")
    msgs = _tool("extract_strings").extract([str(tmp_path)])
    assert set(msgs) == {"One", "Two"}
    assert set(msgs["One"]) == {"One", "Detection", "Thing", "shared help", "Shared label"}
    assert set(msgs["Two"]) == {"Two", "Detection", "Thing", "own help", "Shared label"}


def test_repository_ts_is_current(tmp_path):
    """i18n/gcp_detect_en.ts is what `make translations` writes now (rerun it after changing strings)."""
    tool = _tool("extract_strings")
    out = tmp_path / "gcp_detect_en.ts"
    tool.write_ts(tool.extract(), str(out))
    committed = os.path.join(ROOT, "i18n", "gcp_detect_en.ts")
    assert _messages(committed) == _messages(out), "run `make translations`"


def test_translation_file_lookup(tmp_path):
    import gcp_detect.plugin as plugin

    (tmp_path / "gcp_detect_pt.qm").write_bytes(b"")
    assert plugin.translation_file("pt_BR", str(tmp_path)) == str(tmp_path / "gcp_detect_pt.qm")
    assert plugin.translation_file("de_DE", str(tmp_path)) is None
    assert plugin.translation_file("", str(tmp_path)) is None


def test_package_passes_the_plugin_repository_checks(tmp_path):
    zip_path = str(tmp_path / "gcp_detect.zip")
    _tool("package").build(zip_path)
    assert _tool("check_package").check_zip(zip_path, os.path.join(ROOT, "CHANGELOG.md")) == []


def test_package_check_refuses_a_bad_zip(tmp_path):
    bad = tmp_path / "bad.zip"
    with zipfile.ZipFile(bad, "w") as zf:
        zf.writestr("gcp_detect/metadata.txt", "[general]\nname=x\nversion=one\nicon=missing.svg\n")
        zf.writestr("gcp_detect/__init__.py", "")
        zf.writestr("gcp_detect/processing/__pycache__/x.cpython-311.pyc", b"")
        zf.writestr("other/readme.txt", "")
    assert "exactly one top folder" in " ".join(_tool("check_package").check_zip(str(bad)))
    with zipfile.ZipFile(bad, "w") as zf:
        zf.writestr("gcp_detect/metadata.txt", "[general]\nname=x\nversion=one\nicon=missing.svg\n")
        zf.writestr("gcp_detect/__init__.py", "")
        zf.writestr("gcp_detect/processing/__pycache__/x.cpython-311.pyc", b"")
    problems = " | ".join(_tool("check_package").check_zip(str(bad)))
    for expected in ("required field email", "required field about", "not a version number", "icon missing.svg",
                     "no licence file", "defines no classFactory", "must not be packaged"):
        assert expected in problems


@pytest.mark.parametrize("source, code", [
    ("from qgis.PyQt.QtCore import Qt\nx = Qt.AlignLeft\n", "QT6001"),
    ("from qgis.PyQt.QtCore import Qt\nx = Qt.Checked\n", "QT6001"),
    ("from qgis.PyQt.QtCore import QVariant\nt = QVariant.Double\n", "QT6002"),
])
def test_check_qt6_finds(tmp_path, source, code):
    path = tmp_path / "mod.py"
    path.write_text(source)
    check = _tool("check_qt6")
    problems = check.check_file(str(path), check._Introspector())
    assert [p[3].split()[0] for p in problems] == [code]


def test_check_qt6_accepts_scoped_enums_and_switched_qvariant(tmp_path):
    path = tmp_path / "mod.py"
    path.write_text(
        "from qgis.core import Qgis, QgsProcessing\nfrom qgis.PyQt.QtCore import Qt, QVariant\n"
        "a = Qt.AlignmentFlag.AlignLeft\nb = QgsProcessing.SourceType.TypeRaster\nc = QgsProcessing.TEMPORARY_OUTPUT\n"
        "if Qgis.QGIS_VERSION_INT < 33800:\n    t = QVariant.Type.Double\n")
    check = _tool("check_qt6")
    assert check.check_file(str(path), check._Introspector()) == []


def test_plugin_code_is_qt6_clean():
    check = _tool("check_qt6")
    intro = check._Introspector()
    assert [p for f in check._iter_files(check.DEFAULT_PATHS) for p in check.check_file(f, intro)] == []
