import dataclasses
import pickle

import pytest

from lingua_pddl.domain import Capability, Domain, Predicate, build_domain
from lingua_pddl.errors import CapabilityError
from lingua_pddl.world import World


def small_domain() -> Domain:
    return Domain(name="d", types={"place": "object"}, predicates={"at": ["place"]},
                  capabilities=[{"name": "go", "parameters": {"to": "place"},
                                 "effects": ["at(to)"]}])


def test_building_from_data_converts_and_checks():
    domain = small_domain()
    assert domain.predicates == (Predicate(name="at", args=("place",)),)
    assert isinstance(domain.capabilities[0], Capability)
    assert domain.capabilities[0].add_effects[0].args == ("to",)
    with pytest.raises(ValueError, match="did you mean 'predicates'"):
        build_domain(name="d", predicate={})
    with pytest.raises(CapabilityError, match="greater than or equal to 0"):
        build_domain(name="d", capabilities=[{"name": "go", "cost": -1}])
    with pytest.raises(ValueError):  # the domain's own checks run after the fields'
        Domain(name="d", capabilities=[{"name": "go", "effects": ["at(x)"]}])


def test_construct_checks_nothing_but_the_field_names():
    raw = Predicate.model_construct(name="?bad name", args=("no-such-type",))
    assert raw.name == "?bad name" and raw.description == ""
    with pytest.raises(TypeError, match="no field 'arity'"):
        Predicate.model_construct(name="p", arity=2)


def test_copies_replace_fields_and_drop_what_was_computed_from_them():
    domain = small_domain()
    assert domain.capability("go") is domain.capabilities[0]  # builds an index in the instance
    assert domain.is_subtype("place", "object")
    other = domain.model_copy(update={"capabilities": ()})
    assert not [k for k in vars(other) if k.startswith("_")]
    assert other.capability("go") is None
    assert domain.capability("go") is not None and other.predicates is domain.predicates
    with pytest.raises(dataclasses.FrozenInstanceError):
        other.name = "e"  # type: ignore[misc]


def test_records_pickle_and_compare_by_value():
    domain = small_domain()
    domain.capability("go")
    again = pickle.loads(pickle.dumps(domain))
    assert again == domain and hash(again) == hash(domain)
    assert again.model_dump(mode="json")["capabilities"][0]["name"] == "go"
    world = World.model_validate({"objects": {"home": "place"}, "facts": ["at(home)"]})
    assert world.objects[0].attributes == {} and str(world.facts[0]) == "at(home)"
