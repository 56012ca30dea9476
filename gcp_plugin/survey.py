"""Surveyed ground control points: read from CSV, moved into the run's target CRS.

:func:`read_survey` reads one CSV file of surveyed points; :func:`survey_from_points` builds
the same survey from points already read elsewhere (a QGIS point layer), with the same checks;
:func:`survey_to_crs` moves the points into another CRS with one pyproj Transformer (``always_xy=True``). Both return plain
frozen dataclasses and never guess: a file that cannot be read unambiguously raises
:class:`~.errors.SurveyError` with the file and the line (``row``) of the problem.

The file
    One header line, then one point per line. Blank lines and lines starting with ``#`` are
    skipped (a ``#`` line is taken as the header when it names the columns, as Metashape's own
    reference exports do). The delimiter is sniffed from the header: tab, ``;`` or ``,``. The
    text must be UTF-8 (a byte-order mark is accepted).

Columns (header names are matched case-insensitively; spaces, ``-`` and ``_`` are ignored)
    name      ``name``, ``id``, ``label``, ``point``, ``point_id``, ``point_name``, ``gcp``, ...
    easting   ``e``, ``east``, ``easting``, ``x``
    northing  ``n``, ``north``, ``northing``, ``y``
    longitude ``lon``, ``long``, ``lng``, ``longitude``
    latitude  ``lat``, ``latitude``
    height    ``h``, ``z``, ``height``, ``elevation``, ``elev``, ``alt``, ``altitude`` (optional)

    A header may carry a unit: ``Easting (m)``, ``Z [ft]``, ``height_m``, ``lat_deg``. A name
    made of aliases of one role joined by ``/`` (``X/East``) is that role. Other columns are
    ignored. Easting/northing and longitude/latitude may not both be present.

Numbers
    A dot is the decimal separator. In files delimited by ``;`` or tab a decimal comma is
    read too (``512345,678``); in comma-delimited files it cannot be (the comma splits
    the field), and such a number is reported.

CRS and heights
    ``crs`` declares the CRS of the coordinates ("EPSG:32633", WKT, PROJ string). Longitude
    and latitude columns imply a geographic CRS: WGS 84 (EPSG:4326) unless ``crs`` names
    another geographic one. Easting/northing columns need ``crs`` (a projected CRS); ``x``/``y``
    columns with a geographic ``crs`` are longitude/latitude. Coordinates are always stored
    x = easting (or longitude), y = northing (or latitude), whatever the CRS's axis order.

    Heights are carried unchanged in value and labelled with ``heights`` ('ellipsoidal' or
    'orthometric'; None when not declared). They are never converted: a geoid model or a
    datum change between the survey and the target CRS is the surveyor's business.
"""

import csv
import math
import os
import re
from dataclasses import dataclass, replace
from typing import Dict, Iterable, List, Optional, Tuple

from pyproj.exceptions import ProjError

from .errors import CrsError, InputError, SurveyError
from .georef import TransformerCache, crs_label, parse_crs
from .projdata import ensure_proj_data

HEIGHT_KINDS = ("ellipsoidal", "orthometric")

# Column roles and the header names that mean them (after normalisation, see normalise_header).
ALIASES: Dict[str, Tuple[str, ...]] = {
    # in order of preference when a file has several (e.g. "ID" and "Name": the name wins)
    "name": ("name", "pointname", "gcpname", "label", "point", "gcp", "station", "pointid", "gcpid", "id", "pt"),
    "easting": ("e", "east", "easting", "x"),
    "northing": ("n", "north", "northing", "y"),
    "lon": ("lon", "long", "lng", "longitude"),
    "lat": ("lat", "latitude"),
    "height": ("h", "z", "height", "elevation", "elev", "alt", "altitude"),
}
_ROLE_OF = {alias: role for role, names in ALIASES.items() for alias in names}
# Names that say "projected" outright; plain x/y may be longitude/latitude in a geographic CRS.
_PROJECTED_NAMES = frozenset(("e", "east", "easting", "n", "north", "northing"))

# Units a header may declare, and the canonical unit they mean.
_UNITS = {
    "m": "metre", "meter": "metre", "meters": "metre", "metre": "metre", "metres": "metre",
    "ft": "foot", "feet": "foot", "foot": "foot", "usft": "US survey foot", "ftus": "US survey foot",
    "deg": "degree", "degree": "degree", "degrees": "degree", "°": "degree",
}
_UNIT_SUFFIX = re.compile(r"^(?P<base>.*?)[\s_]*[\(\[](?P<unit>[^\)\]]*)[\)\]]\s*$")
_DELIMITERS = ("\t", ";", ",")
_DELIMITER_NAMES = {"\t": "tab", ";": "semicolon", ",": "comma"}


@dataclass(frozen=True)
class SurveyPoint:
    """One surveyed point: x = easting/longitude, y = northing/latitude, z as surveyed (or None)."""

    name: str
    x: float
    y: float
    z: Optional[float]
    row: int  # line of the file it came from (1-based), or the feature id of a layer's point


@dataclass(frozen=True)
class Survey:
    """Surveyed points in one CRS.

    ``crs`` is the CRS of ``x``/``y`` ('EPSG:n' or WKT); ``source_crs`` the CRS the file was
    written in (equal to ``crs`` until :func:`survey_to_crs`). ``height_kind`` is
    'ellipsoidal', 'orthometric' or None (not declared). ``columns`` maps each role that was
    read to the header name it came from; ``delimiter`` is the one sniffed ('' for a layer).
    ``item`` names what ``SurveyPoint.row`` counts in messages: 'row' (a file's line) or
    'feature' (a layer's feature id).
    """

    path: str
    crs: str
    source_crs: str
    geographic: bool
    height_kind: Optional[str]
    points: Tuple[SurveyPoint, ...]
    columns: Dict[str, str]
    delimiter: str
    item: str = "row"

    def by_name(self) -> Dict[str, SurveyPoint]:
        return {p.name: p for p in self.points}

    @property
    def has_heights(self) -> bool:
        return any(p.z is not None for p in self.points)


def normalise_header(header: str) -> Tuple[str, Optional[str]]:
    """'Easting (m)' -> ('easting', 'metre'); 'height_ft' -> ('height', 'foot'); unit None if none.

    A parenthesised or bracketed suffix is dropped ('Easting (UTM 33N)' -> 'easting'); it is
    the column's unit only when it names one.
    """
    text = header.strip().lstrip("\ufeff").strip().lower()
    unit = None
    m = _UNIT_SUFFIX.match(text)
    if m:
        text = m.group("base")
        unit = _UNITS.get(m.group("unit").strip())
    else:
        for sep in ("_", " ", "-"):
            base, _, tail = text.rpartition(sep)
            if base and tail in _UNITS and _role(re.sub(r"[\s_\-]", "", base)):
                text, unit = base, _UNITS[tail]
                break
    return re.sub(r"[\s_\-]", "", text), unit


def _role(key: str) -> Optional[str]:
    """The role of a normalised header; 'x/east' counts when every part names the same role."""
    if key in _ROLE_OF:
        return _ROLE_OF[key]
    parts = [p for p in key.split("/") if p]
    roles = {_ROLE_OF.get(p) for p in parts}
    if len(parts) > 1 and len(roles) == 1 and None not in roles:
        return roles.pop()
    return None


def _read_lines(path: str) -> List[Tuple[int, str]]:
    if not os.path.isfile(path):
        raise SurveyError(f"{path}: survey file not found")
    try:
        with open(path, "rb") as fh:
            raw = fh.read()
    except OSError as exc:
        raise SurveyError(f"{path}: survey file cannot be read ({exc.strerror})") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise SurveyError(f"{path}: row {line}: the survey file is not UTF-8 text; save it as UTF-8") from None
    return [(i + 1, line) for i, line in enumerate(text.splitlines()) if line.strip()]


def _sniff(header: str) -> str:
    """The delimiter giving the header the most fields (tab, then ';', then ',' on a tie)."""
    best, count = ",", 1
    for d in _DELIMITERS:
        n = len(next(csv.reader([header], delimiter=d)))
        if n > count:
            best, count = d, n
    return best


def _header_roles(cells: List[str]) -> Tuple[Dict[str, int], Dict[str, Optional[str]], Dict[str, str]]:
    """Column index, declared unit and header text of each role found in the header.

    Several name columns are allowed (the preferred alias wins); two columns for one
    coordinate or for the height are ambiguous and raise :class:`SurveyError`.
    """
    index: Dict[str, int] = {}
    units: Dict[str, Optional[str]] = {}
    names: Dict[str, str] = {}
    rank: Dict[str, int] = {}
    for i, cell in enumerate(cells):
        key, unit = normalise_header(cell)
        role = _role(key)
        if role is None:
            continue
        if role == "name":
            preference = ALIASES["name"].index(key) if key in ALIASES["name"] else len(ALIASES["name"])
            if "name" in index and rank["name"] <= preference:
                continue
            rank["name"] = preference
        elif role in index:
            raise SurveyError(f"columns '{names[role]}' and '{cell.strip()}' both give the {role}")
        index[role], units[role], names[role] = i, unit, cell.strip()
    return index, units, names


def _find_header(path: str, lines: List[Tuple[int, str]]) -> int:
    """Index in ``lines`` of the header: the first line that is not a comment, or a '#' line naming columns."""
    for k, (_, line) in enumerate(lines):
        stripped = line.strip()
        if not stripped.startswith("#"):
            return k
        cells = next(csv.reader([stripped.lstrip("#")], delimiter=_sniff(stripped.lstrip("#"))))
        try:
            index, _, _ = _header_roles(cells)
        except SurveyError:
            continue
        if "name" in index and ({"easting", "northing"} <= set(index) or {"lon", "lat"} <= set(index)):
            return k
    raise SurveyError(f"{path}: the survey file is empty (no header and no points)")


def _number(text: str, delimiter: str, path: str, row: int, column: str) -> float:
    value = text.strip().replace("\u2212", "-")
    if delimiter in (";", "\t") and "," in value:
        if "." in value:
            raise SurveyError(f"{path}: row {row}: {column} '{text.strip()}' mixes decimal comma and point")
        value = value.replace(",", ".")
    try:
        number = float(value)
    except ValueError:
        raise SurveyError(f"{path}: row {row}: {column} '{text.strip()}' is not a number") from None
    if not math.isfinite(number):
        raise SurveyError(f"{path}: row {row}: {column} '{text.strip()}' is not a finite number")
    return number


def _same_unit(a: str, b: str) -> bool:
    return a == b or (a == "foot" and "foot" in b) or (b == "foot" and "foot" in a)


def _check_units(where: str, units: Dict[str, Optional[str]], names: Dict[str, str], crs) -> None:
    """Units declared in the header must agree with each other and with the CRS (``where``: 'file: row n')."""
    horizontal = [r for r in ("easting", "northing", "lon", "lat") if units.get(r)]
    if len({units[r] for r in horizontal}) > 1:
        listing = ", ".join(f"'{names[r]}' in {units[r]}" for r in horizontal)
        raise SurveyError(f"{where}: the header mixes units: {listing}")
    declared = units[horizontal[0]] if horizontal else None
    axis_unit = crs.axis_info[0].unit_name if crs.axis_info else ""
    if declared is not None:
        if crs.is_geographic and declared != "degree":
            raise SurveyError(f"{where}: coordinates are declared in {declared} but the CRS is geographic (degrees)")
        if crs.is_projected and declared == "degree":
            raise SurveyError(f"{where}: coordinates are declared in degrees but the CRS is projected ({axis_unit})")
        if crs.is_projected and not _same_unit(declared, axis_unit):
            raise SurveyError(f"{where}: coordinates are declared in {declared} but the CRS uses {axis_unit}")
    height = units.get("height")
    if height == "degree":
        raise SurveyError(f"{where}: height column '{names['height']}' is declared in degrees")
    if height and crs.is_projected and not _same_unit(height, axis_unit):
        raise SurveyError(f"{where}: the header mixes units: heights in {height}, coordinates in {axis_unit}")


def read_survey(path: str, crs: Optional[str] = None, heights: Optional[str] = None) -> Survey:
    """Read surveyed GCPs from the CSV file ``path``.

    ``crs`` declares the CRS of the coordinates (see the module docstring for the defaults);
    ``heights`` labels the height column 'ellipsoidal' or 'orthometric' (None: not declared).
    Raises :class:`SurveyError` naming the file and the row for an empty file, a file without a
    name and a coordinate pair, columns that mix easting/northing with longitude/latitude or
    declare mixed units, a row that does not parse, and duplicate point names;
    :class:`CrsError` for an unknown ``crs`` and :class:`InputError` for a bad ``heights``.
    """
    path = str(path)
    if heights is not None and heights not in HEIGHT_KINDS:
        raise InputError(f"heights must be one of {', '.join(HEIGHT_KINDS)} (or not given), got '{heights}'")
    lines = _read_lines(path)
    if not lines:
        raise SurveyError(f"{path}: the survey file is empty")
    k = _find_header(path, lines)
    header_row, header = lines[k]
    header = header.strip()
    if header.startswith("#"):
        header = header.lstrip("#")
    delimiter = _sniff(header)
    cells = next(csv.reader([header], delimiter=delimiter))
    try:
        index, units, names = _header_roles(cells)
    except SurveyError as exc:
        raise SurveyError(f"{path}: row {header_row}: {exc}") from None
    projected_cols = {"easting", "northing"} & set(index)
    geographic_cols = {"lon", "lat"} & set(index)
    found = ", ".join(f"'{c.strip()}'" for c in cells)
    if projected_cols and geographic_cols:
        raise SurveyError(
            f"{path}: row {header_row}: the header mixes projected columns ({', '.join(names[r] for r in sorted(projected_cols))}) "
            f"and geographic ones ({', '.join(names[r] for r in sorted(geographic_cols))}); keep one pair"
        )
    pair = ("easting", "northing") if projected_cols else ("lon", "lat")
    if len(projected_cols) == 1 or len(geographic_cols) == 1:
        have = (projected_cols or geographic_cols).pop()
        partner = {"easting": "northing", "northing": "easting", "lon": "latitude", "lat": "longitude"}[have]
        raise SurveyError(f"{path}: row {header_row}: column '{names[have]}' has no {partner} column beside it")
    missing = [r for r in ("name",) + pair if r not in index]
    if missing:
        if len(cells) == 1:
            hint = f"the header has one column ({found}): the delimiter must be comma, semicolon or tab"
        else:
            hint = f"found {found}"
        raise SurveyError(
            f"{path}: row {header_row}: no usable columns: need a name column (name/id/label/point) and "
            f"easting/northing (e/east/easting/x, n/north/northing/y) or lon/lat; {hint}"
        )

    # The CRS the coordinates are in, checked against what the columns say.
    if crs is None:
        if pair == ("lon", "lat"):
            crs_obj = parse_crs("EPSG:4326", "survey CRS")
        else:
            raise SurveyError(
                f"{path}: row {header_row}: easting/northing columns need a declared CRS (e.g. crs='EPSG:32633'); none was given"
            )
    else:
        crs_obj = parse_crs(crs, f"{path}: survey CRS")
    if pair == ("lon", "lat") and not crs_obj.is_geographic:
        raise SurveyError(
            f"{path}: row {header_row}: columns '{names['lon']}'/'{names['lat']}' hold degrees "
            f"but the declared CRS {crs} is not geographic"
        )
    if pair == ("easting", "northing") and crs_obj.is_geographic:
        if {normalise_header(names[r])[0] for r in pair} & _PROJECTED_NAMES:
            raise SurveyError(
                f"{path}: row {header_row}: columns '{names['easting']}'/'{names['northing']}' are "
                f"easting/northing but the declared CRS {crs} is geographic"
            )
    if not (crs_obj.is_geographic or crs_obj.is_projected):
        raise CrsError(f"{path}: survey CRS {crs} is neither geographic nor projected")
    _check_units(f"{path}: row {header_row}", units, names, crs_obj)

    xi, yi = index[pair[0]], index[pair[1]]
    ni, hi = index["name"], index.get("height")
    geographic = bool(crs_obj.is_geographic)
    points: List[SurveyPoint] = []
    seen: Dict[str, int] = {}
    for row, line in lines[k + 1:]:
        if line.lstrip().startswith("#"):
            continue
        fields = next(csv.reader([line], delimiter=delimiter))
        if len(fields) != len(cells):
            raise SurveyError(
                f"{path}: row {row}: {len(fields)} fields where the header has {len(cells)} "
                f"({_DELIMITER_NAMES[delimiter]}-delimited)"
            )
        name = fields[ni].strip()
        if not name:
            raise SurveyError(f"{path}: row {row}: the point has no name")
        if name in seen:
            raise SurveyError(f"{path}: row {row}: duplicate point name '{name}' (first on row {seen[name]})")
        x = _number(fields[xi], delimiter, path, row, names[pair[0]])
        y = _number(fields[yi], delimiter, path, row, names[pair[1]])
        z = None
        if hi is not None and fields[hi].strip():
            z = _number(fields[hi], delimiter, path, row, names["height"])
        if geographic and not (-180.0 <= x <= 360.0 and -90.0 <= y <= 90.0):
            raise SurveyError(
                f"{path}: row {row}: ({x:g}, {y:g}) are not longitude/latitude degrees: mixed units, or the wrong CRS"
            )
        seen[name] = row
        points.append(SurveyPoint(name, x, y, z, row))
    if not points:
        raise SurveyError(f"{path}: row {header_row}: the survey file holds a header but no point")
    label = crs_label(crs_obj)
    columns = {("x" if r in ("easting", "lon") else "y" if r in ("northing", "lat") else r): names[r] for r in index}
    return Survey(path, label, label, geographic, heights, tuple(points), columns, delimiter)


def _finite(value, source: str, where: str, what: str) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise SurveyError(f"{source}: {where}: {what} '{value}' is not a number") from None
    if not math.isfinite(number):
        raise SurveyError(f"{source}: {where}: {what} {value} is not a finite number")
    return number


def survey_from_points(
    points: Iterable[Tuple[object, object, object, object, int]],
    crs: str,
    heights: Optional[str] = None,
    source: str = "survey layer",
    columns: Optional[Dict[str, str]] = None,
) -> Survey:
    """A survey from points read elsewhere (a QGIS point layer's features), checked as a file is.

    ``points`` yields ``(name, x, y, z, fid)``: x = easting/longitude, y = northing/latitude in
    ``crs`` (required, geographic or projected), z the height or None, fid the feature id named in
    messages. ``heights`` labels the heights as :func:`read_survey` does; ``source`` is the
    survey's ``path`` in messages and in the audit (a layer name or source); ``columns`` the
    fields the roles came from. Raises :class:`SurveyError` naming the source and the feature for
    a point without a name, a duplicate name, a coordinate or height that is not a finite number,
    lon/lat out of range, and a survey without points; :class:`CrsError` for a bad ``crs`` and
    :class:`InputError` for a bad ``heights``.
    """
    if heights is not None and heights not in HEIGHT_KINDS:
        raise InputError(f"heights must be one of {', '.join(HEIGHT_KINDS)} (or not given), got '{heights}'")
    if not crs:
        raise SurveyError(f"{source}: the survey points have no CRS")
    crs_obj = parse_crs(crs, f"{source}: survey CRS")
    if not (crs_obj.is_geographic or crs_obj.is_projected):
        raise CrsError(f"{source}: survey CRS {crs} is neither geographic nor projected")
    geographic = bool(crs_obj.is_geographic)
    out: List[SurveyPoint] = []
    seen: Dict[str, int] = {}
    for name, x, y, z, fid in points:
        text = "" if name is None else str(name).strip()
        if not text:
            raise SurveyError(f"{source}: feature {fid}: the point has no name")
        where = f"feature {fid} ('{text}')"
        if text in seen:
            raise SurveyError(f"{source}: {where}: duplicate point name '{text}' (first on feature {seen[text]})")
        px = _finite(x, source, where, "x")
        py = _finite(y, source, where, "y")
        pz = None if z is None else _finite(z, source, where, "height")
        if geographic and not (-180.0 <= px <= 360.0 and -90.0 <= py <= 90.0):
            raise SurveyError(
                f"{source}: {where}: ({px:g}, {py:g}) are not longitude/latitude degrees: mixed units, or the wrong CRS"
            )
        seen[text] = fid
        out.append(SurveyPoint(text, px, py, pz, int(fid)))
    if not out:
        raise SurveyError(f"{source}: the survey holds no point")
    label = crs_label(crs_obj)
    return Survey(str(source), label, label, geographic, heights, tuple(out), dict(columns or {}), "", "feature")


def survey_to_crs(survey: Survey, target_crs, cache=None) -> Survey:
    """The survey with x/y in ``target_crs`` (a pyproj CRS or anything :func:`georef.parse_crs` reads).

    One pyproj Transformer (``always_xy=True``) for the whole survey, from ``cache`` (a
    :class:`georef.TransformerCache`, shared with the run) when given. Heights are carried
    unchanged. A point that does not transform raises :class:`SurveyError` naming it.
    """
    ensure_proj_data()
    src = parse_crs(survey.crs, f"{survey.path}: survey CRS")
    dst = target_crs if hasattr(target_crs, "to_wkt") else parse_crs(target_crs, "target CRS")
    if src == dst:
        return replace(survey, crs=crs_label(dst), geographic=bool(dst.is_geographic))
    try:
        tr = (cache or TransformerCache()).get(src, dst)
        xs, ys = tr.transform([p.x for p in survey.points], [p.y for p in survey.points])
    except ProjError as exc:
        raise CrsError(f"{survey.path}: no transformation from {survey.crs} to {crs_label(dst)} ({exc})") from None
    moved = []
    for p, x, y in zip(survey.points, xs, ys):
        if not (math.isfinite(x) and math.isfinite(y)):
            raise SurveyError(f"{survey.path}: {survey.item} {p.row}: point '{p.name}' cannot be transformed to {crs_label(dst)}")
        moved.append(replace(p, x=float(x), y=float(y)))
    return replace(survey, crs=crs_label(dst), geographic=bool(dst.is_geographic), points=tuple(moved))
