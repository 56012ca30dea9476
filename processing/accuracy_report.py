"""gcp:accuracyreport — the page an auditor reads: RMSE, NSSDA 95 %, a table, chips and residual vectors."""

import inspect

from qgis.core import QgsProcessingParameterFileDestination, QgsProcessingParameterString

from ..gcp_plugin.report import write_report
from .base import GcpAlgorithm, engine_errors, make_folders
from .features import control_from_layers, operator_control
from .params import ControlLayers

# The report's default title is the engine's (write_report's own default): one source.
DEFAULT_TITLE = inspect.signature(write_report).parameters["title"].default


class AccuracyReportAlgorithm(ControlLayers, GcpAlgorithm):
    ALG_ID = "accuracyreport"
    ICON = "accuracyreport.svg"
    LISTS_REASONS = True
    TAGS = ("accuracy", "RMSE", "NSSDA", "report", "residuals", "audit")
    NAME = "Accuracy report"
    GROUP = "Control"
    GROUP_ID = "control"
    HELP = (
        "HTML report of the control's accuracy against the survey: RMSE x, y and radial, mean and max "
        "error, the NSSDA 95 % horizontal accuracy (1.7308 x RMSE_r), a per-point table, an image chip with "
        "a crosshair for every marker and a residual vector plot (PNGs beside the HTML)."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS's name)
        self.add_control_layers()
        self.add(QgsProcessingParameterString("TITLE", self.tr("Title"), DEFAULT_TITLE),
                 "Title of the report page.")
        self.add(QgsProcessingParameterFileDestination("OUTPUT", self.tr("Report"), self.tr("HTML files (*.html)")),
                 "The HTML file; its PNGs are written beside it.")

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        (validated, validated_label), (review, review_label) = self.control_layers(parameters, context)
        out = self.parameterAsFileOutput(parameters, "OUTPUT", context)
        with engine_errors():
            matches, _, crs = control_from_layers(validated, review, feedback, (validated_label, review_label))
            make_folders(out)
            report = write_report(out, operator_control(matches, crs), self.parameterAsString(parameters, "TITLE", context))
        stats = report.get("stats", {})
        feedback.pushInfo(self.tr("{n} points, RMSE radial {r} m, NSSDA 95 % {a} m").format(
            n=len(matches), r=stats.get("rmse_r_m"), a=stats.get("nssda_horizontal_95_m")))
        return {"OUTPUT": out}
