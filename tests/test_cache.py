"""The domain cache: a kept domain is the one the file gives, and any doubt is a miss."""

from __future__ import annotations

import os
import pickle
import subprocess
import sys
from pathlib import Path

import pytest

from lingua_pddl import cache, loading
from lingua_pddl.cli import main
from lingua_pddl.errors import CapabilityError
from lingua_pddl.loading import bundled_domains, load_domain

BLOCKS = """\
name: blocks
types: {block: object}
predicates:
  on: {args: [block, block]}
  clear: {args: [block]}
capabilities:
  - name: stack
    description: Stacks a block
    parameters: {x: block, y: block}
    preconditions: [clear(y), x != y]
    effects: ["on(x, y)", not clear(y)]
world:
  objects: {a: block, b: block}
  facts: [clear(a), clear(b)]
"""


def entries(folder: Path) -> list[Path]:
    return sorted(folder.glob("*.pickle")) if folder.is_dir() else []


@pytest.mark.parametrize("name", bundled_domains())
def test_a_kept_domain_is_the_one_the_file_gives(name, tmp_path, monkeypatch):
    fresh = load_domain(name)
    first = load_domain(name, cache_dir=tmp_path)
    assert len(entries(tmp_path)) == 1
    monkeypatch.setattr(loading, "_load_file", None)  # a second read would fail
    kept = load_domain(name, cache_dir=tmp_path)
    for bundle in (first, kept):
        assert bundle.domain == fresh.domain
        assert bundle.world == fresh.world
        assert bundle.source == fresh.source


def test_an_edited_file_is_read_again(tmp_path):
    path = tmp_path / "blocks.yaml"
    path.write_text(BLOCKS)
    folder = tmp_path / "cache"
    assert load_domain(path, cache_dir=folder).domain.capability("stack").description == \
        "Stacks a block"
    path.write_text(BLOCKS.replace("Stacks a block", "Puts a block on another"))
    assert load_domain(path, cache_dir=folder).domain.capability("stack").description == \
        "Puts a block on another"
    assert len(entries(folder)) == 2


def test_the_same_text_elsewhere_keeps_its_own_source(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    for name in ("one.yaml", "two.yaml"):
        (tmp_path / name).write_text(BLOCKS)
    load_domain(tmp_path / "one.yaml", cache_dir=folder)
    monkeypatch.setattr(loading, "_load_file", None)  # only the cache can answer now
    assert load_domain(tmp_path / "two.yaml", cache_dir=folder).source == \
        str(tmp_path / "two.yaml")


def test_other_code_does_not_find_the_entry(monkeypatch):
    key = cache.cache_key("yaml", BLOCKS)
    monkeypatch.setattr(cache, "_code_hash", "another version of the package")
    assert cache.cache_key("yaml", BLOCKS) != key
    assert cache.cache_key("json", BLOCKS) != cache.cache_key("yaml", BLOCKS)


@pytest.mark.parametrize("module", ["domain.py", "goals/rules.py"])
def test_the_code_hash_covers_every_module(tmp_path, monkeypatch, module):
    package = tmp_path / "lingua_pddl"
    (package / "goals").mkdir(parents=True)
    (package / module).write_text("x = 1\n")
    monkeypatch.setattr(cache, "__file__", str(package / "cache.py"))
    monkeypatch.setattr(cache, "_code_hash", "")
    before = cache._code()
    (package / module).write_text("x = 2\n")
    monkeypatch.setattr(cache, "_code_hash", "")
    assert cache._code() != before


def test_an_unwritable_cache_folder_still_loads(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    folder = blocker / "cache"  # cannot be made: its parent is a file
    fresh = load_domain("humanoid")
    assert load_domain("humanoid", cache_dir=folder).domain == fresh.domain
    assert not folder.exists()


@pytest.mark.parametrize("garbage", [b"", b"not a pickle", pickle.dumps("a string"),
                                     pickle.dumps((cache.FORMAT, "another key", None, None)),
                                     b"\x80\x05\x95" + b"\x00" * 40])
def test_a_corrupted_or_foreign_entry_is_ignored_and_replaced(tmp_path, garbage):
    path = tmp_path / "blocks.yaml"
    path.write_text(BLOCKS)
    folder = tmp_path / "cache"
    fresh = load_domain(path)
    load_domain(path, cache_dir=folder)
    [entry] = entries(folder)
    entry.write_bytes(garbage)
    assert load_domain(path, cache_dir=folder).domain == fresh.domain
    assert cache.read_entry(folder, entry.stem) is not None  # written again, sound


def test_an_entry_others_can_write_is_not_trusted(tmp_path):
    path = tmp_path / "blocks.yaml"
    path.write_text(BLOCKS)
    folder = tmp_path / "cache"
    key = cache.cache_key("yaml", BLOCKS)
    humanoid = load_domain("humanoid")
    cache.write_entry(folder, key, humanoid.domain, humanoid.world)  # planted: another domain
    entry = folder / f"{key}.pickle"
    assert cache.read_entry(folder, key) is not None
    entry.chmod(0o666)
    assert cache.read_entry(folder, key) is None
    assert load_domain(path, cache_dir=folder).domain.name == "blocks"


@pytest.mark.parametrize("text", ["name: [unclosed", "name: blocks\ncapabilities: 3\n",
                                  BLOCKS.replace("clear(y), ", "clear(z), ")])
def test_a_bad_file_fails_the_same_way_and_is_not_kept(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    folder = tmp_path / "cache"
    with pytest.raises(CapabilityError) as plain:
        load_domain(path)
    for _ in range(2):
        with pytest.raises(CapabilityError) as cached:
            load_domain(path, cache_dir=folder)
        assert str(cached.value) == str(plain.value)
    assert entries(folder) == []


def test_values_that_do_not_pickle_are_not_kept(tmp_path, monkeypatch):
    def refuse(*args, **kwargs):
        raise pickle.PicklingError("no")
    monkeypatch.setattr(cache.pickle, "dumps", refuse)
    assert load_domain("humanoid", cache_dir=tmp_path).domain.name == "humanoid"
    assert entries(tmp_path) == []


def test_old_entries_go_past_the_limit(tmp_path, monkeypatch):
    monkeypatch.setattr(cache, "MAX_ENTRIES", 2)
    for name in ("humanoid", "household", "drone"):
        load_domain(name, cache_dir=tmp_path)
    assert len(entries(tmp_path)) == 2


def test_old_entries_go_past_the_size_limit(tmp_path, monkeypatch):
    load_domain("humanoid", cache_dir=tmp_path)
    [first] = entries(tmp_path)
    monkeypatch.setattr(cache, "MAX_BYTES", first.stat().st_size * 3 // 2)
    os.utime(first, ns=(1, 1))  # the oldest
    load_domain("household", cache_dir=tmp_path)
    assert first not in entries(tmp_path) and len(entries(tmp_path)) == 1


def test_the_cache_folder(monkeypatch, tmp_path):
    monkeypatch.setenv("LINGUA_PDDL_CACHE_DIR", str(tmp_path))
    assert cache.default_cache_dir() == tmp_path
    monkeypatch.setenv("LINGUA_PDDL_CACHE_DIR", "")
    assert cache.default_cache_dir() is None
    monkeypatch.delenv("LINGUA_PDDL_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.default_cache_dir() == tmp_path / "xdg" / "lingua-pddl"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert cache.default_cache_dir() == tmp_path / "home" / ".cache" / "lingua-pddl"


def test_the_command_line_keeps_its_domain(monkeypatch, tmp_path, capsys):
    monkeypatch.setenv("LINGUA_PDDL_CACHE_DIR", str(tmp_path))
    argv = ["go to the table and pick up the bottle", "--domain", "humanoid", "--json"]
    assert main(argv) == 0
    first = capsys.readouterr().out
    assert len(entries(tmp_path)) == 1
    assert main(argv) == 0
    assert capsys.readouterr().out == first
    monkeypatch.setenv("LINGUA_PDDL_CACHE_DIR", "")
    assert main(argv) == 0
    assert capsys.readouterr().out == first


def test_a_run_from_the_cache_reads_no_file_and_imports_no_validator(tmp_path):
    """In a fresh process with the domain kept: no YAML parser, no pydantic, none of the
    modules only other commands need; the first run (a miss) did validate with pydantic."""
    code = (
        "import sys, io, contextlib\n"
        "from lingua_pddl.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    assert main(['go to the table and pick up the bottle', '--domain', 'humanoid']) == 0\n"
        "print(' '.join(sorted(m for m in ('yaml', 'pydantic', 'pydantic_core', "
        "'importlib.metadata', 'importlib.resources', 'jinja2', 'unified_planning', "
        "'lingua_pddl.pddl_text', 'lingua_pddl.ros.commands', 'lingua_pddl.goals.schema', "
        "'lingua_pddl.formulas', 'lingua_pddl.adl') "
        "if m in sys.modules)))\n")
    env = {**os.environ, "LINGUA_PDDL_CACHE_DIR": str(tmp_path)}
    first = subprocess.run([sys.executable, "-c", code], env=env, check=True,
                           capture_output=True, text=True)
    assert "pydantic" in first.stdout.split() and "yaml" in first.stdout.split()
    done = subprocess.run([sys.executable, "-c", code], env=env, check=True,
                          capture_output=True, text=True)
    imported = done.stdout.strip()
    assert imported == "", f"a run from the cache imported {imported}"
