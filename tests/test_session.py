import pytest

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, parse_goal
from lingua_pddl.loading import load_domain
from lingua_pddl.session import Session
from lingua_pddl.settings import PlanSettings, backend_options


@pytest.fixture(scope="module")
def humanoid():
    return load_domain("humanoid")


def robot_at(world):
    return next(a.args[0] for a in world.facts if a.predicate == "robot_at")


def test_a_dialogue_carries_the_world_the_mentions_and_the_last_place_over(humanoid):
    session = Session(humanoid.domain, humanoid.world, PlanSettings(planner="pyperplan"))
    start = robot_at(session.world)
    first = session.instruct("grab the cup")
    assert first.plan.planned
    assert Atom("holding", ("cup",)) in session.world.facts  # the world after the plan
    assert session.context.mentioned[-1] == "cup"
    second = session.instruct("now put it on the shelf")  # "it": the cup just named
    assert [[str(g) for g in stage] for stage in second.task.stages] == [["item_at(cup,shelf)"]]
    back = session.instruct("go back")  # to where the robot stood before the last move
    assert back.plan.planned and back.plan.steps[-1].args["location_name"] != "shelf"
    assert robot_at(session.world) == back.plan.steps[-1].args["location_name"]
    assert robot_at(humanoid.world) == start  # the bundle's world is left alone


@pytest.mark.parametrize("put", ["put it down", "set it down please", "put the cup down"])
def test_put_it_down_after_a_pick_puts_it_where_the_robot_is(put):
    """The textbook's dialogue: "put it down" asks nothing; the place is where the robot is."""
    household = load_domain("household")
    session = Session(household.domain, household.world, PlanSettings(planner="pyperplan"))
    picked = session.instruct("pick up the white cup")
    assert picked.plan.planned
    here = robot_at(session.world)
    down = session.instruct(put.replace("the cup", "the white cup"))
    assert down.spec.status.value == "planned", down.spec.reason
    assert [[str(g) for g in stage] for stage in down.task.stages] == [
        [f"item_at(white_cup,{here})"]]
    assert [s.capability for s in down.plan.steps] == ["place"]
    assert robot_at(session.world) == here


def test_one_shot_sessions_keep_nothing(humanoid):
    session = Session(humanoid.domain, humanoid.world, dialogue=False)
    assert session.context is None
    outcome = session.instruct("grab the cup")
    assert outcome.plan.planned and session.world is humanoid.world


def test_observed_facts_replace_what_the_plan_predicted(humanoid):
    session = Session(humanoid.domain, humanoid.world)
    session.instruct("grab the cup")
    observed = [a for a in humanoid.world.facts if a.predicate != "holding"]
    session.observe(facts=observed)
    assert Atom("holding", ("cup",)) not in session.world.facts
    assert session.context.world is session.world


def test_goal_stages_plan_on_the_session_world_and_override_settings(humanoid):
    session = Session(humanoid.domain, humanoid.world, PlanSettings(optimal=False))
    outcome = session.plan_goals([parse_goal("holding(cup)")], optimal=True)
    assert outcome.plan.planned and outcome.plan.optimal
    assert Atom("holding", ("cup",)) in session.world.facts


def test_backend_options_are_checked_once_for_every_front_end():
    with pytest.raises(CapabilityError, match="--replies"):
        backend_options("scripted")
    with pytest.raises(CapabilityError, match="GGUF"):
        backend_options("llamacpp")
    assert backend_options("openai", model="m", base_url="http://x") == {
        "model": "m", "timeout": None, "base_url": "http://x"}
    assert backend_options("scripted", replies="r.json") == {"replies": "r.json"}


def test_no_module_imports_the_command_line():
    from pathlib import Path

    import lingua_pddl

    package = Path(lingua_pddl.__file__).parent
    for path in package.rglob("*.py"):
        if path.name == "cli.py":
            continue
        text = path.read_text(encoding="utf-8")
        assert "from lingua_pddl.cli import" not in text and "import lingua_pddl.cli" not in \
            text, path


def test_execution_runs_one_plan_at_a_time_and_leaves_the_world_it_ends_in(humanoid):
    import threading

    from lingua_pddl.executors import SimulatedExecutor

    session = Session(humanoid.domain, humanoid.world, PlanSettings(planner="pyperplan"))
    outcome = session.instruct("bring the cup to the shelf")
    session.observe(humanoid.world)  # what the robot reports: nothing has happened yet
    started, release = threading.Event(), threading.Event()

    def slow(event):
        if event.kind.value == "step_started":
            started.set()
            release.wait(10)

    box = {}
    runner = threading.Thread(target=lambda: box.update(report=session.execute(
        outcome, SimulatedExecutor(), subscribers=[slow])))
    runner.start()
    assert started.wait(10) and session.running
    with pytest.raises(CapabilityError, match="still running"):
        session.execute(outcome, SimulatedExecutor())
    release.set()
    runner.join(10)
    assert box["report"].status.value == "completed" and not session.running
    assert Atom("item_at", ("cup", "shelf")) in session.world.facts
    with pytest.raises(CapabilityError, match="no plan"):
        session.execute(session.instruct("xyzzy"), SimulatedExecutor())


def test_start_runs_in_a_thread_refuses_a_second_run_and_cancels(humanoid):
    from lingua_pddl.executors import SimulatedExecutor

    session = Session(humanoid.domain, humanoid.world, PlanSettings(planner="pyperplan"))
    outcome = session.instruct("bring the cup to the shelf")
    session.observe(humanoid.world)
    slow = SimulatedExecutor(durations={c.name: 5.0 for c in humanoid.domain.capabilities})
    run = session.start(outcome, slow)
    assert session.running  # claimed before start returns: no window for a second run
    with pytest.raises(CapabilityError, match="still running"):
        session.start(outcome, SimulatedExecutor())
    assert run.wait(0.2) is None  # still going
    run.cancel()
    report = run.wait(10)
    assert report is not None and report.status.value == "cancelled"
    assert not session.running
    second = session.start(session.instruct("go to the door"), SimulatedExecutor())
    assert second.wait(10).status.value == "completed"
    assert robot_at(session.world) == "door"


def test_a_run_that_raises_reports_the_error_on_its_handle(humanoid):
    class Broken:
        name = "broken"

        def run_step(self, step, **_):
            raise RuntimeError("the robot fell over")

    session = Session(humanoid.domain, humanoid.world, PlanSettings(planner="pyperplan"))
    run = session.start(session.instruct("go to the door"), Broken())
    with pytest.raises(RuntimeError, match="fell over"):
        run.wait(10)
    assert not session.running


def test_a_plan_of_a_later_turn_runs_from_the_observed_world(humanoid):
    from lingua_pddl.executors import SimulatedExecutor

    session = Session(humanoid.domain, humanoid.world, PlanSettings(planner="pyperplan"))
    session.plan_goals([parse_goal("robot_at(door)")])  # planned, never run: still at the dock
    second = session.plan_goals([parse_goal("said(hi)"), parse_goal("holding(box)")])
    assert [s.capability for s in second.plan.steps] == ["say", "pick_up_object"]
    assert robot_at(session.observed_world) == "charging_dock"
    report = session.execute(second, SimulatedExecutor())
    assert report.status.value == "completed"
    # Checked whole on the observed world and planned again before anything ran: no step
    # started that could not finish (`say` first, then a pick at the dock would have).
    kinds = [e.kind.value for e in report.events]
    assert "step_failed" not in kinds and "replanning" not in kinds
    ran = [e.capability for e in report.events if e.kind.value == "step_succeeded"]
    assert "navigate_to_location" in ran and ran.index("say") < ran.index("pick_up_object")
    assert Atom("holding", ("box",)) in report.final_facts


def test_a_plan_made_while_a_run_ended_does_not_undo_what_it_observed(humanoid):
    session = Session(humanoid.domain, humanoid.world, PlanSettings(planner="pyperplan"))
    stale = session._observed
    outcome = session.plan_goals([parse_goal("robot_at(door)")])
    session.observe(facts=[*humanoid.world.facts])  # a run ended meanwhile, say
    session._carry_over(outcome, stale)  # the prediction from before is not kept
    assert robot_at(session.world) == "charging_dock"
