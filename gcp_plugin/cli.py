"""Command line: ``python -m gcp_plugin detect ...``, ``... frames ...`` and ``... verify ...``.

Exit codes: 0 success, 1 verification failed, 2 bad input (one line on stderr, no traceback).
"""

import argparse
import logging
import os
import sys
import time
from typing import List, Optional

from . import __version__
from .audit import verify_run
from .camera import ALTITUDE_MODES, PoseUncertainty
from .coded import CODED_TYPES, read_id_mapping
from .errors import Cancelled, GcpError, VerifyError
from .frames import POSE_MODES, FramesParams, frame_output_paths, parse_frame_exports, run_frames, write_frame_outputs
from .gate import read_aoi
from .match import COARSE_MARGIN
from .outputs import export_paths, output_paths, parse_exports, write_outputs
from .params import ControlParams, DetectParams, parse_scales
from .pipeline import run_detection, tie_to_survey
from .survey import HEIGHT_KINDS, read_survey
from .targets import BUILTIN_TARGETS, parse_size, resolve_templates

# The defaults of every option are the engine's: its parameter dataclasses, never typed here again.
DETECT_DEFAULTS = DetectParams()
FRAMES_DEFAULTS = FramesParams()
CONTROL_DEFAULTS = ControlParams()


class _Bar:
    """A one-line progress bar on a terminal: jobs (``unit``: tiles, frames) done of total, and the current file."""

    def __init__(self, stream, unit: str = "tiles"):
        self.stream = stream
        self.unit = unit
        self.last = 0.0

    def __call__(self, done: int, total: int, label: str = "") -> None:
        now = time.monotonic()
        if done < total and now - self.last < 0.1:
            return
        self.last = now
        width = 30
        filled = int(width * done / total) if total else width
        self.stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {self.unit}  {label[:40]:<40}")
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


def _target_arguments(p, defaults, size_help: str) -> None:
    """What is searched for: templates or a built-in or coded target, its size, coded names, rotation."""
    p.add_argument("--template", action="append", default=[], metavar="T",
                   help="template image, or a folder of them; may be repeated (wins over --target-type)")
    p.add_argument("--target-type", choices=sorted(BUILTIN_TARGETS) + sorted(CODED_TYPES),
                   help="a built-in or coded (ArUco/AprilTag) target instead of a template")
    p.add_argument("--target-size", metavar="SIZE", help=size_help)
    p.add_argument("--gcp-pattern", default=defaults.gcp_pattern, help="GCP name of a coded marker (default %(default)s)")
    p.add_argument("--id-mapping", metavar="CSV", help="CSV of coded marker id and GCP name (wins over the pattern)")
    p.add_argument("--no-rotation", dest="rotation", action="store_false", default=defaults.rotation,
                   help="search axis-aligned targets only (faster)")


def _matching_arguments(p, defaults, unit: str, workers_help: str) -> None:
    """The correlation cut-off, and where the search runs (``unit``: what a job is, tiles or frames)."""
    p.add_argument("--min-threshold", type=float, default=defaults.min_threshold,
                   help="floor of the correlation cut-off (default %(default)s)")
    p.add_argument("--k-sigma", type=float, default=defaults.k_sigma,
                   help=f"coarse cut-off = max(min_threshold - {COARSE_MARGIN}, mean + k*std of the response), never "
                        f"above min_threshold (default %(default)s)")
    p.add_argument("--max-workers", type=int, default=defaults.max_workers, help=f"{workers_help} (default %(default)s)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help=f"a Dask scheduler (tls://host:8786 with Dask's TLS configuration, or tcp://host:8786 on a "
                        f"trusted network): {unit} run on its workers, which need the engine and the files under the "
                        f"same paths (needs dask[distributed])")


def _survey_arguments(p, required: bool) -> None:
    p.add_argument("--gcps", required=required, metavar="FILE",
                   help="surveyed GCPs (CSV: name, easting/northing or lon/lat, height)")
    p.add_argument("--gcps-crs", metavar="EPSG:n", help="CRS of the survey's coordinates (lon/lat columns: EPSG:4326)")
    p.add_argument("--heights", choices=HEIGHT_KINDS, help="what the survey's heights are")


def _output_arguments(p, export_help: str) -> None:
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created if missing)")
    p.add_argument("--project-id", required=True, metavar="ID", help="prefix of the output file names")
    p.add_argument("--export", metavar="FORMATS", default="", help=export_help)
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m gcp_plugin", description="Find GCP targets in georeferenced rasters.")
    p.add_argument("--version", action="version", version=f"gcp_plugin {__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    d = sub.add_parser("detect", help="detect targets and write the audit JSON and export CSV")
    d.add_argument("images", nargs="+", metavar="IMAGE", help="raster files (GeoTIFF, or any GDAL raster)")
    _target_arguments(d, DETECT_DEFAULTS, "size of the built-in target: pixels (48px) or metres (0.6m)")
    _output_arguments(d, "with --gcps: any of odm,metashape,pix4d,points (comma separated)")
    d.add_argument("--target-crs", metavar="EPSG:n", help="projected CRS of the markers (default: the raster's, or its UTM zone)")
    d.add_argument("--aoi", metavar="FILE", help="polygon file (GeoJSON, GeoPackage, shapefile): markers outside go to review")
    d.add_argument("--chunk-size", type=int, default=DETECT_DEFAULTS.chunk_size, help="tile size in px (default %(default)s)")
    d.add_argument("--overlap", type=int, default=DETECT_DEFAULTS.overlap,
                   help="tile overlap in px; default: what the largest template needs (at least 64; 256 for coded targets)")
    _matching_arguments(d, DETECT_DEFAULTS, "tiles", "tiles read and matched at once")
    d.add_argument("--scales", default=",".join(str(s) for s in DETECT_DEFAULTS.scales),
                   help="template scales, comma separated, or a range MIN:MAX such as 0.6:1.6 (default %(default)s)")
    _survey_arguments(d, required=False)
    d.add_argument("--match-radius-m", type=float, default=CONTROL_DEFAULTS.match_radius_m,
                   help="largest detection-survey distance (default %(default)s)")
    d.add_argument("--residual-budget-m", type=float, default=CONTROL_DEFAULTS.residual_budget_m,
                   help="residual above which a marker goes to review (default %(default)s)")
    d.add_argument("--report", action="store_true", help="with --gcps: write DIR/ID_accuracy_report.html")

    f = sub.add_parser("frames", help="find the surveyed GCPs in raw drone frames (pose from EXIF/XMP, or named by "
                                      "the survey's geometry when a frame has none)")
    f.add_argument("frames", nargs="+", metavar="FRAME", help="JPEG/TIFF frames, or folders of them")
    _survey_arguments(f, required=True)
    _target_arguments(f, FRAMES_DEFAULTS, "side of the target in metres, e.g. 0.6m (needed for frames with poses); "
                                          "frames without poses also take pixels (150px) with --scales")
    _output_arguments(f, "any of odm,metashape,pix4d (comma separated)")
    f.add_argument("--altitude", choices=ALTITUDE_MODES, default=FRAMES_DEFAULTS.altitude,
                   help="camera height from DJI RelativeAltitude + take-off height (auto prefers it) or the absolute altitude")
    f.add_argument("--takeoff-height", type=float, metavar="M", default=FRAMES_DEFAULTS.takeoff_z,
                   help="take-off ground height in the survey's heights (default: the survey's median height)")
    uncertainty = FRAMES_DEFAULTS.uncertainty
    for option, default, what in (("--horizontal-m", uncertainty.horizontal_m, "GNSS horizontal uncertainty, m"),
                                  ("--vertical-m", uncertainty.vertical_m, "altitude uncertainty, m"),
                                  ("--yaw-deg", uncertainty.yaw_deg, "yaw uncertainty, deg"),
                                  ("--tilt-deg", uncertainty.tilt_deg, "pitch/roll uncertainty, deg")):
        f.add_argument(option, type=float, default=default, help=f"{what} (default %(default)s)")
    f.add_argument("--local-crs", metavar="EPSG:n", help="projected CRS to work in (default: the survey's, or its UTM zone)")
    _matching_arguments(f, FRAMES_DEFAULTS, "frames", "frames processed at once")
    posefree = f.add_argument_group("frames without poses", "searched whole, then every target named by the shape of "
                                    "the survey (and through overlapping frames)")
    posefree.add_argument("--poses", choices=POSE_MODES, default=FRAMES_DEFAULTS.poses,
                          help="auto: a frame without a usable pose (no GPS, heading or focal length) is named by "
                               "geometry; yes: such frames are skipped; no: every frame is named by geometry "
                               "(default %(default)s)")
    posefree.add_argument("--no-poses", dest="poses", action="store_const", const="no",
                          help="the same as --poses no: ignore the frames' tags, name every target by geometry")
    posefree.add_argument("--gsd", type=float, metavar="M", default=FRAMES_DEFAULTS.gsd_m,
                          help="rough ground sampling distance in m/px (within a factor 1.5): it sets the target size "
                               "in pixels from --target-size in metres and prunes the naming's hypotheses")
    posefree.add_argument("--flight-height", type=float, metavar="M", default=FRAMES_DEFAULTS.flight_height_m,
                          help="instead of --gsd: the height above ground, m, with --focal-mm and --pixel-um")
    posefree.add_argument("--focal-mm", type=float, metavar="MM", default=FRAMES_DEFAULTS.focal_mm,
                          help="focal length in mm (with --flight-height)")
    posefree.add_argument("--pixel-um", type=float, metavar="UM", default=FRAMES_DEFAULTS.pixel_um,
                          help="pixel pitch in micrometres (with --flight-height)")
    posefree.add_argument("--survey-tolerance", type=float, metavar="M", default=FRAMES_DEFAULTS.survey_tolerance_m,
                          help="how far a surveyed point may lie from its target, m, added to the naming's tolerances: a "
                               "few cm for RTK (default %(default)s), 1-3 m for a handheld GNSS average")
    posefree.add_argument("--no-oblique", dest="oblique", action="store_false", default=FRAMES_DEFAULTS.oblique,
                          help="do not search a frame again squeezed across where the plain search found a weak hit "
                               "(the targets an oblique view foreshortens)")
    posefree.add_argument("--scales", default=",".join(str(v) for v in FRAMES_DEFAULTS.scales),
                          help="without --gsd: template scales, comma separated, or a range MIN:MAX such as 0.6:1.7 "
                               "(default %(default)s)")

    v = sub.add_parser("verify", help="check an audit log; exit 1 when the run must not be trusted")
    v.add_argument("audit", metavar="JSON")
    v.add_argument("--max-residual-m", type=float, default=CONTROL_DEFAULTS.residual_budget_m,
                   help="residual budget in metres (default %(default)s)")
    return p


def _search_values(args) -> dict:
    """The engine parameters every search takes (DetectParams and FramesParams alike), from the options."""
    return {"min_threshold": args.min_threshold, "k_sigma": args.k_sigma, "rotation": args.rotation,
            "max_workers": args.max_workers, "scheduler": (args.scheduler or "").strip() or None}


def _coded(args, params) -> bool:
    """Whether a coded target is searched (a coded --target-type, no template); sets it on ``params`` then."""
    if args.target_type not in CODED_TYPES or args.template:
        return False
    params.coded, params.gcp_pattern = args.target_type, args.gcp_pattern
    params.id_mapping = read_id_mapping(args.id_mapping) if args.id_mapping else None
    return True


def _output_folder(path: str) -> None:
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as exc:
        raise GcpError(f"{path}: output folder cannot be created ({exc.strerror})") from None


def _warn(args):
    return None if args.quiet else (lambda m: print(f"warning: {m}", file=sys.stderr))


def _progress(args, unit: str):
    return _Bar(sys.stderr, unit) if not args.quiet and sys.stderr.isatty() else None


def _detect(args) -> int:
    params = DetectParams(chunk_size=args.chunk_size, overlap=args.overlap, scales=parse_scales(args.scales),
                          target_crs=args.target_crs, **_search_values(args))
    coded = _coded(args, params)
    params.check()
    paths = output_paths(args.out, args.project_id)
    formats = parse_exports(args.export)
    if (formats or args.report) and not args.gcps:
        raise GcpError("--export and --report need the surveyed GCPs (--gcps FILE)")
    templates = [] if coded else resolve_templates(args.template, args.target_type, args.target_size)
    aoi = read_aoi(args.aoi) if args.aoi else None
    _output_folder(args.out)
    result = run_detection(args.images, templates, params, aoi=aoi, progress=_progress(args, "tiles"),
                           on_warning=_warn(args))
    exports = {fmt: export_paths(args.out, args.project_id, fmt) for fmt in formats}
    if args.gcps:
        tie_to_survey(result, ControlParams(args.gcps, args.gcps_crs, args.heights, args.match_radius_m,
                                            args.residual_budget_m))
    failed = [i for i in result.inputs if i["status"] != "ok"]
    if len(failed) == len(result.inputs):  # nothing could be processed: a failed run keeps the previous outputs
        for item in failed:
            print(f"error: {item['error']}", file=sys.stderr)
        return 2
    write_outputs(result, args.project_id, paths["audit"], paths["csv"], paths["review"], control_exports=exports,
                  report_path=os.path.join(args.out, f"{args.project_id}_accuracy_report.html") if args.report else None,
                  on_warning=_warn(args))
    for item in failed:
        print(f"error: {item['error']}", file=sys.stderr)
    if not args.quiet:
        n_val, n_rev = len(result.exported), len(result.review)
        print(f"{n_val} validated, {n_rev} for review in {len(result.inputs) - len(failed)} of "
              f"{len(result.inputs)} rasters; target CRS {result.target_crs}")
        if result.association is not None:
            a = result.association
            print(f"{len(a.exportable)} markers tied to surveyed GCPs, {len(a.missing)} surveyed points not found: "
                  f"{', '.join(p.name for p in a.missing) or 'none'}")
        for key in ("csv", "review", "audit"):
            print(f"  {key:<7}{paths[key]}")
    return 2 if failed else 0


def _frames(args) -> int:
    size_m = None
    if args.target_size:
        value, unit = parse_size(args.target_size)
        if unit != "m" and args.poses != "no":
            raise GcpError(f"--target-size '{args.target_size}': raw frames need the target side in metres (e.g. 0.6m); "
                           f"a size in pixels is for frames without poses (--no-poses, with --scales)")
        size_m = value if unit == "m" else None
    params = FramesParams(
        uncertainty=PoseUncertainty(horizontal_m=args.horizontal_m, vertical_m=args.vertical_m, yaw_deg=args.yaw_deg,
                                    tilt_deg=args.tilt_deg),
        altitude=args.altitude, takeoff_z=args.takeoff_height, target_size_m=size_m, local_crs=args.local_crs,
        poses=args.poses, gsd_m=args.gsd, flight_height_m=args.flight_height, focal_mm=args.focal_mm,
        pixel_um=args.pixel_um, scales=parse_scales(args.scales), survey_tolerance_m=args.survey_tolerance, oblique=args.oblique,
        **_search_values(args),
    )
    coded = _coded(args, params)
    params.check()
    paths = frame_output_paths(args.out, args.project_id)
    formats = parse_frame_exports(args.export)
    templates = [] if coded else resolve_templates(args.template, args.target_type, args.target_size)
    survey = read_survey(args.gcps, args.gcps_crs, args.heights)
    _output_folder(args.out)
    result = run_frames(args.frames, templates, survey, params, progress=_progress(args, "frames"),
                        on_warning=_warn(args))
    skipped = [fr for fr in result.frames if fr["status"] != "ok"]
    if len(skipped) == len(result.frames):
        for fr in skipped:
            print(f"error: {fr['reason']}", file=sys.stderr)
        return 2
    write_frame_outputs(result, args.out, args.project_id, formats, on_warning=_warn(args))
    for fr in skipped:
        print(f"error: {fr['reason']}", file=sys.stderr)
    if not args.quiet:
        gcps = sorted({d.gcp_name for d in result.exported})
        print(f"{len(result.exported)} observations of {len(gcps)} GCPs validated, {len(result.review)} for review, in "
              f"{len(result.frames) - len(skipped)} of {len(result.frames)} frames; local CRS {result.crs}")
        pose_free = [fr for fr in result.frames if fr.get("pose_free") and fr["status"] == "ok"]
        if pose_free:
            how = [(fr.get("fit") or {}).get("connected", "") for fr in pose_free]
            print(f"{len(pose_free)} frames without pose named by geometry: {how.count('alone')} alone, "
                  f"{sum(h.startswith('block:') for h in how)} through overlapping frames, "
                  f"{how.count('not connected')} not connected")
        for key in ("observations", "review", "missing", "audit"):
            print(f"  {key:<13}{paths[key]}")
    return 2 if skipped else 0


def main(argv: Optional[List[str]] = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.ERROR, format="%(message)s")
    try:
        if args.command == "detect":
            return _detect(args)
        if args.command == "frames":
            return _frames(args)
        print(verify_run(args.audit, args.max_residual_m))
        return 0
    except VerifyError as exc:
        print(f"verify failed: {exc}", file=sys.stderr)
        return 1
    except Cancelled:
        print("cancelled", file=sys.stderr)
        return 130
    except GcpError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
