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
from .coded import CODED_TYPES
from .errors import Cancelled, GcpError, VerifyError
from .targets import BUILTIN_TARGETS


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


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m gcp_plugin", description="Find GCP targets in georeferenced rasters.")
    p.add_argument("--version", action="version", version=f"gcp_plugin {__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    d = sub.add_parser("detect", help="detect targets and write the audit JSON and export CSV")
    d.add_argument("images", nargs="+", metavar="IMAGE", help="raster files (GeoTIFF, or any GDAL raster)")
    d.add_argument("--template", action="append", default=[], metavar="T",
                   help="template image, or a folder of them; may be repeated (wins over --target-type)")
    d.add_argument("--target-type", choices=sorted(BUILTIN_TARGETS) + sorted(CODED_TYPES),
                   help="a built-in or coded (ArUco/AprilTag) target instead of a template")
    d.add_argument("--gcp-pattern", default="GCP{id}", help="GCP name of a coded marker (default GCP{id})")
    d.add_argument("--id-mapping", metavar="CSV", help="CSV of coded marker id and GCP name (wins over the pattern)")
    d.add_argument("--target-size", metavar="SIZE", help="size of the built-in target: pixels (48px) or metres (0.6m)")
    d.add_argument("--no-rotation", action="store_true", help="search axis-aligned targets only (faster)")
    d.add_argument("--out", required=True, metavar="DIR", help="output folder (created if missing)")
    d.add_argument("--project-id", required=True, metavar="ID", help="prefix of the output file names")
    d.add_argument("--target-crs", metavar="EPSG:n", help="projected CRS of the markers (default: the raster's, or its UTM zone)")
    d.add_argument("--aoi", metavar="FILE", help="polygon file (GeoJSON, GeoPackage, shapefile): markers outside go to review")
    d.add_argument("--chunk-size", type=int, default=2048, help="tile size in px (default 2048)")
    d.add_argument("--overlap", type=int, default=None,
                   help="tile overlap in px; default: what the largest template needs (at least 64; 256 for coded targets)")
    d.add_argument("--max-workers", type=int, default=4, help="tiles read and matched at once (default 4)")
    d.add_argument("--scheduler", metavar="ADDRESS",
                   help="a Dask scheduler (tls://host:8786 with Dask's TLS configuration, or tcp://host:8786 on a trusted "
                        "network): tiles run on its workers, which need the engine and the rasters under the same "
                        "paths (needs dask[distributed])")
    d.add_argument("--min-threshold", type=float, default=0.75, help="floor of the correlation cut-off (default 0.75)")
    d.add_argument("--k-sigma", type=float, default=1.5, help="cut-off = max(min_threshold, mean + k*std of the response) (default 1.5)")
    d.add_argument("--scales", default="1.0,0.75,0.5",
                   help="template scales, comma separated, or a range MIN:MAX such as 0.6:1.6 (default 1.0,0.75,0.5)")
    d.add_argument("--gcps", metavar="FILE", help="surveyed GCPs (CSV: name, easting/northing or lon/lat, height)")
    d.add_argument("--gcps-crs", metavar="EPSG:n", help="CRS of the survey's coordinates (lon/lat columns: EPSG:4326)")
    d.add_argument("--heights", choices=("ellipsoidal", "orthometric"), help="what the survey's heights are")
    d.add_argument("--match-radius-m", type=float, default=1.0, help="largest detection-survey distance (default 1.0)")
    d.add_argument("--residual-budget-m", type=float, default=0.05,
                   help="residual above which a marker goes to review (default 0.05)")
    d.add_argument("--export", metavar="FORMATS", default="",
                   help="with --gcps: any of odm,metashape,pix4d,points (comma separated)")
    d.add_argument("--report", action="store_true", help="with --gcps: write DIR/ID_accuracy_report.html")
    d.add_argument("--quiet", action="store_true", help="no progress bar and no summary")

    f = sub.add_parser("frames", help="find the surveyed GCPs in raw drone frames (pose from EXIF/XMP)")
    f.add_argument("frames", nargs="+", metavar="FRAME", help="JPEG/TIFF frames, or folders of them")
    f.add_argument("--gcps", required=True, metavar="FILE", help="surveyed GCPs (CSV: name, easting/northing or lon/lat, height)")
    f.add_argument("--gcps-crs", metavar="EPSG:n", help="CRS of the survey's coordinates (lon/lat columns: EPSG:4326)")
    f.add_argument("--heights", choices=("ellipsoidal", "orthometric"), help="what the survey's heights are")
    f.add_argument("--template", action="append", default=[], metavar="T",
                   help="template image, or a folder of them; may be repeated (wins over --target-type)")
    f.add_argument("--target-type", choices=sorted(BUILTIN_TARGETS) + sorted(CODED_TYPES),
                   help="a built-in or coded (ArUco/AprilTag) target instead of a template")
    f.add_argument("--target-size", metavar="SIZE", help="side of the target in metres, e.g. 0.6m (needed)")
    f.add_argument("--gcp-pattern", default="GCP{id}", help="GCP name of a coded marker (default GCP{id})")
    f.add_argument("--id-mapping", metavar="CSV", help="CSV of coded marker id and GCP name (wins over the pattern)")
    f.add_argument("--out", required=True, metavar="DIR", help="output folder (created if missing)")
    f.add_argument("--project-id", required=True, metavar="ID", help="prefix of the output file names")
    f.add_argument("--export", metavar="FORMATS", default="", help="any of odm,metashape,pix4d (comma separated)")
    f.add_argument("--altitude", choices=("auto", "relative", "absolute"), default="auto",
                   help="camera height from DJI RelativeAltitude + take-off height (auto prefers it) or the absolute altitude")
    f.add_argument("--takeoff-height", type=float, metavar="M",
                   help="take-off ground height in the survey's heights (default: the survey's median height)")
    f.add_argument("--horizontal-m", type=float, default=5.0, help="GNSS horizontal uncertainty (default 5 m)")
    f.add_argument("--vertical-m", type=float, default=10.0, help="altitude uncertainty (default 10 m)")
    f.add_argument("--yaw-deg", type=float, default=5.0, help="yaw uncertainty (default 5 deg)")
    f.add_argument("--tilt-deg", type=float, default=3.0, help="pitch/roll uncertainty (default 3 deg)")
    f.add_argument("--local-crs", metavar="EPSG:n", help="projected CRS to work in (default: the survey's, or its UTM zone)")
    f.add_argument("--min-threshold", type=float, default=0.75, help="floor of the correlation cut-off (default 0.75)")
    f.add_argument("--k-sigma", type=float, default=1.5,
                   help="coarse cut-off = max(min_threshold - 0.05, mean + k*std of the response), never above "
                        "min_threshold (default 1.5)")
    f.add_argument("--no-rotation", action="store_true", help="search axis-aligned targets only (faster)")
    f.add_argument("--max-workers", type=int, default=2, help="frames processed at once (default 2)")
    f.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler address (tls://host:8786, or tcp:// on a trusted network): "
                                                          "frames run on its workers")
    f.add_argument("--quiet", action="store_true", help="no progress bar and no summary")

    v = sub.add_parser("verify", help="check an audit log; exit 1 when the run must not be trusted")
    v.add_argument("audit", metavar="JSON")
    v.add_argument("--max-residual-m", type=float, default=0.05, help="residual budget in metres (default 0.05)")
    return p


def _detect(args) -> int:
    from .gate import read_aoi
    from .pipeline import (
        ControlParams,
        DetectParams,
        export_paths,
        output_paths,
        parse_exports,
        parse_scales,
        run_detection,
        tie_to_survey,
        write_outputs,
    )
    from .targets import resolve_templates

    params = DetectParams(
        chunk_size=args.chunk_size, overlap=args.overlap, max_workers=args.max_workers,
        min_threshold=args.min_threshold, k_sigma=args.k_sigma, scales=parse_scales(args.scales),
        target_crs=args.target_crs, rotation=not args.no_rotation, scheduler=(args.scheduler or "").strip() or None,
    )
    coded = args.target_type in CODED_TYPES and not args.template
    if coded:
        from .coded import read_id_mapping

        params.coded, params.gcp_pattern = args.target_type, args.gcp_pattern
        params.id_mapping = read_id_mapping(args.id_mapping) if args.id_mapping else None
    params.check()
    paths = output_paths(args.out, args.project_id)
    formats = parse_exports(args.export)
    if (formats or args.report) and not args.gcps:
        raise GcpError("--export and --report need the surveyed GCPs (--gcps FILE)")
    templates = [] if coded else resolve_templates(args.template, args.target_type, args.target_size)
    aoi = read_aoi(args.aoi) if args.aoi else None
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as exc:
        raise GcpError(f"{args.out}: output folder cannot be created ({exc.strerror})") from None
    show = not args.quiet and sys.stderr.isatty()
    result = run_detection(
        args.images, templates, params, aoi=aoi, progress=_Bar(sys.stderr) if show else None,
        on_warning=None if args.quiet else (lambda m: print(f"warning: {m}", file=sys.stderr)),
    )
    exports = {fmt: export_paths(args.out, args.project_id, fmt) for fmt in formats}
    if args.gcps:
        tie_to_survey(result, ControlParams(args.gcps, args.gcps_crs, args.heights, args.match_radius_m,
                                            args.residual_budget_m))
    warn = None if args.quiet else (lambda m: print(f"warning: {m}", file=sys.stderr))
    failed = [i for i in result.inputs if i["status"] != "ok"]
    if len(failed) == len(result.inputs):  # nothing could be processed: a failed run keeps the previous outputs
        for item in failed:
            print(f"error: {item['error']}", file=sys.stderr)
        return 2
    write_outputs(result, args.project_id, paths["audit"], paths["csv"], paths["review"], control_exports=exports,
                  report_path=os.path.join(args.out, f"{args.project_id}_accuracy_report.html") if args.report else None,
                  on_warning=warn)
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
    from .camera import PoseUncertainty
    from .frames import FramesParams, frame_output_paths, parse_frame_exports, run_frames, write_frame_outputs
    from .survey import read_survey
    from .targets import resolve_templates

    coded = args.target_type in CODED_TYPES and not args.template
    size_m = None
    if args.target_size:
        from .targets import parse_size

        value, unit = parse_size(args.target_size)
        if unit != "m":
            raise GcpError(f"--target-size '{args.target_size}': raw frames need the target side in metres (e.g. 0.6m)")
        size_m = value
    params = FramesParams(
        uncertainty=PoseUncertainty(horizontal_m=args.horizontal_m, vertical_m=args.vertical_m, yaw_deg=args.yaw_deg,
                                    tilt_deg=args.tilt_deg),
        altitude=args.altitude, takeoff_z=args.takeoff_height, target_size_m=size_m, min_threshold=args.min_threshold,
        k_sigma=args.k_sigma, rotation=not args.no_rotation, max_workers=args.max_workers,
        scheduler=(args.scheduler or "").strip() or None, local_crs=args.local_crs,
    )
    if coded:
        from .coded import read_id_mapping

        params.coded, params.gcp_pattern = args.target_type, args.gcp_pattern
        params.id_mapping = read_id_mapping(args.id_mapping) if args.id_mapping else None
    params.check()
    paths = frame_output_paths(args.out, args.project_id)
    formats = parse_frame_exports(args.export)
    templates = [] if coded else resolve_templates(args.template, args.target_type, args.target_size)
    survey = read_survey(args.gcps, args.gcps_crs, args.heights)
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as exc:
        raise GcpError(f"{args.out}: output folder cannot be created ({exc.strerror})") from None
    show = not args.quiet and sys.stderr.isatty()
    warn = None if args.quiet else (lambda m: print(f"warning: {m}", file=sys.stderr))
    result = run_frames(args.frames, templates, survey, params, progress=_Bar(sys.stderr, "frames") if show else None,
                        on_warning=warn)
    skipped = [fr for fr in result.frames if fr["status"] != "ok"]
    if len(skipped) == len(result.frames):
        for fr in skipped:
            print(f"error: {fr['reason']}", file=sys.stderr)
        return 2
    write_frame_outputs(result, args.out, args.project_id, formats, on_warning=warn)
    for fr in skipped:
        print(f"error: {fr['reason']}", file=sys.stderr)
    if not args.quiet:
        gcps = sorted({d.gcp_name for d in result.exported})
        print(f"{len(result.exported)} observations of {len(gcps)} GCPs validated, {len(result.review)} for review, in "
              f"{len(result.frames) - len(skipped)} of {len(result.frames)} frames; local CRS {result.crs}")
        for key in ("observations", "review", "missing", "audit"):
            print(f"  {key:<13}{paths[key]}")
    return 2 if skipped else 0


def main(argv: Optional[List[str]] = None) -> int:
    args = _parser().parse_args(argv)
    logging.basicConfig(level=logging.ERROR, format="%(message)s")
    try:
        if args.command == "detect":
            return _detect(args)
        if args.command == "frames":
            return _frames(args)
        from .audit import verify_run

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
