# SPDX-License-Identifier: MIT
"""Loading domains and worlds from YAML, JSON and PDDL files, and the bundled domains by name."""

from __future__ import annotations

import contextlib
import gc
import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lingua_pddl.domain import Domain, build_domain, first_error_message
from lingua_pddl.errors import CapabilityError
from lingua_pddl.files import read_text
from lingua_pddl.world import World, check_world


@dataclass(frozen=True, slots=True, kw_only=True)
class DomainBundle:
    """A domain with the world it ships with (None when the file has none)."""

    domain: Domain
    world: World | None
    source: str


def domains_dir() -> Path:
    """The folder of bundled domains: inside the installed package, or the source checkout's."""
    # The package's own folder, what importlib.resources.files gives for an installed package,
    # without importing importlib.resources and zipfile (5 ms of a cold start).
    packaged = Path(__file__).parent / "domains"
    if packaged.is_dir():
        return packaged
    return Path(__file__).resolve().parents[2] / "domains"


def bundled_domains() -> list[str]:
    """Names of the bundled domains, sorted."""
    root = domains_dir()
    names = {p.stem for p in root.glob("*.yaml")}
    names |= {p.name for p in root.iterdir() if (p / "domain.pddl").is_file()}
    return sorted(names)


def _bundled_path(name: str) -> Path | None:
    root = domains_dir()
    for candidate in (root / f"{name}.yaml", root / name / "domain.pddl"):
        if candidate.is_file():
            return candidate
    return None


_YAML_LOADER: Any = None


def _yaml_loader() -> Any:
    """A YAML SafeLoader with YAML 1.2 core booleans.

    Only true and false are booleans, so predicates and values named on, off, yes, no stay names.
    """
    global _YAML_LOADER
    if _YAML_LOADER is None:
        import re

        import yaml

        # libyaml's parser when PyYAML was built with it: the same data, several times faster.
        base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

        class Loader(base):  # type: ignore[misc,valid-type]
            pass

        resolvers = {key: [(tag, regexp) for tag, regexp in value
                           if tag != "tag:yaml.org,2002:bool"]
                     for key, value in yaml.SafeLoader.yaml_implicit_resolvers.items()}
        Loader.yaml_implicit_resolvers = resolvers
        Loader.add_implicit_resolver("tag:yaml.org,2002:bool",
                                     re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                                     list("tTfF"))
        _YAML_LOADER = Loader
    return _YAML_LOADER


def _read_mapping(path: Path, text: str | None = None) -> dict[str, Any]:
    if text is None:
        text = read_text(path)
    try:
        if path.suffix.lower() == ".json":
            data = json.loads(text)
        else:
            import yaml

            data = yaml.load(text, Loader=_yaml_loader())
    except json.JSONDecodeError as e:
        raise CapabilityError(f"line {e.lineno}: invalid JSON: {e.msg}", source=str(path),
                              fix="fix the JSON syntax") from None
    except RecursionError:
        raise CapabilityError("nested too deeply", source=str(path),
                              fix="write the file as the README shows") from None
    except Exception as e:  # yaml.YAMLError; yaml is imported lazily
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark is not None else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise CapabilityError(f"{where}invalid YAML: {problem}", source=str(path),
                              fix="fix the YAML syntax (quote facts that contain ': ')") from None
    if not isinstance(data, dict):
        raise CapabilityError("expected a mapping at the top level", source=str(path),
                              fix="start the file with name:, types:, predicates: ...")
    _check_keys(data, str(path))
    return data


def _check_keys(data: dict[Any, Any], source: str) -> None:
    """Top-level keys are field names: `0:` or `true:` is a typo, not a field."""
    for key in data:
        if not isinstance(key, str):
            raise CapabilityError(f"top-level key {key!r} is not a field name", source=source,
                                  fix="use field names such as name:, types:, predicates:, "
                                  "capabilities:, objects:, facts:")


def parse_domain_data(data: dict[str, Any], source: str) -> DomainBundle:
    """Build a domain (and its world, from a `world:` key) from already-read data.

    Raises:
        CapabilityError: naming the file, the item, the field and the fix.
    """
    try:
        domain = build_domain(**{k: v for k, v in data.items() if k not in ("world", "codes")})
    except CapabilityError as e:
        raise e.with_source(source) from None
    world = None
    if data.get("world") is not None:
        world = parse_world_data(data["world"], domain, source)
    return DomainBundle(domain=domain, world=world, source=source)


def parse_world_data(data: Any, domain: Domain, source: str) -> World:
    """Build and check a world from already-read data.

    Raises:
        CapabilityError: naming the file, the object or fact and the fix.
    """
    if not isinstance(data, dict):
        raise CapabilityError("world must be a mapping with objects: and facts:", source=source)
    _check_keys(data, source)
    try:
        world = World(**data)
        check_world(domain, world)
    except CapabilityError as e:
        raise e.with_source(source) from None
    except ValueError as e:
        raise CapabilityError(first_error_message(e, data), source=source) from None
    return world


def load_domain(spec: str | Path, *, cache_dir: Path | None = None) -> DomainBundle:
    """Load a bundled domain by name, or a YAML, JSON or PDDL domain file.

    A bundled PDDL domain brings `problem.pddl` beside it as its world.

    Args:
        spec: a bundled domain's name or a file path.
        cache_dir: keep the checked domain in this folder and read it from there while the file
            (and this package) stay the same (see `cache.py`); None reads the file every time.
            The result is the same either way.

    Raises:
        CapabilityError: for an unknown name, an unreadable or invalid file.
    """
    path = Path(spec)
    bundled = _bundled_path(str(spec)) if not path.exists() else None
    if bundled is not None:
        path = bundled
    elif not path.exists():
        raise CapabilityError(f"no domain named {str(spec)!r} and no such file",
                              fix=f"use one of: {', '.join(bundled_domains())}, or a file path")
    if path.is_dir():
        path = path / "domain.pddl"
    if cache_dir is not None:
        return _load_cached(path, bundled is not None, cache_dir)
    return _load_file(path, bundled is not None)


def _load_file(path: Path, bundled: bool, text: str | None = None,
               problem_text: str | None = None) -> DomainBundle:
    """The bundle of a file.

    `text` (and a bundled PDDL domain's `problem_text`) are given when already read, so that
    what is cached is what was hashed.
    """
    if path.suffix.lower() == ".pddl":
        from lingua_pddl.pddl_text import load_pddl_problem, read_domain_pddl, read_problem_pddl

        domain = read_domain_pddl(read_text(path, "PDDL file") if text is None else text,
                                  str(path))
        world = None
        problem = path.with_name("problem.pddl")
        if problem_text is not None:
            world = read_problem_pddl(problem_text, domain, str(problem))
        elif bundled and problem.is_file():
            world = load_pddl_problem(problem, domain)
        return DomainBundle(domain=domain, world=world, source=str(path))
    with no_cyclic_gc():
        return parse_domain_data(_read_mapping(path, text), str(path))


def _load_cached(path: Path, bundled: bool, cache_dir: Path) -> DomainBundle:
    """`_load_file` through the domain cache: the same bundle, from the cache when it has it."""
    from lingua_pddl import cache

    kind = path.suffix.lower().lstrip(".")
    problem_text = None
    if kind == "pddl":
        text = read_text(path, "PDDL file")
        problem = path.with_name("problem.pddl")
        key = None
        if not (bundled and problem.is_file()):
            key = cache.cache_key(kind, text, None)
        else:
            with contextlib.suppress(CapabilityError):  # then the reader reports it
                problem_text = read_text(problem, "PDDL file")
                key = cache.cache_key(kind, text, problem_text)
    else:
        text = read_text(path)
        key = cache.cache_key("json" if kind == "json" else "yaml", text)
    if key is not None:
        kept = cache.read_entry(cache_dir, key)
        if kept is not None:
            return DomainBundle(domain=kept[0], world=kept[1], source=str(path))
    bundle = _load_file(path, bundled, text, problem_text)
    if key is not None:
        cache.write_entry(cache_dir, key, bundle.domain, bundle.world)
    return bundle


@contextlib.contextmanager
def no_cyclic_gc() -> Iterator[None]:
    """Pause the cyclic garbage collector while a file becomes objects.

    Reading builds millions of small objects and no cycles to collect; the collector's passes
    over them took a third of the time of a 20,000-capability domain.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def load_world(path: str | Path, domain: Domain) -> World:
    """Load a world for `domain`.

    The file is YAML or JSON with objects:, facts: and an optional goal:, or a PDDL problem.

    Raises:
        CapabilityError: for an unreadable file or a world that does not fit the domain.
    """
    path = Path(path)
    if path.suffix.lower() == ".pddl":
        from lingua_pddl.pddl_text import load_pddl_problem

        return load_pddl_problem(path, domain)
    data = _read_mapping(path)
    if "world" in data and "objects" not in data:
        data = data["world"]
    return parse_world_data(data, domain, str(path))


def load_robot(domain_ref: str | Path, problem: str | Path | None = None
               ) -> tuple[Domain, World]:
    """The domain and the world to plan on: the problem file's, else the domain's own.

    The domain is read through the cache folder (`cache.default_cache_dir`).

    Raises:
        CapabilityError: as `load_domain` and `load_world` do, and when no problem is given and
            the domain has no world of its own.
    """
    from lingua_pddl.cache import default_cache_dir

    bundle = load_domain(domain_ref, cache_dir=default_cache_dir())
    world = load_world(problem, bundle.domain) if problem else bundle.world
    if world is None:
        raise CapabilityError(f"domain {bundle.domain.name!r} has no world",
                              source=bundle.source, fix="give --problem FILE")
    return bundle.domain, world
