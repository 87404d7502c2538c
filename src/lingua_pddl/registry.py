# SPDX-License-Identifier: MIT
"""The capability registry, with the predecessor's API over a typed, checked domain.

Register, update, unregister, lookups by tag and world state work as before. A tag filter
restricts the planner too, not just the prompt: `domain(tags=...)` is what planning uses.
"""

from __future__ import annotations

from collections.abc import Iterable

from lingua_pddl.domain import Capability, Domain
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Literal, parse_literal
from lingua_pddl.world import World, resolve_atom


class CapabilityRegistry:
    """Capabilities registered at run time (by robot nodes), with the world state they act on.

    The registry starts from a domain that declares the types and predicates; every
    registration is checked against it, so a capability naming an undeclared predicate or type
    is refused when it is registered, not when planning fails later.
    """

    def __init__(self, domain: Domain, world: World | None = None) -> None:
        self._base = domain.with_capabilities(())
        # Capabilities by name, in registration order.
        self._capabilities: dict[str, Capability] = {c.name: c for c in domain.capabilities}
        self._world = world or World()
        self._facts: set[Atom] = set(
            resolve_atom(domain, self._world, a, where="world fact") for a in self._world.facts)

    # -- capabilities -------------------------------------------------------------------------

    def _checked(self, capabilities: Iterable[Capability]) -> Domain:
        return self._base.with_capabilities(capabilities)

    def _check(self, capability: Capability) -> None:
        # Whether a capability fits depends on the domain's types, predicates and constants,
        # not on the other capabilities (names are checked here): checking it alone keeps
        # registering n capabilities linear.
        self._checked([capability])

    def register(self, capability: Capability) -> None:
        """Add a capability.

        Raises:
            CapabilityError: when the name is taken or the capability does not fit the domain.
        """
        if capability.name in self._capabilities:
            raise CapabilityError(f"capability {capability.name!r} is already registered",
                                  item=capability.name, fix="use update() to replace it")
        self._check(capability)
        self._capabilities[capability.name] = capability

    def update(self, capability: Capability) -> None:
        """Replace a registered capability with a new version.

        Raises:
            CapabilityError: when it is not registered or does not fit the domain.
        """
        if capability.name not in self._capabilities:
            raise CapabilityError(f"capability {capability.name!r} is not registered",
                                  item=capability.name, fix="use register() to add it")
        self._check(capability)
        self._capabilities[capability.name] = capability

    def unregister(self, name: str) -> bool:
        """Remove a capability; return False when it was not registered."""
        return self._capabilities.pop(name, None) is not None

    def get(self, name: str) -> Capability | None:
        """Return the capability called `name`, or None."""
        return self._capabilities.get(name)

    def all(self) -> list[Capability]:
        """Every registered capability, in registration order."""
        return list(self._capabilities.values())

    def by_tag(self, tag: str) -> list[Capability]:
        """Capabilities carrying `tag`."""
        return [c for c in self._capabilities.values() if tag in c.tags]

    def by_tags(self, tags: Iterable[str], match_all: bool = False) -> list[Capability]:
        """Capabilities carrying any of `tags` (or all of them with `match_all`)."""
        wanted = set(tags)
        return [c for c in self._capabilities.values()
                if (wanted <= set(c.tags) if match_all else wanted & set(c.tags))]

    def all_tags(self) -> list[str]:
        """Every tag in use, sorted."""
        return sorted({t for c in self._capabilities.values() for t in c.tags})

    def untagged(self) -> list[Capability]:
        """Capabilities without tags."""
        return [c for c in self._capabilities.values() if not c.tags]

    def __len__(self) -> int:
        return len(self._capabilities)

    def __contains__(self, name: object) -> bool:
        return name in self._capabilities

    def domain(self, tags: Iterable[str] | None = None, match_all: bool = False) -> Domain:
        """The domain of the registered capabilities, restricted to `tags` when given.

        This is what the planner gets: a capability outside the tags cannot appear in a plan.
        """
        tags = list(tags or ())
        caps = self.by_tags(tags, match_all) if tags else self.all()
        return self._checked(caps)

    # -- world state ----------------------------------------------------------------------------

    def _fact(self, fact: str | Atom) -> Atom:
        atom = parse_literal(fact).atom if isinstance(fact, str) else fact
        return resolve_atom(self._base, self._world, atom)

    def set_state(self, fact: str | Atom) -> None:
        """Make a fact true.

        Raises:
            CapabilityError: for an unknown predicate or object.
        """
        self._facts.add(self._fact(fact))

    def clear_state(self, fact: str | Atom) -> None:
        """Make a fact false (nothing else changes)."""
        self._facts.discard(self._fact(fact))

    def state(self) -> frozenset[Atom]:
        """The facts true now."""
        return frozenset(self._facts)

    def world(self) -> World:
        """The world: its objects with the facts true now."""
        return self._world.with_facts(self._facts)

    def is_satisfied(self, conditions: Iterable[str | Literal]) -> bool:
        """True when every literal holds in the current state."""
        for cond in conditions:
            lit = parse_literal(cond) if isinstance(cond, str) else cond
            atom = resolve_atom(self._base, self._world, lit.atom)
            if (atom in self._facts) != lit.positive:
                return False
        return True

    # -- rendering ------------------------------------------------------------------------------

    def render(self, tags: Iterable[str] | None = None, match_all: bool = False) -> str:
        """A compact text view of the capabilities (for prompts), filtered by tags."""
        return render_capabilities(self.domain(tags, match_all))


def render_capabilities(domain: Domain) -> str:
    """One line per capability: signature, preconditions, effects and description."""
    lines = []
    for cap in domain.capabilities:
        pre = [str(a) for a in cap.preconditions]
        pre += [f"not {a}" for a in cap.negative_preconditions]
        pre += [str(e) for e in cap.equalities]
        eff = [str(a) for a in cap.add_effects] + [f"not {a}" for a in cap.delete_effects]
        planning = [p.name for p in cap.parameters if p.planning_only]
        line = f"- {cap.signature()}"
        if pre:
            line += f" | needs {', '.join(pre)}"
        line += f" | makes {', '.join(eff)}"
        if planning:
            line += f" | chosen by the planner: {', '.join(planning)}"
        if cap.description:
            line += f" | {cap.description}"
        lines.append(line)
    return "\n".join(lines)
