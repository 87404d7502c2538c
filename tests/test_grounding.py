from lingua_pddl.domain import Domain
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.grounding import fact_text, ground_task, negation_text
from lingua_pddl.task import encode_task, make_task
from lingua_pddl.world import World

from .conftest import task_for


def test_grounding_keeps_only_relaxed_reachable_actions(humanoid):
    domain = humanoid.domain.with_capabilities(
        c for c in humanoid.domain.capabilities if c.name != "place_object")
    task = make_task(domain, humanoid.world, ((Literal(Atom("holding", ("bottle",))),),))
    ground = ground_task(encode_task(task))
    names = {a.name for a in ground.actions}
    # Nothing can move the bottle: it is picked only where it is, at the table.
    picks = {n for n in names if n.startswith("(pick_up_object bottle")}
    assert picks == {"(pick_up_object bottle table)"}
    assert not any(n.startswith("(place_object") for n in names)
    # navigate: from every reachable location to every location, never to nowhere.
    assert "(navigate_to_location table charging_dock)" in names
    assert not ground.unreachable


def test_static_facts_leave_preconditions():
    ground = ground_task(encode_task(task_for("warehouse", "tote_at(tote_1,station_1)")))
    assert not any("next_level" in f for a in ground.actions for f in a.pre)
    # The inequality from != destination is decided while grounding.
    assert not any(a.args[0] == a.args[1] for a in ground.actions if a.capability == "drive_to")


def test_negative_preconditions_become_complement_facts():
    domain = Domain(name="d", predicates=["busy", "done"], capabilities=[
        {"name": "work", "preconditions": ["not busy"], "effects": ["busy", "done"]},
        {"name": "rest", "preconditions": ["busy"], "effects": ["not busy"]}])
    world = World()
    ground = ground_task(encode_task(make_task(domain, world, ((Literal(Atom("done")),),))))
    work = next(a for a in ground.actions if a.capability == "work")
    rest = next(a for a in ground.actions if a.capability == "rest")
    not_busy = negation_text(fact_text(Atom("busy")))
    assert not_busy in work.pre and not_busy in work.delete
    assert not_busy in rest.add
    assert not_busy in ground.init


def test_unreachable_goal_is_reported():
    ground = ground_task(encode_task(task_for("humanoid", "holding(phone)",
                                              tags=("manipulation",))))
    assert [str(lit) for lit in ground.unreachable] == ["holding(phone)"]


def test_grounding_a_large_world_keeps_every_reachable_move():
    # How fast this is belongs to benchmarks/planning.py (a wall-clock limit here failed on a
    # busy 2-core machine); this checks what the grounding holds.
    objects = {f"room{i}": "location" for i in range(200)}
    objects.update({f"thing{i}": "item" for i in range(200)})
    world = World(objects=objects, facts=["robot_at(room0)", "arm_is_free"]
                  + [f"item_at(thing{i}, room{i})" for i in range(200)])
    from lingua_pddl.loading import load_domain

    domain = load_domain("humanoid").domain
    task = make_task(domain, world, ((Literal(Atom("item_at", ("thing5", "room9"))),),))
    ground = ground_task(encode_task(task))
    assert len(ground.actions) > 40000  # 200 x 200 moves, as reachability allows


def _fresh(task):
    """A grounding with the memo of ground actions emptied first (the reference)."""
    import lingua_pddl.grounding as grounding

    with grounding._MEMO_LOCK:
        grounding._MEMOS.clear()
        grounding._memo_size = 0
    return ground_task(task)


def _same(a, b):
    assert sorted(a.actions, key=lambda x: x.name) == sorted(b.actions, key=lambda x: x.name)
    assert (a.init, a.goal, a.facts, a.unreachable) == (b.init, b.goal, b.facts, b.unreachable)


def test_remembered_ground_actions_give_the_same_task(humanoid):
    first = encode_task(task_for("humanoid", "item_at(cup,shelf)"))
    reference = _fresh(first)
    _same(ground_task(first), reference)  # from the memo now
    # Another task on the same domain objects: other goal, other start, stage variants.
    other = encode_task(task_for("humanoid", "robot_at(door)", "holding(box)"))
    remembered = ground_task(other)
    _same(remembered, _fresh(other))


def test_the_memo_is_bounded(monkeypatch):
    import lingua_pddl.grounding as grounding

    monkeypatch.setattr(grounding, "_MEMO_LIMIT", 10)
    monkeypatch.setattr(grounding, "_MEMO_CAPABILITIES", 3)
    task = encode_task(task_for("humanoid", "item_at(cup,shelf)"))
    reference = _fresh(task)
    for _ in range(3):
        _same(ground_task(task), reference)
    assert grounding._memo_size == sum(len(m) for _, _, m in grounding._MEMOS.values()) <= 10
    assert len(grounding._MEMOS) <= 3
