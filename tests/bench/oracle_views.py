"""The oracle's verdict on our core with absolute lengths (mm) for chosen views of one part.

Run: ``PYTHONPATH=$PWD .venv/bin/python tests/bench/oracle_views.py PART Front,Top``. Shares
alone mislead when a change moves confirmed lines out of the judged set (tangent edges).
"""
import sys

from supermodel_wb.freecad_env import ensure_module_paths  # noqa: E402

ensure_module_paths()

from algorithms.drawing.primitives import Projection  # noqa: E402
from algorithms.drawing.views import standard_views  # noqa: E402
from algorithms.hidden_lines.view_lines import as_drawn  # noqa: E402
from supermodel_wb.crosscheck import default_ours  # noqa: E402
from supermodel_wb.loaders import load_part  # noqa: E402
from supermodel_wb.objects import largest_solid  # noqa: E402
from supermodel_wb.oracle_input import OracleSolid  # noqa: E402
from supermodel_wb.projection import project_view  # noqa: E402
path, names = sys.argv[1], sys.argv[2].split(",")
solid, _ = largest_solid(load_part(path).obj.Shape)
ours = default_ours()[0](solid)
judge = OracleSolid(solid)
for spec in standard_views(Projection.FIRST_ANGLE, pictorial=True):
    if spec.name not in names:
        continue
    mine = ours(spec)
    theirs = project_view(solid, spec, True).curves
    drawn, _ = as_drawn(list(mine.curves), list(mine.tangent_curves), theirs)
    v = judge.view(spec).judge(drawn)
    print(path.split("/")[-1][:30], spec.name, "vis %.2f%% of %.1f wrong %.1f" % (100 * (v.visible_correct or 1), v.visible_length, v.visible_length - v.visible_confirmed),
          "| hid %.2f%% of %.1f wrong %.1f" % (100 * (v.hidden_correct or 1), v.hidden_length, v.hidden_length - v.hidden_confirmed),
          "| missing %.1f (vis %.1f hid %.1f)" % (v.missing, v.missing_visible, v.missing_hidden), flush=True)
