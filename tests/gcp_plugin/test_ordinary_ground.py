"""Detection on ordinary ground, end to end, with default settings except SCALES.

Preset scenes of gcp_plugin.synthetic_ground (textured ground at the targets' scale, look-alikes,
cast shadows, blur, noise, JPEG) searched with the three template sources a user has: the built-in
target, a clean crop of the target on a flat margin and a crop cut from the image with ground
around it, a few px off-centre. What the issue asks of every run: every target without a shadow
validated, no false marker, centres within 0.05 px RMSE; a shadow-crossed target validated only
with its centre within 0.1 px (otherwise in review or missed). The share of shadow-crossed
targets validated is a benchmark figure (benchmarks/accuracy.py --only ground), not asserted here.
"""

import math
import zlib

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_ground as sg
from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales, run_detection
from gcp_detect.gcp_plugin.records import VALIDATED
from gcp_detect.gcp_plugin.targets import make_template, render_target

SIZE = 2048


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    folder = tmp_path_factory.mktemp("ground")
    cache = {}

    def get(name):
        if name not in cache:
            scene = sg.scene_preset(name, size=SIZE, seed=3)
            path = str(folder / f"{name}.tif")
            scene.render(path)
            cache[name] = (scene, path)
        return cache[name]

    return get


def _templates(scene, path):
    mid = scene.mid_size_px
    builtin = render_target("checkerboard" if scene.kind == "checker" else scene.kind, int(round(mid)))
    clean = sg.clean_template(mid, mid * scene.plate_ratio, scene.kind, margin=1.5, margin_level=128.0)
    pick = next(t for t, tr in zip(scene.targets, scene.truth) if not tr.shadowed)
    cut = sg.random_cut(path, pick, seed=zlib.crc32(scene.name.encode()) % 1000)
    return {"built-in": (builtin, _scales(scene, mid)), "clean": (clean, _scales(scene, mid)),
            "cut": (cut.image, _scales(scene, pick.size))}


def _scales(scene, mid):
    """SCALES as a user sets them around the target the template holds: 0.6:1.6, wider if needed."""
    lo, hi = scene.size_band_px
    return f"{min(0.6, math.floor(20 * 0.95 * lo / mid) / 20):g}:{max(1.6, math.ceil(20 * 1.05 * hi / mid) / 20):g}"


@pytest.mark.parametrize("name", ["grass-any-shadow", "sand-north", "gravel-north-small"])
@pytest.mark.parametrize("source", ["built-in", "clean", "cut"])
def test_ordinary_ground_validates_every_clear_target_and_nothing_false(rendered, name, source):
    scene, path = rendered(name)
    image, scales = _templates(scene, path)[source]
    check_ground_run(scene, path, image, scales)


def check_ground_run(scene, path, image, scales) -> None:
    """Run the engine on one rendered scene with one template and check what the issue asks: no false
    marker, one marker per target, every clear target validated within 0.05 px RMSE, a shadow-crossed
    target validated only with its centre within 0.1 px."""
    result = run_detection([path], [make_template("target", image)], DetectParams(scales=parse_scales(scales)),
                           hash_inputs=False)
    truth = scene.centres
    validated = [r for r in result.records if r.status == VALIDATED]
    d = np.array([np.hypot(truth[:, 0] - r.pixel[0], truth[:, 1] - r.pixel[1]) for r in validated]).reshape(-1, len(truth))
    nearest, which = d.min(axis=1), d.argmin(axis=1)
    assert (nearest <= 3.0).all(), [validated[i].pixel for i in np.nonzero(nearest > 3.0)[0]]  # no false marker
    assert len(set(which.tolist())) == len(which)  # one marker per target
    clear = ~scene.shadowed
    found = {int(j): float(e) for j, e in zip(which, nearest)}
    missing = [j for j in np.nonzero(clear)[0] if j not in found]
    assert not missing, [(j, round(float(scene.targets[j].size), 1)) for j in missing]
    errors = np.array([found[j] for j in np.nonzero(clear)[0]])
    assert math.sqrt(float(np.mean(errors ** 2))) <= 0.05
    off = {j: round(e, 3) for j, e in found.items() if scene.shadowed[j] and e > 0.1}
    assert not off, off  # a shadow-crossed target validated only with a good centre
