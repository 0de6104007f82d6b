"""DXF of the page: TechDraw's own writer, guarded, with ours as the fallback.

TechDraw's writer (ImpExpDxfWrite) dereferences a null spline when OCCT cannot
approximate a B-spline edge of a view, and the whole process dies with SIGSEGV: seen on
a corpus part (Flange_or_Mounting_bracket) with FreeCAD 0.20.2. So where the system can
fork, the writer runs in a forked child that shares the computed page; if the child dies
or stalls, our own writer (``algorithms.output.dxf_writer``) writes the same views instead and
the caller gets a warning that says so.
"""
from __future__ import annotations

import faulthandler
import os
import signal
import time

import TechDraw

from algorithms.drawing.primitives import Drawing
from algorithms.output.dxf_writer import write_dxf

__all__ = ["export_dxf"]

_CHILD_TIMEOUT_S = 120.0
_FATAL_SIGNALS = tuple(getattr(signal, name) for name in
                       ("SIGSEGV", "SIGABRT", "SIGBUS", "SIGFPE", "SIGILL") if hasattr(signal, name))


def export_dxf(page, drawing: Drawing, path: str) -> str | None:
    """Write ``path``; returns None, or a warning when our writer had to stand in."""
    if not hasattr(os, "fork"):
        TechDraw.writeDXFPage(page, path)
        return None
    outcome = _techdraw_in_child(page, path)
    if outcome is None and os.path.isfile(path) and os.path.getsize(path) > 0:
        return None
    with open(path, "w", encoding="ascii", errors="replace") as handle:
        handle.write(write_dxf(drawing))
    return (f"TechDraw's DXF writer failed ({outcome}); the DXF was written by SuperModel's "
            "own writer from the same views")


def _techdraw_in_child(page, path: str) -> str | None:
    """Run TechDraw.writeDXFPage in a forked child; None on success, else what happened."""
    pid = os.fork()
    if pid == 0:  # the child: die plainly on a crash instead of running FreeCAD's handler
        faulthandler.disable()
        for number in _FATAL_SIGNALS:
            signal.signal(number, signal.SIG_DFL)
        try:
            TechDraw.writeDXFPage(page, path)
            code = 0
        except BaseException:
            code = 3
        os._exit(code)
    deadline = time.monotonic() + _CHILD_TIMEOUT_S
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return f"no result after {_CHILD_TIMEOUT_S:.0f} s"
        time.sleep(0.01)
    if os.WIFSIGNALED(status):
        return f"it crashed with signal {signal.Signals(os.WTERMSIG(status)).name}"
    if os.WEXITSTATUS(status) != 0:
        return "it raised an error"
    return None
