# SPDX-License-Identifier: MIT
"""Why there is no plan, in domain terms, from relaxed reachability (delete effects ignored).

For each goal fact that no relaxed plan reaches, we name the capabilities that could make it true,
the preconditions that block them (for the most promising choice of their other parameters), and
recurse into the first blocked fact: "holding(phone) needs pick_up_object, which needs
robot_at(window); nothing makes robot_at(window) true because navigate_to_location needs
robot_is_balanced, and stabilize_robot, which makes it true, is not in the allowed tags".
"""

from __future__ import annotations

from collections.abc import Mapping
from itertools import islice, product

from lingua_pddl.domain import Capability
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.grounding import GroundTask, all_objects, objects_by_type
from lingua_pddl.mutex import is_small_enough, unreachable_goal_pair
from lingua_pddl.task import STAGE_ACTION, STAGE_FACT, EncodedTask

_MAX_DEPTH = 4
_MAX_CHOICES = 5000


class _Explainer:
    def __init__(self, encoded: EncodedTask, ground: GroundTask) -> None:
        self.encoded = encoded
        self.domain = encoded.domain
        full = encoded.task.full_domain or encoded.task.domain
        allowed = {c.name for c in self.domain.capabilities}
        self.excluded = [c for c in full.capabilities if c.name not in allowed]
        self.reachable = ground.reachable
        self.objects = all_objects(encoded)
        self.typed = objects_by_type(self.domain, self.objects)
        self.by_pred: dict[str, list[tuple[str, ...]]] = {}
        for atom in self.reachable:
            self.by_pred.setdefault(atom.predicate, []).append(atom.args)

    def fact_label(self, fact: str) -> str:
        """A STRIPS fact string `(pred a b)` in our fact syntax, with value labels."""
        parts = fact.strip("()").split()
        return self.label(Atom(parts[0], tuple(parts[1:])))

    def label(self, atom: Atom) -> str:
        args = tuple(self.encoded.names.label(a) or a for a in atom.args)
        return str(Atom(atom.predicate, args))

    def holds_somehow(self, atom: Atom, params: frozenset[str]) -> bool:
        """True when some reachable fact matches `atom` (parameters match anything)."""
        for args in self.by_pred.get(atom.predicate, []):
            if all(a in params or a == b for a, b in zip(atom.args, args)):
                return True
        return False

    def producers(self, domain_caps: list[Capability],
                  atom: Atom) -> list[tuple[Capability, dict[str, str]]]:
        out = []
        for cap in domain_caps:
            params = {p.name: p.type for p in cap.pddl_parameters()}
            for eff in cap.add_effects:
                if eff.predicate != atom.predicate:
                    continue
                binding: dict[str, str] = {}
                ok = True
                for var, value in zip(eff.args, atom.args):
                    if var in params:
                        if binding.get(var, value) != value or value not in self.typed.get(
                                params[var], ()):
                            ok = False
                        binding[var] = value
                    elif var != value:
                        ok = False
                if ok:
                    out.append((cap, binding))
                    break
        return out

    def blocked(self, cap: Capability, binding: Mapping[str, str],
                goal_args: frozenset[str]) -> list[Atom]:
        """The preconditions that block `cap` for the best choice of its free parameters."""
        params = [p for p in cap.pddl_parameters() if p.name not in binding]
        pools = [self.typed.get(p.type, []) for p in params]
        best: list[Atom] | None = None
        best_score: tuple[int, int] | None = None
        for choice in islice(product(*pools), _MAX_CHOICES):
            full = {**binding, **{p.name: c for p, c in zip(params, choice)}}
            if any((full.get(e.left, e.left) == full.get(e.right, e.right)) != e.equal
                   for e in cap.equalities):
                continue
            ground = [Atom(a.predicate, tuple(full.get(x, x) for x in a.args))
                      for a in cap.preconditions]
            missing = [g for g in ground if g not in self.reachable]
            satisfied_goal_args = sum(1 for g in ground if g in self.reachable
                                      and goal_args & set(g.args))
            score = (len(missing), -satisfied_goal_args)
            if best_score is None or score < best_score:
                best, best_score = missing, score
                if not missing:
                    break
        return best or []

    def explain(self, atom: Atom, depth: int, seen: set[Atom], first: bool) -> str:
        seen.add(atom)
        caps = list(self.domain.capabilities)
        producers = self.producers(caps, atom)
        fact = self.label(atom)
        lead = f"{fact} needs" if first else f"nothing makes {fact} true because"
        if not producers:
            others = self.producers(self.excluded, atom)
            if others:
                names = ", ".join(c.name for c, _ in others)
                verb = "is" if len(others) == 1 else "are"
                if first:
                    return f"{fact} needs {names}, which {verb} not in the allowed tags"
                return f"{names}, which makes {fact} true, {verb} not in the allowed tags"
            if first:
                return (f"nothing makes {fact} true: no capability has {atom.predicate} as an "
                        "effect and the world does not start with it")
            return f"no capability makes {fact} true"
        clauses = []
        for cap, binding in producers[:2]:
            missing = self.blocked(cap, binding, frozenset(atom.args))
            if cap.name.startswith(STAGE_ACTION.format("")):
                if missing:
                    return self.explain(missing[0], depth, seen, first=True)
                continue
            shown = ", ".join(self.label(m) for m in missing) or "parameters no object fits"
            clause = f"{cap.name}, which needs {shown}" if first else f"{cap.name} needs {shown}"
            clauses.append(clause)
            if missing and depth < _MAX_DEPTH and missing[0] not in seen:
                deeper = self.explain(missing[0], depth + 1, seen, first=False)
                # "..., and stabilize_robot, which makes X true, is not in the allowed tags"
                # continues the sentence; a new "nothing makes ..." starts a clause.
                joiner = "; " if deeper.startswith("nothing") else ", and "
                clauses[-1] += f"{joiner}{deeper}"
            break
        return f"{lead} {' or '.join(clauses)}" if clauses else f"{lead} an unreachable stage"


def explain_unsolvable(encoded: EncodedTask, ground: GroundTask,
                       unreachable: tuple[Literal, ...]) -> str:
    """Explain why the encoded task has no plan.

    Args:
        encoded: the task as planned.
        ground: its grounding (for the relaxed-reachable facts).
        unreachable: goal literals no relaxed plan reaches; empty when each fact is reachable
            on its own and only their combination or order fails.

    Returns:
        One or more sentences in domain terms.
    """
    if not encoded.domain.is_conjunctive:
        # The grounding ignores conditional effects and derived predicates: its reachability
        # is no reason in domain terms here.
        return ("the planner found no plan (the domain uses ADL: formulas, conditional "
                "effects, cost functions or derived predicates, which the explanation in "
                "domain terms does not cover)")
    ex = _Explainer(encoded, ground)
    if not unreachable:
        stages = len(encoded.task.stages)
        together = "in the order given" if stages > 1 else "at the same time"
        text = ("each goal fact can be reached on its own (ignoring what steps undo), but no "
                f"plan makes them hold {together}")
        pair = unreachable_goal_pair(ground) if is_small_enough(ground) else None
        if pair is not None and pair[0] != pair[1] and not any(
                STAGE_FACT.format("") in f or "lingua-fresh" in f for f in pair):
            text += f": {ex.fact_label(pair[0])} and {ex.fact_label(pair[1])} exclude each other"
        return text
    parts = []
    for lit in unreachable[:3]:
        if not lit.positive:
            parts.append(f"{ex.label(lit.atom)} is always true: nothing makes it false")
            continue
        if lit.atom.predicate.startswith(STAGE_FACT.format("")):
            stage = int(lit.atom.predicate.rsplit("-", 1)[1])
            cap = ex.domain.capability(STAGE_ACTION.format(stage))
            blocked = [a for a in cap.preconditions if a not in ex.reachable] if cap else []
            for atom in blocked[:3]:
                if atom.predicate.startswith(STAGE_FACT.format("")):
                    continue
                parts.append(ex.explain(atom, 0, set(), first=True))
            if cap and cap.negative_preconditions and not blocked:
                parts.append(f"goal stage {stage} cannot be reached")
            continue
        parts.append(ex.explain(lit.atom, 0, set(), first=True))
    return "; ".join(dict.fromkeys(parts))
