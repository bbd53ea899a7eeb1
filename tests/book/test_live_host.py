"""The live figures under the page's Python without scipy (book/_ext/live/host.py).

The worker loads only the packages the figures import (bytecode.mjs finds them). A flight
finds its roots with rocketlib's own Brent's method and ambiance is imported with
scipy.optimize deferred (``host.import_ambiance``), so no figure needs scipy: its 13 MB
package and OpenBLAS stay out of a figure's start.
"""

import subprocess
import sys
from pathlib import Path

import pytest

HOST = Path(__file__).resolve().parents[2] / "book" / "_ext" / "live" / "host.py"

ABSENT = """
import sys, types
class Absent:  # scipy is not installed, as in the browser before a solver needs it
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] == "scipy":
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
sys.meta_path.insert(0, Absent())
host = types.ModuleType("live_host")
exec(open(sys.argv[1]).read(), host.__dict__)
"""


def _run(code):
    done = subprocess.run([sys.executable, "-c", ABSENT + code, str(HOST)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-1500:]
    return done.stdout


@pytest.mark.parametrize("figure", ["fig-13-3", "fig-13-4", "fig-13-8"])
def test_each_figure_draws_and_moves_without_scipy(figure):
    out = _run(f"""
import json
h = host.Host()
control = json.loads(h.open("c", {figure!r}, False))["controls"][0]
before = h.frame("c")[2]
if control["kind"] == "choices":
    move = {{control["name"]: [0]}}
else:
    move = {{control["name"]: str(control["max"] if control["kind"] != "log-slider"
                                 else 10 ** control["max"])}}
h.set("c", json.dumps(move))
width, height, after, _ = h.frame("c")
print(width * height * 4 == len(after), after != before,
      any(m.startswith("scipy") for m in sys.modules))
""")
    assert out.split() == ["True", "True", "False"]


def test_ambiance_imports_the_real_scipy_on_use():
    # the stand-in leaves sys.modules once ambiance is in: its inverse functions (which
    # rocketlib never calls) reach for the real scipy.optimize, which is missing here
    out = _run("""
host.import_ambiance()
import ambiance
print("scipy" in sys.modules, ambiance.Atmosphere(1000.0).speed_of_sound[0] > 300)
try:
    ambiance.Atmosphere.from_pressure(50000.0)
except ModuleNotFoundError as error:
    print(error.name)
""")
    assert out.split() == ["False", "True", "scipy"]


def test_an_early_start_imports_what_the_figures_draw_with_and_opens_none():
    # the worker's early start (the reader asked for Python as each page opens): after it,
    # a click only builds its figure
    out = _run("""
h = host.Host()
explorers = h.prepare()
from rocketlib.widgets import EXPLORERS
print(explorers is EXPLORERS, sorted(explorers) == ["fig-13-3", "fig-13-4", "fig-13-8"],
      "ambiance" in sys.modules, "matplotlib.figure" in sys.modules, h.clients == {})
""")
    assert out.split() == ["True"] * 5
