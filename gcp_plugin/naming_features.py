"""A frame's SIFT features for the links between frames (:mod:`naming_block`).

:func:`sift_features` finds them on a grey image of the frame at any resolution, reduced to a
longest side of ``BlockParams.max_side``; :class:`Features` holds them as plain numpy arrays (never
``cv2.KeyPoint``), so they pickle: a frame job (:func:`frames.posefree.posefree_job`, in a thread,
a worker process or on a Dask worker) finds them beside its search, and the naming takes them as
they are (:func:`frame_features`) instead of finding them again, one frame after the other. They
remember the parameters they were found with (:func:`feature_key`): features of other parameters
are found again from the frame's image. SIFT is deterministic, whatever OpenCV's thread count.

Keypoints are converted once from OpenCV's index convention to the engine's (pixel centres at
+0.5) by :func:`keypoint_to_engine`.
"""

from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from .opencv import cv2


def keypoint_to_engine(pt: Tuple[float, float], factor: float) -> Tuple[float, float]:
    """OpenCV index coordinates (pixel centres at integers) on an image reduced by ``factor`` ->
    engine coordinates (corner at 0, centres at +0.5) in full-resolution px."""
    return (pt[0] + 0.5) * factor, (pt[1] + 0.5) * factor


def feature_key(p) -> Tuple[int, int, int]:
    """What of the block parameters ``p`` (a :class:`naming_block.BlockParams`) the features depend on."""
    return (int(p.max_side), int(p.n_features), int(p.probe_features))


@dataclass
class Features:
    pts: np.ndarray  # (k, 2) full-resolution engine px
    desc: Optional[np.ndarray]
    factor: float  # full px per px of the image the features were found on
    probe: Optional[np.ndarray] = None  # descriptors of the strongest features (candidate pairs)
    probe_pts: Optional[np.ndarray] = None  # their points, px of the reduced image
    key: Optional[Tuple[int, int, int]] = None  # feature_key of the parameters they were found with


def sift_features(grey: Optional[np.ndarray], size: Tuple[int, int], p) -> Features:
    """SIFT features of a frame of full-resolution ``size`` (width, height) on its uint8 ``grey``
    image (any resolution; reduced to ``p.max_side``), with the block parameters ``p``."""
    key = feature_key(p)
    if grey is None:
        return Features(np.zeros((0, 2)), None, 1.0, key=key)
    factor = size[0] / float(grey.shape[1])
    longest = max(grey.shape[:2])
    if longest > p.max_side:
        r = p.max_side / float(longest)
        grey = cv2.resize(grey, (max(1, round(grey.shape[1] * r)), max(1, round(grey.shape[0] * r))), interpolation=cv2.INTER_AREA)
        factor = size[0] / float(grey.shape[1])
    kps, desc = cv2.SIFT_create(nfeatures=p.n_features).detectAndCompute(grey, None)
    pts = np.array([keypoint_to_engine(k.pt, factor) for k in kps], dtype=np.float64).reshape(-1, 2)
    strongest = sorted(range(len(kps)), key=lambda i: (-kps[i].response, i))[: p.probe_features]
    if desc is None or not strongest:
        return Features(pts, desc, factor, key=key)
    probe_pts = np.array([kps[i].pt for i in strongest], dtype=np.float32)
    return Features(pts, desc, factor, desc[strongest], probe_pts, key)


def frame_features(frame, p) -> Features:
    """The features of ``frame`` (a :class:`naming_block.BlockFrame`): those it carries when they were
    found with the parameters ``p``, else found on its grey image now."""
    got = frame.features
    if got is not None and got.key == feature_key(p):
        return got
    if got is not None and frame.grey is None:
        raise ValueError(f"{frame.key}: its features were found with other parameters ({got.key}, not "
                         f"{feature_key(p)}) and it has no image to find them again")
    return sift_features(frame.grey, frame.size, p)
