"""A real orthophoto run for the review tests: a rendered 2 cm scene, a survey with one GCP displaced
(review: residual_exceeds_budget) and one target nobody surveyed (review: unmatched_detection),
detected once per session into GeoPackages; each test edits its own copy."""

import os
import shutil

import pytest

PIXEL_M = 0.02
ORIGIN = (500000.0, 5000000.0)
SIZE = 640
TARGET_PX = 40


class Run:
    def __init__(self, folder, raster, template, targets, outputs):
        self.folder, self.raster, self.template, self.targets, self.outputs = folder, raster, template, targets, outputs

    def layer(self, key, tmp_path):
        """A copy of output ``key`` (VALIDATED, REVIEW, MISSING) as a GeoPackage layer of its own."""
        from qgis.core import QgsVectorLayer

        src = self.outputs[key]
        dst = os.path.join(str(tmp_path), os.path.basename(src))
        shutil.copyfile(src, dst)
        layer = QgsVectorLayer(dst, key, "ogr")
        assert layer.isValid(), dst
        return layer


@pytest.fixture(scope="session")
def ortho_run(qgis_processing, tmp_path_factory):
    from gcp_detect.gcp_plugin import synthetic
    from gcp_detect.gcp_plugin.synthetic import Shape
    from gcp_detect.processing.provider import GcpProvider
    from qgis.core import QgsApplication

    import processing

    registry = QgsApplication.processingRegistry()
    if registry.providerById("gcp") is None:
        provider = GcpProvider()
        assert registry.addProvider(provider)
        _keep.append(provider)
    folder = tmp_path_factory.mktemp("ortho_run")
    targets = [Shape("checker", 120.4, 130.6, TARGET_PX, 10.0), Shape("checker", 480.3, 150.2, TARGET_PX, -25.0),
               Shape("checker", 150.7, 470.4, TARGET_PX, 40.0), Shape("checker", 500.2, 500.8, TARGET_PX, 0.0)]
    raster = str(folder / "ortho.tif")
    synthetic.render_orthophoto(raster, SIZE, SIZE, targets, seed=3)
    template = str(folder / "template.png")
    synthetic.write_template(template, TARGET_PX)
    rows = ["name,easting,northing,height"]
    for k, t in enumerate(targets[:3]):  # the fourth target is not surveyed
        e, n = ORIGIN[0] + t.x * PIXEL_M, ORIGIN[1] - t.y * PIXEL_M
        rows.append(f"P{k},{e + (0.2 if k == 0 else 0.0):.4f},{n:.4f},{200 + k}")  # P0 surveyed 20 cm east
    survey = folder / "gcps.csv"
    survey.write_text("\n".join(rows) + "\n", encoding="utf-8")
    outputs = {key: str(folder / f"{key.lower()}.gpkg") for key in ("VALIDATED", "REVIEW", "MISSING")}
    processing.run("gcp:detecttargets", {
        "INPUT": [raster], "TEMPLATE": template, "GCPS": str(survey), "GCPS_CRS": "EPSG:32633", "HEIGHTS": 2,
        "AUDIT_JSON": str(folder / "audit.json"), "CSV": str(folder / "markers.csv"), **outputs,
    })
    return Run(str(folder), raster, template, targets, outputs)


_keep = []
