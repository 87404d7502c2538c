"""Hypothesis strategies: random small typed domains, worlds and goal stages."""

from __future__ import annotations

import itertools

from hypothesis import strategies as st

from lingua_pddl.domain import Domain
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.world import World


@st.composite
def small_tasks(draw, costs: bool = False):
    """(domain, world, stages) with 2-3 predicates, 1-4 capabilities and up to 4 objects."""
    types = {"t0": "object"}
    if draw(st.booleans()):
        types["t1"] = "t0"
    type_names = list(types)
    n_preds = draw(st.integers(2, 3))
    predicates = {}
    for i in range(n_preds):
        arity = draw(st.integers(0, 2))
        predicates[f"p{i}"] = [draw(st.sampled_from(type_names)) for _ in range(arity)]
    objects = {}
    for i in range(draw(st.integers(2, 4))):
        objects[f"o{i}"] = draw(st.sampled_from(type_names))
    # Each object type must allow every predicate argument to be filled: keep one t0 and one t1.
    objects["o0"] = "t0"
    if "t1" in types:
        objects["o1"] = "t1"

    def atom_over(params):
        """A predicate applied to parameters whose types fit, or None."""
        pred = draw(st.sampled_from(sorted(predicates)))
        arg_types = predicates[pred]
        args = []
        for t in arg_types:
            fitting = [name for name, pt in params if pt == t or (pt == "t1" and t == "t0")]
            if not fitting:
                return None
            args.append(draw(st.sampled_from(fitting)))
        return Atom(pred, tuple(args))

    capabilities = []
    for c in range(draw(st.integers(1, 4))):
        params = [(f"x{j}", draw(st.sampled_from(type_names)))
                  for j in range(draw(st.integers(0, 2)))]
        pre, neg, add, dele = [], [], [], []
        for _ in range(draw(st.integers(0, 2))):
            a = atom_over(params)
            if a is not None:
                (neg if draw(st.integers(0, 4)) == 0 else pre).append(a)
        for _ in range(draw(st.integers(1, 2))):
            a = atom_over(params)
            if a is not None:
                (dele if draw(st.integers(0, 2)) == 0 else add).append(a)
        if not add and not dele:
            zero = [p for p, a in predicates.items() if not a]
            if not zero:
                predicates["p_done"] = []
                zero = ["p_done"]
            add.append(Atom(zero[0]))
        used = {x for a in pre + neg + add + dele for x in a.args}
        params = [(n, t) for n, t in params if n in used]
        equalities = []
        if len(params) == 2 and draw(st.booleans()):
            equalities.append({"left": params[0][0], "right": params[1][0], "equal": False})
        capabilities.append({
            "name": f"a{c}", "parameters": [{"name": n, "type": t} for n, t in params],
            "preconditions": pre, "negative_preconditions": neg, "add_effects": add,
            "delete_effects": [d for d in dele if d not in add], "equalities": equalities,
            "cost": draw(st.integers(1, 3)) if costs else 1,
        })
    domain = Domain(name="random", types=[{"name": k, "parent": v} for k, v in types.items()],
                    predicates=[{"name": k, "args": v} for k, v in predicates.items()],
                    capabilities=capabilities)

    def ground_atoms():
        for name, arg_types in predicates.items():
            pools = [[o for o, t in objects.items() if domain.is_subtype(t, at)]
                     for at in arg_types]
            for combo in itertools.product(*pools):
                yield Atom(name, combo)

    atoms = sorted(set(ground_atoms()))
    facts = draw(st.lists(st.sampled_from(atoms), max_size=4, unique=True)) if atoms else []
    world = World(objects=[{"name": k, "type": v} for k, v in objects.items()], facts=facts)
    stages = []
    for _ in range(draw(st.integers(1, 2))):
        lits = draw(st.lists(st.sampled_from(atoms), min_size=1, max_size=2, unique=True))
        stage = tuple(Literal(a, positive=draw(st.integers(0, 5)) > 0) for a in lits)
        stages.append(stage)
    return domain, world, tuple(stages)


@st.composite
def phrase_instructions(draw, domain, world, cap, phrase):
    """A capability's phrase with each `{slot}` filled: an object of the parameter's type said
    by its name ("bench 2"), or a valid value of a value parameter (a choice, a number in its
    range, a short message)."""
    import re

    from lingua_pddl.goals.samples import spoken_name
    from lingua_pddl.world import world_objects

    objects = world_objects(domain, world)
    text = phrase
    for name in re.findall(r"\{(\w+)\}", phrase):
        param = cap.param(name)
        if param.is_value:
            if param.choices:
                value = str(draw(st.sampled_from(list(param.choices))))
            elif param.type == "text":
                value = draw(st.sampled_from(["hello", "dinner is ready", "good morning team",
                                              "the door is open"]))
            elif param.type in ("int", "float"):
                low = int(param.min if param.min is not None else 1)
                high = int(param.max if param.max is not None else low + 20)
                low += 1 if param.exclusive_min else 0
                value = str(draw(st.integers(max(low, 1), max(min(high, low + 40), 1))))
            else:
                value = draw(st.sampled_from(["true", "false"]))
        else:
            pool = sorted(o for o, t in objects.items() if domain.is_subtype(t, param.type))
            value = spoken_name(draw(st.sampled_from(pool)))
        text = text.replace("{" + name + "}", value, 1)
    return text


# Words no bundled or test domain uses: filler for word salad.
SALAD_WORDS = ["blorp", "quantum", "zebra", "marmalade", "sideways", "glimmer", "tractor",
               "velvet", "purple", "yesterday", "ocean", "piano", "xylophone", "umbra",
               "the", "a", "of", "very", "quickly", "and", "to", "with"]


@st.composite
def word_salad(draw, domain_words):
    """Random words: unknown ones mixed with a domain's own object words, in any order."""
    words = draw(st.lists(st.sampled_from(SALAD_WORDS + list(domain_words)), min_size=1,
                          max_size=7))
    # at least one word nothing declares, so that no reading can explain every word
    words.insert(draw(st.integers(0, len(words))), draw(st.sampled_from(SALAD_WORDS[:14])))
    return " ".join(words)
