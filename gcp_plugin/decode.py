"""Image decoding shared by templates and raw frames: the file's bytes (any path, non-ASCII too), the
damage checks before OpenCV sees them, and OpenCV's decoding with its log silenced, so a bad file is
one message naming it (the CLI's one-line rule; no libpng complaint on QGIS's console)."""

import zlib
from contextlib import contextmanager
from typing import Optional, Type

import numpy as np

from .errors import GcpError, InputError
from .opencv import cv2


def read_bytes(path: str, what: str, error: Type[GcpError]) -> np.ndarray:
    """The bytes of ``path`` as a uint8 array (np.fromfile reads non-ASCII paths, unlike
    cv2.imread); ``error`` naming it and ``what`` it is when it cannot be read."""
    try:
        return np.fromfile(path, dtype=np.uint8)
    except OSError as exc:
        raise error(f"{path}: {what} cannot be read ({exc.strerror})") from None


def decode(raw: np.ndarray, flags: int) -> Optional[np.ndarray]:
    """cv2.imdecode of ``raw`` with OpenCV's log silenced (malformed input logs, and some
    decoders raise); None when it cannot be decoded."""
    if not raw.size:
        return None
    with quiet_opencv():
        try:
            return cv2.imdecode(raw, flags)
        except cv2.error:
            return None


def frame_grey(path: str, width: int, height: int) -> np.ndarray:
    """A raw frame's stored pixel grid as grey (EXIF orientation not applied): uint8 for 8-bit frames,
    float32 on the 0-255 scale for 16-bit ones; InputError if unreadable."""
    raw = read_bytes(path, "frame", InputError)
    problem = damaged(raw.tobytes()) if raw.size else "empty file"
    if problem:
        raise InputError(f"{path}: frame is truncated or corrupt ({problem})")
    img = decode(raw, cv2.IMREAD_GRAYSCALE | cv2.IMREAD_IGNORE_ORIENTATION | cv2.IMREAD_ANYDEPTH)
    if img is None or img.ndim != 2:
        raise InputError(f"{path}: frame pixels cannot be decoded")
    if img.shape != (height, width):
        raise InputError(f"{path}: decoded size {img.shape[1]}x{img.shape[0]} differs from the tags' {width}x{height}")
    if img.dtype == np.uint16:
        return (img.astype(np.float32) / 257.0)
    return img  # uint8: windows are converted to float32 when searched (a whole-frame copy costs more)


@contextmanager
def quiet_opencv():
    """OpenCV's log silenced for the duration (restored after)."""
    level = _log_level(0)
    try:
        yield
    finally:
        _log_level(level)


def _log_level(level: int) -> int:
    """Set OpenCV's log level and return the previous one: ``cv2.utils.logging.setLogLevel`` from
    OpenCV 4.11 (the top-level ``cv2.setLogLevel`` is gone there), ``cv2.setLogLevel`` before."""
    logging_mod = getattr(getattr(cv2, "utils", None), "logging", None)
    setter = getattr(logging_mod, "setLogLevel", None) or getattr(cv2, "setLogLevel", None)
    return setter(level) if setter is not None else level


_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_PNG_CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}  # colour type -> samples per pixel


def damaged(data: bytes) -> Optional[str]:
    """Why a PNG or JPEG file is truncated or corrupt, or None (other formats: None).

    libpng and libjpeg print their complaints straight to the process's stderr, which would
    break the one-message rule of the CLI and litter QGIS's console; a truncated JPEG even
    decodes "successfully" with a grey lower half. So these two formats are checked first:
    PNG chunk by chunk (lengths, CRCs, the zlib stream and each row's filter byte), JPEG for
    its end-of-image marker after the last scan.
    """
    if data.startswith(_PNG_SIGNATURE):
        pos, idat, ihdr = len(_PNG_SIGNATURE), [], None
        while True:
            if pos + 8 > len(data):
                return "truncated PNG: no IEND chunk"
            length = int.from_bytes(data[pos:pos + 4], "big")
            kind = data[pos + 4:pos + 8]
            end = pos + 12 + length
            if length > 0x7FFFFFFF or end > len(data):
                return f"truncated PNG: chunk {kind.decode('latin-1')!r} runs past the end of the file"
            body = data[pos + 8:pos + 8 + length]
            if zlib.crc32(kind + body) != int.from_bytes(data[end - 4:end], "big"):
                return f"corrupt PNG: CRC error in chunk {kind.decode('latin-1')!r}"
            if ihdr is None:
                if kind != b"IHDR" or length != 13:
                    return "corrupt PNG: no IHDR chunk first"
                ihdr = body
            elif kind == b"IDAT":
                idat.append(body)
            elif kind == b"IEND":
                break
            pos = end
        width, height = int.from_bytes(ihdr[0:4], "big"), int.from_bytes(ihdr[4:8], "big")
        depth, colour, interlace = ihdr[8], ihdr[9], ihdr[12]
        if not (width and height) or colour not in _PNG_CHANNELS or depth not in (1, 2, 4, 8, 16):
            return "corrupt PNG: invalid image header"
        row = (width * _PNG_CHANNELS[colour] * depth + 7) // 8 + 1  # one filter byte per row
        expected = row * height
        limit = 2 * expected + 64 if interlace else expected  # Adam7 passes add filter bytes
        inflate = zlib.decompressobj()
        try:
            pixels = inflate.decompress(b"".join(idat), limit + 1)
        except zlib.error as exc:
            return f"corrupt PNG: {exc}"
        if not inflate.eof or len(pixels) > limit:
            return "truncated PNG: image data ends early" if len(pixels) < expected else "corrupt PNG: too much image data"
        if not interlace and (len(pixels) != expected or max(pixels[::row], default=0) > 4):
            return "corrupt PNG: image data does not match its header"
        return None
    if data.startswith(b"\xff\xd8\xff"):
        if data.rfind(b"\xff\xd9") < max(0, data.rfind(b"\xff\xda")):
            return "truncated JPEG: no end-of-image marker after the image data"
    return None


