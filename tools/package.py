"""Build dist/gcp_detect.zip: the plugin under one top folder ``gcp_detect/``, no tests or dev files.

What goes in is an explicit list, so a stray file in the work tree never ships.
"""

import os
import sys
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOP = "gcp_detect"
FILES = ["metadata.txt", "__init__.py", "plugin.py", "LICENSE", "README.md", "CHANGELOG.md"]
FOLDERS = ["gcp_plugin", "processing", "review", "resources", "i18n"]  # i18n: .ts sources and any compiled .qm
SKIP_DIRS = {"__pycache__"}
SKIP_SUFFIXES = (".pyc", ".pyo", ".orig", ".rej", ".swp")


def members():
    yield from FILES
    for folder in FOLDERS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(ROOT, folder)):
            dirnames[:] = sorted(d for d in dirnames if d not in SKIP_DIRS and not d.startswith("."))
            for f in sorted(filenames):
                if f.startswith(".") or f.endswith(SKIP_SUFFIXES):
                    continue
                yield os.path.relpath(os.path.join(dirpath, f), ROOT)


def build(out: str) -> str:
    os.makedirs(os.path.dirname(out), exist_ok=True)
    tmp = out + ".part"
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zf:
        for rel in members():
            src = os.path.join(ROOT, rel)
            info = zipfile.ZipInfo(f"{TOP}/{rel}", date_time=(2020, 1, 1, 0, 0, 0))  # reproducible zip
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            with open(src, "rb") as fh:
                zf.writestr(info, fh.read())
    os.replace(tmp, out)
    return out


if __name__ == "__main__":
    print(build(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "dist", f"{TOP}.zip")))
