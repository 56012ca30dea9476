"""gcp:maketarget — render a built-in target to an image file, for printing and as a template."""

import struct
import zlib

import numpy as np
from qgis.core import (
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
)

from ..gcp_plugin.atomic import atomic_open
from ..gcp_plugin.opencv import cv2
from ..gcp_plugin.targets import BUILTIN_TARGETS, LIGHT_LEVEL, render_target
from .base import (
    NUMBER_DOUBLE,
    NUMBER_INTEGER,
    GcpAlgorithm,
    engine_errors,
    enum_parameter,
    make_folders,
    require_opencv,
)
from .params import DEFAULT_TARGET_TYPE

TARGET_TYPES = list(BUILTIN_TARGETS)  # coded markers are drawn by OpenCV's own tools
PRINT_UNITS = {"mm": 25.4, "cm": 2.54, "in": 1.0}  # per inch


def print_pixels(size: float, unit: str, dpi: float) -> int:
    """A printed length (``unit`` mm, cm or in) at ``dpi`` dots per inch, in whole pixels."""
    return int(round(size / PRINT_UNITS[unit] * dpi))


def png_with_dpi(data: bytes, dpi: float) -> bytes:
    """A PNG with one pHYs chunk (pixels per metre) right after IHDR, so that a printer or layout program
    prints it at ``dpi``; a pHYs chunk the encoder wrote is replaced."""
    ppm = int(round(dpi / 0.0254))
    body = b"pHYs" + struct.pack(">IIB", ppm, ppm, 1)
    phys = struct.pack(">I", 9) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)
    out, at = [data[:8]], 8  # the signature, then chunks: length, type, data, CRC
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        kind, end = data[at + 4:at + 8], at + 12 + length
        if kind != b"pHYs":
            out.append(data[at:end])
        if kind == b"IHDR":
            out.append(phys)
        at = end
    return b"".join(out)


class MakeTargetAlgorithm(GcpAlgorithm):
    ALG_ID = "maketarget"
    NAME = "Make target image"
    GROUP = "Targets"
    GROUP_ID = "targets"
    ICON = "maketarget.svg"
    TAGS = ("print", "template", "dpi")
    LEGACY_ENUMS = {"TARGET_TYPE": ("checkerboard", "checkerboard_border", "cross_square", "cross", "ring")}
    HELP = (
        "Renders one of the built-in GCP targets as an 8-bit grey image: to print and lay out in the field, "
        "or to use as the TEMPLATE of Detect GCP targets. The target centre is the image centre.<br><br>"
        "Size it in pixels (SIZE_PX, MARGIN_PX), or as printed: PRINT_SIZE and PRINT_MARGIN in PRINT_UNIT (mm, cm, "
        "in) at DPI dots per inch give the pixels (e.g. 600 mm at 300 DPI: 7087 px). The DPI is written into the "
        "PNG (pHYs) or TIFF (resolution tags), so the image prints at its size."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS's name)
        self.add(
            enum_parameter("TARGET_TYPE", self.tr("Target type"), TARGET_TYPES, DEFAULT_TARGET_TYPE),
            "Which built-in target to draw: checkerboard (2x2, dark top-left), checkerboard_border (inside a light "
            "border), cross_square (black square, white cross), cross (white cross on dark ground), ring (bull's-eye).",
        )
        self.add(
            QgsProcessingParameterNumber("SIZE_PX", self.tr("Target side (px)"), NUMBER_INTEGER, 512,
                                         minValue=8, maxValue=20000),
            "Side of the target in pixels; a print size below wins over it.",
        )
        self.add(
            QgsProcessingParameterNumber("MARGIN_PX", self.tr("Light margin (px)"), NUMBER_INTEGER, 0,
                                         minValue=0, maxValue=20000),
            "Light margin drawn around the target on every side; a print margin below wins over it.",
        )
        self.add(
            QgsProcessingParameterNumber("PRINT_SIZE", self.tr("Printed target side"), NUMBER_DOUBLE, optional=True,
                                         minValue=0.0),
            "Side of the target as printed, in the print unit; with the DPI it gives the side in pixels.",
        )
        self.add(
            QgsProcessingParameterNumber("PRINT_MARGIN", self.tr("Printed light margin"), NUMBER_DOUBLE,
                                         optional=True, minValue=0.0),
            "Light margin as printed, in the print unit, on every side.",
        )
        self.add(enum_parameter("PRINT_UNIT", self.tr("Print unit"), list(PRINT_UNITS), "mm"),
                 "Unit of the print size and margin: mm, cm or in.")
        self.add(
            QgsProcessingParameterNumber("DPI", self.tr("Print resolution (DPI)"), NUMBER_DOUBLE, 300.0,
                                         minValue=1.0, maxValue=10000.0),
            "Dots per inch of the print: turns the print size into pixels, and is written into the image.",
        )
        self.add(
            QgsProcessingParameterFileDestination("OUTPUT", self.tr("Target image"),
                                                  self.tr("PNG (*.png);;TIFF (*.tif *.tiff)")),
            "The image file to write (PNG or TIFF); its folder is created when missing.",
        )
        self.addOutput(QgsProcessingOutputNumber("SIZE_PX_USED", self.tr("Target side written (px)")))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        require_opencv()

        kind = self.enum_value(parameters, "TARGET_TYPE", context)
        unit = self.enum_value(parameters, "PRINT_UNIT", context)
        dpi = self.parameterAsDouble(parameters, "DPI", context)
        size = self.parameterAsInt(parameters, "SIZE_PX", context)
        margin = self.parameterAsInt(parameters, "MARGIN_PX", context)
        if parameters.get("PRINT_SIZE") not in (None, ""):
            size = print_pixels(self.parameterAsDouble(parameters, "PRINT_SIZE", context), unit, dpi)
            if not 8 <= size <= 20000:
                raise QgsProcessingException(self.tr(
                    "PRINT_SIZE at {dpi:g} DPI is {size} px; choose a size or DPI giving 8 to 20000 px").format(
                    dpi=dpi, size=size))
        if parameters.get("PRINT_MARGIN") not in (None, ""):
            margin = print_pixels(self.parameterAsDouble(parameters, "PRINT_MARGIN", context), unit, dpi)
        out = self.parameterAsFileOutput(parameters, "OUTPUT", context)
        img = render_target(kind, size)
        if margin:
            img = np.pad(img, margin, constant_values=LIGHT_LEVEL)
        tiff = out.lower().endswith((".tif", ".tiff"))
        grey = np.clip(np.round(img), 0, 255).astype(np.uint8)
        if tiff:
            dots = int(round(dpi))
            ok, buf = cv2.imencode(".tif", grey, [cv2.IMWRITE_TIFF_RESUNIT, 2, cv2.IMWRITE_TIFF_XDPI, dots,
                                                  cv2.IMWRITE_TIFF_YDPI, dots])
        else:
            ok, buf = cv2.imencode(".png", grey)
        if not ok:
            raise QgsProcessingException(self.tr("{path}: the image could not be encoded").format(path=out))
        data = buf.tobytes() if tiff else png_with_dpi(buf.tobytes(), dpi)
        make_folders(out)
        with engine_errors(), atomic_open(out, "wb") as fh:
            fh.write(data)
        printed = (size / dpi) * PRINT_UNITS[unit]
        feedback.pushInfo(self.tr("{kind}, {size} px ({printed:.1f} {unit} at {dpi:g} DPI), written to {path}").format(
            kind=kind, size=size, printed=printed, unit=unit, dpi=dpi, path=out))
        return {"OUTPUT": out, "SIZE_PX_USED": size}
