"""Where tile and frame jobs run: local worker processes or threads, or the workers of a Dask cluster.

``task_pool(max_workers, scheduler, jobs, processes)`` yields a :class:`concurrent.futures.Executor`.

* With a scheduler address (``tcp://host:8786``) it is a Dask distributed client's executor; the
  jobs are plain engine functions (no QGIS), and their inputs must be readable under the same path
  on the workers.
* With ``processes`` (the tile search asks for it) and more than one worker, it is a pool of local
  worker processes where that is safe (see :func:`_process_context`). The search's verification
  and refinement run many small numpy and SciPy steps that hold Python's GIL, so threads cannot
  spread them over the cores (measured: two threads took as long as one on a textured 8192²
  orthophoto); processes can.
* Otherwise it is a thread pool (OpenCV, numpy and GDAL release the GIL for their large steps).

Every job opens its own dataset handle, so no GDAL handle is ever shared. Callers collect results
by job key, never in completion order, so the outputs do not depend on where, in which kind of
worker or in which order the jobs ran. In worker processes a job looks at :func:`cancel_check`
(a flag the processes share, raised when the caller leaves the pool with an exception: a
cancel, Ctrl-C, an error) instead of the caller's own cancel callable.
"""

import multiprocessing
import os
import signal
import sys
import threading
from concurrent.futures import Executor, ProcessPoolExecutor, ThreadPoolExecutor
from contextlib import contextmanager
from typing import Iterator, Optional

from .opencv import cv2

THREADS_ENV = "GCP_DETECT_THREADS"  # set (to 1) to search tiles in threads, never in forked processes
_CANCEL = None  # in a worker process: the run's shared cancel flag (a multiprocessing Event)


@contextmanager
def task_pool(max_workers: int, scheduler: Optional[str] = None, jobs: Optional[int] = None,
              processes: bool = False) -> Iterator[Executor]:
    """An executor for ``jobs`` jobs (workers are capped at the job count and the core count)."""
    if scheduler:
        from .scheduler import dask_executor  # the Dask backend (optional dependency, imported when asked for)

        with dask_executor(scheduler) as pool:
            yield pool
        return
    # The jobs are CPU-bound (decoding, correlation): workers beyond the machine's cores only
    # compete for them, so the pool is capped at the core count as well as at the job count.
    n = max(1, min(int(max_workers), int(jobs) if jobs else int(max_workers), os.cpu_count() or 1))
    context = _process_context() if processes and n > 1 else None
    if context is not None:
        cancel = context.Event()
        # one OpenCV thread in this process too while it forks: no pool thread of its own to copy
        with _opencv_threads(1), ProcessPoolExecutor(max_workers=n, mp_context=context,
                                                     initializer=_worker_start, initargs=(cancel,)) as pool:
            pool.cancel_check = cancel_check
            pool.kind = f"{n} processes ({context.get_start_method()})"
            try:
                yield pool
            except BaseException:
                cancel.set()  # running jobs stop at their next check; the pool then shuts down
                raise
        return
    with _opencv_threads(1 if n > 1 else None), ThreadPoolExecutor(max_workers=n) as pool:
        pool.kind = f"{n} thread{'s' if n > 1 else ''}"
        yield pool


def pool_kind(pool: Executor) -> str:
    """What the jobs run in, for the log: "2 processes (fork)", "1 thread", "dask"."""
    return getattr(pool, "kind", "dask")


def cancel_check() -> bool:
    """In a worker process: True once the run that started the pool asked to cancel."""
    return _CANCEL is not None and _CANCEL.is_set()


def _worker_start(cancel) -> None:
    """A worker process's start: the shared cancel flag, one OpenCV thread (the processes are the
    parallelism), and Ctrl-C left to the parent, which cancels the run and stops the pool."""
    global _CANCEL
    _CANCEL = cancel
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    cv2.setNumThreads(1)


def _process_context():
    """The multiprocessing context of worker processes, or None (the jobs run in threads).

    Processes are forked: a fresh interpreter ("spawn") would import the caller's main script
    again, which runs a script without a ``__main__`` guard twice. A fork copies only the calling
    thread, so it is safe only where no other thread can hold a lock the child needs (GDAL's
    mid-read): on Linux, from the main thread, and not in the QGIS desktop, whose map canvas reads
    rasters in threads of its own (its algorithms, run in background tasks, use threads).
    """
    if os.environ.get(THREADS_ENV, "").strip().lower() not in ("", "0", "no", "false"):
        return None  # the user's way out, should a fork ever hang where this rule did not foresee it
    if not sys.platform.startswith("linux") or threading.current_thread() is not threading.main_thread():
        return None
    desktop = sys.modules.get("qgis.utils")
    if desktop is not None and getattr(desktop, "iface", None) is not None:
        return None
    return multiprocessing.get_context("fork")


@contextmanager
def _opencv_threads(n: Optional[int]):
    """OpenCV's own thread count for the duration (restored after): the jobs are the parallelism,
    and OpenCV splitting each call over the same cores again only adds overhead."""
    if n is None:
        yield
        return
    before = cv2.getNumThreads()
    cv2.setNumThreads(n)
    try:
        yield
    finally:
        cv2.setNumThreads(before)

