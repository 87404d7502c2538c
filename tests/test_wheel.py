import subprocess
import sys
import zipfile

from .conftest import ROOT


def test_wheel_ships_domains_prompts_and_types(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "build", "--wheel", "--no-isolation",
                           "--outdir", str(tmp_path), str(ROOT)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-1000:]
    wheel = next(tmp_path.glob("lingua_pddl-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    for needed in ["lingua_pddl/domains/humanoid.yaml", "lingua_pddl/domains/household.yaml",
                   "lingua_pddl/domains/warehouse.yaml", "lingua_pddl/domains/drone.yaml",
                   "lingua_pddl/domains/blocksworld/domain.pddl",
                   "lingua_pddl/domains/blocksworld/problem.pddl",
                   "lingua_pddl/prompts/system.j2", "lingua_pddl/prompts/repair.j2",
                   "lingua_pddl/py.typed",
                   "lingua_pddl/cli.py",
                   "lingua_pddl/server/static/index.html",
                   "lingua_pddl/server/static/dashboard.js",
                   "lingua_pddl/server/static/dashboard.css"]:
        assert needed in names, needed
    metadata = next(n for n in names if n.endswith("METADATA"))
    text = zipfile.ZipFile(wheel).read(metadata).decode()
    assert "Requires-Dist: pyperplan==2.1" in text
    assert "Provides-Extra: fast-downward" in text
    assert "Provides-Extra: web" in text
