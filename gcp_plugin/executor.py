"""Where tile and frame jobs run: a local thread pool, or the workers of a Dask cluster.

``task_pool(max_workers, scheduler)`` yields a :class:`concurrent.futures.Executor`. Without a
scheduler it is a thread pool of ``max_workers`` threads (OpenCV, numpy and GDAL release the
GIL, and every job opens its own dataset handle, so no GDAL handle is ever shared). With a
scheduler address (``tcp://host:8786``) it is a Dask distributed client's executor; the jobs are
plain engine functions (no QGIS), and their inputs must be readable under the same path on the
workers. Callers collect results by job key, never in completion order, so the outputs do not
depend on where or in which order the jobs ran.
"""

import ctypes
import os
import threading
from concurrent.futures import Executor, ThreadPoolExecutor
from contextlib import contextmanager
from typing import Iterator, List, Optional


@contextmanager
def task_pool(max_workers: int, scheduler: Optional[str] = None, jobs: Optional[int] = None) -> Iterator[Executor]:
    """An executor for ``jobs`` jobs (threads are capped at the job count and the core count)."""
    if scheduler:
        from .scheduler import dask_executor  # the Dask backend (optional dependency)

        with dask_executor(scheduler) as pool:
            yield pool
        return
    # The jobs are CPU-bound (decoding, correlation): threads beyond the machine's cores only
    # compete for them, so the pool is capped at the core count as well as at the job count.
    n = max(1, min(int(max_workers), int(jobs) if jobs else int(max_workers), os.cpu_count() or 1))
    with _opencv_threads(1 if n > 1 else None), blas_threads(1), ThreadPoolExecutor(max_workers=n) as pool:
        yield pool


@contextmanager
def _opencv_threads(n: Optional[int]):
    """OpenCV's own thread count for the duration (restored after): the jobs are the parallelism,
    and OpenCV splitting each call over the same cores again only adds overhead."""
    if n is None:
        yield
        return
    import cv2

    before = cv2.getNumThreads()
    cv2.setNumThreads(n)
    try:
        yield
    finally:
        cv2.setNumThreads(before)


# OpenBLAS (numpy's BLAS on Debian and in the numpy wheels) runs its own threads, which spin for a
# while after every call: beside tile workers that already use every core they only take cycles from
# them (a fifth of the CPU time of a run on textured ground). The engine's matrices are small (least-
# squares normal equations, a few hundred samples), so one BLAS thread loses nothing; and with one
# thread whatever the worker count, no BLAS reduction is split differently from one run to another.
_BLAS_LOCK = threading.Lock()
_BLAS_LIBS: Optional[List[ctypes.CDLL]] = None


def _openblas_libs() -> List[ctypes.CDLL]:
    """The OpenBLAS libraries loaded in this process (found in /proc/self/maps; none elsewhere)."""
    global _BLAS_LIBS
    with _BLAS_LOCK:
        if _BLAS_LIBS is None:
            libs = []
            paths = set()
            try:
                with open("/proc/self/maps") as fh:
                    for line in fh:  # address perms offset dev inode [path]
                        path = line[line.find("/"):].strip() if "/" in line else ""
                        if "openblas" in os.path.basename(path).lower() and os.path.isfile(path):
                            paths.add(path)
            except OSError:
                pass
            for path in sorted(paths):
                try:
                    lib = ctypes.CDLL(path, mode=getattr(os, "RTLD_NOLOAD", 0) | ctypes.RTLD_LOCAL)
                    lib.openblas_get_num_threads.restype = ctypes.c_int
                    lib.openblas_set_num_threads.argtypes = [ctypes.c_int]
                except (OSError, AttributeError):
                    continue
                libs.append(lib)
            _BLAS_LIBS = libs
        return _BLAS_LIBS


def blas_thread_counts() -> List[int]:
    """The thread count of every OpenBLAS loaded in this process (empty when there is none)."""
    import numpy  # noqa: F401  (loads numpy's BLAS, so it is found)

    return [int(lib.openblas_get_num_threads()) for lib in _openblas_libs()]


@contextmanager
def blas_threads(n: int):
    """OpenBLAS's thread count for the duration (restored after); nothing happens without OpenBLAS."""
    import numpy  # noqa: F401

    libs = _openblas_libs()
    before = [int(lib.openblas_get_num_threads()) for lib in libs]
    for lib in libs:
        lib.openblas_set_num_threads(int(n))
    try:
        yield
    finally:
        for lib, m in zip(libs, before):
            lib.openblas_set_num_threads(m)
