"""The provider, its frozen algorithm ids, and a help string for every parameter."""

import pytest

FROZEN_IDS = {"gcp:detecttargets", "gcp:verifyrun", "gcp:maketarget", "gcp:exportmarkers", "gcp:accuracyreport",
              "gcp:detectframes"}


def test_provider_identity(gcp_provider):
    assert gcp_provider.id() == "gcp"
    assert gcp_provider.name() == "GCP Detect"
    assert {a.id() for a in gcp_provider.algorithms()} == FROZEN_IDS


@pytest.mark.parametrize("alg_id", sorted(FROZEN_IDS))
def test_every_parameter_has_help(gcp_provider, alg_id):
    from qgis.core import QgsApplication

    alg = QgsApplication.processingRegistry().algorithmById(alg_id)
    assert alg is not None
    assert alg.shortHelpString()
    missing = [p.name() for p in alg.parameterDefinitions() if not p.help()]
    assert not missing, f"{alg_id}: parameters without help: {missing}"


def test_detect_parameters_and_defaults(gcp_provider):
    from qgis.core import QgsApplication

    alg = QgsApplication.processingRegistry().algorithmById("gcp:detecttargets")
    defaults = {p.name(): p.defaultValue() for p in alg.parameterDefinitions()}
    assert {"INPUT", "TEMPLATE", "TARGET_CRS", "AOI", "VALIDATED", "REVIEW", "AUDIT_JSON", "CSV"} <= set(defaults)
    assert (defaults["CHUNK_SIZE"], defaults["OVERLAP"], defaults["MAX_WORKERS"]) == (2048, None, 4)
    assert (defaults["MIN_THRESHOLD"], defaults["K_SIGMA"], defaults["SCALES"]) == (0.75, 1.5, "1.0,0.75,0.5")
