"""A value parameter takes only its own values in the search: two int parameters of one
domain share PDDL's `int` objects, and without this the planner could give `trim` the 1 that
is `print_copies`'s default, outside trim's [20, 450] (and the plan was refused after
planning)."""

import textwrap

from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import find_plan
from lingua_pddl.planners.base import PlanStatus
from lingua_pddl.task import encode_task, make_task, parse_goal

SHOP = textwrap.dedent("""\
    name: shop
    types:
      document: {}
    predicates:
      copies_of: {args: [document, int]}
      cut_to: {args: [document, int]}
      trimmed: {args: [document]}
    capabilities:
      - name: print_copies
        parameters:
          document: document
          copies: {type: int, min: 1, max: 500, default: 1}
        effects: ["copies_of(document, copies)"]
      - name: trim
        parameters:
          document: document
          width: {type: int, min: 20, max: 450, default: 210}
        effects: [trimmed(document), "cut_to(document, width)"]
    world:
      objects:
        flyer: document
""")


def _task(tmp_path, *goals):
    path = tmp_path / "shop.yaml"
    path.write_text(SHOP)
    bundle = load_domain(path)
    return make_task(bundle.domain, bundle.world, tuple(parse_goal(g) for g in goals))


def test_a_parameter_is_given_only_the_values_it_may_take(tmp_path):
    encoded = encode_task(_task(tmp_path, "trimmed(flyer)"))
    trim = next(c for c in encoded.domain.capabilities if c.name == "trim")
    guard = next(a for a in trim.preconditions if a.predicate.startswith("lingua-value"))
    assert guard.args == ("width",)
    allowed = {encoded.names.label(a.args[0]) for a in encoded.init
               if a.predicate == guard.predicate}
    assert allowed == {"210"}  # the other parameter's 1 is not among them
    printing = next(c for c in encoded.domain.capabilities if c.name == "print_copies")
    # copies may be 1 or 210: both values of the task are in its range, no guard is needed
    assert not any(a.predicate.startswith("lingua-value") for a in printing.preconditions)


def test_every_planner_plans_trim_with_its_own_width(tmp_path):
    for planner in ("pyperplan", "fast-downward"):
        result = find_plan(_task(tmp_path, "copies_of(flyer, 1)", "trimmed(flyer)"),
                           planner=planner)
        assert result.status is PlanStatus.PLANNED, planner
        trim = next(s for s in result.steps if s.capability == "trim")
        assert dict(trim.args)["width"] == 210
