"""Start-up cost: commands that do no numerical work do not import the numerical stack.

``import scipy.signal`` alone cost 0.4 s and ``pint``'s registry 0.14 s per process (issue 12);
``footcheck --version`` and ``--help`` must not pay for them. Run in a fresh interpreter, since
this test process has imported everything already.
"""

import json
import subprocess
import sys
from pathlib import Path

import pytest

PASS_FILE = str(Path(__file__).resolve().parents[2] / "configs" / "paper" / "span-30m.yaml")

HEAVY = ("scipy", "matplotlib", "pint", "numpy")

PROBE = """
import json, sys
sys.argv = ["footcheck", *{args!r}]
from footcheck.cli import main
try:
    main()
except SystemExit:
    pass
heavy = {heavy!r}
print(json.dumps(sorted({{m.split(".")[0] for m in sys.modules}} & set(heavy))))
"""


def _typer_imports_rich() -> bool:
    """Whether ``import typer`` alone loads rich (typer before 0.17 does: not footcheck's doing)."""
    code = "import sys, typer; print('rich' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    return out.stdout.strip() == "True"


def _numpy_imports_ma() -> bool:
    """Whether ``import numpy`` alone loads numpy.ma (numpy 1.x does; 2.x on first use)."""
    code = "import sys, numpy; print('numpy.ma' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    return out.stdout.strip() == "True"


# --help is drawn by typer with rich (typer.rich_utils), so rich is allowed there; --version
# must not load it unless the installed typer itself does on import
@pytest.mark.parametrize(
    ("args", "heavy"), [(["--version"], (*HEAVY, "rich")), (["--help"], HEAVY)]
)
def test_light_commands_import_no_numerics(args, heavy):
    if "rich" in heavy and _typer_imports_rich():
        heavy = tuple(h for h in heavy if h != "rich")
    code = PROBE.format(args=args, heavy=heavy)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    loaded = json.loads(out.stdout.strip().splitlines()[-1])
    assert loaded == []


def _loaded(args, heavy) -> list[str]:
    code = PROBE.format(args=args, heavy=heavy)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_validate_imports_no_numerics_and_no_renderer():
    # validate reads and checks the spec only: no scipy, matplotlib, pint, and no rich
    # (its report is one line per problem)
    heavy = ("scipy", "matplotlib", "pint", *(() if _typer_imports_rich() else ("rich",)))
    assert _loaded(["validate", PASS_FILE], heavy) == []


def test_json_analysis_imports_only_the_json_renderer(tmp_path):
    # the renderer registry imports a format's module on use: a JSON report does not load
    # rich (text), the HTML/markdown document model or matplotlib (figures); a small bridge
    # needs no scipy (dense modes by numpy, scipy.sparse only above 500 DOF, scipy.linalg
    # only for the Newmark cross-check); numpy.ma (np.unique/np.median import it: ~10 ms,
    # footcheck.arrays instead) and concurrent.futures (the spectrum's threads, on use)
    out = str(tmp_path / "r.json")
    heavy = (
        "scipy",
        *(() if _numpy_imports_ma() else ("numpy.ma",)),
        "concurrent.futures",
        *(() if _typer_imports_rich() else ("rich",)),  # typer < 0.17 imports rich itself
        "matplotlib",
        "pint",
        "footcheck.render.text",
        "footcheck.render.html",
        "footcheck.render.document",
    )
    probe = PROBE.replace('m.split(".")[0] for m in sys.modules', "m for m in sys.modules")
    code = probe.format(args=["analyse", PASS_FILE, "-f", "json", "-o", out], heavy=heavy)
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout.strip().splitlines()[-1]) == []
    assert json.loads(Path(out).read_text(encoding="utf-8"))["status"] == "pass"


PLUGIN_PROBE = """
import importlib.metadata, json, os, sys
os.environ.pop("PYDANTIC_DISABLE_PLUGINS", None)
asked = []
real = importlib.metadata.entry_points
def entry_points(**kw):
    asked.append(kw.get("group"))
    return real(**kw)
importlib.metadata.entry_points = entry_points  # before pydantic binds the name
sys.argv = ["footcheck", "validate", {path!r}]
from footcheck.cli import main
try:
    main()
except SystemExit:
    pass
print(json.dumps("pydantic" in asked))
"""


def test_pydantic_plugins_are_not_looked_for():
    # footcheck's models use no pydantic plugin; pydantic's search for them reads every
    # installed distribution's entry points (~20 ms of each run), so the CLI turns it off
    code = PLUGIN_PROBE.format(path=PASS_FILE)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout.strip().splitlines()[-1]) is False
