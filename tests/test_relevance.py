import dataclasses
import types

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from lingua_pddl import relevance
from lingua_pddl.domain import Domain
from lingua_pddl.facts import Atom, Literal, parse_goal
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import find_plan, validate_task_plan
from lingua_pddl.planners.base import PlanStatus
from lingua_pddl.task import make_task
from lingua_pddl.world import World

from . import oracle
from .strategies import small_tasks


@pytest.fixture
def tiny_subsets(monkeypatch):
    """Use the subset loop on every world, starting from one object beyond the seeds."""
    monkeypatch.setattr(relevance, "SUBSET_MIN_OBJECTS", 0)
    monkeypatch.setattr(relevance, "FIRST_SUBSET", 1)


def _params(**kinds):
    return [{"name": n, "type": t} for n, t in kinds.items()]


def A(pred, *args):
    return Atom(pred, tuple(args))


# Rooms joined by doors; a locked room opens with its key, which lies in some room; items to
# carry. The robot's room is the only `at` fact: a fact about the robot.
ROOMS = Domain(
    name="rooms",
    types=[{"name": "room", "parent": "object"}, {"name": "key", "parent": "object"},
           {"name": "item", "parent": "object"}],
    predicates=[{"name": "at", "args": ["room"]}, {"name": "door", "args": ["room", "room"]},
                {"name": "locked", "args": ["room"]}, {"name": "opens", "args": ["key", "room"]},
                {"name": "key_at", "args": ["key", "room"]}, {"name": "has", "args": ["key"]},
                {"name": "item_at", "args": ["item", "room"]},
                {"name": "holding", "args": ["item"]}, {"name": "free", "args": []}],
    capabilities=[
        {"name": "move", "parameters": _params(a="room", b="room"),
         "preconditions": [A("at", "a"), A("door", "a", "b")],
         "negative_preconditions": [A("locked", "b")],
         "add_effects": [A("at", "b")], "delete_effects": [A("at", "a")]},
        {"name": "take_key", "parameters": _params(k="key", r="room"),
         "preconditions": [A("at", "r"), A("key_at", "k", "r")],
         "add_effects": [A("has", "k")], "delete_effects": [A("key_at", "k", "r")]},
        {"name": "unlock", "parameters": _params(k="key", a="room", b="room"),
         "preconditions": [A("at", "a"), A("door", "a", "b"), A("has", "k"),
                           A("opens", "k", "b"), A("locked", "b")],
         "delete_effects": [A("locked", "b")], "add_effects": [A("free")]},
        {"name": "pick", "parameters": _params(i="item", r="room"),
         "preconditions": [A("at", "r"), A("item_at", "i", "r")],
         "add_effects": [A("holding", "i")], "delete_effects": [A("item_at", "i", "r")]},
        {"name": "drop", "parameters": _params(i="item", r="room"),
         "preconditions": [A("at", "r"), A("holding", "i")],
         "add_effects": [A("item_at", "i", "r")], "delete_effects": [A("holding", "i")]},
    ])


def rooms_world(n_rooms, doors, locked, keys, items, robot=0):
    objects = [{"name": f"r{i}", "type": "room"} for i in range(n_rooms)]
    objects += [{"name": k, "type": "key"} for k in keys]
    objects += [{"name": i, "type": "item"} for i in items]
    facts = [A("at", f"r{robot}")]
    for a, b in doors:
        facts += [A("door", f"r{a}", f"r{b}"), A("door", f"r{b}", f"r{a}")]
    facts += [A("locked", f"r{r}") for r in locked]
    for k, (opens, where) in keys.items():
        facts += [A("opens", k, f"r{opens}"), A("key_at", k, f"r{where}")]
    facts += [A("item_at", i, f"r{where}") for i, where in items.items()]
    return World(objects=objects, facts=sorted(set(facts)))


@st.composite
def rooms_tasks(draw):
    """A random rooms world (a corridor plus random doors) and a goal about one item or room."""
    n = draw(st.integers(3, 8))
    doors = {(i, i + 1) for i in range(n - 1)} if draw(st.booleans()) else set()
    doors |= set(draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)),
                               max_size=n)))
    doors = {(a, b) for a, b in doors if a != b}
    locked = draw(st.lists(st.integers(1, n - 1), max_size=2, unique=True))
    keys = {f"key{j}": (draw(st.integers(0, n - 1)), draw(st.integers(0, n - 1)))
            for j in range(draw(st.integers(0, 2)))}
    items = {f"thing{j}": draw(st.integers(0, n - 1)) for j in range(draw(st.integers(1, 2)))}
    world = rooms_world(n, sorted(doors), locked, keys, items)
    target = f"r{draw(st.integers(0, n - 1))}"
    goal = draw(st.sampled_from([f"item_at(thing0,{target})", f"at({target})",
                                 "holding(thing0)"]))
    return ROOMS, world, (tuple(parse_goal(goal)),)


def check_against_oracle(domain, world, stages, **kwargs):
    best = oracle.shortest(domain, world, stages, max_states=20000)
    assume(best != "too big")
    task = make_task(domain, world, stages)
    result = find_plan(task, planner="pyperplan", **kwargs)
    if best is None:  # completeness: "unsolvable" only when no plan exists
        assert result.status is PlanStatus.UNSOLVABLE
        assert result.stats["subset_objects"] == len(world.objects)  # decided on the world
        assert result.reason
    else:  # completeness and soundness: a plan exists, so one is found, valid on the world
        assert result.status is PlanStatus.PLANNED, result.reason
        assert oracle.check(domain, world, stages, result.steps)
        assert validate_task_plan(task, result.steps).valid
    return best, result


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                    HealthCheck.function_scoped_fixture])
@given(small_tasks())
def test_random_tasks_on_subsets_match_the_oracle(tiny_subsets, case):
    check_against_oracle(*case)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                    HealthCheck.function_scoped_fixture])
@given(rooms_tasks())
def test_random_rooms_on_subsets_match_the_oracle(tiny_subsets, case):
    check_against_oracle(*case)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                    HealthCheck.function_scoped_fixture])
@given(rooms_tasks())
def test_optimal_is_exact_for_the_world(tiny_subsets, case):
    best, result = check_against_oracle(*case, optimal=True)
    if best is not None:
        assert len(result.steps) == best[0]
        assert result.optimal and result.optimal_scope == "world"
        # The whole world is searched, unless a sub-world's plan costs nothing: none is cheaper.
        assert result.stats["subset_rounds"] == 0 or result.cost == 0


def test_a_goal_already_true_is_the_worlds_cheapest_plan_from_the_first_round(tiny_subsets):
    world = rooms_world(9, [(i, i + 1) for i in range(8)], locked=[], keys={},
                        items={"thing0": 0})
    task = make_task(ROOMS, world, (tuple(parse_goal("at(r0)")),))
    result = find_plan(task, planner="pyperplan", optimal=True)
    assert result.planned and not result.steps and result.cost == 0
    assert result.optimal and result.optimal_scope == "world"
    assert result.stats["subset_rounds"] == 1  # no whole-world search: nothing is cheaper


def corridor_with_far_key(length):
    """The goal room r1 is locked; its key lies at the end of a long corridor r0 - r2 - ... ."""
    doors = [(0, 1), (0, 2)] + [(i, i + 1) for i in range(2, length - 1)]
    return rooms_world(length, doors, locked=[1], keys={"key0": (1, length - 1)}, items={})


def test_a_far_away_key_needs_more_rounds(tiny_subsets):
    world = corridor_with_far_key(12)
    task = make_task(ROOMS, world, (tuple(parse_goal("at(r1)")),))
    order = relevance.relevance_order(task)
    assert order.index("r6") > 8  # the corridor's middle is far from the seeds
    result = find_plan(task, planner="pyperplan")
    assert result.planned
    assert result.stats["subset_rounds"] >= 2
    assert oracle.check(ROOMS, world, task.stages, result.steps)
    assert [s.capability for s in result.steps].count("move") == 2 * 10 + 1


def test_the_last_round_is_the_whole_world(tiny_subsets):
    # The key is in a room no door reaches: unsolvable, proven and explained on the world.
    world = rooms_world(6, [(0, 1), (0, 2), (3, 4)], locked=[1], keys={"key0": (1, 4)}, items={})
    task = make_task(ROOMS, world, (tuple(parse_goal("at(r1)")),))
    result = find_plan(task, planner="pyperplan")
    assert result.status is PlanStatus.UNSOLVABLE
    assert result.stats["subset_objects"] == result.stats["world_objects"] == 7
    assert result.stats["subset_rounds"] >= 2
    assert result.reason


def scaled_household(n_places, n_items):
    bundle = load_domain("household")
    objects = [{"name": "user", "type": "place"}]
    objects += [{"name": f"spot_{i}", "type": "place"} for i in range(n_places)]
    objects += [{"name": f"thing_{i}", "type": "item"} for i in range(n_items)]
    facts = [A("robot_at", "spot_0"), A("hand_empty")]
    facts += [A("item_at", f"thing_{i}", f"spot_{(i * 7) % n_places}") for i in range(n_items)]
    return bundle.domain, World(objects=objects, facts=sorted(facts))


def test_a_large_world_is_planned_on_a_subset():
    domain, world = scaled_household(200, 200)
    assert len(world.objects) >= relevance.SUBSET_MIN_OBJECTS
    task = make_task(domain, world, (tuple(parse_goal("item_at(thing_3,spot_5)")),))
    result = find_plan(task, planner="pyperplan")
    assert result.planned
    assert result.stats["subset_rounds"] >= 1
    assert result.stats["subset_objects"] < result.stats["world_objects"] == len(world.objects)
    assert validate_task_plan(task, result.steps).valid
    assert result.steps[-1].capability == "place"
    assert dict(result.steps[-1].args) == {"object": "thing_3", "location": "spot_5"}
    assert not result.optimal and result.optimal_scope is None


def test_a_small_world_is_planned_whole():
    domain, world = scaled_household(5, 5)
    task = make_task(domain, world, (tuple(parse_goal("item_at(thing_3,spot_1)")),))
    result = find_plan(task, planner="pyperplan", optimal_first=5.0)
    assert result.planned and result.stats["subset_rounds"] == 0
    assert result.optimal and result.optimal_scope == "world"


def test_optimal_first_on_a_subset_says_its_scope(tiny_subsets):
    world = corridor_with_far_key(8)
    task = make_task(ROOMS, world, (tuple(parse_goal("at(r2)")),))
    result = find_plan(task, planner="pyperplan", optimal_first=5.0)
    assert result.planned and result.stats["subset_rounds"] == 1
    assert result.optimal_scope == "subset" and not result.optimal
    exact = find_plan(task, planner="pyperplan", optimal=True)
    assert exact.optimal and exact.optimal_scope == "world"
    assert exact.stats["subset_rounds"] == 0


def test_a_domain_that_is_not_conjunctive_is_planned_whole(tiny_subsets, monkeypatch):
    assert not relevance.is_subset_sound(types.SimpleNamespace(is_conjunctive=False))
    assert relevance.is_subset_sound(ROOMS)
    monkeypatch.setattr(relevance, "is_subset_sound", lambda domain: False)
    world = corridor_with_far_key(8)
    task = make_task(ROOMS, world, (tuple(parse_goal("at(r1)")),))
    result = find_plan(task, planner="pyperplan")
    assert result.planned and result.stats["subset_rounds"] == 0


def test_order_starts_from_the_goal_and_the_robot():
    world = rooms_world(6, [(i, i + 1) for i in range(5)], locked=[], keys={},
                        items={"thing0": 5, "thing1": 3}, robot=2)
    task = make_task(ROOMS, world, (tuple(parse_goal("holding(thing0)")),))
    order = relevance.relevance_order(task)
    assert order[:2] == ["thing0", "r2"]  # the goal's object, the robot's room (one `at` fact)
    assert order.index("r5") < order.index("r0")
    assert sorted(order) == sorted(o.name for o in world.objects)


def test_a_sub_world_keeps_exactly_the_facts_among_its_objects():
    bundle = load_domain("humanoid")
    world = bundle.world.with_facts([*bundle.world.facts, Atom("said", ("hello there",))])
    sub = relevance.sub_world(world, bundle.domain, ["cup", "table"])
    assert {o.name for o in sub.objects} == {"cup", "table", "home"}  # home: a constant
    assert set(sub.facts) == {Atom("item_at", ("cup", "table")), Atom("arm_is_free"),
                              Atom("said", ("hello there",))}  # values are no objects
    task = make_task(bundle.domain, world, (tuple(parse_goal("robot_at(home)")),))
    kept = relevance.sub_task(task, ["table"])
    assert dataclasses.replace(kept, world=task.world) == task
    assert "home" in relevance.seed_objects(task)  # a constant


def test_subset_sizes_grow_up_to_the_world(monkeypatch):
    monkeypatch.setattr(relevance, "FIRST_SUBSET", 4)
    monkeypatch.setattr(relevance, "GROWTH", 2)
    assert list(relevance.subset_sizes(50, 2)) == [6, 12, 24, 48, 50]
    monkeypatch.setattr(relevance, "GROWTH", 4)
    assert list(relevance.subset_sizes(50, 2)) == [6, 24, 50]
    assert list(relevance.subset_sizes(5, 2)) == [5]


@pytest.mark.parametrize("doors", [[(0, 1), (1, 2)], [(1, 2)]])
def test_negated_goals_survive_sub_worlds(tiny_subsets, doors):
    world = rooms_world(5, [*doors, (2, 3), (3, 4)], locked=[3], keys={"key0": (3, 4)},
                        items={"thing0": 0})
    stages = ((Literal(Atom("at", ("r0",)), positive=False), Literal(Atom("free"))),)
    best = oracle.shortest(ROOMS, world, stages)
    task = make_task(ROOMS, world, stages)
    result = find_plan(task, planner="pyperplan")
    assert result.planned == (best is not None)
    assert not result.planned or oracle.check(ROOMS, world, stages, result.steps)


class _SlowOnTheWholeWorld:
    """Pyperplan, except that the search on the whole world (of `size` objects) times out."""

    name = "pyperplan"

    def __init__(self, size):
        from lingua_pddl.planners.pyperplan import PyperplanPlanner

        self.inner = PyperplanPlanner()
        self.size = size

    def solve(self, task, *, optimal=False, timeout=None):
        from lingua_pddl.planners.base import SearchResult

        if len(task.task.world.objects) == self.size:
            return SearchResult(status=PlanStatus.TIMEOUT, planner=self.name, reason="slow")
        return self.inner.solve(task, optimal=optimal, timeout=timeout)


def test_optimal_falls_back_to_the_subset_and_says_so(tiny_subsets, monkeypatch):
    import lingua_pddl.pipeline as pipeline

    world = corridor_with_far_key(8)
    task = make_task(ROOMS, world, (tuple(parse_goal("at(r2)")),))
    monkeypatch.setattr(pipeline, "get_planner",
                        lambda name, task=None: _SlowOnTheWholeWorld(len(world.objects)))
    result = find_plan(task, planner="pyperplan", optimal=True, timeout=30)
    assert result.planned and result.optimal_scope == "subset" and not result.optimal
    assert "ran out of time" in result.reason
    assert result.stats["subset_objects"] < len(world.objects)
    assert oracle.check(ROOMS, world, task.stages, result.steps)


def test_optimal_on_a_world_too_large_to_search_keeps_the_subsets_plan(tiny_subsets,
                                                                       monkeypatch):
    import lingua_pddl.pipeline as pipeline

    monkeypatch.setattr(pipeline, "OPTIMAL_MAX_GROUNDINGS", 0)
    world = corridor_with_far_key(8)
    task = make_task(ROOMS, world, (tuple(parse_goal("at(r2)")),))
    result = find_plan(task, planner="pyperplan", optimal=True, timeout=30)
    assert result.planned and result.optimal_scope == "subset" and not result.optimal
    assert "too many" in result.reason
    exact = find_plan(task, planner="pyperplan", optimal=True)  # no time limit: exact
    assert exact.optimal_scope == "world" and exact.cost <= result.cost
