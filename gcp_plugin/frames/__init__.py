"""Raw drone frames: find each surveyed GCP in every frame that sees it, from the frame's own pose.

:func:`run_frames` is what the CLI and the Processing algorithm call; :func:`write_frame_outputs`
writes its result. Per frame (one job each, through :func:`executor.task_pool`, :mod:`.run`):

1. **Pose.** :func:`frame_tags.read_pose` (EXIF + DJI XMP) and :func:`camera.place_pose` in the
   run's local projected CRS (the survey's when projected, else the UTM zone of the survey). A
   frame without what it needs is skipped with the reason; the others go on.
2. **Prediction.** Every GCP is projected with the pinhole model; its search radius is the
   root-sum-square of the pixel shifts the pose uncertainties cause there
   (:func:`camera.perturbation_shifts`), so it grows with yaw and height errors away from the
   image centre. GCPs whose window does not reach the image are not searched, and a frame that
   sees none is never decoded. The expected target size (target side x the square root of the
   ground-to-image area scale there, :func:`ground_scale`: f / depth when nadir, smaller where an
   oblique view compresses the target) and the height uncertainty give the template scales, in
   pixels, per window. A frame whose file name repeats an earlier one's is skipped
   (:func:`.run.repeated_names`): the exports name images by file name.
3. **Windows.** The frame is decoded once (grey, uint8, no EXIF rotation: the stored pixel
   grid; each window is converted to float32 when searched) and only windows are searched, with
   the orthophoto engine (:func:`search.search_tile`). The GCP with the smallest window goes
   first; when its window holds exactly one strong target that only it can claim, the pose
   errors are fitted to the GCPs found so far (:func:`camera.pose_posterior`: Gauss-Newton on the
   exact projection, the bounds as prior) and the GCP the fit predicts best is searched next, in
   a window of ``FIT_K`` x the spread the fit leaves (a few tens of px once two or three are
   found), with scales from the measured target size. A GCP not found there is searched in its
   full window again, so the shortcut never loses a target; it decides where to look, never who
   is who. Coded targets are tied by their decoded ID first (:func:`.association.associate_coded`).
4. **Association** (:func:`.association.associate_frame`): one-to-one, by a robust fit of the predicted to the
   detected positions: translations from every plausible (GCP, detection) pair and similarities
   from every two pairs are scored by how many GCPs they explain within their tolerances; the
   best wins. An observation that the best fit does not explain, or that a leave-one-out fit of
   the others does not predict, is ``frame_fit_outlier``; a second fit as good with another
   assignment makes the observations it changes ``ambiguous_match``. Detections no GCP claims
   are ``unassigned_detection``.
5. **Across frames** (:func:`.checks.cross_frame_check`): a GCP's target must have the same size and
   orientation on the ground in all its frames; an observation outside the majority that agrees
   is ``inconsistent_across_frames``, and without a majority (two that disagree) all are.

6. **Frames without poses** (:mod:`.posefree`): with ``poses="no"``, or ``"auto"`` for a frame
   without a usable pose, the frame is searched whole (tiles, the orthophoto search) and its
   gate-passing detections are named with those of the other pose-free frames by the survey's own
   geometry (:func:`naming_block.name_block`): alone with three or more targets, else through the
   frames it overlaps. Unnamed ones go to review with the naming's reason and candidate names.

The package's modules, from the bottom up: :mod:`.model` (parameters, job and result data),
:mod:`.geometry` (local CRS, ground scale), :mod:`.observations` (records, gate reasons, chips),
:mod:`.windows` (search windows, the progressive search), :mod:`.association` (the per-frame fit),
:mod:`.checks` (across frames), :mod:`.posefree` (frames without poses), :mod:`.outputs` (files and
exports) and :mod:`.run` (the run).

Pixel positions are in the engine's convention on the stored pixel grid (EXIF Orientation is
reported per frame, never applied). Results are collected by frame index: the outputs do not
depend on the number of workers.
"""

from .association import associate_coded, associate_frame, fit_similarity, similarity_bound
from .checks import cross_frame_check, unconfirmed_check
from .geometry import ground_jacobian, ground_scale, local_crs_for, oblique_slack
from .model import FRAME_EXPORTS, POSE_MODES, FrameContext, FrameOutcome, FramesParams, FramesResult, chip_key, chip_name, set_reasons
from .outputs import export_refusal, frame_output_paths, parse_frame_exports, write_frame_outputs
from .posefree import name_frames, pose_problem, posefree_job, search_plan
from .run import frame_job, repeated_names, run_frames
from .windows import Searcher, merge_rects

__all__ = [
    "FRAME_EXPORTS", "POSE_MODES", "FrameContext", "FrameOutcome", "FramesParams", "FramesResult", "Searcher",
    "associate_coded", "associate_frame", "chip_key", "chip_name", "cross_frame_check", "export_refusal",
    "fit_similarity", "frame_job", "frame_output_paths", "ground_jacobian", "ground_scale", "local_crs_for",
    "merge_rects", "name_frames", "oblique_slack", "parse_frame_exports", "pose_problem", "posefree_job",
    "repeated_names", "run_frames", "search_plan", "set_reasons",
    "similarity_bound", "unconfirmed_check", "write_frame_outputs",
]
