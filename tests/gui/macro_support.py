"""What the GUI test macros share inside FreeCAD: a record of their steps, written as JSON
when the macro ends FreeCAD, a watchdog, a closer of modal dialogs and the screenshot.

``gui_smoke_macro.py`` and ``face_class_macro.py`` import it by name: FreeCAD puts the folder
of a ``.py`` file given on its command line on ``sys.path`` before loading it. Environment:

- ``SUPERMODEL_REPO``: the repository (default: where ``supermodel_wb`` is found)
- ``SUPERMODEL_GUI_SCREENSHOT``: the PNG to write (default: the macro's, in ``out/gui/``)
- ``SUPERMODEL_GUI_RESULT``: the JSON to write (default: the macro's, beside the screenshot)
- ``SUPERMODEL_GUI_TIMEOUT``: seconds before the watchdog gives up (default 180)
"""
import importlib.util
import json
import os
import threading
import time
import traceback

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore, QtGui


def repo_dir():
    if os.environ.get("SUPERMODEL_REPO"):
        return os.environ["SUPERMODEL_REPO"]
    spec = importlib.util.find_spec("supermodel_wb")
    return os.path.dirname(next(iter(spec.submodule_search_locations)))


REPO = repo_dir()
TIMEOUT = float(os.environ.get("SUPERMODEL_GUI_TIMEOUT", "180"))


def last_free_solid(doc, source):
    """The last object of ``doc`` holding a solid that nothing else uses (the one to draw);
    ``source`` names the document in the error when there is none."""
    candidates = [o for o in doc.Objects
                  if hasattr(o, "Shape") and o.Shape.Solids and not o.InList]
    if not candidates:
        raise AssertionError(f"no solid in {source}")
    return candidates[-1]


def settle(seconds=0.3):
    """Let queued events (the panel's refresh, the view's redraw) run."""
    end = time.time() + seconds
    while time.time() < end:
        QtGui.QApplication.processEvents()
        time.sleep(0.02)


def show_page(page):
    """Open ``page`` in its page window, as double-clicking it does."""
    page.ViewObject.show()
    settle(1.0)
    return True


def exported_page_svg(page, result_path, name):
    """``page`` exported as TechDraw's GUI exports it, beside the run's record:
    (path, SVG text)."""
    import TechDrawGui

    path = os.path.join(os.path.dirname(result_path), name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    TechDrawGui.exportPageAsSvg(page, path)
    with open(path, encoding="utf-8") as f:
        return path, f.read()


class MacroRun:
    """One macro's run: ``record`` holds its steps and the dialogs it closed.

    ``label`` starts each step's console line; ``screenshot_name`` and ``result_name`` are
    the files written when the environment names none.
    """

    def __init__(self, label, screenshot_name, result_name):
        self.label = label
        self.screenshot_path = os.path.abspath(os.environ.get(
            "SUPERMODEL_GUI_SCREENSHOT", os.path.join(REPO, "out", "gui", screenshot_name)))
        self.result_path = os.path.abspath(os.environ.get(
            "SUPERMODEL_GUI_RESULT",
            os.path.join(os.path.dirname(self.screenshot_path), result_name)))
        self.record = {"steps": [], "dialogs": [], "ok": False, "started": time.time()}

    def start(self, run_steps):
        """Start the watchdog and the dialog closer, and ``run_steps`` once the GUI is up."""
        dog = threading.Timer(TIMEOUT, self.watchdog)
        dog.daemon = True
        dog.start()
        QtCore.QTimer.singleShot(300, self.close_dialogs)
        QtCore.QTimer.singleShot(1500, run_steps)

    def write_record(self):
        record = self.record
        record["seconds"] = round(time.time() - record["started"], 2)
        record["ok"] = bool(record["steps"]) and all(s["ok"] for s in record["steps"])
        os.makedirs(os.path.dirname(self.result_path), exist_ok=True)
        with open(self.result_path, "w") as f:
            json.dump(record, f, indent=2)

    def finish(self, code=None):
        self.write_record()
        if code is None:
            code = 0 if self.record["ok"] else 1
        os._exit(code)

    def steps_in_order(self, steps):
        """Run ``steps`` ((name, function), ...) until one fails, then finish the run."""
        for name, function in steps:
            if not self.step(name, function):
                break
        self.finish()

    def step(self, name, function):
        """Run one step and record it; a failed step is recorded and the test goes on.

        Returns whether the step succeeded.
        """
        steps = self.record["steps"]
        try:
            detail = function()
            steps.append({"name": name, "ok": True, "detail": detail})
        except Exception as error:  # noqa: BLE001  (record any failure, go on)
            steps.append({"name": name, "ok": False, "detail": f"{error!r}",
                          "traceback": traceback.format_exc()})
        App.Console.PrintMessage(f"{self.label}: {steps[-1]}\n")
        return steps[-1]["ok"]

    def watchdog(self):
        # A thread, not a QTimer: it fires even when the event loop is stuck.
        self.record["steps"].append({"name": "watchdog", "ok": False,
                                     "detail": f"timed out after {TIMEOUT:.0f} s"})
        self.finish(3)

    def close_dialogs(self):
        """Record and close any modal dialog (an error box would block the test)."""
        widget = QtGui.QApplication.activeModalWidget()
        if widget is not None:
            text = widget.text() if hasattr(widget, "text") else widget.windowTitle()
            self.record["dialogs"].append(text)
            widget.close()
        QtCore.QTimer.singleShot(300, self.close_dialogs)

    def save_screenshot(self):
        """Save the main window, painted, as the run's PNG."""
        main_window = Gui.getMainWindow()
        settle(0.2)
        image = QtGui.QGuiApplication.primaryScreen().grabWindow(main_window.winId())
        os.makedirs(os.path.dirname(self.screenshot_path), exist_ok=True)
        if not image.save(self.screenshot_path, "PNG"):
            raise AssertionError(f"could not save {self.screenshot_path}")
        return {"path": self.screenshot_path, "size": [image.width(), image.height()]}
