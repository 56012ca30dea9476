"""FramesParams.check refuses every bad value, including those of the search each window gets."""

import pytest
from gcp_detect.gcp_plugin.errors import InputError
from gcp_detect.gcp_plugin.frames import FramesParams


@pytest.mark.parametrize("change, words", [
    ({"k_sigma": -0.5}, "k_sigma must be between 0 and 10"),
    ({"k_sigma": 11.0}, "k_sigma must be between 0 and 10"),
    ({"max_candidates_per_window": 0}, "max_candidates_per_window must be at least 1"),
])
def test_bad_search_values_are_refused(change, words):
    with pytest.raises(InputError, match=words):
        FramesParams(**change).check()


def test_the_search_parameters_of_each_window_are_the_checked_ones(monkeypatch):
    """check() checks the DetectParams the windows are searched with (the same object the jobs build)."""
    from gcp_detect.gcp_plugin import pipeline

    seen = []
    real = pipeline.DetectParams.check

    def spy(self):
        seen.append(self)
        real(self)

    monkeypatch.setattr(pipeline.DetectParams, "check", spy)
    p = FramesParams(k_sigma=2.5, max_candidates_per_window=7, min_threshold=0.8, rotation=False)
    p.check()
    assert len(seen) == 1
    assert seen[0] == p.detect_params()
    assert (seen[0].k_sigma, seen[0].max_candidates_per_tile, seen[0].min_threshold, seen[0].rotation) == \
        (2.5, 7, 0.8, False)
