"""The Dask backend of :func:`executor.task_pool`: jobs run on the workers of a Dask cluster.

``dask_executor(address)`` connects a ``dask.distributed.Client`` to the scheduler at ``address``
(``tcp://host:8786``, or ``tls://host:8786``), checks that its workers can run the jobs, and yields a
:class:`concurrent.futures.Executor` that submits to them. The client is closed on exit.

What travels: the job function by reference (its module path, e.g.
``gcp_detect.gcp_plugin.search.tile_job``) and its arguments (file paths, tile windows, the
search plan, the parameters), never pixels. So every worker must import the engine under the
name this process uses, and must read the rasters under the same paths (a shared mount). Both are
checked when connecting, the first on every worker (with the engine's version, a digest of its
sources and the libraries the jobs import), and fail with one line naming the scheduler; a worker that fails later turns
into one :class:`GcpError` as well. Arguments larger than ``SCATTER_BYTES`` once pickled (the
search plan with its template banks) are sent to every worker once, not with each job.

Security: a Dask scheduler runs the pickled code any client that reaches its port sends it, so a
plain ``tcp://`` scheduler belongs on a trusted network only. A ``tls://`` address encrypts and
authenticates with certificates: the client's come from Dask's security configuration
(``distributed.comm.tls.ca-file``, ``distributed.comm.tls.client.cert``, ``...client.key``, e.g.
``DASK_DISTRIBUTED__COMM__TLS__CA_FILE``); without them the run stops with one line naming them.

Dask is optional: it is imported here only, when a scheduler is given. The connection timeout is
Dask's ``distributed.comm.timeouts.connect`` (30 s by default; environment variable
``DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT=5s``).
"""

import concurrent.futures as cf
import hashlib
import importlib
import logging
import os
import pickle
import threading
from contextlib import contextmanager
from typing import Dict, Iterator, List, Optional, Tuple

from .errors import GcpError, InputError
from .io import first_line

ENGINE = __package__  # "gcp_plugin", or "gcp_detect.gcp_plugin" inside the QGIS plugin
SCATTER_BYTES = 8 * 1024  # a search plan is 10 KB per template and scale; a tile or the parameters far less
# What the jobs import besides the engine; OpenCV only on first use (gcp_plugin.opencv), so a worker
# without it would fail only mid-run: each is imported on every worker when connecting.
WORKER_MODULES = ("numpy", "cv2", "rasterio", "pyproj")
INSTALL = 'pip install "dask[distributed]"'


def _install_advice() -> str:
    if ENGINE == "gcp_plugin":
        return ("install the engine on every worker (pip install /path/to/gcp_detect: the repository's "
                "pyproject.toml installs gcp_plugin and its dependencies)")
    top = ENGINE.split(".")[0]
    return (f"runs from QGIS use the plugin's copy of the engine: on every worker pip install /path/to/gcp_detect "
            f"(the engine's dependencies) and put the folder holding the plugin folder '{top}' on PYTHONPATH "
            f"(README: Running a block on a Dask cluster)")


def _connect_timeout() -> float:
    # Dask is optional: imported only when a scheduler is used (dask_executor says how to install it)
    import dask.config
    from dask.utils import parse_timedelta

    return float(parse_timedelta(dask.config.get("distributed.comm.timeouts.connect", "30s"), default="seconds"))


@contextmanager
def _quiet_distributed() -> Iterator[None]:
    """Keep distributed's own log lines (connection retries, closing comms) off the console: the
    caller reports one line."""
    logger = logging.getLogger("distributed")
    level = logger.level
    logger.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        logger.setLevel(level)


def _probe_function():
    """A worker-side check, built in a function so that Dask pickles it by value: it must run on a
    worker that cannot import the engine, to say so. It also runs here, for the reference answer."""

    def probe(engine: str, modules: Tuple[str, ...]) -> Dict[str, Optional[str]]:
        out: Dict[str, Optional[str]] = {"error": None, "version": None, "sources": None}
        for name in (engine, *modules):
            try:
                mod = importlib.import_module(name)
            except Exception as exc:  # ImportError, or an engine that fails to import
                text = str(exc).strip()
                out["error"] = f"cannot import {name} ({type(exc).__name__}: {text.splitlines()[0] if text else ''})"
                return out
            if name == engine:
                out["version"] = getattr(mod, "__version__", None)
                folder = os.path.dirname(getattr(mod, "__file__", "") or "")
                if os.path.isdir(folder):  # the engine's sources, to tell two installs of one version apart
                    digest = hashlib.sha256()
                    for entry in sorted(f for f in os.listdir(folder) if f.endswith(".py")):
                        with open(os.path.join(folder, entry), "rb") as fh:
                            digest.update(entry.encode() + b"\0" + fh.read() + b"\0")
                    out["sources"] = digest.hexdigest()
        return out

    return probe


def check_workers(client, address: str, timeout: float) -> List[str]:
    """The addresses of the scheduler's workers, once each has been shown to import the engine (the
    same version and sources as here) and the modules its jobs need. Raises :class:`InputError`
    otherwise."""
    try:
        client.wait_for_workers(1, timeout=timeout)
    except Exception:
        raise InputError(f"scheduler {address} has no workers (none joined within {timeout:g} s); start them "
                         f"with `dask worker {address}`") from None
    probe = _probe_function()
    try:
        answers = client.run(probe, ENGINE, WORKER_MODULES)
    except Exception as exc:
        raise InputError(f"scheduler {address}: its workers could not be checked ({first_line(exc)})") from None
    bad = {w: a["error"] for w, a in answers.items() if a["error"]}
    if bad:
        worker, why = sorted(bad.items())[0]
        raise InputError(f"scheduler {address}: {len(bad)} of {len(answers)} workers cannot run the engine's jobs, "
                         f"e.g. {worker}: {why}; {_install_advice()}")
    here = probe(ENGINE, ())
    other = {w: a for w, a in answers.items() if a["version"] != here["version"] or
             (a["sources"] and here["sources"] and a["sources"] != here["sources"])}
    if other:
        worker, answer = sorted(other.items())[0]
        what = (f"engine version {answer['version']}, this run {here['version']}" if answer["version"] != here["version"]
                else f"engine {answer['version']} with other sources than this run's")
        raise InputError(f"scheduler {address}: {len(other)} of {len(answers)} workers run another engine, e.g. "
                         f"{worker}: {what}; install the same engine on every worker (results must not depend on "
                         f"where the tiles run)")
    return sorted(answers)


class ClusterExecutor(cf.Executor):
    """A concurrent.futures Executor over a Dask client: jobs are submitted with ``pure=False`` (no
    hashing of the arguments), big arguments are scattered once (broadcast), and a job that fails for
    a reason of the cluster's (a worker lost, a job that cannot be unpickled) fails as one
    :class:`GcpError`. An engine error raised by a job (``GcpError``) is passed on unchanged."""

    def __init__(self, client, address: str):
        self._client = client
        self._address = address
        self._shared: Dict[int, tuple] = {}  # id(argument) -> (argument, its scattered future)
        self._futures: set = set()
        self._lock = threading.Lock()
        self._shutdown = False

    def _argument(self, value):
        if value is None or isinstance(value, (str, bytes, int, float, bool)):
            return value
        with self._lock:
            known = self._shared.get(id(value))
            if known is not None and known[0] is value:
                return known[1]
        try:
            size = len(pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL))
        except Exception:  # only cloudpickle can: Dask sends it with the job
            return value
        if size < SCATTER_BYTES:
            return value
        future = self._client.scatter([value], broadcast=True, hash=False)[0]
        with self._lock:
            self._shared[id(value)] = (value, future)  # keeps ``value`` alive: its id stays its own
        return future

    def _failure(self, exc: BaseException) -> BaseException:
        if isinstance(exc, GcpError):
            return exc
        return GcpError(f"scheduler {self._address}: a job failed on the cluster ({type(exc).__name__}: "
                        f"{first_line(exc, 'no message')})")

    def submit(self, fn, /, *args, **kwargs):
        if self._shutdown:
            raise RuntimeError("cannot schedule new futures after shutdown")
        args = tuple(self._argument(a) for a in args)
        kwargs = {k: self._argument(v) for k, v in kwargs.items()}
        remote = self._client.submit(fn, *args, pure=False, **kwargs)
        local: cf.Future = cf.Future()
        with self._lock:
            self._futures.add(remote)

        def settle(done) -> None:  # in a thread of the client's, once the job ended
            with self._lock:
                self._futures.discard(done)
            if not local.set_running_or_notify_cancel():
                return  # cancelled here first
            try:
                if done.status == "finished":
                    local.set_result(done.result())
                    return
                exc = done.exception() if done.status == "error" else None
                local.set_exception(self._failure(exc) if exc is not None else
                                    GcpError(f"scheduler {self._address}: a job was cancelled on the cluster"))
            except BaseException as exc:  # result() raising: the job's result could not be fetched
                if not local.done():
                    local.set_exception(self._failure(exc))

        def forward_cancel(f: cf.Future) -> None:
            if f.cancelled():
                remote.cancel()

        local.add_done_callback(forward_cancel)
        remote.add_done_callback(settle)
        return local

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self._shutdown = True
        with self._lock:
            pending = list(self._futures)
        if pending and (cancel_futures or not wait):
            self._client.cancel(pending)
        elif pending:
            # Dask is optional: imported only when a scheduler is used (dask_executor says how to install it)
            from distributed import wait as dask_wait

            dask_wait(pending)
        with self._lock:
            shared = [f for _, f in self._shared.values()]
            self._shared.clear()
        if shared:
            self._client.cancel(shared)  # release the scattered arguments on the workers


TLS_SETTINGS = ("distributed.comm.tls.ca-file", "distributed.comm.tls.client.cert")


def _env_name(key: str) -> str:
    """The environment variable Dask reads a configuration key from."""
    return "DASK_" + key.upper().replace(".", "__").replace("-", "_")


def _missing_tls_settings() -> List[str]:
    """The TLS settings a client of a tls:// scheduler needs that Dask's configuration lacks (the
    client key may be inside the certificate file, so it is not required)."""
    # Dask is optional: imported only when a scheduler is used (dask_executor says how to install it)
    import dask.config

    return [k for k in TLS_SETTINGS if not dask.config.get(k, None)]


@contextmanager
def dask_executor(address: str) -> Iterator[cf.Executor]:
    """An Executor whose jobs run on the workers of the Dask scheduler at ``address``."""
    address = str(address).strip()
    try:  # Dask is optional: imported here, when a scheduler is asked for, to say how to install it when missing
        from distributed import Client
    except ImportError:
        raise InputError(f"scheduler {address}: the Dask backend needs dask.distributed, which is not installed "
                         f"in this Python; install it with {INSTALL}, or leave the scheduler empty to run here") from None
    tls = address.lower().startswith("tls://")
    if tls:
        missing = _missing_tls_settings()
        if missing:
            raise InputError(f"scheduler {address}: a tls:// scheduler needs the CA and this client's certificate in "
                             f"Dask's security configuration; not set: {', '.join(missing)} (environment "
                             f"{', '.join(_env_name(k) for k in missing)}; README: Running a block on a Dask cluster)")
    timeout = _connect_timeout()
    with _quiet_distributed():
        try:
            client = Client(address, timeout=timeout, set_as_default=False)
        except Exception as exc:
            hint = ("check the address (tls://host:8786), that `dask scheduler` runs there with TLS, and that "
                    "its CA signed this client's certificate (distributed.comm.tls.*)") if tls else \
                "check the address (tcp://host:8786, or tls://host:8786) and that `dask scheduler` runs there"
            raise InputError(f"scheduler {address} cannot be reached ({first_line(exc)}); {hint}") from None
    try:
        check_workers(client, address, timeout)
        pool = ClusterExecutor(client, address)
        try:
            yield pool
        finally:
            pool.shutdown(wait=False, cancel_futures=True)
    finally:
        with _quiet_distributed():
            client.close()
