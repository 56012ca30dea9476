"""The review reasons in plain words, for the review panel, the attribute forms and the map tips.

Keyed by the engine's one list of reason codes (:data:`gcp_plugin.records.REASONS`); a test keeps the
two in step. Each entry is a short title (the value map of the ``reason`` field) and a sentence that
says what the operator should look at.
"""

from ..gcp_plugin.records import REASONS
from ..processing.base import tr


def reason_texts() -> dict:
    """{reason code: (title, what to check)}, translated for the user's locale."""
    return {
        "no_georeference": (
            tr("Raster without georeference"),
            tr("The raster has no CRS or no geotransform, so the target has a pixel position only. Georeference the "
               "raster (or use its frames workflow) before this marker can be control.")),
        "nodata": (
            tr("Target touches empty pixels"),
            tr("Part of the target lies on nodata or masked pixels (the edge of the mosaic, a hole). Accept only if "
               "the visible part shows the centre clearly.")),
        "out_of_crs_area": (
            tr("Outside the CRS's area of use"),
            tr("The marker lies outside the area the target CRS is defined for; its coordinates may be distorted. "
               "Check the CRS of the run.")),
        "outside_aoi": (
            tr("Outside the area of interest"),
            tr("The marker lies outside the area of interest given to the run. Accept it only if the area was "
               "drawn too tight.")),
        "low_confidence": (
            tr("Weak or uncertain match"),
            tr("The image matches the target only weakly, or the centre is uncertain or lopsided. Look at the "
               "chip: is it a target, and is the cross on its centre?")),
        "ambiguous": (
            tr("Could be another target type"),
            tr("Another target type fits this place almost as well. Check that it is a control target and that "
               "the centre is right.")),
        "duplicate": (
            tr("Second hit on one target"),
            tr("Another detection of the same target in the same image is the better one. Usually reject this "
               "one.")),
        "unmatched_detection": (
            tr("No surveyed point nearby"),
            tr("No surveyed GCP lies within the match radius (or the code names no surveyed point). A target that "
               "was not surveyed, or a look-alike: usually reject.")),
        "code_far_from_survey": (
            tr("Code names a distant GCP"),
            tr("The coded target's ID names a surveyed point farther away than the match radius. Check the code "
               "and the survey.")),
        "ambiguous_match": (
            tr("Identity uncertain"),
            tr("Another detection or surveyed point is almost as close (frames without pose: another layout of the "
               "survey fits almost as well), so which GCP this is is uncertain. Check the GCP name (the candidates "
               "are listed) before accepting.")),
        "residual_exceeds_budget": (
            tr("Too far from its surveyed point"),
            tr("The detected centre is farther from its surveyed point than the residual budget allows. Check "
               "the centre on the chip (move it if needed), then the survey.")),
        "frame_fit_outlier": (
            tr("Disagrees with the frame's other GCPs"),
            tr("This observation does not fit the shift the frame's other observations agree on. Check that the "
               "right target was found in this frame.")),
        "inconsistent_across_frames": (
            tr("Looks different in other frames"),
            tr("The target's size or orientation on the ground differs from its other frames: perhaps another "
               "object. Compare with the chips of the same GCP.")),
        "unassigned_detection": (
            tr("Target not predicted here"),
            tr("A target was found in this frame where no surveyed GCP is predicted. Name it (gcp_name and its "
               "survey) and accept, or reject it.")),
        "unconfirmed_observation": (
            tr("Seen once, nothing to check it"),
            tr("The only observation of this GCP in any frame, and alone in its frame: nothing confirms it. "
               "Accept only if the chip clearly shows the right target.")),
        "not_enough_geometry": (
            tr("Too few targets to name it"),
            tr("This frame has no pose, and it and the frames it overlaps show too few targets (or targets in a "
               "line) to tell which GCP this is by their layout. Name it from the candidates (or by eye), then "
               "accept.")),
        "frame_not_connected": (
            tr("Frame overlaps no other frame"),
            tr("This frame has no pose, shows fewer than three targets and shares no ground with the other "
               "frames, so nothing names them. Name the target by eye (gcp_name and its survey) and accept, or "
               "reject it.")),
    }


def reason_title(code) -> str:
    """The title of one reason code; an unknown code is shown as it is, no code as "validated"."""
    if not code:
        return tr("Validated")
    return reason_texts().get(str(code), (str(code), ""))[0]


def reason_help(code) -> str:
    """What to check for one reason code (empty for no code or an unknown one)."""
    return reason_texts().get(str(code), ("", ""))[1] if code else ""


def reasons_in_step() -> bool:
    """The plain table covers exactly the engine's list of reasons."""
    return set(reason_texts()) == set(REASONS)
