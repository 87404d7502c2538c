# SPDX-License-Identifier: MIT
"""What the planning node knows: registered capabilities with their owners, and the world.

Pure Python (no rclpy), so that the rules are tested without ROS 2:

- a capability is owned by the node that registered it; another node that registers the same
  name for a different action or service target is refused unless the request says `update`
  (the same target, or the owner itself re-registering after a restart, is accepted);
- a node that owns predicates (`owns`) replaces every fact of them with the facts it reports;
- every capability and fact is checked against the vocabulary before anything changes.
"""

from __future__ import annotations

import threading
import uuid
from collections.abc import Iterable

from lingua_pddl.domain import Capability, Domain, first_error_message
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, parse_literal
from lingua_pddl.registry import CapabilityRegistry
from lingua_pddl.ros.protocol import CapabilitiesMessage, RegisterRequest, UnregisterRequest
from lingua_pddl.world import World, resolve_atom


def _target(cap: Capability) -> tuple[str | None, str | None]:
    inv = cap.invoke
    return (inv.ros_target, inv.interface) if inv is not None else (None, None)


class PlannerState:
    """Capabilities, owners and world facts behind one lock (callbacks run in several threads)."""

    def __init__(self, vocabulary: Domain, world: World) -> None:
        self.vocabulary = vocabulary.with_capabilities(())
        self.session = uuid.uuid4().hex[:12]  # new at every start: robots re-register on it
        self._lock = threading.Lock()
        self._registry = CapabilityRegistry(self.vocabulary, world)
        self._owners: dict[str, str] = {}
        self._version = 0

    def _parse(self, owner: str, entries: Iterable[dict[str, object]]) -> list[Capability]:
        caps = []
        for entry in entries:
            name = entry.get("name", "?") if isinstance(entry, dict) else "?"
            try:
                caps.append(Capability.model_validate(entry))
            except CapabilityError as e:
                raise CapabilityError(f"registration from {owner}: {e.detail}", fix=e.fix) from None
            except ValueError as e:
                raise CapabilityError(f"registration from {owner}: capability {name!r}: "
                                      f"{first_error_message(e)}",
                                      fix="send entries as in a domain file") from None
        return caps

    def register(self, request: RegisterRequest) -> list[str]:
        """Add or replace the request's capabilities and owned facts; all or nothing.

        Raises:
            CapabilityError: for a capability or fact that does not fit the vocabulary, or a
                takeover of another node's capability without `update`.
        """
        caps = self._parse(request.owner, request.capabilities)
        with self._lock:
            for cap in caps:
                old = self._registry.get(cap.name)
                holder = self._owners.get(cap.name)
                if old is None or holder == request.owner or request.update:
                    continue
                if _target(old) != _target(cap):
                    raise CapabilityError(
                        f"capability {cap.name!r} is registered by {holder} for "
                        f"{_target(old)[0]}; {request.owner} cannot point it at "
                        f"{_target(cap)[0]}", item=cap.name,
                        fix="send update: true to replace it on purpose")
            staged = CapabilityRegistry(self.vocabulary, self._registry.world())
            for existing in self._registry.all():
                if existing.name not in {c.name for c in caps}:
                    staged.register(existing)
            for cap in caps:
                try:
                    staged.register(cap)
                except CapabilityError as e:
                    raise CapabilityError(f"registration from {request.owner}: {e.detail}",
                                          fix=e.fix) from None
            facts = self._owned_facts(staged, request)
            self._registry = staged
            for cap in caps:
                self._owners[cap.name] = request.owner
            if facts is not None:
                self._replace(set(request.owns), facts)
            self._version += 1
            return [c.name for c in caps]

    def _owned_facts(self, registry: CapabilityRegistry,
                     request: RegisterRequest) -> list[Atom] | None:
        if not request.owns and not request.facts:
            return None
        for pred in request.owns:
            if self.vocabulary.predicate(pred) is None:
                raise CapabilityError(f"registration from {request.owner}: owns unknown "
                                      f"predicate {pred!r}", fix="name declared predicates")
        atoms = [self._fact(f, f"fact from {request.owner}") for f in request.facts]
        for atom in atoms:
            if atom.predicate not in request.owns:
                raise CapabilityError(f"registration from {request.owner}: fact {atom} is not "
                                      "of a predicate it owns", fix="add it to owns")
        return atoms

    def _fact(self, text: str, where: str) -> Atom:
        lit = parse_literal(text)
        return resolve_atom(self.vocabulary, self._registry.world(), lit.atom, where=where)

    def _replace(self, predicates: set[str], facts: list[Atom]) -> None:
        world = self._registry.world()
        kept = [a for a in world.facts if a.predicate not in predicates]
        self._set_world_facts([*kept, *facts])

    def _set_world_facts(self, facts: Iterable[Atom]) -> None:
        """Make exactly `facts` true (already checked) through the registry's own state calls."""
        wanted, now = set(facts), self._registry.state()
        for atom in now - wanted:
            self._registry.clear_state(atom)
        for atom in wanted - now:
            self._registry.set_state(atom)

    def unregister(self, request: UnregisterRequest) -> list[str]:
        """Remove the owner's capabilities (all, or the named ones); return what was removed.

        Raises:
            CapabilityError: for a capability another node owns.
        """
        with self._lock:
            names = request.names or [n for n, o in self._owners.items() if o == request.owner]
            for name in names:
                holder = self._owners.get(name)
                if holder is not None and holder != request.owner:
                    raise CapabilityError(f"capability {name!r} is owned by {holder}, not "
                                          f"{request.owner}", fix="unregister it from its owner")
            removed = [n for n in names if self._registry.unregister(n)]
            for name in removed:
                self._owners.pop(name, None)
            self._version += 1
            return removed

    def set_facts(self, make_true: Iterable[str], make_false: Iterable[str],
                  where: str = "set_facts") -> None:
        """Change world facts; all are checked before any is applied.

        Raises:
            CapabilityError: for an unknown predicate or object.
        """
        with self._lock:
            adds = [self._fact(f, where) for f in make_true]
            dels = [self._fact(f, where) for f in make_false]
            facts = (set(self._registry.state()) - set(dels)) | set(adds)
            self._set_world_facts(facts)

    def replace_facts(self, facts: Iterable[str], where: str) -> None:
        """Make exactly `facts` true (the executor's observed state at the end of a run)."""
        with self._lock:
            self._set_world_facts([self._fact(f, where) for f in facts])

    def snapshot(self, tags: Iterable[str] = ()) -> tuple[Domain, World]:
        """The domain of the registered capabilities (restricted to `tags`) and the world now."""
        with self._lock:
            return self._registry.domain(tags=list(tags)), self._registry.world()

    def owners(self) -> dict[str, str]:
        """Capability -> the node that registered it."""
        with self._lock:
            return dict(self._owners)

    def capabilities_message(self) -> CapabilitiesMessage:
        """What the capabilities topic publishes."""
        with self._lock:
            domain = self._registry.domain()
            return CapabilitiesMessage(session=self.session,
                                       domain=domain.model_dump(mode="json"),
                                       owners=dict(self._owners))
