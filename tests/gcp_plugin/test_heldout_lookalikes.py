"""Look-alikes and shadows that held-out renders (seeds the ordinary-ground test does not use) got
past the checks, each rendered again with its known truth.

- A thinner white cross on a dark square (the built-in ``cross``) matched as a square with a cross:
  inside the target's size it differs only in its bars' width, and the tie rule "of near-equal
  scores the largest" (and growth past the outline) took it to a size where the pattern seems to
  stop. A square with a cross is not self-similar, so neither applies to it.
- Bowties (two dark triangles in a light square) matched as a checker inside them: both outline
  checks sat at their bars (extent 0.50-0.83, continuation 0.47-0.50); the checker's dividing
  lines going on past its outline (the bowtie's diagonals) are what the edges show.
- Shadow edges crossing a checker's dividing line at a shallow angle near the centre, and a pole's
  narrow shadow band next to it: centres validated 0.10-0.16 px off.
"""

import math
import os
import sys

import pytest
from gcp_detect.gcp_plugin import synthetic_ground as sg
from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales, run_detection
from gcp_detect.gcp_plugin.records import VALIDATED
from gcp_detect.gcp_plugin.synthetic import Shape
from gcp_detect.gcp_plugin.targets import builtin_template

sys.path.insert(0, os.path.dirname(__file__))
from test_ordinary_ground import _templates, check_ground_run  # noqa: E402  (the template sources a user has, the checks)


@pytest.mark.parametrize("kind, expected", [("checkerboard", True), ("cross_square", False), ("cross", False),
                                             ("ring", False), ("checkerboard_border", False)])
def test_only_a_checker_is_self_similar(kind, expected):
    from gcp_detect.gcp_plugin.scores import self_similar
    from gcp_detect.gcp_plugin.targets import render_target

    assert all(self_similar(render_target(kind, n)) == expected for n in (12, 16, 31, 64, 150))


def test_a_thinner_cross_in_a_larger_square_is_not_validated_as_a_square_with_a_cross(scenes):
    targets = [Shape("cross_square", 150.3, 150.6, 31.0, 2.0, levels=(30.0, 225.0)),
               Shape("cross_square", 600.2, 600.7, 29.0, 88.0, levels=(35.0, 230.0))]
    thin = [Shape("cross", 400.0, 150.0, 37.8, 74.9, levels=(69.5, 212.2)),
            Shape("cross", 150.0, 400.0, 43.5, 81.7, levels=(39.0, 216.1)),
            Shape("cross", 400.0, 400.0, 40.0, 3.0, levels=(40.0, 220.0)),
            Shape("cross", 620.0, 380.0, 42.0, 30.0, levels=(50.0, 210.0))]
    scene = scenes(768, 768, targets, thin, ground="grass", seed=1, noise_sigma=2.5, blur_sigma=0.8)
    result = run_detection([scene.path], [builtin_template("cross_square", 31)],
                           DetectParams(scales=parse_scales("0.6:1.6")), hash_inputs=False)
    validated = [r for r in result.records if r.status == VALIDATED]
    false = [r.pixel for r in validated if min(math.hypot(r.pixel[0] - s.x, r.pixel[1] - s.y) for s in thin) < 5]
    assert not false
    found = [min(math.hypot(r.pixel[0] - t.x, r.pixel[1] - t.y) for r in validated) for t in targets]
    assert max(found) < 0.05, found


@pytest.fixture(scope="module")
def preset(tmp_path_factory):
    folder = tmp_path_factory.mktemp("heldout")
    cache = {}

    def get(name, seed):
        if (name, seed) not in cache:
            scene = sg.scene_preset(name, size=2048, seed=seed)
            path = str(folder / f"{name}-{seed}.tif")
            scene.render(path)
            cache[name, seed] = (scene, path)
        return cache[name, seed]

    return get


@pytest.mark.parametrize("name, seed, source", [
    ("sand-any", 6, "built-in"),  # a bowtie of 28 px
    ("gravel-north-small", 7, "built-in"),  # a bowtie of 19 px
    ("sand-north", 4, "built-in"),  # a bowtie of 40 px
    ("sand-any", 6, "clean"),  # a pole's shadow band 1 px from the centre
    ("gravel-north", 7, "built-in"),  # a tree's shadow edge crossing a dividing line at 11 degrees
    ("asphalt-any", 6, "clean"),  # the same at 10 degrees
])
def test_held_out_look_alikes_and_shadows(preset, name, seed, source):
    scene, path = preset(name, seed)
    image, scales = _templates(scene, path)[source]
    check_ground_run(scene, path, image, scales)
