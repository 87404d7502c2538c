import pytest

from lingua_pddl.domain import Capability
from lingua_pddl.errors import CapabilityError
from lingua_pddl.registry import CapabilityRegistry, render_capabilities


@pytest.fixture
def registry(humanoid):
    return CapabilityRegistry(humanoid.domain, humanoid.world)


def test_register_update_unregister(registry):
    jump = Capability(name="jump", preconditions=["robot_is_balanced"], effects=["waved"],
                      tags=["fun"])
    registry.register(jump)
    assert registry.get("jump") == jump and "jump" in registry
    with pytest.raises(CapabilityError, match="already registered"):
        registry.register(jump)
    registry.update(jump.model_copy(update={"cost": 3}))
    assert registry.get("jump").cost == 3
    assert registry.unregister("jump") is True
    assert registry.unregister("jump") is False
    assert registry.get("jump") is None
    with pytest.raises(CapabilityError, match="not registered"):
        registry.update(jump)


def test_registration_is_checked_against_the_domain(registry):
    with pytest.raises(CapabilityError, match="undeclared predicate 'flying'"):
        registry.register(Capability(name="fly", effects=["flying"]))
    assert "fly" not in registry


def test_lookups_by_tag(registry):
    assert [c.name for c in registry.by_tag("social")] == ["wave_hand", "say"]
    assert [c.name for c in registry.by_tags(["speech", "balance"])] == ["stabilize_robot", "say"]
    assert [c.name for c in registry.by_tags(["manipulation", "social"], match_all=True)] == [
        "wave_hand"]
    assert registry.all_tags() == ["balance", "locomotion", "manipulation", "navigation",
                                   "social", "speech"]
    assert registry.untagged() == []
    assert len(registry.all()) == len(registry) == 7


def test_world_state(registry):
    assert registry.is_satisfied(["arm_is_free", "not robot_is_balanced"])
    registry.set_state("robot_is_balanced")
    assert registry.is_satisfied(["robot_is_balanced", "robot_at(charging_dock)"])
    registry.clear_state("robot_at(charging_dock)")
    assert not registry.is_satisfied(["robot_at(charging_dock)"])
    assert "item_at(cup,table)" in {str(a) for a in registry.state()}
    with pytest.raises(CapabilityError, match="unknown object"):
        registry.set_state("robot_at(moon)")


def test_tag_filter_restricts_planning_not_just_the_prompt(registry):
    from lingua_pddl.facts import parse_goal
    from lingua_pddl.pipeline import find_plan
    from lingua_pddl.planners.base import PlanStatus
    from lingua_pddl.task import make_task

    domain = registry.domain(tags=["manipulation"])
    assert {c.name for c in domain.capabilities} == {"pick_up_object", "place_object",
                                                     "wave_hand"}
    result = find_plan(make_task(domain, registry.world(), (parse_goal("holding(phone)"),)))
    assert result.status is PlanStatus.UNSOLVABLE


def test_compact_rendering_is_filtered_by_tags(registry):
    text = registry.render(tags=["speech"])
    assert text.splitlines() == ["- say(message: text) | makes said(message) | Speaks a message "
                                 "aloud with text-to-speech."]
    full = render_capabilities(registry.domain())
    assert "navigate_to_location(location_name: location, speed: float [0.1, 1] = 0.5) | needs " \
           "robot_is_balanced, robot_at(from)" in full
    assert "chosen by the planner: from" in full
