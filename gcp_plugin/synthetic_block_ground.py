"""The ground of a rendered block without poses: hashed lattice noise at several scales, grass
blades, grain and tufts sized from the target, soft shadows, and the frame renderer over it
(:func:`render_frame`, on :func:`synthetic_frames.render`'s camera model). Deterministic from the seed."""

import math
from dataclasses import dataclass
from typing import Tuple

import numpy as np

from . import synthetic_frames as sf
from .opencv import cv2
from .synthetic_fields import lattice_uniform, smoothstep

F32 = np.float32


# --------------------------------------------------------------------------------- the ground

def value_noise(x: np.ndarray, y: np.ndarray, cell: float, seed: int) -> np.ndarray:
    """Smooth lattice noise in -0.5..0.5 with features of about ``cell`` (same unit as x, y; keep them
    within a few km of 0: float32)."""
    gx, gy = np.asarray(x, F32) * F32(1.0 / cell), np.asarray(y, F32) * F32(1.0 / cell)
    fx0, fy0 = np.floor(gx), np.floor(gy)
    fx, fy = gx - fx0, gy - fy0
    fx, fy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
    ix, iy = fx0.astype(np.int32).view(np.uint32), fy0.astype(np.int32).view(np.uint32)
    one = np.uint32(1)
    with np.errstate(over="ignore"):
        a, b = lattice_uniform(ix, iy, seed), lattice_uniform(ix + one, iy, seed)
        c, d = lattice_uniform(ix, iy + one, seed), lattice_uniform(ix + one, iy + one, seed)
    return (a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy - F32(0.5)


@dataclass(frozen=True)
class Texture:
    """The ground of a block, in metres: ``kind`` "grass" or "clean", its grain sized from the targets."""

    kind: str = "grass"
    target_m: float = 1.0
    seed: int = 0
    origin: Tuple[float, float] = (0.0, 0.0)  # subtracted from the coordinates (small lattice indices)
    blade_deg: float = 30.0

    def value(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Grey level of the bare ground (no shapes, no shadows) at (x, y)."""
        lx, ly = (x - self.origin[0]).astype(F32), (y - self.origin[1]).astype(F32)
        s, sd = self.target_m, self.seed * 31 + 7
        out = F32(118.0) + 18.0 * value_noise(lx, ly, 15.0, sd) + 14.0 * value_noise(lx, ly, 5.0, sd + 1) \
            + 12.0 * value_noise(lx, ly, 1.8, sd + 2)
        if self.kind == "clean":
            return out
        out = out + 10.0 * value_noise(lx, ly, 0.6 * s, sd + 3)
        # grass: blades (noise stretched along two directions, mixed in patches), grain, tufts at the targets' scale
        blades = F32(0.0)
        mix = smoothstep(value_noise(lx, ly, 3.0, sd + 4) * 3.0 + 0.5)
        for k, ang in enumerate((self.blade_deg, self.blade_deg + 70.0)):
            a = math.radians(ang)
            u, v = math.cos(a) * lx + math.sin(a) * ly, -math.sin(a) * lx + math.cos(a) * ly
            b = value_noise(u, v * 5.0, 0.2 * s, sd + 5 + k)
            blades = blades + b * (mix if k == 0 else 1 - mix)
        grain = value_noise(lx, ly, 0.035 * s, sd + 7)
        clump = value_noise(lx, ly, 0.35 * s, sd + 8) + 0.6 * value_noise(lx, ly, 0.8 * s, sd + 9)
        out = out + 22.0 * blades + 14.0 * grain - 26.0 * smoothstep((clump - 0.08) / 0.22) + 20.0 * smoothstep((-clump - 0.15) / 0.2)
        return out

    def shade(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Factor of the light at (x, y): soft shadows of trees and bushes over about a tenth of the ground."""
        if self.kind == "clean":
            return np.ones(np.shape(x), F32)
        lx, ly = (x - self.origin[0]).astype(F32), (y - self.origin[1]).astype(F32)
        sd = self.seed * 31 + 20
        m = value_noise(lx, ly, 9.0, sd) + 0.45 * value_noise(lx, ly, 2.5, sd + 1) + 0.15 * value_noise(lx, ly, 0.5, sd + 2)
        return F32(1.0) - F32(0.5) * smoothstep((m - 0.22) / 0.05)


def ground_value(scene: sf.Scene, texture: Texture, x: np.ndarray, y: np.ndarray, shapes: bool = True) -> np.ndarray:
    """Grey level at ground (x, y) metres: the texture, the scene's shapes on it, the shadows over both."""
    out = texture.value(x, y).astype(np.float64)
    if shapes:
        sf.paint_shapes(scene, x, y, out)
    return out * texture.shade(x, y)


def render_frame(scene: sf.Scene, texture: Texture, pose: sf.TruePose, supersample: int = 1, target_supersample: int = 8,
                 blur_sigma: float = 0.7, noise_sigma: float = 2.0, noise_seed: int = 0) -> np.ndarray:
    """The frame as a float grey image (rows, cols), 0-255: :func:`synthetic_frames.render` on ``texture``."""
    yaw = sf.grid_yaw(scene.crs, pose.x, pose.y, pose.yaw_deg)
    right, down, forward = sf.look_vectors(yaw, pose.pitch_deg, pose.roll_deg)
    centre = np.array([pose.x, pose.y, pose.z])
    w, h, f = pose.width, pose.height, pose.focal_px

    def sample(u: np.ndarray, v: np.ndarray, shapes: bool = True) -> np.ndarray:
        d = forward[None, :] + ((u - w / 2.0) / f)[:, None] * right[None, :] + ((v - h / 2.0) / f)[:, None] * down[None, :]
        t = (scene.ground_z - centre[2]) / d[:, 2]
        gx, gy = centre[0] + t * d[:, 0], centre[1] + t * d[:, 1]
        return np.where(t > 0, ground_value(scene, texture, gx, gy, shapes), 0.0)

    img = np.empty((h, w), np.float32)
    sf.supersampled(img, lambda u, v: sample(u, v, shapes=False), 0, w, 0, h, supersample, 400000)
    # the shapes again with fine supersampling: exact anti-aliased edges and centres
    for s in scene.shapes:
        ss = target_supersample if s.kind not in sf.DISTRACTORS else max(2, target_supersample // 2)
        r = sf.reach(s)
        corners = np.array([[s.x + dx * r, s.y + dy * r, scene.ground_z] for dx in (-1, 1) for dy in (-1, 1)])
        uv = sf.project(pose, yaw, corners)
        if not np.isfinite(uv).all():
            continue
        x0, y0 = int(max(0, math.floor(uv[:, 0].min()) - 1)), int(max(0, math.floor(uv[:, 1].min()) - 1))
        x1, y1 = int(min(w, math.ceil(uv[:, 0].max()) + 1)), int(min(h, math.ceil(uv[:, 1].max()) + 1))
        if x0 >= x1 or y0 >= y1:
            continue
        sf.supersampled(img, sample, x0, x1, y0, y1, ss, 200000)  # bounded memory for big targets
    if blur_sigma > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur_sigma)
    if noise_sigma > 0:
        img = img + np.random.default_rng((scene.seed, noise_seed, 7)).normal(0.0, noise_sigma, img.shape).astype(F32)
    return np.clip(img, 0, 255)
