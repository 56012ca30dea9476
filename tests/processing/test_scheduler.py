"""gcp:detecttargets with SCHEDULER: the tiles run on a Dask LocalCluster (real worker processes,
which import the engine only, no QGIS) and the outputs are those of a local run."""

import json

import dask
import pytest
from distributed import LocalCluster

from .conftest import layer_pixels
from .test_detect_targets import base_params, run


@pytest.fixture(scope="module")
def cluster():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c:
        yield c


def test_scheduler_is_an_optional_advanced_parameter(gcp_provider):
    from gcp_detect.processing.base import FLAG_ADVANCED
    from qgis.core import QgsApplication, QgsProcessingParameterDefinition

    alg = QgsApplication.processingRegistry().algorithmById("gcp:detecttargets")
    param = alg.parameterDefinition("SCHEDULER")
    assert param is not None and param.type() == "string"
    assert param.flags() & FLAG_ADVANCED
    assert param.flags() & QgsProcessingParameterDefinition.Flag.FlagOptional
    assert not param.defaultValue()
    assert "tcp://host:8786" in param.help() and "tls://host:8786" in param.help()


def test_a_run_on_a_cluster_gives_the_local_outputs(gcp_provider, scenes, tmp_path, cluster):
    scene = scenes["utm"]
    (tmp_path / "local").mkdir()
    (tmp_path / "dask").mkdir()
    local = run(base_params(scene, scenes["template"], tmp_path / "local", SCHEDULER=""))
    remote = run(base_params(scene, scenes["template"], tmp_path / "dask", SCHEDULER=cluster.scheduler_address))
    assert cluster.scheduler.task_prefixes["tile_job"].state_counts["memory"] == 9  # 3 x 3 tiles, all on the cluster
    assert layer_pixels(remote["VALIDATED"]) == layer_pixels(local["VALIDATED"])
    assert layer_pixels(remote["REVIEW"]) == layer_pixels(local["REVIEW"])
    recall, false_hits, _ = scene.score(layer_pixels(remote["VALIDATED"]))
    assert recall >= 0.95 and false_hits == 0
    assert (tmp_path / "dask" / "export.csv").read_bytes() == (tmp_path / "local" / "export.csv").read_bytes()
    doc = json.loads((tmp_path / "dask" / "audit.json").read_text(encoding="utf-8"))
    assert doc["parameters"]["scheduler"] == cluster.scheduler_address
    local_doc = json.loads((tmp_path / "local" / "audit.json").read_text(encoding="utf-8"))
    assert local_doc["parameters"]["scheduler"] is None and doc["detections"] == local_doc["detections"]


def test_an_unreachable_scheduler_is_a_processing_exception(gcp_provider, scenes, tmp_path):
    from qgis.core import QgsProcessingException

    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}), pytest.raises(QgsProcessingException) as err:
        run(base_params(scenes["utm"], scenes["template"], tmp_path, SCHEDULER="tcp://127.0.0.1:9"))
    message = str(err.value)
    assert "scheduler tcp://127.0.0.1:9 cannot be reached" in message and "Traceback" not in message
    assert not (tmp_path / "audit.json").exists()


def test_a_tls_scheduler_address_is_taken(gcp_provider, scenes, tmp_path, tls_certs):
    """SCHEDULER=tls://... (with Dask's TLS configuration for the client) runs on a TLS-only cluster."""
    scene = scenes["utm"]
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, protocol="tls://", host="127.0.0.1",
                      security=tls_certs.security(), dashboard_address=":0") as tls, \
            dask.config.set(tls_certs.client_config()):
        assert tls.scheduler_address.startswith("tls://")
        remote = run(base_params(scene, scenes["template"], tmp_path, SCHEDULER=f" {tls.scheduler_address} "))
        assert tls.scheduler.task_prefixes["tile_job"].state_counts["memory"] == 9
    doc = json.loads((tmp_path / "audit.json").read_text(encoding="utf-8"))
    assert doc["parameters"]["scheduler"] == tls.scheduler_address
    recall, false_hits, _ = scene.score(layer_pixels(remote["VALIDATED"]))
    assert recall >= 0.95 and false_hits == 0
