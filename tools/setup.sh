#!/usr/bin/env bash
# One-time, idempotent set-up on Debian 12: system packages (QGIS and the geo stack that shares
# its GDAL and PROJ; xvfb for tools/review_desktop.py, the review panel in the QGIS desktop), then .venv
# with system site packages and the pinned pip packages.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(qgis python3-qgis qgis-providers python3-rasterio python3-pyproj python3-gdal
              python3-venv python3-opencv python3-scipy python3-pil xvfb)
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install ${missing[*]}" >&2; exit 1; }
    SUDO=sudo
  fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q "${missing[@]}"
fi

if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv (system site packages)"
  /usr/bin/python3 -m venv --system-site-packages .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -c constraints.txt -r requirements-dev.txt
.venv/bin/python - <<'PY'
import cv2, numpy, pyproj, rasterio
from qgis.core import Qgis
assert numpy.__version__.startswith("1."), f"numpy {numpy.__version__}: numpy 2 breaks the system rasterio"
print(f"setup: QGIS {Qgis.QGIS_VERSION}, GDAL {rasterio.__gdal_version__}, PROJ {pyproj.proj_version_str}, "
      f"rasterio {rasterio.__version__}, pyproj {pyproj.__version__}, OpenCV {cv2.__version__}, numpy {numpy.__version__}")
PY
