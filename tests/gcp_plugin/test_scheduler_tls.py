"""The Dask backend over TLS: a LocalCluster whose scheduler and workers only speak ``tls://`` with
certificates made for the test (``tls_certs`` in tests/conftest.py: a CA and one certificate for
127.0.0.1 it signs). A client with the
certificates in Dask's security configuration gets the records of a local run; one without them is
refused with one line saying what to configure.

Skipped, with the reason, when dask.distributed or cryptography is not installed.
"""

from dataclasses import asdict

import pytest

distributed = pytest.importorskip("distributed", reason="dask.distributed is not installed: no TLS cluster to test")

import dask  # noqa: E402 (after the skip)
from distributed import LocalCluster  # noqa: E402
from gcp_detect.gcp_plugin.cli import main  # noqa: E402
from gcp_detect.gcp_plugin.errors import InputError  # noqa: E402
from gcp_detect.gcp_plugin.pipeline import run_detection  # noqa: E402
from gcp_detect.gcp_plugin.scheduler import dask_executor  # noqa: E402


@pytest.fixture(scope="module")
def tls_cluster(tls_certs):
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, protocol="tls://", host="127.0.0.1",
                      security=tls_certs.security(), dashboard_address=":0") as c:
        yield c


def test_a_tls_cluster_run_gives_the_local_records(tls_cluster, tls_certs, ortho, ortho_run, templates, make_params):
    address = tls_cluster.scheduler_address
    assert address.startswith("tls://")
    with dask.config.set(tls_certs.client_config()):
        remote = run_detection([ortho.path], templates, make_params(scheduler=address))
    assert [asdict(r) for r in remote.records] == [asdict(r) for r in ortho_run.records]
    assert remote.parameters["scheduler"] == address


def test_the_cli_takes_a_tls_address(tls_cluster, tls_certs, ortho, template_path, tmp_path, capsys):
    with dask.config.set(tls_certs.client_config()):
        code = main(["detect", ortho.path, "--template", template_path, "--scales", "1.0", "--out", str(tmp_path),
                     "--project-id", "tls", "--quiet", "--scheduler", f" {tls_cluster.scheduler_address} "])
    assert code == 0, capsys.readouterr().err
    assert (tmp_path / "tls_gcp_export.csv").is_file()


def test_a_tls_scheduler_without_client_certificates_is_one_clear_error(tls_cluster):
    quick = {"distributed.comm.timeouts.connect": "3s", "distributed.comm.tls.ca-file": None,
             "distributed.comm.tls.client.cert": None, "distributed.comm.tls.client.key": None}
    with dask.config.set(quick), pytest.raises(InputError) as err:
        with dask_executor(tls_cluster.scheduler_address):
            pass
    text = str(err.value)
    assert tls_cluster.scheduler_address in text and "distributed.comm.tls" in text and "\n" not in text
