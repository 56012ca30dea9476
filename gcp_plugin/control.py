"""What is control: the one rule every consumer of marker rows applies before bundle adjustment.

A row (of a layer, a table, a run) is control only when

- its ``status`` is ``validated`` and the operator did not reject it (``accept`` not set to false), or
- its ``status`` is ``review`` and the operator ticked ``accept``.

Everything else is not control, and some of it is a mistake to stop at rather than skip:

- a table without a ``status`` or an ``accept`` column is not a marker table of GCP Detect;
- a status other than ``validated``/``review``, or an ``accept`` that is neither yes nor no, is doubtful;
- a table given as the *validated* markers that holds review rows nobody accepted is the wrong table
  (typically the REVIEW layer given as VALIDATED): refused whole, never filtered silently.

In the table given as the *review* markers, review rows without ``accept`` are the ones the operator
left out: skipped and counted. Every refusal is an :class:`InputError` naming the table and, where there
is one, the row. ``gcp:exportmarkers``, ``gcp:accuracyreport`` and the engine's own exports
(:attr:`associate.Association.exportable`) all decide through :func:`is_control`.
"""

from dataclasses import dataclass, field
from typing import Any, Iterable, List, Optional, Sequence

from .errors import InputError
from .records import REVIEW, VALIDATED

CONTROL_FIELDS = ("status", "accept")
# The two roles a marker table plays for a consumer.
AS_VALIDATED = "validated"
AS_REVIEW = "review"
_YES = ("true", "t", "yes", "y", "1")
_NO = ("false", "f", "no", "n", "0")


def parse_accept(value: Any, where: str) -> Optional[bool]:
    """The operator's ``accept``: True (ticked), False (rejected) or None (not decided).

    Booleans, 0/1 and the words true/false, yes/no, t/f, y/n, 1/0 (any case) are read; an empty
    value is no decision. Anything else is refused naming ``where``: a doubtful tick is no tick.
    """
    if value is None:
        return None
    if isinstance(value, bool):
        return value
    if isinstance(value, (int, float)) and value in (0, 1):
        return bool(value)
    if isinstance(value, str):
        word = value.strip().lower()
        if not word:
            return None
        if word in _YES:
            return True
        if word in _NO:
            return False
    raise InputError(f"{where}: accept is {value!r}, neither ticked (true) nor unticked (false)")


def parse_status(value: Any, where: str) -> str:
    """``validated`` or ``review``; any other status is refused naming ``where``."""
    status = value.strip().lower() if isinstance(value, str) else value
    if status not in (VALIDATED, REVIEW):
        raise InputError(f"{where}: status is {value!r}, neither {VALIDATED} nor {REVIEW}")
    return status


def is_control(status: Optional[str], accept: Optional[bool] = None) -> bool:
    """The rule: validated and not rejected, or review and accepted."""
    return (status == VALIDATED and accept is not False) or (status == REVIEW and accept is True)


@dataclass
class Row:
    """One marker row as a consumer sees it: ``key`` names it in messages (a feature id, a line)."""

    key: Any
    status: Any
    accept: Any
    reason: Optional[str] = None
    name: Optional[str] = None
    item: Any = None  # what the caller wants back (a feature, a record)


@dataclass
class Selection:
    """The control rows of one table (with ``accept`` parsed) and what was left out."""

    taken: List[Row] = field(default_factory=list)
    not_accepted: List[Row] = field(default_factory=list)  # review rows without accept (review role only)
    rejected: List[Row] = field(default_factory=list)  # validated rows the operator unticked


def check_fields(label: str, names: Sequence[str]) -> None:
    """Refuse a table that lacks the fields the rule reads."""
    missing = [n for n in CONTROL_FIELDS if n not in names]
    if missing:
        raise InputError(
            f"{label}: no {' and no '.join(repr(n) for n in missing)} field, so it is not a marker layer of GCP "
            f"Detect (VALIDATED, REVIEW or OBSERVATIONS): nothing can be taken from it as control")


def _which(row: Row) -> str:
    parts = [f"feature {row.key}"]
    if row.name:
        parts.append(str(row.name))
    if row.reason:
        parts.append(str(row.reason))
    return ", ".join(parts)


def select_control(label: str, names: Sequence[str], rows: Iterable[Row], role: str) -> Selection:
    """The control among ``rows`` of the table ``label`` (field ``names``), given in ``role``.

    ``role`` is :data:`AS_VALIDATED` (the table given as the validated markers: a review row nobody
    accepted refuses the whole table) or :data:`AS_REVIEW` (such rows are skipped). ``row.accept`` of
    the returned rows holds the parsed decision.
    """
    if role not in (AS_VALIDATED, AS_REVIEW):
        raise ValueError(role)
    check_fields(label, names)
    out = Selection()
    for row in rows:
        where = f"{label}, feature {row.key}"
        row.status = parse_status(row.status, where)
        row.accept = parse_accept(row.accept, where)
        if is_control(row.status, row.accept):
            out.taken.append(row)
        elif row.status == REVIEW:
            out.not_accepted.append(row)
        else:
            out.rejected.append(row)
    if role == AS_VALIDATED and out.not_accepted:
        first = out.not_accepted[0]
        n = len(out.not_accepted)
        raise InputError(
            f"{label} is given as the validated markers but holds {n} review row{'s' if n != 1 else ''} nobody "
            f"accepted ({_which(first)}{', ...' if n > 1 else ''}): give the VALIDATED (or OBSERVATIONS) layer "
            f"there and the REVIEW layer as the reviewed markers, where rows ticked accept are taken; nothing "
            f"was written")
    return out
