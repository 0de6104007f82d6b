"""The decision panel: after "Make drawing", why each view is on the sheet (thesis 6.2-6.6).

It reads the ``DecisionReport`` the drawing stored on its ``SuperModel`` object, so the
panel shows the same evidence as ``report.json`` and can be reopened from a saved document.
The decisions' words come from ``algorithms.output.wording``, from each decision's code and
parameters, as the report's do. Imported only when ``FreeCAD.GuiUp``.
"""
from __future__ import annotations

import json

import FreeCADGui as Gui
from PySide import QtGui

from algorithms.output.wording import algorithm_name, criterion, sentence

__all__ = ["DecisionPanel", "show_decision_panel"]


def _words(entry: dict, stored: str, words_of=sentence) -> str:
    """A decision's words (``words_of``: its sentence, criterion or algorithm) from its
    code and parameters; a drawing saved before decisions carried codes keeps its
    ``stored`` words."""
    return words_of(entry) if entry.get("code") else stored


def _evidence_items(parent: QtGui.QTreeWidgetItem, evidence) -> None:
    """Evidence as nested rows: dicts by key, lists by position, values as text."""
    if isinstance(evidence, dict):
        entries = evidence.items()
    elif isinstance(evidence, list) and any(isinstance(v, (dict, list)) for v in evidence):
        entries = ((str(i + 1), v) for i, v in enumerate(evidence))
    else:
        return
    for key, value in entries:
        leaf = not isinstance(value, (dict, list)) or not any(
            isinstance(v, (dict, list)) for v in (value.values() if isinstance(value, dict)
                                                  else value))
        text = "" if isinstance(value, dict) or not leaf else _text(value)
        item = QtGui.QTreeWidgetItem(parent, [str(key), text])
        if not (leaf and not isinstance(value, dict)):
            _evidence_items(item, value)


def _section_items(item: QtGui.QTreeWidgetItem, view: dict) -> None:
    """Algorithm D's verdict on the view and, drawn in section, Algorithm E's and the
    hatching's, each with its evidence."""
    section = view.get("section")
    if section:
        verdict = "section" if section["section"] else "exterior view"
        d_item = QtGui.QTreeWidgetItem(item, [f"Algorithm D ({section['mode']})",
                                              f"{verdict}: "
                                              f"{_words(section, section['steps'][-1])}"])
        _evidence_items(d_item, {"steps": section["steps"], **section["evidence"]})
    drawn = view.get("sectional_view")
    if drawn and drawn.get("algorithm_e"):
        strategy = drawn["algorithm_e"]
        e_item = QtGui.QTreeWidgetItem(item, ["Algorithm E",
                                              _words(strategy, strategy["sentence"])])
        _evidence_items(e_item, strategy)
    if drawn:
        hatching = drawn["hatching"]
        QtGui.QTreeWidgetItem(item, ["hatching", _words(hatching, hatching["sentence"])])


def _text(value) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, list):
        return ", ".join(_text(v) for v in value)
    return str(value)


class DecisionPanel:
    """A task panel listing the drawn views (and the rejected ones) with their evidence."""

    def __init__(self, report: dict, label: str):
        self.form = QtGui.QWidget()
        self.form.setWindowTitle("Views")
        self.form.setToolTip(f"Why each view of {label} is on the sheet")
        layout = QtGui.QVBoxLayout(self.form)
        self.tree = QtGui.QTreeWidget()
        self.tree.setHeaderLabels(["View", "Decision"])
        self.tree.setWordWrap(True)
        layout.addWidget(self.tree)
        for view in report.get("views", []):
            decision = view["decision"]
            words = _words(decision, decision["sentence"])
            item = QtGui.QTreeWidgetItem(self.tree, [view["name"], words])
            item.setToolTip(1, words)
            rows = {"algorithm": _words(decision, decision["algorithm"], algorithm_name),
                    "criterion": _words(decision, decision.get("criterion"), criterion),
                    "chosen": decision.get("chosen"), "runner_up": decision.get("runner_up")}
            for key, text in rows.items():
                if text:
                    QtGui.QTreeWidgetItem(item, [key.replace("_", " "), str(text)])
            evidence = QtGui.QTreeWidgetItem(item, ["evidence", ""])
            _evidence_items(evidence, decision.get("evidence", {}))
            _section_items(item, view)
            item.setExpanded(True)
        for rejected in report.get("view_selection", {}).get("rejected", []):
            QtGui.QTreeWidgetItem(self.tree, [f"not drawn: {rejected['arrow']}",
                                              rejected["rule"]])
        self.tree.resizeColumnToContents(0)
        # The task pane is narrow: the selected row's full text shows below the tree.
        self.detail = QtGui.QLabel()
        self.detail.setWordWrap(True)
        for widget in (self.tree, self.detail):  # fit the pane, do not widen it
            widget.setSizePolicy(QtGui.QSizePolicy.Ignored, QtGui.QSizePolicy.Preferred)
        layout.addWidget(self.detail)
        self.tree.currentItemChanged.connect(self._show_detail)
        if self.tree.topLevelItemCount():
            self.tree.setCurrentItem(self.tree.topLevelItem(0))

    def _show_detail(self, item, _previous=None) -> None:
        if item is not None:
            self.detail.setText(f"<b>{item.text(0)}</b>: {item.text(1)}")

    def rows(self) -> list[str]:
        """The top-level rows' first column: what a test or a user sees listed."""
        return [self.tree.topLevelItem(i).text(0) for i in range(self.tree.topLevelItemCount())]

    def getStandardButtons(self):
        return int(QtGui.QDialogButtonBox.Close)

    def reject(self):
        Gui.Control.closeDialog()
        return True


def show_decision_panel(supermodel) -> DecisionPanel | None:
    """Open the panel for a ``SuperModel`` object's last drawing (None if it has none)."""
    text = getattr(supermodel, "DecisionReport", "")
    if not text:
        return None
    panel = DecisionPanel(json.loads(text), supermodel.Label)
    Gui.Control.closeDialog()
    Gui.Control.showDialog(panel)
    return panel
