"""Domain files (YAML, JSON, PDDL, bytes) through load_domain: a DomainBundle or one-line error."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl.loading import DomainBundle, load_domain

from .contract import FUZZ, answer, scratch, write
from .strategies import (
    dump_json,
    dump_yaml,
    file_bytes,
    mutated,
    pddl_pairs,
    plausible_domains,
    values,
    yaml_domain_files,
)

# A small domain whose every field is one a mutation can break (first: examples shrink to it).
BASES = [{
    "name": "tiny",
    "types": {"place": "object", "item": {"parent": "object"}},
    "constants": {"home": "place"},
    "predicates": {"at": ["place"], "has": {"args": {"what": "item"}}, "ready": []},
    "capabilities": [{
        "name": "go",
        "parameters": {"to": "place", "from": {"type": "place", "planning_only": True},
                       "speed": {"type": "float", "min": 0.1, "max": 1.0, "default": 0.5}},
        "preconditions": ["at(from)", "to != from"],
        "effects": ["at(to)", "not at(from)"],
        "invoke": {"ros_action": "/go", "interface": "pkg/action/Go",
                   "goal": {"to": "target", "speed": {"field": "v", "codes": {"fast": 1}}},
                   "result": {"success": "ok"}},
        "phrases": ["go to the {to}"], "tags": ["move"], "cost": 2}],
    "world": {"objects": {"kitchen": "place", "cup": {"type": "item", "aliases": ["mug"]}},
              "facts": ["at(home)"], "goal": ["at(kitchen)"]},
}, *(yaml.safe_load(p.read_text(encoding="utf-8")) for p in yaml_domain_files())]
ORIGINALS = [p.read_bytes() for p in yaml_domain_files()] + \
    [d.read_bytes() for d, _ in pddl_pairs()[:3]]


def load(path: Path) -> DomainBundle | Exception:
    result = answer(lambda: load_domain(path))
    assert isinstance(result, (DomainBundle, Exception))
    return result


@settings(FUZZ, max_examples=300)
@given(plausible_domains(), st.sampled_from(["domain.yaml", "domain.json"]))
def test_plausible_domain(data, name):
    """Shaped like a real domain file, with wrong-typed values anywhere."""
    with scratch() as folder:
        load(write(folder, name, dump_json(data) if name.endswith("json") else dump_yaml(data)))


@settings(FUZZ, max_examples=250)
@given(st.sampled_from(BASES).flatmap(mutated))
def test_mutated_yaml_domain(data):
    with scratch() as folder:
        load(write(folder, "domain.yaml", dump_yaml(data)))


@settings(FUZZ, max_examples=120)
@given(st.sampled_from(BASES).flatmap(mutated))
def test_mutated_json_domain(data):
    with scratch() as folder:
        load(write(folder, "domain.json", dump_json(data)))


@settings(FUZZ, max_examples=60)
@given(values, st.sampled_from(["domain.yaml", "domain.json"]))
def test_any_value_as_domain(data, name):
    with scratch() as folder:
        load(write(folder, name, dump_json(data) if name.endswith("json") else dump_yaml(data)))


@settings(FUZZ, max_examples=120)
@given(file_bytes(ORIGINALS), st.sampled_from(["d.yaml", "d.yml", "d.json", "d.pddl", "d.txt",
                                               "D.YAML"]))
def test_bytes_as_domain(data, name):
    with scratch() as folder:
        load(write(folder, name, data))


@pytest.mark.parametrize("make", [
    lambda f: "",
    lambda f: ".",
    lambda f: "/",
    lambda f: str(f),  # a folder without domain.pddl
    lambda f: str((f / "domain.pddl").mkdir() or f),  # domain.pddl is a folder
    lambda f: str(f / "missing.yaml"),
    lambda f: "household\x00",
    lambda f: "no such domain",
    lambda f: str(write(f, "empty.yaml", b"")),
    lambda f: str(write(f, "empty.json", b"")),
    lambda f: str(write(f, "bom.yaml", b"\xef\xbb\xbfname: x\n")),
    lambda f: str(write(f, "deep.json", "[" * 5000 + "]" * 5000)),
    lambda f: str(write(f, "deep.yaml", "[" * 5000 + "]" * 5000)),
    lambda f: str(write(f, "deep.pddl", "(" * 100_000 + ")" * 100_000)),
], ids=["empty", "dot", "root", "folder", "pddl-folder", "missing", "nul", "name", "empty-yaml",
        "empty-json", "bom", "deep-json", "deep-yaml", "deep-pddl"])
def test_odd_domain_paths(make):
    with scratch() as folder:
        load(make(folder))
