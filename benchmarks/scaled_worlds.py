"""Write the bundled household, humanoid and warehouse worlds scaled to many objects.

Each world keeps its domain's capabilities and the shape of its bundled world: rooms with
furniture (household), named locations (humanoid), shelves, stations and chargers (warehouse);
every item or tote stands somewhere, the robot's own facts are as in the bundled world. The
domains say nothing of which place is next to which (the robot drives anywhere), so the facts
between objects are where things are: a place with the items on it. Placement is seeded, so
the same size always gives the same file. Each world comes with a few instructions naming
objects far apart in the file (a specific item, a specific place, the user).

Usage: python benchmarks/scaled_worlds.py [--sizes 100,1000,10000] [--out benchmarks/out]
Writes OUT/<domain>_<n>.json (a problem file for `lingua-plan plan --problem`; JSON, which
loads in milliseconds where YAML of 10,000 objects takes half a second) and
OUT/<domain>_<n>.instructions.json (its instructions).
"""

from __future__ import annotations

import argparse
import itertools
import json
import random
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "out"
SIZES = (100, 1000, 10000)
DOMAINS = ("household", "humanoid", "warehouse")
COLOURS = ("red", "white", "blue", "green", "black", "yellow")
KINDS = ("cup", "book", "bottle", "plate", "box", "phone")
FURNITURE = ("table", "shelf", "counter")


def _fact(pred: str, *args: str) -> str:
    return f"{pred}({', '.join(args)})" if args else pred


def household(n: int, rng: random.Random) -> tuple[dict[str, Any], list[str]]:
    """Rooms with a table, a shelf and a counter each, the user, and items on them."""
    rooms = max(2, n // 20)
    objects: dict[str, Any] = {"user": {"type": "place", "aliases": ["me"]}}
    places = []
    for r in range(1, rooms + 1):
        objects[f"room_{r}"] = {"type": "place"}
        places.append(f"room_{r}")
        for f in FURNITURE:
            objects[f"{f}_{r}"] = {"type": "place"}
            places.append(f"{f}_{r}")
    items = n - len(objects)
    facts = ["robot_at(room_1)", "hand_empty"]
    for i in range(1, items + 1):
        colour, kind = COLOURS[i % len(COLOURS)], KINDS[(i // len(COLOURS)) % len(KINDS)]
        name = f"{kind}_{i}"
        objects[name] = {"type": "item", "attributes": {"colour": colour, "kind": kind}}
        facts.append(_fact("item_at", name, rng.choice(places)))
    far = items - items // 7
    texts = [f"bring me the {_item(objects, far)}",
             f"put the {_item(objects, items // 3)} on the table {rooms}",
             f"go to the shelf {rooms // 2 + 1} and pick up the {_item(objects, items // 2)}"]
    return {"objects": objects, "facts": facts}, texts


def _item(objects: dict[str, Any], i: int) -> str:
    name = next(k for k in objects if k.endswith(f"_{max(1, i)}")
                and objects[k]["type"] in ("item", "tote"))
    return name.replace("_", " ")


def humanoid(n: int, rng: random.Random) -> tuple[dict[str, Any], list[str]]:
    """Locations (home is the domain's constant) and items lying at them."""
    locations = max(3, n * 2 // 5)
    objects: dict[str, Any] = {"charging_dock": {"type": "location", "aliases": ["dock"]}}
    names = ["charging_dock", "home"]
    for i in range(1, locations - 1):
        kind = ("table", "door", "shelf", "kitchen", "window")[i % 5]
        objects[f"{kind}_{i}"] = {"type": "location"}
        names.append(f"{kind}_{i}")
    facts = ["robot_at(charging_dock)", "arm_is_free"]
    items = n - len(objects) - 1
    for i in range(1, items + 1):
        kind = ("bottle", "cup", "book", "box", "tool", "phone")[i % 6]
        objects[f"{kind}_{i}"] = {"type": "item"}
        facts.append(_fact("item_at", f"{kind}_{i}", rng.choice(names)))
    last = next(k for k in reversed(objects) if objects[k]["type"] == "location")
    texts = [f"go to the {last.replace('_', ' ')} and pick up the {_item(objects, items - 3)}",
             f"put the {_item(objects, items // 2)} on the {names[len(names) // 3]}"
             .replace("_", " "),
             f"pick up the {_item(objects, items // 4)} and go home"]
    return {"objects": objects, "facts": facts}, texts


def warehouse(n: int, rng: random.Random) -> tuple[dict[str, Any], list[str]]:
    """Shelves, stations and chargers, totes on the shelves, the five battery levels."""
    levels = ("empty", "low", "medium", "high", "full")
    shelves, stations, chargers = max(2, n // 4), max(2, n // 25), max(1, n // 100)
    objects: dict[str, Any] = {}
    for i in range(1, shelves + 1):
        objects[f"shelf_{i}"] = "shelf"
    for i in range(1, stations + 1):
        objects[f"station_{i}"] = "station"
    for i in range(1, chargers + 1):
        objects[f"dock_{i}"] = "charger"
    for level in levels:
        objects[level] = "level"
    totes = n - len(objects)
    facts = ["robot_at(dock_1)", "battery(medium)", "cargo_empty"]
    facts += [_fact("next_level", a, b) for a, b in itertools.pairwise(levels)]
    for i in range(1, totes + 1):
        objects[f"tote_{i}"] = "tote"
        facts.append(_fact("tote_at", f"tote_{i}", f"shelf_{rng.randint(1, shelves)}"))
    texts = [f"bring tote {totes - totes // 5} to station {stations}",
             f"drive to shelf {shelves // 2}",
             f"pick up tote {totes // 3}"]
    return {"objects": objects, "facts": facts}, texts


GENERATORS = {"household": household, "humanoid": humanoid, "warehouse": warehouse}


def write(domain: str, n: int, out: Path = OUT) -> tuple[Path, list[str]]:
    """Write the world of `domain` at `n` objects; return its path and its instructions."""
    world, texts = GENERATORS[domain](n, random.Random(f"{domain}-{n}"))
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{domain}_{n}.json"
    path.write_text(json.dumps(world, indent=0) + "\n", encoding="utf-8")
    (out / f"{domain}_{n}.instructions.json").write_text(json.dumps(texts, indent=1) + "\n",
                                                         encoding="utf-8")
    return path, texts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default=",".join(map(str, SIZES)))
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    for domain in DOMAINS:
        for n in (int(s) for s in args.sizes.split(",")):
            path, texts = write(domain, n, args.out)
            print(f"{path}: {texts}")


if __name__ == "__main__":
    main()
