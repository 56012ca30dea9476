"""executor: where tile jobs run (worker processes, threads), and what a run keeps of it."""

import logging
import multiprocessing
import os
import sys
import threading
import types

import pytest
from gcp_detect.gcp_plugin import pipeline
from gcp_detect.gcp_plugin.errors import Cancelled
from gcp_detect.gcp_plugin.executor import pool_kind, task_pool
from gcp_detect.gcp_plugin.export import write_csv
from gcp_detect.gcp_plugin.pipeline import run_detection

linux = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="worker processes are forked on Linux only")


@pytest.fixture
def outside_desktop(monkeypatch):
    """This process as a script or qgis_process sees it: pytest-qgis sets a desktop iface."""
    utils = sys.modules.get("qgis.utils")
    if utils is not None:
        monkeypatch.setattr(utils, "iface", None)


def _whoami(_):
    return os.getpid()


@linux
def test_jobs_asking_for_processes_run_in_forked_workers(outside_desktop):
    with task_pool(2, jobs=8, processes=True) as pool:
        assert pool_kind(pool) == "2 processes (fork)"
        pids = set(pool.map(_whoami, range(8)))
    assert os.getpid() not in pids
    assert multiprocessing.active_children() == []  # the pool is gone with the run


def test_threads_where_a_fork_is_not_safe(monkeypatch, outside_desktop):
    with task_pool(2, jobs=8, processes=False) as pool:  # frames ask for threads
        assert pool_kind(pool) == "2 threads"
    # the QGIS desktop renders rasters in threads of its own: its lock could be copied mid-read
    monkeypatch.setitem(sys.modules, "qgis.utils", types.SimpleNamespace(iface=object()))
    with task_pool(2, jobs=8, processes=True) as pool:
        assert pool_kind(pool) == "2 threads"
    monkeypatch.setitem(sys.modules, "qgis.utils", types.SimpleNamespace(iface=None))
    kinds = []
    worker = threading.Thread(target=lambda: kinds.append(_kind_here()))  # a caller in a thread of its own
    worker.start()
    worker.join()
    assert kinds == ["2 threads"]
    with task_pool(1, jobs=8, processes=True) as pool:
        assert pool_kind(pool) == "1 thread"
    monkeypatch.setitem(sys.modules, "qgis.utils", types.SimpleNamespace(iface=None))
    monkeypatch.setenv("GCP_DETECT_THREADS", "1")  # the user's way out
    with task_pool(2, jobs=8, processes=True) as pool:
        assert pool_kind(pool) == "2 threads"


def _kind_here():
    with task_pool(2, jobs=8, processes=True) as pool:
        return pool_kind(pool)


@linux
def test_processes_give_the_bytes_one_worker_gives(outside_desktop, ortho, templates, make_params, tmp_path, caplog):
    outputs = []
    for workers in (1, 2):
        with caplog.at_level(logging.INFO, logger="gcp_plugin"):
            result = run_detection([ortho.path], templates, make_params(max_workers=workers))
        path = tmp_path / f"run{workers}.csv"
        write_csv(result.records, str(path))
        outputs.append(path.read_bytes())
    assert "16 tiles searched in 2 processes (fork)" in caplog.text
    assert outputs[0].count(b"\n") > 20 and outputs[0] == outputs[1]


@linux
def test_a_cancel_stops_the_worker_processes(outside_desktop, ortho, templates, make_params):
    ticks = []
    with pytest.raises(Cancelled):
        run_detection([ortho.path], templates, make_params(max_workers=2),
                      progress=lambda done, total, label: ticks.append(done), cancelled=lambda: len(ticks) >= 1)
    assert 1 <= len(ticks) < 16
    assert multiprocessing.active_children() == []


def _dies(*args, **kwargs):
    os._exit(3)  # a worker killed mid-tile (out of memory, say)


@linux
def test_a_worker_that_dies_fails_its_file_with_one_message(outside_desktop, monkeypatch, ortho, templates,
                                                            make_params):
    monkeypatch.setattr(pipeline, "tile_job", _dies)
    result = run_detection([ortho.path], templates, make_params(max_workers=2))
    assert result.inputs[0]["status"] == "failed"
    assert ortho.path in result.inputs[0]["error"] and "worker process stopped" in result.inputs[0]["error"]
    assert result.records == []
