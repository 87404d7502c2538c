import importlib
import subprocess
import sys

import lingua_pddl


def test_every_exported_name_resolves():
    for name in lingua_pddl.__all__:
        assert getattr(lingua_pddl, name) is not None, name
    namespace = {}
    exec("from lingua_pddl import *", namespace)
    assert set(lingua_pddl.__all__) <= set(namespace)


def test_the_default_path_does_not_import_unified_planning():
    code = ("import sys, lingua_pddl.cli as c; "
            "c.main(['plan', '--domain', 'humanoid', '--goal', 'holding(cup)', '--json']); "
            "print('unified_planning' in sys.modules, 'scipy' in sys.modules, file=sys.stderr)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0
    assert proc.stderr.strip().splitlines()[-1] == "False False"


def test_the_core_never_imports_rclpy():
    code = ("import sys, lingua_pddl.cli as c; "
            "c.main(['plan', 'go to the table', '--domain', 'humanoid', '--json']); "
            "print('rclpy' in sys.modules, file=sys.stderr)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.strip().splitlines()[-1] == "False"


def test_ros_commands_without_rclpy_say_how_to_install_it():
    code = ("import sys; sys.modules['rclpy'] = None; import lingua_pddl.cli as c; "
            "sys.exit(c.main(['ros', 'send', 'go to the table']))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 3
    assert proc.stderr.strip() == ("error: ROS 2 is not installed (rclpy: import of rclpy "
                                   "halted; None in sys.modules) (pip install "
                                   "'lingua-pddl[ros]')")


def test_library_modules_never_print():
    import pathlib

    src = pathlib.Path(importlib.util.find_spec("lingua_pddl").origin).parent
    for path in src.rglob("*.py"):
        if path.name in ("cli.py", "cli_text.py") or \
                path.relative_to(src).as_posix() in ("ros/commands.py", "server/command.py"):
            continue  # the command line (its text for people, `ros` and `serve`) prints
        text = path.read_text()
        assert "print(" not in text, path
        assert "sys.exit" not in text, path
