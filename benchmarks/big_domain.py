"""Write a large robot domain (YAML, with its world) of N capabilities, for scaling benchmarks.

The domain is a facility robot: it drives between the rooms of many areas (boiler rooms, labs,
wards, docks ...), and each area has its own equipment: valves to open and close, pumps to start
and stop, lights, doors to lock, sensors to calibrate, tanks to fill, bins to empty, samples and
parts to carry. Every area adds its own types (`valve_boiler_room_3`, a `valve`), its own
capabilities (`open_valve_boiler_room_3`) with phrases, typed and planning-only parameters,
values with ranges and choices, negative preconditions and inequalities, and its objects and
facts in the world. Verbs repeat across areas, as they do in a real large domain; a few areas
reuse another area's phrase on a related type, and a few capabilities have no phrase and a name
no user says, so that `check` has vocabulary warnings to find.

Usage: python benchmarks/big_domain.py N [--out big.yaml] [--seed 0]
"""

from __future__ import annotations

import argparse
import random
import sys
from pathlib import Path
from typing import Any

AREAS = ("boiler_room", "lab", "ward", "dock", "kitchen", "workshop", "greenhouse", "archive",
         "server_room", "laundry", "pharmacy", "garage", "studio", "cold_store", "lobby")
# Equipment: (kind, parent type, state predicate, [(verb for on, phrases)], [(verb for off,
# phrases)]); the state predicate is unary on the kind.
DEVICES = (
    ("valve", "device", "valve_open",
     ("open", ["open the {x}", "open up the {x}"]), ("close", ["close the {x}", "shut the {x}"])),
    ("pump", "device", "pump_running",
     ("start", ["start the {x}", "run the {x}"]), ("stop", ["stop the {x}"])),
    ("lamp", "device", "lamp_on",
     ("switch_on", ["switch on the {x}", "turn on the {x}"]),
     ("switch_off", ["switch off the {x}", "turn the {x} off"])),
    ("door", "device", "door_locked",
     ("lock", ["lock the {x}", "bolt the {x}"]), ("unlock", ["unlock the {x}"])),
    ("fan", "device", "fan_running",
     ("start", ["start the {x}", "power on the {x}"]), ("stop", ["stop the {x}"])),
    ("hatch", "device", "hatch_open",
     ("open", ["open the {x}"]), ("close", ["close the {x}", "seal the {x}"])),
    ("heater", "device", "heater_on",
     ("activate", ["activate the {x}", "turn on the {x}"]),
     ("deactivate", ["deactivate the {x}"])),
    ("conveyor", "device", "conveyor_running",
     ("start", ["start the {x}"]), ("halt", ["halt the {x}", "stop the {x}"])),
)
CONTAINERS = (
    ("tank", "container", "tank_full", ("fill", ["fill the {x}", "top up the {x}"]),
     ("drain", ["drain the {x}", "empty the {x}"])),
    ("bin", "container", "bin_full", ("load", ["load the {x}"]),
     ("empty", ["empty the {x}", "clear out the {x}"])),
)
ITEMS = ("sample", "part", "tray", "kit", "parcel", "cartridge")
TOOLS = ("wrench", "probe", "scanner", "brush")
# Names of the two units of each kind in an area ("valve boiler room 3 alpha").
UNITS = ("alpha", "beta")
COLOURS = ("red", "blue", "green", "yellow", "grey", "white")
NAVIGATION_PHRASES = ["go to the {to}", "drive to the {to}", "head to the {to}"]


def _area(m: int) -> str:
    base = AREAS[m % len(AREAS)]
    return f"{base}_{m // len(AREAS) + 1}"


def _spoken(name: str) -> str:
    return name.replace("_", " ")


def build(n: int, seed: int = 0) -> dict[str, Any]:
    """The domain (with its world) as YAML-ready data; exactly `n` capabilities."""
    rng = random.Random(seed)
    types: dict[str, Any] = {
        "place": {"description": "somewhere the robot can drive to"},
        "device": {"description": "equipment that is switched, opened or locked"},
        "container": {"description": "something that is filled and emptied"},
        "item": {"description": "a thing the robot can carry"},
        "tool": {"description": "a tool the robot can hold"},
        "person": {"description": "someone the robot works for"},
    }
    for kind, parent, *_ in (*DEVICES, *CONTAINERS):
        types[kind] = {"parent": parent, "description": f"a {kind}"}
    for kind in ITEMS:
        types[kind] = {"parent": "item", "description": f"a {kind}"}
    for kind in TOOLS:
        types[kind] = {"parent": "tool", "description": f"a {kind}"}
    predicates: dict[str, Any] = {
        "robot_at": {"args": ["place"], "description": "the robot is at the place"},
        "gripper_empty": {"description": "the robot holds nothing"},
        "holding": {"args": ["item"], "description": "the robot holds the item"},
        "item_at": {"args": ["item", "place"], "description": "the item lies at the place"},
        "tool_ready": {"args": ["tool"], "description": "the tool is mounted on the robot"},
        "tool_at": {"args": ["tool", "place"], "description": "the tool is stored at the place"},
        "installed_at": {"args": ["object", "place"],
                         "description": "the equipment is installed at the place"},
        "inspected": {"args": ["object"], "description": "the robot has inspected it"},
        "faulty": {"args": ["object"], "description": "the equipment has a fault"},
        "serviced": {"args": ["object"], "description": "the equipment has been serviced"},
        "level_set": {"args": ["object", "float"],
                      "description": "the equipment is set to that level in percent"},
        "reported": {"args": ["object", "text"], "description": "the robot reported on it"},
        "person_at": {"args": ["person", "place"], "description": "the person is at the place"},
        "delivered": {"args": ["item", "person"], "description": "the person has the item"},
        "said": {"args": ["text"], "description": "the robot has said the message"},
        "waited": {"args": ["float"], "description": "the robot has waited that many seconds"},
        "docked": {"description": "the robot is on its charger"},
        "calibration_mode": {"args": ["object"],
                             "description": "the equipment is in calibration mode"},
    }
    for kind, _, state, *_ in (*DEVICES, *CONTAINERS):
        predicates[state] = {"args": [kind], "description": f"the {kind} is {state.split('_')[-1]}"}
    capabilities: list[dict[str, Any]] = [
        {"name": "navigate_to", "description": "Drives the robot to a place.",
         "parameters": {"to": "place",
                        "speed": {"type": "float", "min": 0.1, "max": 1.0, "default": 0.5},
                        "from": {"type": "place", "planning_only": True}},
         "preconditions": ["robot_at(from)", "from != to", "not docked"],
         "effects": ["robot_at(to)", "not robot_at(from)"], "tags": ["locomotion"],
         "invoke": {"ros_action": "facility/navigate"}, "phrases": NAVIGATION_PHRASES},
        {"name": "undock", "description": "Leaves the charger.", "preconditions": ["docked"],
         "effects": ["not docked"], "tags": ["locomotion"],
         "phrases": ["undock", "leave the charger"]},
        {"name": "say", "description": "Says a message aloud.",
         "parameters": {"message": "text"}, "effects": ["said(message)"], "tags": ["speech"],
         "phrases": ["say {message}", "announce {message}"]},
        {"name": "wait", "description": "Waits for a number of seconds.",
         "parameters": {"duration": {"type": "float", "min": 0, "exclusive_min": True,
                                     "max": 3600}},
         "effects": ["waited(duration)"], "tags": ["timing"],
         "phrases": ["wait {duration} seconds"]},
    ]
    objects: dict[str, Any] = {
        "charger": {"type": "place", "aliases": ["dock", "charging station"]},
        "operator": {"type": "person", "aliases": ["me"]}}
    facts: list[str] = ["robot_at(charger)", "gripper_empty", "docked",
                        "person_at(operator, charger)"]
    m = 0
    while len(capabilities) < n:
        area = _area(m)
        said = _spoken(area)
        place_type = f"{area}_room"
        types[place_type] = {"parent": "place", "description": f"a room of the {said}"}
        rooms = [f"{area}_{r}" for r in ("entrance", "bench", "store")]
        for room in rooms:
            objects[room] = {"type": place_type}
        family = (*DEVICES, *CONTAINERS)[m % (len(DEVICES) + len(CONTAINERS))]
        kind, _, state, (on_verb, on_phrases), (off_verb, off_phrases) = family
        # One area in 25 reuses its family's type instead of its own: its phrases then meet the
        # other areas' on related types (same-trigger, shadowed-phrase warnings).
        shared = m % 25 == 10
        own = kind if shared else f"{kind}_{area}"
        if not shared:
            types[own] = {"parent": kind, "description": f"a {kind} of the {said}"}
        units = [f"{kind}_{area}_{u}" for u in UNITS]
        # One area in 30 has two units that nothing tells apart (indistinct-objects).
        twins = m % 30 == 6
        for u, unit in enumerate(units):
            room = rooms[0 if twins else u % len(rooms)]
            colour = COLOURS[(m + (0 if twins else u)) % len(COLOURS)]
            objects[unit] = {"type": own, "aliases": [kind], "attributes": {"colour": colour}}
            facts.append(f"installed_at({unit}, {room})")
            if not twins and rng.random() < 0.5:
                facts.append(f"{state}({unit})")
            if u == 0 or twins or rng.random() < 0.3:
                facts.append(f"faulty({unit})")
        item_kind = ITEMS[m % len(ITEMS)]
        item_type = f"{item_kind}_{area}"
        types[item_type] = {"parent": item_kind, "description": f"a {item_kind} of the {said}"}
        items = [f"{item_kind}_{area}_{u}" for u in UNITS]
        for u, item in enumerate(items):
            objects[item] = {"type": item_type, "aliases": [item_kind],
                             "attributes": {"colour": COLOURS[(m + 2 * u) % len(COLOURS)]}}
            facts.append(f"item_at({item}, {rooms[(u + 1) % len(rooms)]})")
        tool_kind = TOOLS[m % len(TOOLS)]
        tool = f"{tool_kind}_{area}"
        objects[tool] = {"type": tool_kind}
        facts.append(f"tool_at({tool}, {rooms[2]})")
        at = {"type": place_type, "planning_only": True,
              "description": f"the room of the {said} where it is"}
        x = {"type": own, "description": f"the {kind}"}
        region = f"in the {said}"
        area_caps: list[dict[str, Any]] = [
            {"name": f"{on_verb}_{kind}_{area}",
             "description": f"{on_verb.replace('_', ' ').capitalize()}s a {kind} of the {said}.",
             "parameters": {"x": x, "at": at},
             "preconditions": ["robot_at(at)", "installed_at(x, at)", f"not {state}(x)"],
             "effects": [f"{state}(x)"], "tags": [kind, area],
             "invoke": {"ros_action": f"facility/{area}/{on_verb}"},
             "phrases": [p.replace("{x}", "{x}") for p in on_phrases]
             + [on_phrases[0].replace("{x}", "{x} " + region)]},
            {"name": f"{off_verb}_{kind}_{area}",
             "description": f"{off_verb.replace('_', ' ').capitalize()}s a {kind} of the {said}.",
             "parameters": {"x": x, "at": at},
             "preconditions": ["robot_at(at)", "installed_at(x, at)", f"{state}(x)"],
             "effects": [f"not {state}(x)"], "tags": [kind, area],
             "invoke": {"ros_action": f"facility/{area}/{off_verb}"}, "phrases": off_phrases},
            {"name": f"inspect_{kind}_{area}",
             "description": f"Inspects a {kind} of the {said} for faults.",
             "parameters": {"x": x, "at": at},
             "preconditions": ["robot_at(at)", "installed_at(x, at)"],
             "effects": ["inspected(x)"], "tags": ["inspection", area],
             "phrases": ["inspect the {x}", "check the {x} " + region]},
            {"name": f"repair_{kind}_{area}",
             "description": f"Repairs a faulty {kind} of the {said} with a mounted {tool_kind}.",
             "parameters": {"x": x, "t": tool_kind, "at": at},
             "preconditions": ["robot_at(at)", "installed_at(x, at)", "faulty(x)", "inspected(x)",
                               "tool_ready(t)"],
             "effects": ["not faulty(x)", "serviced(x)"], "tags": ["maintenance", area],
             "phrases": ["repair the {x} with the {t}", "fix the {x}"]},
            {"name": f"set_{kind}_{area}_level",
             "description": f"Sets the level of a {kind} of the {said}.",
             "parameters": {"x": x, "level": {"type": "float", "min": 0, "max": 100},
                            "mode": {"type": "text", "choices": ["eco", "normal", "boost"],
                                     "default": "normal"},
                            "at": at},
             "preconditions": ["robot_at(at)", "installed_at(x, at)"],
             "effects": ["level_set(x, level)"], "tags": ["control", area],
             "phrases": ["set the {x} to {level} percent"]},
            {"name": f"report_{kind}_{area}",
             "description": f"Reports on a {kind} of the {said}.",
             "parameters": {"x": x, "note": {"type": "text"},
                            "priority": {"type": "int", "min": 1, "max": 5, "default": 3}},
             "preconditions": ["inspected(x)"], "effects": ["reported(x, note)"],
             "tags": ["reporting", area], "phrases": ["report on the {x} saying {note}"]},
            {"name": f"pick_{item_kind}_{area}",
             "description": f"Picks up a {item_kind} in the {said}.",
             "parameters": {"thing": item_type, "at": at},
             "preconditions": ["robot_at(at)", "item_at(thing, at)", "gripper_empty"],
             "effects": ["holding(thing)", "not gripper_empty", "not item_at(thing, at)"],
             "tags": ["manipulation", area],
             "phrases": ["pick up the {thing}", "grab the {thing} " + region]},
            {"name": f"place_{item_kind}_{area}",
             "description": f"Places a held {item_kind} in a room of the {said}.",
             "parameters": {"thing": item_type, "room": place_type},
             "preconditions": ["holding(thing)", "robot_at(room)"],
             "effects": ["item_at(thing, room)", "gripper_empty", "not holding(thing)"],
             "tags": ["manipulation", area],
             "phrases": ["put the {thing} on the {room}", "place the {thing} in the {room}"]},
            {"name": f"mount_{tool_kind}_{area}",
             "description": f"Mounts the {tool_kind} stored in the {said}.",
             "parameters": {"t": tool_kind, "at": at},
             "preconditions": ["robot_at(at)", "tool_at(t, at)", "not tool_ready(t)"],
             "effects": ["tool_ready(t)", "not tool_at(t, at)"], "tags": ["tools", area],
             "phrases": ["mount the {t} " + region]},
            {"name": f"deliver_{item_kind}_{area}",
             "description": f"Hands a held {item_kind} of the {said} to a person.",
             "parameters": {"thing": item_type, "who": "person",
                            "at": {"type": "place", "planning_only": True}},
             "preconditions": ["holding(thing)", "robot_at(at)", "person_at(who, at)"],
             "effects": ["delivered(thing, who)", "gripper_empty", "not holding(thing)"],
             "tags": ["delivery", area],
             "phrases": ["give the {thing} to {who}", "hand the {thing} to {who}"]},
            # No phrase, and a name no user says: an unreachable-capability warning.
            {"name": f"zz_{area}_telemetry_{kind}",
             "description": f"Telemetry of the {said}.",
             "parameters": {"x": x}, "preconditions": ["inspected(x)"],
             "effects": ["serviced(x)"], "tags": ["internal", area]},
        ]
        if m % 3:
            area_caps.pop()  # only one area in three has the telemetry capability
        if m % 40 == 3:
            # Needs a fact nothing makes true (unproduced-predicate, never-applies), and a type
            # nothing uses (unused-type).
            types[f"spare_{area}"] = {"parent": "item", "description": "a spare part"}
            area_caps.insert(0, {
                "name": f"calibrate_{kind}_{area}",
                "description": f"Calibrates a {kind} of the {said} in calibration mode.",
                "parameters": {"x": x, "at": at},
                "preconditions": ["robot_at(at)", "installed_at(x, at)", "calibration_mode(x)"],
                "effects": ["serviced(x)"], "tags": ["maintenance", area],
                "phrases": ["calibrate the {x}"]})
        for cap in area_caps:
            if len(capabilities) >= n:
                break
            capabilities.append(cap)
        m += 1
    return {"name": f"facility_{n}",
            "description": f"A facility robot over {m} areas ({n} capabilities), generated by "
                           "benchmarks/big_domain.py.",
            "types": types, "predicates": predicates, "capabilities": capabilities,
            "world": {"objects": objects, "facts": facts}}


def write(n: int, path: Path, seed: int = 0) -> Path:
    """Write the domain of `n` capabilities to `path` (YAML) and return the path."""
    import yaml

    path.write_text(f"# Generated by benchmarks/big_domain.py {n} --seed {seed}\n"
                    + yaml.safe_dump(build(n, seed), sort_keys=False, width=100))
    return path


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("n", type=int, help="number of capabilities")
    parser.add_argument("--out", type=Path, default=Path("big.yaml"))
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    write(args.n, args.out, args.seed)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
