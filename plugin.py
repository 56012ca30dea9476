"""The plugin object QGIS creates: it loads the translation for the user's locale, registers the
Processing provider and adds the review panel (toolbar button, Plugins menu entry and
:meth:`GcpDetectPlugin.open_review`, which the REVIEW layers' actions call)."""

import os

from qgis.core import QgsApplication, QgsProject, QgsSettings
from qgis.PyQt.QtCore import QCoreApplication, QLocale, Qt, QTranslator
from qgis.PyQt.QtGui import QIcon

from .processing.base import tr
from .processing.provider import GcpProvider
from .review.session import why_not_reviewable

try:
    from qgis.PyQt.QtGui import QAction  # Qt6
except ImportError:
    from qgis.PyQt.QtWidgets import QAction  # Qt5

I18N = os.path.join(os.path.dirname(__file__), "i18n")
ICONS = os.path.join(os.path.dirname(__file__), "resources", "icons")


def translation_file(locale: str, folder: str = I18N):
    """``i18n/gcp_detect_<locale>.qm`` for a locale such as ``pt_BR`` (then ``pt``), or None."""
    locale = (locale or "").replace("-", "_")
    for name in (locale, locale.split("_")[0]):
        if name:
            path = os.path.join(folder, f"gcp_detect_{name}.qm")
            if os.path.isfile(path):
                return path
    return None


def user_locale() -> str:
    """QGIS's UI locale: ``locale/userLocale`` from QgsSettings, else the system's."""
    value = QgsSettings().value("locale/userLocale", "")
    return str(value) if value else QLocale().name()


class GcpDetectPlugin:
    def __init__(self, iface=None):  # noqa: QGS105 (QGIS hands iface to classFactory)
        self.iface = iface
        self.provider = None
        self.translator = None
        self.review_action = None
        self.dock = None
        path = translation_file(user_locale())
        if path:
            translator = QTranslator()
            if translator.load(path):
                QCoreApplication.installTranslator(translator)
                self.translator = translator

    def initProcessing(self):  # noqa: N802 (QGIS's name)
        if self.provider is None:
            self.provider = GcpProvider()
            QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):  # noqa: N802 (QGIS's name)
        self.initProcessing()
        if self.iface is None:
            return
        self.review_action = QAction(QIcon(os.path.join(ICONS, "review_panel.svg")), tr("Review GCP markers"),
                                     self.iface.mainWindow())
        self.review_action.setObjectName("GcpDetectReview")
        self.review_action.setToolTip(tr("Review GCP markers: step through a REVIEW layer, accept, reject, move"))
        self.review_action.triggered.connect(lambda _checked=False: self.open_review())
        self.iface.addToolBarIcon(self.review_action)
        self.iface.addPluginToMenu(tr("&GCP Detect"), self.review_action)

    def open_review(self, layer_id=None, fid=None):
        """Show the review panel, on layer ``layer_id`` (default: the active layer, if it is a marker
        layer) at feature ``fid``; the REVIEW layer's actions call this."""
        # The panel's widgets (qgis.gui) load when the desktop first opens it: qgis_process and a desktop
        # that never reviews load this plugin for its Processing provider alone.
        from .review.panel import ReviewDock

        if self.dock is None:
            self.dock = ReviewDock(self.iface, self.iface.mainWindow())
            self.iface.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.dock)
        layer = QgsProject.instance().mapLayer(layer_id) if layer_id else None
        if layer is None and not layer_id:
            active = self.iface.activeLayer()
            layer = active if active is not None and why_not_reviewable(active) is None else None
        if layer is not None:
            self.dock.refresh_layers()
            self.dock.set_layer(layer, None if fid is None else int(fid))
        self.dock.show()
        self.dock.raise_()
        self.dock.setFocus()
        return self.dock

    def unload(self):
        if self.dock is not None:
            self.dock.shutdown()
            self.iface.removeDockWidget(self.dock)
            self.dock.deleteLater()
            self.dock = None
        if self.review_action is not None:
            self.iface.removeToolBarIcon(self.review_action)
            self.iface.removePluginMenu(tr("&GCP Detect"), self.review_action)
            self.review_action.deleteLater()
            self.review_action = None
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
        if self.translator is not None:
            QCoreApplication.removeTranslator(self.translator)
            self.translator = None
