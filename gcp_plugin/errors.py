"""The engine's exception hierarchy, and the warnings a run collects.

Every error the engine raises on purpose derives from :class:`GcpError` and carries a
one-line message that names the input and the problem. The CLI turns these into exit
code 2 and one line on stderr; the Processing algorithms into ``QgsProcessingException``.
"""

import logging
from typing import Callable, List, Optional


class GcpError(Exception):
    """Base of every error the engine raises on purpose."""


class InputError(GcpError):
    """An input file or parameter cannot be used (missing, unreadable, out of range)."""


class CrsError(GcpError):
    """A coordinate reference system is unknown, unsuitable or cannot be transformed."""


class TemplateError(GcpError):
    """A target template is missing, unreadable, blank or does not fit the tiles."""


class SurveyError(GcpError):
    """A survey (GCP coordinate) file cannot be parsed."""


class OutputError(GcpError):
    """An output cannot be written."""


class VerifyError(GcpError):
    """An audit log fails verification."""


class Cancelled(GcpError):
    """The run was cancelled by the caller."""


def warning_sink(warnings: List[str], logger: logging.Logger, on_warning: Optional[Callable[[str], None]] = None):
    """``warn(message)`` for a run: kept in ``warnings`` (the audit's), logged, and handed to the
    caller's ``on_warning`` (the Processing feedback, the CLI) when there is one."""

    def warn(message: str) -> None:
        warnings.append(message)
        logger.warning(message)
        if on_warning is not None:
            on_warning(message)

    return warn
