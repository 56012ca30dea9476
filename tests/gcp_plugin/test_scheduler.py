"""scheduler: the Dask backend. Tiles sent to a LocalCluster of real worker processes give exactly
the records of a local run; an unreachable scheduler, one without workers, workers without the
engine and a missing dask.distributed are each one clear error.

The workers are spawned processes: they get this process's ``sys.path`` (so ``gcp_detect`` from
``build/pkgroot``) and import the engine as ``gcp_detect.gcp_plugin``, as the jobs name it.
"""

import json
import os
import shutil
import socket
import subprocess
import sys
from dataclasses import asdict
from pathlib import Path

import dask
import gcp_detect.gcp_plugin as engine
import numpy as np
import pytest
from distributed import LocalCluster
from gcp_detect.gcp_plugin.cli import main
from gcp_detect.gcp_plugin.errors import GcpError, InputError
from gcp_detect.gcp_plugin.pipeline import parse_scales, run_detection
from gcp_detect.gcp_plugin.scheduler import SCATTER_BYTES, dask_executor

PLUGIN_DIR = Path(engine.__file__).parent.parent  # the plugin folder: there `gcp_plugin` is top-level
QUICK = {"distributed.comm.timeouts.connect": "2s"}


@pytest.fixture(scope="module")
def cluster():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c:
        yield c


def in_memory(cluster, prefix: str) -> int:
    """How many tasks named ``prefix-...`` (jobs, or scattered data named by type) have been held on
    the cluster (its scheduler runs in this process and counts the tasks that entered each state)."""
    found = cluster.scheduler.task_prefixes.get(prefix)
    return 0 if found is None else found.state_counts["memory"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _records(result):
    return [asdict(r) for r in result.records]


def test_a_cluster_run_gives_the_local_records(cluster, ortho, ortho_run, templates, make_params, match_truth):
    jobs, plans = in_memory(cluster, "tile_job"), in_memory(cluster, "SearchPlan")
    remote = run_detection([ortho.path], templates, make_params(scheduler=cluster.scheduler_address))
    assert in_memory(cluster, "tile_job") - jobs == ortho_run.inputs[0]["tiles"] == 16  # every tile ran there
    assert in_memory(cluster, "SearchPlan") - plans == 1  # the plan was sent once, not with each tile
    assert len(remote.records) == len(ortho_run.records) > 20
    assert _records(remote) == _records(ortho_run)  # pixel, score, status, reason, sigma, ... all identical
    assert remote.inputs == ortho_run.inputs and remote.warnings == ortho_run.warnings
    assert remote.parameters["scheduler"] == cluster.scheduler_address
    m = match_truth(remote.exported, ortho.truth)
    assert len(m.pairs) >= 0.95 * len(ortho.targets) and not m.unmatched and m.rmse <= 0.5


def test_the_cli_with_a_scheduler_writes_the_local_outputs(cluster, scenes, small_layout, template_path, sizes,
                                                            tmp_path, capsys):
    scene = scenes(1024, 1024, small_layout, seed=1)
    common = [scene.path, "--template", template_path, "--chunk-size", sizes.chunk, "--overlap", sizes.overlap,
              "--scales", "1.0", "--project-id", "site1", "--quiet"]
    assert main(["detect", *map(str, common), "--out", str(tmp_path / "local")]) == 0
    assert main(["detect", *map(str, common), "--out", str(tmp_path / "dask"),
                 "--scheduler", f" {cluster.scheduler_address} "]) == 0
    assert capsys.readouterr().err == ""
    local, remote = (tmp_path / "local" / "site1_gcp_export.csv"), (tmp_path / "dask" / "site1_gcp_export.csv")
    assert remote.read_bytes() == local.read_bytes() and local.read_text().count("\n") == len(small_layout) + 1
    audit = tmp_path / "dask" / "site1_gcp_audit.json"
    doc = json.loads(audit.read_text(encoding="utf-8"))
    assert doc["parameters"]["scheduler"] == cluster.scheduler_address
    local_doc = json.loads((tmp_path / "local" / "site1_gcp_audit.json").read_text(encoding="utf-8"))
    assert local_doc["parameters"]["scheduler"] is None
    assert doc["detections"] == local_doc["detections"]
    assert main(["verify", str(audit)]) == 0
    assert capsys.readouterr().out.startswith(f"OK: {len(small_layout)} validated markers")


def _cli(*args, env=None):
    return subprocess.run([sys.executable, "-m", "gcp_plugin", *map(str, args)], cwd=PLUGIN_DIR,
                          capture_output=True, text=True, timeout=180, env={**os.environ, **(env or {})})


def _one_error_line(proc, *needles):
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2, proc.stderr
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert lines[0].startswith("error: ") and all(n in lines[0] for n in needles), lines[0]
    return lines[0]


def _cli_detect(scene_path, template_path, out, scheduler):
    return _cli("detect", scene_path, "--template", template_path, "--out", out, "--project-id", "p",
                "--chunk-size", 512, "--overlap", 128, "--scales", "1.0", "--scheduler", scheduler,
                env={"DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT": "1s"})


def test_an_unreachable_scheduler_is_one_error_line(scenes, small_layout, template_path, tmp_path):
    address = f"tcp://127.0.0.1:{free_port()}"
    proc = _cli_detect(scenes(1024, 1024, small_layout, seed=1).path, template_path, tmp_path / "out", address)
    _one_error_line(proc, f"scheduler {address} cannot be reached", "dask scheduler")
    assert not (tmp_path / "out" / "p_gcp_audit.json").exists()


def test_workers_without_the_engine_are_one_error_line(cluster, scenes, small_layout, template_path, tmp_path):
    # `python -m gcp_plugin` in the plugin folder names its jobs gcp_plugin.search.tile_job; the
    # cluster's workers only know the engine as gcp_detect.gcp_plugin.
    proc = _cli_detect(scenes(1024, 1024, small_layout, seed=1).path, template_path, tmp_path / "out",
                       cluster.scheduler_address)
    line = _one_error_line(proc, f"scheduler {cluster.scheduler_address}", "2 of 2 workers",
                           "cannot import gcp_plugin", "pip install")
    assert "pyproject.toml" in line
    assert not (tmp_path / "out" / "p_gcp_audit.json").exists()


def test_a_scheduler_without_workers_is_refused():
    with LocalCluster(n_workers=0, processes=False, dashboard_address=":0") as empty, dask.config.set(QUICK):
        with pytest.raises(InputError, match=r"has no workers .*dask worker"):
            with dask_executor(empty.scheduler_address):
                pass


def test_without_dask_distributed_the_error_says_how_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # `import distributed` now raises ImportError
    with pytest.raises(InputError, match=r"scheduler tcp://h:8786: .*not installed.*pip install \"dask\[distributed\]\""):
        with dask_executor("tcp://h:8786"):
            pass


def test_the_executor_shares_big_arguments_and_reports_failures(cluster):
    big = np.arange(2 * SCATTER_BYTES // 8, dtype=np.float64)  # 16 KiB: scattered once
    with dask_executor(cluster.scheduler_address) as pool:
        futures = [pool.submit(np.sum, big) for _ in range(4)]
        assert [f.result(timeout=60) for f in futures] == [float(big.sum())] * 4
        shared = [ts for key, ts in cluster.scheduler.tasks.items() if ts.who_wants and not ts.run_spec]
        # scattered once, not once per job (it is broadcast, but how many workers hold a copy when
        # is Dask's business: the jobs that need it fetch it)
        assert len(shared) == 1 and len(shared[0].who_has) >= 1
        with pytest.raises(InputError, match="scales 'x'"):  # an engine error comes back as raised
            pool.submit(parse_scales, "x").result(timeout=60)
        with pytest.raises(GcpError, match=r"a job failed on the cluster \(ZeroDivisionError: integer division"):
            pool.submit(divmod, 1, 0).result(timeout=60)


@pytest.mark.parametrize("changed", [False, True])
def test_a_command_line_worker_needs_the_same_engine_sources(tmp_path, changed):
    # A `dask worker` started from the command line, as on a real cluster, with a copy of the plugin
    # on its PYTHONPATH (what the README says for runs from QGIS). A copy that differs in one line has
    # the same version number but could give other results: it is refused.
    copy = tmp_path / "plugins" / "gcp_detect"
    shutil.copytree(PLUGIN_DIR / "gcp_plugin", copy / "gcp_plugin", ignore=shutil.ignore_patterns("__pycache__"))
    (copy / "__init__.py").write_text("", encoding="utf-8")
    if changed:
        with open(copy / "gcp_plugin" / "records.py", "a", encoding="utf-8") as fh:
            fh.write("# changed\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(tmp_path / "plugins")
    with LocalCluster(n_workers=0, processes=False, protocol="tcp://", dashboard_address=":0") as empty:
        worker = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", empty.scheduler_address,
                                   "--nthreads", "1", "--no-nanny", "--no-dashboard"],
                                  cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            with dask.config.set({"distributed.comm.timeouts.connect": "30s"}):
                if changed:
                    with pytest.raises(InputError, match=r"1 of 1 workers run another engine, .*other sources"):
                        with dask_executor(empty.scheduler_address):
                            pass
                else:
                    with dask_executor(empty.scheduler_address) as pool:
                        assert pool.submit(parse_scales, "0.5:0.5").result(timeout=60) == (0.5,)
        finally:
            worker.terminate()
            try:
                worker.wait(timeout=15)
            except subprocess.TimeoutExpired:  # a worker still closing its comms: its exit is not under test
                worker.kill()
                worker.wait(timeout=30)
