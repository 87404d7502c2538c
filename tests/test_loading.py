import pytest

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom
from lingua_pddl.loading import bundled_domains, domains_dir, load_domain, load_world
from lingua_pddl.world import World, check_world

from .conftest import ROOT


def test_bundled_domains_are_listed():
    assert bundled_domains() == ["blocksworld", "drone", "household", "humanoid", "warehouse"]


@pytest.mark.parametrize("name", ["blocksworld", "drone", "household", "humanoid", "warehouse"])
def test_every_bundled_domain_loads_with_its_world(name):
    bundle = load_domain(name)
    assert bundle.world is not None
    check_world(bundle.domain, bundle.world)


def robot_params(cap):
    return {p.name: (p.type, p.default, p.choices) for p in cap.robot_parameters()}


def test_humanoid_is_exactly_as_designed(humanoid):
    d = humanoid.domain
    assert [c.name for c in d.capabilities] == [
        "stabilize_robot", "navigate_to_location", "return_to_home", "pick_up_object",
        "place_object", "wave_hand", "say"]
    assert robot_params(d.capability("navigate_to_location")) == {
        "location_name": ("location", None, None), "speed": ("float", 0.5, None)}
    nav = d.capability("navigate_to_location").param("speed")
    assert (nav.min, nav.max) == (0.1, 1.0)
    assert robot_params(d.capability("pick_up_object")) == {
        "object_name": ("item", None, None), "arm": ("text", "auto", ("left", "right", "auto"))}
    assert robot_params(d.capability("place_object")) == {"surface_name": ("location", None, None)}
    assert robot_params(d.capability("wave_hand")) == {
        "hand": ("text", "right", ("left", "right"))}
    assert robot_params(d.capability("say")) == {"message": ("text", None, None)}
    assert robot_params(d.capability("return_to_home")) == {}
    world = humanoid.world
    assert sorted(o.name for o in world.objects if o.type == "location") == sorted(
        ["table", "door", "shelf", "charging_dock", "home", "kitchen", "window"])
    assert sorted(o.name for o in world.objects if o.type == "item") == sorted(
        ["bottle", "cup", "book", "box", "tool", "phone"])
    assert {str(f) for f in world.facts} == {
        "robot_at(charging_dock)", "arm_is_free", "item_at(bottle,table)", "item_at(cup,table)",
        "item_at(book,shelf)", "item_at(box,door)", "item_at(tool,kitchen)",
        "item_at(phone,window)"}


def test_household_is_exactly_as_designed(household):
    d = household.domain
    assert [c.name for c in d.capabilities] == [
        "navigate_to", "look_at", "pick_up", "place", "speak", "wait"]
    assert robot_params(d.capability("navigate_to")) == {"location": ("place", None, None)}
    assert robot_params(d.capability("place")) == {"object": ("item", None, None),
                                                   "location": ("place", None, None)}
    assert robot_params(d.capability("speak")) == {"text": ("text", None, None)}
    wait = d.capability("wait").param("duration")
    assert (wait.type, wait.min, wait.exclusive_min, wait.max) == ("float", 0, True, 3600)
    world = household.world
    assert sorted(o.name for o in world.objects if o.type == "place") == sorted(
        ["kitchen", "living_room", "bedroom", "table", "shelf", "coffee_table", "counter",
         "user"])
    assert world.object("red_cup").attributes == {"colour": "red", "kind": "cup"}
    assert {str(f) for f in world.facts} == {
        "robot_at(living_room)", "hand_empty", "item_at(red_cup,coffee_table)",
        "item_at(white_cup,counter)", "item_at(blue_book,shelf)",
        "item_at(green_bottle,living_room)"}


def test_unknown_domain_lists_the_bundled_ones():
    with pytest.raises(CapabilityError, match="use one of: blocksworld, drone"):
        load_domain("no-such-robot")


def test_world_files_load_with_goals(humanoid):
    world = load_world(ROOT / "problems" / "humanoid_tidy.yaml", humanoid.domain)
    assert [[str(lit) for lit in stage] for stage in world.goals] == [
        ["item_at(cup,table)", "item_at(book,table)"], ["said(the table is tidy)"]]


@pytest.mark.parametrize(("world", "words"), [
    ({"objects": {"table": "locaton"}}, ["unknown type 'locaton'", "did you mean 'location'"]),
    ({"objects": {"table": "location"}, "facts": ["robot_at(tabel)"]},
     ["unknown object 'tabel'", "did you mean 'table'", "objects of type location: home, table"]),
    ({"objects": {"table": "location"}, "facts": ["robot_att(table)"]},
     ["unknown predicate 'robot_att'", "did you mean 'robot_at'"]),
    ({"objects": {"table": "location", "cup": "item"}, "facts": ["robot_at(cup)"]},
     ["'cup' is a item", "wants a location"]),
    ({"objects": [{"name": "a b", "type": "location"}]}, ["contains a space"]),
])
def test_bad_worlds_are_refused(tmp_path, humanoid, world, words):
    import yaml

    file = tmp_path / "world.yaml"
    file.write_text(yaml.safe_dump(world))
    with pytest.raises(CapabilityError) as err:
        load_world(file, humanoid.domain)
    for word in words:
        assert word in str(err.value)
    assert str(err.value).startswith(str(file))


def test_world_with_facts_replaces_facts_only():
    world = World(objects=[{"name": "a", "type": "object"}], facts=["p(a)"])
    assert world.with_facts([Atom("q")]).facts == (Atom("q"),)
    assert world.objects == world.with_facts([]).objects


def test_domains_dir_exists():
    assert (domains_dir() / "humanoid.yaml").is_file()


BLOCKS = """\
name: blocks
types: {block: object}
predicates:
  on: {args: [block, block]}
  clear: {args: [block]}
  yes: {}
capabilities:
  - name: stack
    parameters: {x: block, y: block}
    preconditions: [clear(y), x != y]
    effects: ["on(x, y)", not clear(y), yes]
world:
  objects: {a: block, b: block}
  facts: [clear(a), clear(b)]
"""


def test_yaml_reads_on_off_yes_no_as_names(tmp_path):
    """YAML 1.2 core booleans: only true/false are booleans, so a blocksworld `on` is a name."""
    path = tmp_path / "blocks.yaml"
    path.write_text(BLOCKS)
    bundle = load_domain(path)
    assert [p.name for p in bundle.domain.predicates] == ["on", "clear", "yes"]
    assert load_domain(path).domain.capability("stack").add_effects[0].predicate == "on"


def test_a_flag_that_is_true_is_still_a_boolean(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text(BLOCKS.replace("effects: [", "requires_confirmation: True\n    effects: ["))
    assert load_domain(path).domain.capability("stack").requires_confirmation is True


@pytest.mark.parametrize(("edit", "words"), [
    (("    effects:", "    effect:"), ["capability 'stack'", "unknown field 'effect'",
                                        "did you mean 'effects'?"]),
    (("  clear: {args: [block]}", "  12: {args: [block]}"), ["predicate '12'",
                                                             'quote it: "12"']),
])
def test_validation_errors_name_the_item_and_the_fix(tmp_path, edit, words):
    path = tmp_path / "d.yaml"
    path.write_text(BLOCKS.replace(*edit))
    with pytest.raises(CapabilityError) as e:
        load_domain(path)
    message = str(e.value)
    assert str(path) in message and "\n" not in message
    for word in words:
        assert word in message


def test_the_fast_yaml_parser_reads_what_the_python_one_reads():
    import yaml

    from lingua_pddl import loading

    fast = loading._yaml_loader()

    class Plain(yaml.SafeLoader):
        pass

    Plain.yaml_implicit_resolvers = fast.yaml_implicit_resolvers
    files = sorted(loading.domains_dir().glob("*.yaml"))
    assert files
    for path in files:
        text = path.read_text(encoding="utf-8")
        assert yaml.load(text, Loader=fast) == yaml.load(text, Loader=Plain), path.name
    text = "predicates:\n  - name: on\n  - {name: yes, args: [off, 1.5, '2']}\n"
    assert yaml.load(text, Loader=fast) == yaml.load(text, Loader=Plain)
    assert yaml.load(text, Loader=fast)["predicates"][0]["name"] == "on"


def test_load_robot_takes_the_problem_else_the_domains_world(tmp_path):
    from lingua_pddl.loading import load_robot

    domain, world = load_robot("humanoid")
    assert domain.name == "humanoid" and world == load_domain("humanoid").world
    problem = tmp_path / "world.yaml"
    problem.write_text("objects: {door: {type: location}}\nfacts: []\n")
    assert [o.name for o in load_robot("humanoid", problem)[1].objects] == ["door"]


def test_load_robot_refuses_a_domain_without_a_world(tmp_path):
    from lingua_pddl.loading import load_robot

    bare = tmp_path / "bare.yaml"
    bare.write_text("name: bare\npredicates: []\ncapabilities: []\n")
    with pytest.raises(CapabilityError, match="has no world"):
        load_robot(bare)
