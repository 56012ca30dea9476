"""The local task pool: thread counts of the libraries the jobs use."""

import pytest
from gcp_detect.gcp_plugin import executor


def test_jobs_run_with_one_blas_thread_and_the_count_is_restored():
    before = executor.blas_thread_counts()
    if not before:
        pytest.skip("numpy is not linked with OpenBLAS here")
    with executor.task_pool(2, jobs=2) as pool:
        inside = [f.result() for f in [pool.submit(executor.blas_thread_counts) for _ in range(2)]]
    assert inside == [[1] * len(before)] * 2
    assert executor.blas_thread_counts() == before
    with executor.blas_threads(1):
        assert executor.blas_thread_counts() == [1] * len(before)
    assert executor.blas_thread_counts() == before


def test_blas_threads_is_harmless_without_openblas(monkeypatch):
    monkeypatch.setattr(executor, "_BLAS_LIBS", [])
    with executor.blas_threads(1):
        assert executor.blas_thread_counts() == []
