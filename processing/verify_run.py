"""gcp:verifyrun — fail loudly when an audit log shows a run that must not reach bundle adjustment."""

from qgis.core import (
    QgsProcessingException,
    QgsProcessingOutputString,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
)

from ..gcp_plugin.audit import verify_run
from ..gcp_plugin.errors import VerifyError
from ..gcp_plugin.params import ControlParams
from .base import FILE_BEHAVIOR_FILE, NUMBER_DOUBLE, GcpAlgorithm, engine_bounds


class VerifyRunAlgorithm(GcpAlgorithm):
    ALG_ID = "verifyrun"
    ICON = "verifyrun.svg"
    TAGS = ("verify", "audit", "quality control", "check")
    NAME = "Verify detection run"
    GROUP = "Quality control"
    GROUP_ID = "qualitycontrol"
    HELP = (
        "Reads the audit JSON of a detection run and fails when the log is missing, holds no detection, "
        "exports a marker that is not validated, exports a residual over the budget, mixes target CRSs, "
        "or when an export it lists is missing or was changed after the run."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS's name)
        self.add(
            QgsProcessingParameterFile("AUDIT_JSON", self.tr("Audit log"), FILE_BEHAVIOR_FILE, extension="json"),
            "The audit JSON written by Detect GCP targets.",
        )
        self.add(
            QgsProcessingParameterNumber("MAX_RESIDUAL_M", self.tr("Residual budget (m)"), NUMBER_DOUBLE,
                                         ControlParams().residual_budget_m,
                                         **engine_bounds(ControlParams.LIMITS, "residual_budget_m")),
            "Largest residual, in metres, an exported marker may have. Unknown residuals (no survey) pass.",
        )
        self.addOutput(QgsProcessingOutputString("SUMMARY", self.tr("Summary")))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        path = self.parameterAsFile(parameters, "AUDIT_JSON", context)
        budget = self.parameterAsDouble(parameters, "MAX_RESIDUAL_M", context)
        try:
            summary = verify_run(path, budget)
        except VerifyError as exc:
            raise QgsProcessingException(self.tr("Verification failed: {reason}").format(reason=exc)) from None
        feedback.pushInfo(summary)
        return {"SUMMARY": summary}
