"""The engine as its own package (pyproject.toml): every module in the wheel, every dependency declared."""

import ast
import os
import shutil
import subprocess
import sys
import zipfile

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ENGINE = os.path.join(ROOT, "gcp_plugin")
# import name -> distribution, for what the engine imports. Optional: Dask (the scheduler backend says how to
# install it) and GDAL's Python bindings (AOIs other than GeoJSON; without them one message says so).
DISTRIBUTIONS = {"numpy": "numpy", "rasterio": "rasterio", "pyproj": "pyproj", "cv2": "opencv-python-headless",
                 "scipy": "scipy", "PIL": "Pillow"}
OPTIONAL = {"dask", "distributed", "osgeo"}


def _modules():
    for folder, dirs, files in os.walk(ENGINE):
        dirs[:] = [d for d in dirs if d != "__pycache__"]
        for name in files:
            if name.endswith(".py"):
                yield os.path.relpath(os.path.join(folder, name), ROOT).replace(os.sep, "/")


def _third_party_imports():
    found = set()
    for rel in _modules():
        with open(os.path.join(ROOT, rel), encoding="utf-8") as fh:
            tree = ast.parse(fh.read())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                found.update(a.name.split(".")[0] for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                found.add(node.module.split(".")[0])
    return {m for m in found if m not in sys.stdlib_module_names}


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """A wheel built from a copy of the engine's files (the work tree gets no build folders)."""
    src = tmp_path_factory.mktemp("engine")
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(os.path.join(ROOT, name), src / name)
    shutil.copytree(ENGINE, src / "gcp_plugin", ignore=shutil.ignore_patterns("__pycache__"))
    out = tmp_path_factory.mktemp("wheel")
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                           "-w", str(out), str(src)], capture_output=True, text=True, timeout=300)
    if proc.returncode != 0 and "No module named" in proc.stderr and "setuptools" in proc.stderr:
        pytest.skip("setuptools is not installed here")
    assert proc.returncode == 0, proc.stderr[-2000:]
    (path,) = out.glob("gcp_plugin-*.whl")
    return zipfile.ZipFile(path)


def test_the_wheel_holds_every_engine_module(wheel):
    names = set(wheel.namelist())
    missing = sorted(set(_modules()) - names)
    assert not missing, f"modules the installed engine would lack: {missing}"
    assert "gcp_plugin/frames/run.py" in names  # the subpackages too


def test_every_library_the_engine_imports_is_declared(wheel):
    (meta,) = [n for n in wheel.namelist() if n.endswith(".dist-info/METADATA")]
    declared = {line.split(":", 1)[1].strip().split(" ")[0].split(">")[0].split("<")[0].split("=")[0].split(";")[0]
                for line in wheel.read(meta).decode().splitlines() if line.startswith("Requires-Dist:")}
    imported = _third_party_imports() - OPTIONAL
    unknown = sorted(imported - set(DISTRIBUTIONS))
    assert not unknown, f"the engine imports {unknown}: declare them in pyproject.toml and here"
    undeclared = sorted(DISTRIBUTIONS[m] for m in imported if DISTRIBUTIONS[m] not in declared)
    assert not undeclared, f"imported but not in pyproject.toml's dependencies: {undeclared}"
