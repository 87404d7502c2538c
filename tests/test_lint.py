from lingua_pddl.domain import Domain
from lingua_pddl.lint import lint_domain
from lingua_pddl.loading import load_domain
from lingua_pddl.world import World


def test_bundled_domains_are_clean():
    for name in ["humanoid", "household", "warehouse", "drone", "blocksworld"]:
        bundle = load_domain(name)
        assert lint_domain(bundle.domain, bundle.world) == [], name


def test_findings():
    domain = Domain(name="d", types={"room": "object", "gadget": "object"},
                    predicates={"at": ["room"], "powered": [], "lit": ["room"]},
                    capabilities=[
                        {"name": "go", "parameters": {"to": "room",
                                                      "f": {"type": "room", "planning_only": True}},
                         "preconditions": ["at(f)"], "effects": ["at(to)", "not at(f)"]},
                        {"name": "light", "parameters": {"r": "room"},
                         "preconditions": ["at(r)", "powered"], "effects": ["lit(r)"]}])
    world = World(objects={"a": "room", "b": "room"}, facts=["at(a)"])
    kinds = {(f.kind, f.item) for f in lint_domain(domain, world) if f.severity == "error"}
    assert kinds == {("unproduced-predicate", "powered"), ("unused-type", "gadget"),
                     ("never-applies", "light")}


def test_vocabulary_warnings():
    domain = Domain(
        name="d", types={"room": "object", "lamp": "object"},
        predicates={"at": ["room"], "lit": ["lamp"], "glowing": ["lamp"]},
        capabilities=[
            {"name": "go", "parameters": {"to": "room",
                                          "f": {"type": "room", "planning_only": True}},
             "preconditions": ["at(f)"], "effects": ["at(to)", "not at(f)"],
             "phrases": ["go to {to}"]},
            {"name": "light", "parameters": {"l": "lamp"}, "effects": ["lit(l)"],
             "phrases": ["switch on {l}"]},
            {"name": "glow", "parameters": {"l": "lamp"}, "effects": ["glowing(l)"],
             "phrases": ["switch on {l}"]}])
    world = World(objects={"a": "room", "b": "room", "lamp_1": "lamp"}, facts=["at(a)"])
    found = {(f.kind, f.item, f.severity) for f in lint_domain(domain, world)}
    assert ("same-trigger", "glow", "warning") in found
    assert ("shadowed-phrase", "glow", "warning") in found or \
        ("shadowed-phrase", "light", "warning") in found
