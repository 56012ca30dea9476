"""Regenerate resources/models/detect_and_verify.model3 with PyQGIS (run by `make model`).

The model chains gcp:detecttargets -> gcp:verifyrun: the verify step reads the audit log the
detect step wrote, so a run that must not be trusted fails the whole model. It carries the
target (template or built-in type and size) and the survey inputs (CSV or point layer, CRS,
heights) and one residual budget for both steps, so that the budget checks measured residuals.
Every other parameter of a step gets its default as a static value: the model validates in the
modeler without a warning (QgsProcessingModelAlgorithm.validate). Enum values are option strings.
The provider adds every resources/models/*.model3 to the toolbox (processing/provider.py).
"""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "pkgroot"))

from gcp_detect.gcp_plugin.params import ControlParams  # noqa: E402
from gcp_detect.processing.base import (  # noqa: E402
    FILE_BEHAVIOR_FILE,
    NUMBER_DOUBLE,
    SOURCE_POINT,
    SOURCE_RASTER,
    enum_parameter,
)
from gcp_detect.processing.params import (  # noqa: E402
    DEFAULT_TARGET_TYPE,
    FIELD_ANY,
    HEIGHT_OPTIONS,
    TARGET_TYPES,
    SurveyParameters,
    TargetParameters,
)
from gcp_detect.processing.provider import GcpProvider  # noqa: E402
from qgis.core import (  # noqa: E402
    QgsApplication,
    QgsProcessingDestinationParameter,
    QgsProcessingModelAlgorithm,
    QgsProcessingModelChildAlgorithm,
    QgsProcessingModelChildParameterSource,
    QgsProcessingModelOutput,
    QgsProcessingModelParameter,
    QgsProcessingParameterCrs,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFile,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
)
from qgis.PyQt.QtCore import QPointF  # noqa: E402

OUT = os.path.join(ROOT, "resources", "models", "detect_and_verify.model3")
NAME = "Detect and verify GCP targets"


def _statics(child, alg_id, sourced):
    """Every parameter of the step not given by the model: its default, as a static value."""
    alg = QgsApplication.processingRegistry().algorithmById(alg_id)
    for p in alg.parameterDefinitions():
        if p.name() in sourced or isinstance(p, QgsProcessingDestinationParameter):
            continue
        if p.defaultValue() is not None:
            child.addParameterSources(p.name(), [QgsProcessingModelChildParameterSource.fromStaticValue(p.defaultValue())])


def build():
    model = QgsProcessingModelAlgorithm(NAME, "Models", "models")
    model.setHelpContent({
        "ALG_DESC": "Detect GCP targets in orthophotos, tie them to the surveyed GCPs when given, then verify the "
                    "run's audit log: the model fails when the run must not be trusted (nothing exported, a marker "
                    "not validated or over the residual budget, a changed export).",
        "INPUT": "One or more orthophotos.",
        "TEMPLATE": "An image of one target (or a folder of them); wins over the built-in target type.",
        "TARGET_TYPE": "Built-in target when no template is given (checkerboard, checkerboard_border, cross_square, "
                       "cross, ring, or a coded type).",
        "TARGET_SIZE": "Side of the built-in target, in the unit below.",
        "TARGET_SIZE_UNIT": "px or m.",
        "GCPS": "Surveyed GCPs as a CSV (name, easting/northing or lon/lat, height).",
        "GCPS_CRS": "CRS of the CSV's coordinates.",
        "GCPS_LAYER": "Surveyed GCPs as a point layer, instead of the CSV.",
        "GCPS_NAME_FIELD": "Field of the GCP layer holding the names.",
        "HEIGHTS": "undeclared, ellipsoidal or orthometric.",
        "MAX_RESIDUAL_M": "Residual budget (m): markers over it go to review, and verification fails if one is exported.",
        "ALG_CREATOR": "GCP Detect",
    })
    params = [
        QgsProcessingParameterMultipleLayers("INPUT", "Input rasters", SOURCE_RASTER),
        QgsProcessingParameterFile("TEMPLATE", "Target template (image or folder)", FILE_BEHAVIOR_FILE, optional=True),
        enum_parameter("TARGET_TYPE", "Built-in target type", TARGET_TYPES, DEFAULT_TARGET_TYPE),
        QgsProcessingParameterNumber("TARGET_SIZE", "Built-in target size", NUMBER_DOUBLE, optional=True, minValue=0.0),
        enum_parameter("TARGET_SIZE_UNIT", "Target size unit", TargetParameters.TARGET_SIZE_UNITS,
                       TargetParameters.TARGET_SIZE_UNITS[0]),
        QgsProcessingParameterFile("GCPS", "Surveyed GCPs (CSV)", FILE_BEHAVIOR_FILE, optional=True),
        QgsProcessingParameterCrs("GCPS_CRS", "CRS of the surveyed GCPs", optional=True),
        QgsProcessingParameterFeatureSource("GCPS_LAYER", "Surveyed GCPs (point layer)", [SOURCE_POINT], optional=True),
        QgsProcessingParameterField("GCPS_NAME_FIELD", "GCP name field", SurveyParameters.DEFAULT_NAME_FIELD,
                                    "GCPS_LAYER", FIELD_ANY, optional=True),
        enum_parameter("HEIGHTS", "Survey heights are", HEIGHT_OPTIONS, HEIGHT_OPTIONS[0]),
        QgsProcessingParameterNumber("MAX_RESIDUAL_M", "Residual budget (m)", NUMBER_DOUBLE,
                                     ControlParams().residual_budget_m, minValue=0.0),
    ]
    for i, p in enumerate(params):
        comp = QgsProcessingModelParameter(p.name())
        comp.setPosition(QPointF(120, 60 + 70 * i))
        model.addModelParameter(p, comp)

    detect = QgsProcessingModelChildAlgorithm("gcp:detecttargets")
    detect.setChildId("detect")
    detect.setDescription("Detect GCP targets")
    detect.setPosition(QPointF(460, 200))
    sourced = {"RESIDUAL_BUDGET_M"}
    for p in params:
        if p.name() != "MAX_RESIDUAL_M":
            detect.addParameterSources(p.name(), [QgsProcessingModelChildParameterSource.fromModelParameter(p.name())])
            sourced.add(p.name())
    detect.addParameterSources("RESIDUAL_BUDGET_M",
                               [QgsProcessingModelChildParameterSource.fromModelParameter("MAX_RESIDUAL_M")])
    _statics(detect, "gcp:detecttargets", sourced)
    outputs = {}
    for name, desc in (("VALIDATED", "Validated markers"), ("REVIEW", "Markers for review"),
                       ("MISSING", "Surveyed GCPs not found"), ("AUDIT_JSON", "Audit log"), ("CSV", "Export CSV")):
        out = QgsProcessingModelOutput(name, desc)
        out.setChildId("detect")
        out.setChildOutputName(name)
        out.setMandatory(name != "MISSING")
        outputs[name] = out
    detect.setModelOutputs(outputs)
    model.addChildAlgorithm(detect)

    verify = QgsProcessingModelChildAlgorithm("gcp:verifyrun")
    verify.setChildId("verify")
    verify.setDescription("Verify the run")
    verify.setPosition(QPointF(780, 200))
    verify.addParameterSources(
        "AUDIT_JSON", [QgsProcessingModelChildParameterSource.fromChildOutput("detect", "AUDIT_JSON")]
    )
    verify.addParameterSources(
        "MAX_RESIDUAL_M", [QgsProcessingModelChildParameterSource.fromModelParameter("MAX_RESIDUAL_M")]
    )
    verify_out = QgsProcessingModelOutput("SUMMARY", "Verification summary")
    verify_out.setChildId("verify")
    verify_out.setChildOutputName("SUMMARY")
    verify.setModelOutputs({"SUMMARY": verify_out})
    model.addChildAlgorithm(verify)
    ok, issues = model.validate()
    if not ok:
        sys.exit("the model does not validate: " + "; ".join(issues))
    return model


def main() -> None:
    app = QgsApplication([], False)
    app.initQgis()
    provider = GcpProvider()
    QgsApplication.processingRegistry().addProvider(provider)
    model = build()
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    if not model.toFile(OUT):
        sys.exit(f"cannot write {OUT}")
    print(OUT)
    print("parameters:", ", ".join(p.name() for p in model.parameterDefinitions()))
    app.exitQgis()


if __name__ == "__main__":
    main()
