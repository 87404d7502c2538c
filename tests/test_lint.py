from hypothesis import HealthCheck, given, settings

from lingua_pddl.domain import Domain
from lingua_pddl.lint import lint_domain
from lingua_pddl.loading import load_domain
from lingua_pddl.world import World

from .strategies import small_tasks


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


# -- the fast paths give the findings of the brute-force ones -------------------------------------

def _generated(n: int):
    """The facility domain of benchmarks/big_domain.py with n capabilities, and its world."""
    import importlib.util
    from pathlib import Path

    from lingua_pddl.loading import parse_domain_data

    path = Path(__file__).resolve().parents[1] / "benchmarks" / "big_domain.py"
    spec = importlib.util.spec_from_file_location("big_domain", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    bundle = parse_domain_data(module.build(n), str(path))
    return bundle.domain, bundle.world


def _grounded_capabilities(encoded) -> set[str]:
    """The reference for lint's reachability: every ground action, then their capabilities."""
    from lingua_pddl.grounding import ground_task

    return {a.capability for a in ground_task(encoded, prune=False).actions}


def _reference_findings(domain, world) -> list:
    """lint_domain as it was before its indexes: grounding for never-applies, a scan of every
    template per capability, a scan of the capabilities per phrase template."""
    import dataclasses

    from lingua_pddl.domain import VALUE_TYPES
    from lingua_pddl.goals.context import DialogueContext
    from lingua_pddl.goals.lexicon import SYNSETS
    from lingua_pddl.goals.rules import RulesReader
    from lingua_pddl.goals.samples import phrase_samples
    from lingua_pddl.goals.words import base_forms
    from lingua_pddl.lint import Finding, _indistinct_objects
    from lingua_pddl.task import encode_task, make_task

    produced = {a.predicate for c in domain.capabilities for a in c.add_effects}
    in_world = {a.predicate for a in world.facts}
    findings = [Finding("unproduced-predicate", atom.predicate,
                        f"{cap.name} needs {atom}, but no capability makes {atom.predicate} "
                        "true and the world never has it")
                for cap in domain.capabilities for atom in cap.preconditions
                if atom.predicate not in produced | in_world]
    used = {t for p in domain.predicates for t in p.args}
    used |= {p.type for c in domain.capabilities for p in c.parameters}
    used |= {c.type for c in domain.constants} | {o.type for o in world.objects}
    used = {a for t in used for a in domain.ancestors(t)}
    findings += [Finding("unused-type", t.name, f"type {t.name} is declared but nothing uses it")
                 for t in domain.types if t.name not in used]
    encoded = encode_task(make_task(domain, world, ()))
    value_types = sorted({p.type for c in domain.capabilities for p in c.pddl_parameters()
                          if p.type in VALUE_TYPES})
    encoded = dataclasses.replace(encoded, objects=(
        *encoded.objects, *((f"lint-any-value-{t}", t) for t in value_types)))
    applies = _grounded_capabilities(encoded)
    findings += [Finding("never-applies", c.name,
                         f"{c.name} can never apply in this world, even ignoring what steps "
                         "undo: check its preconditions and parameter types")
                 for c in domain.capabilities if c.name not in applies]
    reader = RulesReader(domain, world)
    for sample in phrase_samples(domain, world):
        context = DialogueContext(world=world)
        if sample.referent:
            context.mention(sample.referent)
        read = reader.capabilities_for(sample.text, context)
        if len(read) == 1 and read[0] != sample.capability:
            findings.append(Finding(
                "shadowed-phrase", sample.capability,
                f"{sample.capability}'s phrase {sample.phrase!r} ({sample.text!r}) reads as "
                f"{read[0]}: reword it, or make {read[0]}'s phrases more specific", "warning"))
        elif len(read) > 1 and sample.capability in read:
            other = next(c for c in read if c != sample.capability)
            findings.append(Finding(
                "shadowed-phrase", sample.capability,
                f"{sample.capability}'s phrase {sample.phrase!r} ({sample.text!r}) reads as "
                f"{other} equally well, so the robot asks which: reword one of them",
                "warning"))
    verbs = {m.split()[0] for members in SYNSETS.values() for m in members}
    for cap in domain.capabilities:
        if cap.phrases:
            continue
        said = [t.verb[0] for t in reader.scene.vocab.templates if t.capability == cap.name
                and t.source in ("name", "description")]
        roles = reader.scene.vocab.roles.get(cap.name)
        if not (any(base_forms(w) & verbs for w in said) or (
                roles is not None and bool(roles.move or roles.take or roles.put))):
            findings.append(Finding(
                "unreachable-capability", cap.name,
                f"nothing in {cap.name}'s name or description is a verb users say, and it "
                "has no phrases: add phrases such as \"verb the {param}\"", "warning"))
    seen: dict[tuple, list] = {}
    for template in reader.scene.vocab.templates:
        if template.source != "phrase":
            continue
        cap = next(c for c in domain.capabilities if c.name == template.capability)
        types = tuple(p.type for name, _ in template.slots for p in cap.parameters
                      if p.name == name and not p.is_value)
        seen.setdefault((template.verb, template.literals), []).append((cap.name, types))
    for (verb, literals), users in seen.items():
        names = sorted({name for name, _ in users})
        if len(names) < 2:
            continue
        first, second = (next(t for n, t in users if n == name) for name in names[:2])
        if len(first) == len(second) and all(
                domain.is_subtype(a, b) or domain.is_subtype(b, a) for a, b in zip(first, second)):
            findings.append(Finding(
                "same-trigger", names[0],
                f"{' and '.join(names)} have the same phrase words "
                f"({' '.join((*verb, *literals))!r}) for objects of the same types: only the "
                "words around them can tell them apart", "warning"))
    findings += _indistinct_objects(world)
    return list(dict.fromkeys(findings))


def test_generated_domain_findings_equal_the_reference():
    domain, world = _generated(120)
    found = lint_domain(domain, world)
    assert sorted(found, key=repr) == sorted(_reference_findings(domain, world), key=repr)
    # The generated domain has every kind of finding, so that none can go missing unseen.
    assert {f.kind for f in found} == {
        "unproduced-predicate", "never-applies", "unused-type", "shadowed-phrase",
        "unreachable-capability", "same-trigger", "indistinct-objects"}


def test_never_applies_on_the_bundled_domains_equals_grounding():
    import dataclasses

    from lingua_pddl.lint import applying_capabilities
    from lingua_pddl.task import encode_task, make_task

    for name in ["humanoid", "household", "warehouse", "drone", "blocksworld"]:
        bundle = load_domain(name)
        encoded = encode_task(make_task(bundle.domain, bundle.world, ()))
        encoded = dataclasses.replace(encoded, objects=(*encoded.objects, ("v", "text")))
        assert applying_capabilities(encoded) == _grounded_capabilities(encoded), name


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_tasks())
def test_never_applies_equals_grounding(task):
    from lingua_pddl.lint import applying_capabilities
    from lingua_pddl.task import encode_task, make_task

    domain, world, _ = task
    encoded = encode_task(make_task(domain, world, ()))
    assert applying_capabilities(encoded) == _grounded_capabilities(encoded)


def test_a_deadline_stops_the_reading_and_keeps_the_errors():
    import time

    domain, world = _generated(60)
    full = lint_domain(domain, world)
    cut = lint_domain(domain, world, deadline=time.monotonic() - 1)
    assert [f for f in cut if f.severity == "error"] == [
        f for f in full if f.severity == "error"]
    incomplete = [f for f in cut if f.kind == "incomplete"]
    assert len(incomplete) == 1 and "after 0 of" in incomplete[0].message
    assert not any(f.kind == "shadowed-phrase" for f in cut)
