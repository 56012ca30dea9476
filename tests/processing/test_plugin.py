"""The plugin object registers the provider in initGui() and removes it in unload()."""

import pytest


@pytest.fixture
def no_session_provider(gcp_provider):
    """Take the tests' provider out (the registry deletes it) so the plugin registers its own."""
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    registry.removeProvider(gcp_provider)
    return registry


def test_load_and_unload(qgis_iface, no_session_provider):
    import gcp_detect

    plugin = gcp_detect.classFactory(qgis_iface)
    plugin.initGui()
    provider = no_session_provider.providerById("gcp")
    assert provider is plugin.provider
    assert no_session_provider.algorithmById("gcp:detecttargets") is not None
    plugin.unload()
    assert no_session_provider.providerById("gcp") is None
    assert no_session_provider.algorithmById("gcp:detecttargets") is None


def test_the_plugin_adds_the_models_to_the_toolbox(qgis_iface, no_session_provider):
    import gcp_detect

    plugin = gcp_detect.classFactory(qgis_iface)
    plugin.initGui()
    try:
        model = no_session_provider.algorithmById("gcp:detectandverify")
        assert model is not None and model.displayName() == "Detect and verify GCP targets"
        assert model.validate() == (True, [])
    finally:
        plugin.unload()
