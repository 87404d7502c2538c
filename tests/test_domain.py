import copy
import dataclasses

import pytest
import yaml

from lingua_pddl.domain import Capability, Domain, Param, value_label
from lingua_pddl.errors import CapabilityError
from lingua_pddl.loading import load_domain

BASE = {
    "name": "mini",
    "types": {"location": "object", "item": "object"},
    "predicates": {"robot_at": ["location"], "holding": ["item"],
                   "item_at": ["item", "location"], "said": ["text"]},
    "capabilities": [
        {"name": "move", "parameters": {"to": "location",
                                        "from": {"type": "location", "planning_only": True}},
         "preconditions": ["robot_at(from)", "from != to"],
         "effects": ["robot_at(to)", "not robot_at(from)"]},
        {"name": "say", "parameters": {"message": "text"}, "effects": ["said(message)"]},
    ],
}


def broken(path, value):
    """BASE with the item at `path` (a tuple of keys/indexes) set to `value`."""
    data = copy.deepcopy(BASE)
    target = data
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    return data


def load_error(tmp_path, data):
    file = tmp_path / "robot.yaml"
    file.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(CapabilityError) as err:
        load_domain(file)
    message = str(err.value)
    assert "\n" not in message
    assert message.startswith(str(file))
    return message


def test_base_domain_is_valid(tmp_path):
    file = tmp_path / "robot.yaml"
    file.write_text(yaml.safe_dump(BASE, sort_keys=False))
    domain = load_domain(file).domain
    move = domain.capability("move")
    assert [p.name for p in move.pddl_parameters()] == ["to", "from"]
    assert [p.name for p in move.robot_parameters()] == ["to"]
    assert move.equalities[0].equal is False


@pytest.mark.parametrize(("path", "value", "words"), [
    (("capabilities", 0, "preconditions"), ["robot_att(from)"],
     ["'move'", "'preconditions'", "undeclared predicate 'robot_att'", "did you mean 'robot_at'",
      "declare it under predicates"]),
    (("capabilities", 0, "effects"), ["robot_at(to, from)"],
     ["'move'", "'effects'", "takes 1", "write robot_at(location)"]),
    (("capabilities", 0, "parameters", "to"), "locaton",
     ["'move'", "unknown type 'locaton'", "did you mean 'location'"]),
    (("capabilities", 0, "parameters"), {"to": "location", "from": "location", "x": "item"},
     ["'move'", "parameter 'x' is unused", "use it in a precondition"]),
    (("capabilities", 0, "parameters"), [{"name": "to", "type": "location"},
                                          {"name": "to", "type": "location"}],
     ["duplicate parameter 'to'"]),
    (("capabilities", 0, "name"), "and", ["'and' is a PDDL keyword", "rename it"]),
    (("capabilities", 0, "name"), "go to", ["contains a space", "use 'go_to'"]),
    (("types",), {"a": "b", "b": "a"}, ["type cycle", "give one of these types the parent"]),
    (("types", "item"), "thing", ["unknown parent 'thing'"]),
    (("capabilities", 1, "effects"), [], ["'say' has no effects", "add an effect fact"]),
    (("capabilities", 0, "preconditions"), ["robot_at(nowhere)"],
     ["'nowhere'", "neither a parameter nor a constant"]),
    (("capabilities", 0, "parameters", "speed"), {"type": "float", "min": 0, "max": 1,
                                                  "default": 2},
     ["'move' default", "must be in [0, 1]"]),
    (("capabilities", 0, "parameters", "level"), {"type": "int"},
     ["'level' has no default", "nothing can choose its value"]),
    (("capabilities", 0, "effects"), ["robot_at(to)", "holding(to)"],
     ["argument 'to'", "is a location", "wants a item"]),
])
def test_bad_domain_files_name_file_item_field_and_fix(tmp_path, path, value, words):
    message = load_error(tmp_path, broken(path, value))
    for word in words:
        assert word in message, message


def test_duplicate_capability_is_an_error(tmp_path):
    data = copy.deepcopy(BASE)
    data["capabilities"].append(copy.deepcopy(data["capabilities"][0]))
    assert "'move' is declared twice" in load_error(tmp_path, data)


def test_unknown_field_is_named(tmp_path):
    data = broken(("capabilities", 0, "precondition"), ["robot_at(from)"])
    assert "precondition" in load_error(tmp_path, data)


def test_invalid_yaml_names_the_line(tmp_path):
    file = tmp_path / "bad.yaml"
    file.write_text("name: x\ntypes: [a\n")
    with pytest.raises(CapabilityError, match=r"bad.yaml: line \d+: invalid YAML"):
        load_domain(file)


def test_json_domain_loads(tmp_path):
    import json

    file = tmp_path / "robot.json"
    file.write_text(json.dumps(BASE))
    assert load_domain(file).domain.name == "mini"


def test_invalid_json_names_the_line(tmp_path):
    file = tmp_path / "robot.json"
    file.write_text('{"name": "x",\n "types": }')
    with pytest.raises(CapabilityError, match="line 2: invalid JSON"):
        load_domain(file)


def test_predecessor_capability_format_loads():
    # The predecessor's fields: ros_action, postconditions, required, metadata, string params.
    domain = Domain(name="legacy", predicates=[{"name": "robot_is_balanced"},
                                               {"name": "said", "args": ["string"]}],
                    capabilities=[
                        {"name": "stabilize_robot", "ros_action": "humanoid/stabilize",
                         "ros_service": None, "parameters": [], "preconditions": [],
                         "postconditions": ["robot_is_balanced"], "metadata": {}, "tags": []},
                        {"name": "say", "ros_action": None, "ros_service": "humanoid/tts",
                         "parameters": [{"name": "message", "type": "string", "required": True,
                                         "default": None, "description": "what"}],
                         "preconditions": [], "postconditions": ["said(message)"]}])
    assert domain.capability("stabilize_robot").invoke.ros_action == "humanoid/stabilize"
    assert domain.capability("say").parameters[0].type == "text"
    assert domain.predicate("said").args == ("text",)


@pytest.mark.parametrize(("param", "value", "expected"), [
    (Param(name="s", type="float", min=0.1, max=1.0), "0.5", 0.5),
    (Param(name="n", type="int"), 3.0, 3),
    (Param(name="b", type="bool"), "true", True),
    (Param(name="a", type="text", choices=("left", "right")), "left", "left"),
])
def test_values_are_converted(param, value, expected):
    assert param.check_value(value) == expected


@pytest.mark.parametrize(("param", "value"), [
    (Param(name="s", type="float", min=0.1, max=1.0), 1.5),
    (Param(name="d", type="float", min=0, exclusive_min=True), 0),
    (Param(name="n", type="int"), 2.5),
    (Param(name="b", type="bool"), "maybe"),
    (Param(name="a", type="text", choices=("left", "right")), "up"),
    (Param(name="f", type="float"), "nan"),
])
def test_bad_values_are_refused(param, value):
    with pytest.raises(CapabilityError):
        param.check_value(value)


def test_value_labels_are_canonical():
    assert value_label(10.0, "float") == "10"
    assert value_label("0.50", "float") == "0.5"
    assert value_label(True, "bool") == "true"


def test_models_are_immutable(humanoid):
    with pytest.raises(dataclasses.FrozenInstanceError):
        humanoid.domain.name = "other"  # type: ignore[misc]


def test_capability_signature_and_restriction(humanoid):
    domain = humanoid.domain
    nav = domain.capability("navigate_to_location")
    assert nav.signature() == "navigate_to_location(location_name: location, speed: float " \
                              "[0.1, 1] = 0.5)"
    social = domain.restricted(["social"])
    assert [c.name for c in social.capabilities] == ["wave_hand", "say"]
    both = domain.restricted(["manipulation", "social"], match_all=True)
    assert [c.name for c in both.capabilities] == ["wave_hand"]


def test_capability_from_python():
    cap = Capability(name="wave", preconditions=["robot_is_balanced"], effects=["waved"])
    domain = Domain(name="d", predicates=["robot_is_balanced", "waved"], capabilities=[cap])
    assert domain.capability("wave").add_effects[0].predicate == "waved"


def test_lookups_by_name_follow_copies(humanoid):
    domain = humanoid.domain
    assert domain.capability("say") is domain.capabilities[-1]  # builds the index
    assert domain.predicate("holding") is not None and domain.predicate("nothing") is None
    social = domain.restricted(["social"])  # a model_copy: the instance dict comes along
    assert social.capability("stabilize_robot") is None
    assert social.capability("say") is not None
    assert domain.capability("stabilize_robot") is not None
    assert domain.is_subtype("location", "object") and not domain.is_subtype("item", "location")
    assert domain.is_subtype("undeclared", "object") and domain.is_subtype("text", "text")
