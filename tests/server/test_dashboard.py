# SPDX-License-Identifier: MIT
"""The dashboard in a real headless Chromium against a real `lingua-plan serve` process.

Needs Playwright for Python (`pip install playwright`) and a Chromium at /usr/bin/chromium (or
$LINGUA_CHROMIUM); Playwright's own browser download is not used. Without them the tests skip,
unless LINGUA_REQUIRE_BROWSER=1 (CI), where they fail.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the web extra is not installed")

from tests.server.process import Server, serve

try:
    from playwright.sync_api import Browser, Page, expect, sync_playwright
except ImportError:  # the `browser` fixture says so (skip, or fail where a browser is required)
    sync_playwright = None

CHROMIUM = Path(os.environ.get("LINGUA_CHROMIUM", "/usr/bin/chromium"))
SCREENSHOT = Path(__file__).resolve().parents[2] / "docs" / "dashboard.png"
VIEWPORT = {"width": 1280, "height": 900}
WAIT = 20_000  # ms: the longest any expectation waits (a busy 2-core machine)
TEXT = "go to the table and pick up the bottle"
HUMANOID = ("--domain", "humanoid", "--planner", "pyperplan")


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    """One headless Chromium for the module; skips (or fails, with LINGUA_REQUIRE_BROWSER=1)
    when Playwright or the browser is missing."""
    missing = None
    if sync_playwright is None:
        missing = "Playwright is not installed (pip install playwright)"
    elif not CHROMIUM.is_file() or not os.access(CHROMIUM, os.X_OK):
        missing = f"no Chromium at {CHROMIUM} (install chromium, or set LINGUA_CHROMIUM)"
    if missing:
        if os.environ.get("LINGUA_REQUIRE_BROWSER") == "1":
            pytest.fail(f"LINGUA_REQUIRE_BROWSER=1 but {missing}")
        pytest.skip(missing)
    expect.set_options(timeout=WAIT)
    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=str(CHROMIUM),
                                     args=["--no-sandbox", "--disable-dev-shm-usage"])
        yield chromium
        chromium.close()


@pytest.fixture(scope="module")
def server() -> Iterator[Server]:
    """A humanoid server for the tests that do not execute (they only read, or plan once)."""
    with serve(*HUMANOID, "--step-duration", "0.3") as s:
        yield s


def open_page(browser: Browser, server: Server, *, loaded: bool = True) -> Page:
    """A fresh tab (its own sessionStorage) on the dashboard, by default once it has loaded the
    domain, the world and the conversation; `page.errors` collects uncaught script errors."""
    page = browser.new_context(viewport=VIEWPORT).new_page()
    page.set_default_timeout(WAIT)
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.errors = errors  # type: ignore[attr-defined]
    page.goto(server.url + "/")
    if loaded:
        expect(page.locator("body")).to_have_attribute("data-ready", "true")
    return page


@pytest.fixture
def page(browser: Browser, server: Server) -> Iterator[Page]:
    tab = open_page(browser, server)
    yield tab
    assert tab.errors == []  # type: ignore[attr-defined]
    tab.context.close()


def plan(page: Page, text: str) -> None:
    """Type an instruction, press Plan, and wait for its answer in the conversation."""
    turns = page.locator("#history > li")
    before = turns.count()
    page.fill("#instruction", text)
    page.click("#plan-button")
    expect(turns).to_have_count(before + 1)
    expect(turns.last).not_to_have_attribute("data-status", "pending")


def expect_all_steps(page: Page, state: str, count: int) -> None:
    """The plan shows `count` steps, each in `state`."""
    expect(page.locator("#plan-steps > li.step")).to_have_count(count)
    expect(page.locator(f'#plan-steps > li.step[data-state="{state}"]')).to_have_count(count)


def event_names(page: Page) -> list[str]:
    return page.locator("#event-log > li").evaluate_all("items => items.map(i => i.dataset.event)")


def in_order(names: list[str], wanted: list[str]) -> bool:
    """True when `wanted` occurs in `names` as a subsequence (in that order)."""
    rest = iter(names)
    return all(any(name == w for name in rest) for w in wanted)


# -- a. a plan: steps, prerequisites, cost, planner, why --------------------------------------


def test_plan_shows_steps_prerequisites_cost_planner_and_why(page: Page):
    plan(page, TEXT)
    expect(page.locator("#history > li").last).to_have_attribute("data-status", "planned")
    steps = page.locator("#plan-steps > li.step")
    expect(steps).to_have_count(3)
    expect(steps.locator(".step-capability")).to_have_text(
        ["stabilize_robot", "navigate_to_location", "pick_up_object"])
    expect(steps.nth(0).locator(".badge.prerequisite")).to_have_text("prerequisite")
    expect(steps.nth(1).locator(".badge.prerequisite")).to_have_count(0)
    expect(steps.nth(1).locator(".step-args")).to_contain_text("location_name=table")
    expect_all_steps(page, "pending", 3)
    expect(page.locator("#plan-cost")).to_have_text("3")
    expect(page.locator("#plan-planner")).to_have_text("pyperplan")
    # Why: step 2 needs the balance that step 1 makes, step 3 the place that step 2 reaches.
    expect(steps.nth(1).locator(".why li").first).to_have_text(
        "needs robot_is_balanced ← step 1 stabilize_robot")
    expect(steps.nth(2).locator(".why li")).to_contain_text(
        ["needs robot_at(table) ← step 2 navigate_to_location",
         "needs item_at(bottle,table) ← held at the start"])
    goals = page.locator("#plan-goals .goal-fact")
    expect(goals).to_have_text(["robot_at(table) ← step 2 navigate_to_location",
                                "holding(bottle) ← step 3 pick_up_object"])
    expect(page.locator("#why-diagram path.arc")).to_have_count(2)


# -- b. a run with a retry and a replan --------------------------------------------------------


def test_execution_with_failures_retries_replans_and_completes(browser: Browser, tmp_path,
                                                              update_goldens):
    with serve(*HUMANOID, "--step-duration", "0.3") as server:
        page = open_page(browser, server)
        facts = page.locator("#world-facts > li")
        expect(facts.filter(has_text="item_at(cup,table)")).to_have_count(1)
        expect(page.locator("#world-version")).to_have_text("v0")
        plan(page, "bring the cup to the shelf")
        expect(page.locator("#plan-steps > li.step")).to_have_count(5)
        # Planning carries the dialogue's world over (the world the next instruction is
        # planned on, shown apart from the observed facts): version 1. The end of the run
        # sends the observed world: version 2.
        expect(page.locator("#world-version")).to_have_text("v1")
        expect(facts.filter(has_text="item_at(cup,table)")).to_have_count(1)  # not run yet
        expect(page.locator("#world-planned > li", has_text="+ item_at(cup,shelf)")
               ).to_have_count(1)
        # Two failures: the retry fails too, so the executor replans from the observed world.
        page.fill("#fail-input", "pick_up_object:2")
        page.click("#execute")
        expect(page.locator("#execution-status")).to_have_text("completed")
        names = event_names(page)
        assert in_order(names, ["plan_started", "step_failed", "retrying", "step_failed",
                                "replanning", "step_succeeded", "completed"]), names
        assert names[-1] == "completed"
        expect(page.locator("#execution-reason")).to_contain_text("1 replan")
        # The steps shown are the new plan's, each succeeded.
        steps = page.locator("#plan-steps > li.step")
        expect(steps.locator(".step-capability")).to_have_text(
            ["pick_up_object", "navigate_to_location", "place_object"])
        expect_all_steps(page, "succeeded", 3)
        # The replaced plan stays in view, with where it stopped.
        expect(page.locator("#plan-replaced .replan-note")).to_have_text(
            "replanned after: pick_up_object failed: simulated failure of pick_up_object "
            "(attempt 2)")
        replaced = page.locator("#plan-replaced li").evaluate_all(
            "items => items.map(i => i.dataset.state)")
        assert replaced == ["succeeded", "succeeded", "failed", "pending", "pending"], replaced
        # The world the run ended in came over the stream.
        expect(page.locator("#world-version")).to_have_text("v2")
        expect(facts.filter(has_text=re.compile(r"^item_at\(cup,shelf\)$"))).to_have_count(1)
        expect(facts.filter(has_text="item_at(cup,table)")).to_have_count(0)
        # The README's picture: this run, saved with --update-goldens (else checked only).
        shot = SCREENSHOT if update_goldens else tmp_path / "dashboard.png"
        shot.parent.mkdir(exist_ok=True)
        page.screenshot(path=str(shot))
        assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert page.errors == []  # type: ignore[attr-defined]
        page.context.close()


def test_a_retried_step_shows_its_attempts(browser: Browser):
    with serve(*HUMANOID, "--step-duration", "0.3", "--fail", "pick_up_object:1") as server:
        page = open_page(browser, server)
        plan(page, TEXT)
        page.click("#execute")
        expect(page.locator("#execution-status")).to_have_text("completed")
        pick = page.locator('#plan-steps > li.step[data-capability="pick_up_object"]')
        expect(pick).to_have_attribute("data-state", "succeeded")
        expect(pick.locator(".badge.attempts")).to_have_attribute("data-attempt", "2")
        names = event_names(page)
        assert in_order(names, ["step_failed", "retrying", "step_started", "step_succeeded",
                                "completed"]), names
        assert "replanning" not in names
        page.context.close()


# -- c. cancel, and 409 while a run goes on ------------------------------------------------------


def test_cancel_stops_a_running_step(browser: Browser):
    with serve(*HUMANOID, "--step-duration", "2") as server:
        page = open_page(browser, server)
        plan(page, TEXT)
        page.click("#execute")
        expect(page.locator('#plan-steps > li.step[data-state="running"]')).to_have_count(1)
        expect(page.locator("#execution-status")).to_have_text("running")
        # A second run while this one goes on: the server's 409 shows in the error line.
        page.click("#execute")
        expect(page.locator("#error")).to_be_visible()
        expect(page.locator("#error")).to_contain_text("409")
        page.click("#cancel")
        expect(page.locator("#execution-status")).to_have_text("cancelled")
        expect(page.locator("#execution-reason")).to_contain_text("cancelled")
        assert event_names(page)[-1] == "cancelled"
        expect(page.locator('#plan-steps > li.step[data-state="running"]')).to_have_count(0)
        expect(page.locator('#plan-steps > li.step[data-state="cancelled"]')).to_have_count(1)
        expect(page.locator("#cancel")).to_be_disabled()
        page.context.close()


def test_stop_instruction_cancels_the_running_execution(browser: Browser):
    with serve(*HUMANOID, "--step-duration", "2") as server:
        page = open_page(browser, server)
        plan(page, TEXT)
        page.click("#execute")
        expect(page.locator('#plan-steps > li.step[data-state="running"]')).to_have_count(1)
        plan(page, "stop")
        expect(page.locator("#history > li").last).to_have_attribute("data-status", "stop")
        expect(page.locator("#history > li").last.locator(".reason")).to_have_text(
            "stop requested")
        expect(page.locator("#execution-status")).to_have_text("cancelled")
        page.context.close()


# -- d. an ambiguous instruction, resolved by a click ---------------------------------------------


def test_ambiguous_question_and_candidate_buttons(browser: Browser):
    with serve("--domain", "household", "--planner", "pyperplan") as server:
        page = open_page(browser, server)
        plan(page, "bring me the cup")
        question = page.locator("#history > li").last
        expect(question).to_have_attribute("data-status", "ambiguous")
        expect(question.locator(".reason")).to_have_text("Which cup: red_cup or white_cup?")
        candidates = page.locator("#ambiguous button")
        expect(candidates).to_have_text(["red_cup", "white_cup"])
        expect(page.locator("#plan")).to_be_hidden()
        candidates.filter(has_text="red_cup").click()
        answer = page.locator("#history > li").nth(1)
        expect(answer.locator(".said")).to_have_text("bring me the red_cup")
        expect(answer).to_have_attribute("data-status", "planned")
        steps = page.locator("#plan-steps > li.step")
        expect(steps.last.locator(".step-capability")).to_have_text("place")
        expect(steps.last.locator(".step-args")).to_have_text("object=red_cup, location=user")
        assert page.errors == []  # type: ignore[attr-defined]
        page.context.close()


# -- e. markup in an instruction stays text ----------------------------------------------------


def test_markup_in_instructions_is_shown_as_text_and_never_runs(page: Page):
    dialogs: list[str] = []

    def record(dialog) -> None:
        dialogs.append(dialog.message)
        dialog.dismiss()

    page.on("dialog", record)
    attacks = ["<script>alert(1)</script>",
               '<img src=x onerror="window.__xss=1;alert(2)">',
               "<b onmouseover=alert(3)>bold</b> <i>x</i>"]
    for text in attacks:
        plan(page, text)
    turns = page.locator("#history > li")
    expect(turns.locator(".said")).to_contain_text(attacks)
    content = page.locator("#history").text_content() or ""
    for text in attacks:
        assert text in content
    script = turns.filter(has_text=attacks[0])
    expect(script).to_have_attribute("data-status", "not_understood")
    expect(script.locator(".reason")).to_have_text("no capability or object matches: script, "
                                                   "alert, 1")
    # Nothing the instructions carried became an element, and nothing ran.
    assert page.locator("img").count() == 0
    assert page.locator("b, i").count() == 0
    assert page.evaluate("document.scripts.length") == 1
    page.mouse.move(0, 0)
    page.locator("#history .said").last.hover()
    assert page.evaluate("typeof window.__xss") == "undefined"
    assert dialogs == []


# -- f. the token --------------------------------------------------------------------------------


def test_token_is_asked_once_then_the_page_loads(browser: Browser):
    with serve(*HUMANOID, token="s3cret") as server:
        page = open_page(browser, server, loaded=False)
        form = page.locator("#token-form")
        expect(form).to_be_visible()
        expect(page.locator("#capabilities .capability")).to_have_count(0)
        page.fill("#token-input", "wrong")
        page.click("#token-submit")
        expect(page.locator("#token-message")).to_contain_text("refused")
        expect(form).to_be_visible()
        page.fill("#token-input", "s3cret")
        page.click("#token-submit")
        expect(form).to_be_hidden()
        expect(page.locator("body")).to_have_attribute("data-ready", "true")
        expect(page.locator("#capabilities .capability").first).to_be_visible()
        expect(page.locator("#world-facts > li").first).to_be_visible()
        expect(page.locator("#connection")).to_have_text("live")
        assert page.evaluate("sessionStorage.getItem('lingua-pddl-token')") == "s3cret"
        # Every later request carries it: planning works without asking again.
        plan(page, TEXT)
        expect(page.locator("#history > li").last).to_have_attribute("data-status", "planned")
        expect(form).to_be_hidden()
        assert page.errors == []  # type: ignore[attr-defined]
        page.context.close()


# -- g. the capabilities and their search --------------------------------------------------------


def test_capabilities_grouped_by_tag_and_filtered_by_search(page: Page):
    groups = page.locator("#capabilities .capability-group")
    expect(groups).to_have_count(6)
    assert groups.evaluate_all("gs => gs.map(g => g.dataset.tag)") == [
        "balance", "locomotion", "manipulation", "navigation", "social", "speech"]
    # A capability with two tags is under each.
    expect(page.locator('#capabilities .capability[data-name="navigate_to_location"]')
           ).to_have_count(2)
    navigate = page.locator('[data-tag="navigation"] .capability[data-name="navigate_to_location"]')
    expect(navigate.locator(".param")).to_contain_text(
        ["location_name: location", "speed: float = 0.5"])
    expect(navigate.locator(".pre .fact")).to_have_text(["robot_is_balanced", "robot_at(from)"])
    expect(navigate.locator(".eff .fact")).to_have_text(
        ["robot_at(location_name)", "not robot_at(from)"])

    shown = page.locator("#capabilities .capability:visible")
    page.fill("#capability-search", "navigation")
    expect(shown).to_have_count(4)  # two capabilities, each under locomotion and navigation
    names = set(shown.evaluate_all("cs => cs.map(c => c.dataset.name)"))
    assert names == {"navigate_to_location", "return_to_home"}
    page.fill("#capability-search", "aloud")  # a word of say's description
    expect(shown).to_have_count(2)
    expect(shown.first).to_have_attribute("data-name", "say")
    page.fill("#capability-search", "no such thing")
    expect(shown).to_have_count(0)
    expect(page.locator("#capabilities-empty")).to_be_visible()
    page.fill("#capability-search", "")
    expect(shown).to_have_count(11)


def test_untagged_capabilities_are_under_other(browser: Browser):
    with serve("--domain", "blocksworld", "--planner", "pyperplan") as server:
        page = open_page(browser, server)
        groups = page.locator("#capabilities .capability-group")
        expect(groups).to_have_count(1)
        expect(groups).to_have_attribute("data-tag", "other")
        expect(groups.locator(".capability")).to_have_count(4)
        assert page.errors == []  # type: ignore[attr-defined]
        page.context.close()


# -- runs the page did not see start or end -------------------------------------------------------


def test_a_run_that_ends_before_the_page_follows_it(browser: Browser):
    """Steps of no duration: the run is over before its events reach the page, which must
    still show how it ended, from the execution itself."""
    with serve(*HUMANOID, "--step-duration", "0") as server:
        page = open_page(browser, server)
        plan(page, TEXT)
        page.click("#execute")
        expect(page.locator("#execution-status")).to_have_text("completed")
        expect_all_steps(page, "succeeded", 3)
        expect(page.locator("#world-facts > li", has_text="holding(bottle)")).to_have_count(1)
        assert page.errors == []  # type: ignore[attr-defined]
        page.context.close()


def test_a_page_opened_late_shows_the_runs_it_missed(browser: Browser):
    """A page opened after a plan ran (through the API) shows the plan, how its run ended and
    the world it left; one opened while a run goes on follows it to its end."""
    with serve(*HUMANOID, "--step-duration", "0.5") as server:
        status, obj = server.request("POST", "/api/plan", {"text": TEXT})
        assert status == 200 and obj["status"] == "planned", obj
        status, run = server.request("POST", "/api/executions", {"plan_id": obj["id"]})
        assert status == 200, run
        # opened while it runs
        during = open_page(browser, server)
        expect(during.locator("#execution-status")).to_have_text("completed")
        expect_all_steps(during, "succeeded", 3)
        # opened after it ended
        after = open_page(browser, server)
        expect(after.locator("#history > li")).to_have_count(1)
        expect(after.locator("#execution-status")).to_have_text("completed")
        expect_all_steps(after, "succeeded", 3)
        expect(after.locator("#world-facts > li", has_text="holding(bottle)")).to_have_count(1)
        for tab in (during, after):
            assert tab.errors == []  # type: ignore[attr-defined]
            tab.context.close()
