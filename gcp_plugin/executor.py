"""Where tile and frame jobs run: a local thread pool, or the workers of a Dask cluster.

``task_pool(max_workers, scheduler)`` yields a :class:`concurrent.futures.Executor`. Without a
scheduler it is a thread pool of ``max_workers`` threads (OpenCV, numpy and GDAL release the
GIL, and every job opens its own dataset handle, so no GDAL handle is ever shared). With a
scheduler address (``tcp://host:8786``) it is a Dask distributed client's executor; the jobs are
plain engine functions (no QGIS), and their inputs must be readable under the same path on the
workers. Callers collect results by job key, never in completion order, so the outputs do not
depend on where or in which order the jobs ran.
"""

import os
from concurrent.futures import Executor, ThreadPoolExecutor
from contextlib import contextmanager
from typing import Iterator, Optional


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
    with _opencv_threads(1 if n > 1 else None), ThreadPoolExecutor(max_workers=n) as pool:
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
