"""GCP Detect QGIS plugin entry point (the repository root is the plugin folder ``gcp_detect``)."""


def classFactory(iface):  # noqa: N802 (QGIS's name)
    # Here, not at the top: the package is imported outside QGIS too (the engine as gcp_detect.gcp_plugin,
    # in the tests and on Dask workers), and plugin.py needs qgis; QGIS calls this once it has loaded.
    from .plugin import GcpDetectPlugin

    return GcpDetectPlugin(iface)
