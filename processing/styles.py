"""Layer post-processors that style algorithm outputs from ``resources/styles/*.qml`` once loaded.

QGIS keeps only a pointer to a post-processor, so each instance is held here until it has run.
"""

import os

from qgis.core import QgsProcessingLayerPostProcessorInterface

from .base import tr

STYLES = os.path.join(os.path.dirname(os.path.dirname(__file__)), "resources", "styles")

_alive = []


class StylePostProcessor(QgsProcessingLayerPostProcessorInterface):
    def __init__(self, qml_name: str):
        super().__init__()
        self.qml = os.path.join(STYLES, qml_name)

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802 (QGIS's name)
        if layer is None or not layer.isValid():
            return
        _message, ok = layer.loadNamedStyle(self.qml)
        if not ok and feedback is not None:
            feedback.reportError(tr("style {qml} could not be applied: {message}").format(qml=self.qml, message=_message))
        layer.triggerRepaint()

    @classmethod
    def attach(cls, context, dest_id: str, qml_name: str, name: str = "") -> None:
        """Style layer ``dest_id`` with ``qml_name`` when Processing loads it into the project, under ``name``
        when given (a layer written to a named file keeps the file's name where QGIS prefers it)."""
        if dest_id and context.willLoadLayerOnCompletion(dest_id):
            proc = cls(qml_name)
            _alive.append(proc)
            details = context.layerToLoadOnCompletionDetails(dest_id)
            details.setPostProcessor(proc)
            if name:
                details.name = name


def run_label(project_id: str, inputs) -> str:
    """What tells two runs' layers apart: the project id and the first input's name (+ how many more)."""
    names = [os.path.splitext(os.path.basename(str(p).rstrip("/\\")))[0] for p in inputs if p]
    label = names[0] if names else ""
    if len(names) > 1:
        label += f" +{len(names) - 1}"
    return " ".join(part for part in (project_id, label) if part)


def layer_name(title: str, project_id: str, inputs) -> str:
    """A loaded layer's name: its output's title and the run, e.g. "Validated markers (gcp ortho_0412 +2)"."""
    run = run_label(project_id, inputs)
    return f"{title} ({run})" if run else title
