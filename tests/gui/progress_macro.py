"""GUI progress test, run as a FreeCAD macro: ``freecad progress_macro.py`` (under Xvfb).

Makes a drawing of a plate with 64 holes (some seconds: FreeCAD shows its progress bar
only after two) with the toolbar command, while FreeCAD's real progress indicator is
watched: the one ``supermodel_wb.progress_bar`` finds is wrapped, and at each step the
record notes the calls, the status bar's progress bar and message, and the screenshot
is taken the first time the bar is on screen. Driven by ``test_progress_gui.py``; writes
``out/gui/progress.png`` and ``progress.json`` (see ``macro_support.py``).
"""
import FreeCAD as App
import FreeCADGui as Gui
import Part
from macro_support import MacroRun
from PySide import QtGui

from supermodel_wb import progress_bar

WORKBENCH = "SuperModelWorkbench"
COMMAND = "SuperModel_MakeDrawing"
HOLES_PER_SIDE = 8

run = MacroRun("gui progress", "progress.png", "progress.json")
state = {"calls": [], "bar": [], "messages": [], "screenshot": None}


def status_progress_bar():
    """FreeCAD's progress bar in the status bar (a QProgressBar of its own)."""
    bars = Gui.getMainWindow().statusBar().findChildren(QtGui.QProgressBar)
    if not bars:
        raise AssertionError("no progress bar in the status bar")
    return bars[0]


class WatchedIndicator:
    """FreeCAD's own progress indicator, passed every call; each is noted with what the
    status bar shows after it."""

    def __init__(self, indicator):
        self.indicator = indicator

    def start(self, text, steps):
        state["calls"].append(["start", text, steps])
        self.indicator.start(text, steps)

    def next(self):
        state["calls"].append(["next"])
        self.indicator.next()
        self.look()

    def stop(self):
        state["calls"].append(["stop"])
        self.indicator.stop()

    def look(self):
        bar = status_progress_bar()
        state["bar"].append([bar.isVisible(), bar.value(), bar.maximum()])
        message = Gui.getMainWindow().statusBar().currentMessage()
        if not state["messages"] or state["messages"][-1] != message:
            state["messages"].append(message)
        if bar.isVisible() and state["screenshot"] is None:
            state["screenshot"] = run.save_screenshot()


def watch_the_indicator():
    found = progress_bar.freecad_progress_indicator
    progress_bar.freecad_progress_indicator = lambda: WatchedIndicator(found())
    return {"wrapped": found.__qualname__}


def make_plate():
    doc = App.newDocument("Progress")
    side = 20 * HOLES_PER_SIDE + 20
    plate = Part.makeBox(side, side, 10)
    for i in range(HOLES_PER_SIDE):
        for j in range(HOLES_PER_SIDE):
            plate = plate.cut(Part.makeCylinder(4, 10, App.Vector(20 + 20 * i, 20 + 20 * j, 0)))
    obj = doc.addObject("Part::Feature", "Plate")
    obj.Shape = plate
    doc.recompute()
    Gui.SendMsgToActiveView("ViewFit")
    Gui.Selection.clearSelection()
    Gui.Selection.addSelection(obj)
    state["doc"] = doc
    return {"faces": len(plate.Faces)}


def run_command():
    Gui.activateWorkbench(WORKBENCH)
    Gui.runCommand(COMMAND)
    QtGui.QApplication.processEvents()
    if run.record["dialogs"]:
        raise AssertionError(f"error dialog: {run.record['dialogs'][-1]}")
    pages = [o for o in state["doc"].Objects if o.isDerivedFrom("TechDraw::DrawPage")]
    return {"pages": len(pages), "calls": state["calls"][:1] + state["calls"][-2:],
            "next_calls": sum(c == ["next"] for c in state["calls"]),
            "bar": state["bar"], "messages": state["messages"],
            "bar_after": status_progress_bar().isVisible()}


def screenshot():
    if state["screenshot"] is None:
        raise AssertionError("the progress bar was never on screen")
    return state["screenshot"]


run.start(lambda: run.steps_in_order([
    ("watch the indicator", watch_the_indicator),
    ("make plate", make_plate),
    ("run command", run_command),
    ("screenshot", screenshot),
]))
