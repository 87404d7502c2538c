"""Language classes found on the fresh robots (benchmarks/data/fresh), each on a robot the
rule was not written for where possible: kept states and their span, a lone verb sharing the
next one's object, a request said as the noun of what a capability makes, a verb made from a
kind of place, who hears a message, and gapped pairs whose objects start with a verb's noun."""

from pathlib import Path

import pytest

from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.evidence import referenced_objects
from lingua_pddl.goals.rules import RulesReader
from lingua_pddl.goals.spec import GoalStatus
from lingua_pddl.loading import load_domain

FRESH = Path(__file__).resolve().parents[2] / "benchmarks" / "data" / "fresh"
ROBOTS = {"mine": "round2", "brewery": "round3", "datacenter": "round3", "aquarium": "round3",
          "hotel": "round4",
          "theatre": "round4", "orchard": "round4", "library": "round5", "ferry": "round5",
          "station": "round6", "zoo": "round6", "laundry": "round6", "bakery": "round7",
          "classroom": "round7", "firestation": "round7", "dental": "round8",
          "postoffice": "round8", "skirental": "round8", "carwash": "round9",
          "florist": "round9", "observatory": "round9", "cinema": "round10",
          "kennel": "round10", "printshop": "round10", "icerink": "round11",
          "gym": "round11", "boatyard": "round11", "bowling": "round12",
          "campsite": "round12", "tailor": "round12", "apiary": "round13",
          "bikeshop": "round13", "hairsalon": "round13",
          "pool": "round14", "pottery": "round14", "valet": "round14",
          "archive": "round15", "icecream": "round15", "stable": "round15",
          "depot": "round16", "sushi": "round16", "tennis": "round16"}
_readers: dict[str, RulesReader] = {}


def read(domain: str, text: str):
    if domain not in _readers:
        folder = FRESH / ROBOTS[domain] if domain in ROBOTS else FRESH.parent / "moredomains"
        bundle = load_domain(folder / f"{domain}.yaml")
        _readers[domain] = RulesReader(bundle.domain, bundle.world)
    reader = _readers[domain]
    return reader.read(text, DialogueContext(world=reader.scene.world))


def stages(spec):
    return [sorted(str(lit) for lit in stage) for stage in spec.stages]


def planned_as(domain: str, text: str, goal):
    """The spec of `text`, asserted planned with the stages `goal` (each in any order)."""
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert [sorted(s) for s in stages(spec)] == [sorted(s) for s in goal]
    return spec


@pytest.mark.parametrize("text", [
    "drive to the dock but keep your beacon off the whole way",
    "drive to the dock, keeping the beacon off the whole time",
    "keep the beacon off at all times and drive to the dock",
])
def test_a_kept_state_and_how_long_it_is_kept(text):
    spec = read("brewery", text)
    # driving needs the beacon on: the plan is refused later, but the words are all read
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert [str(lit) for lit in spec.constraints.never] == ["beacon_on"]


def test_a_kept_state_that_does_not_hold_is_made_so_first():
    spec = read("brewery", "drive to the dock keeping your arm folded")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec)[0] == ["arm_folded"] and stages(spec)[-1] == ["robot_at(dock)"]
    assert [str(lit) for lit in spec.constraints.never] == ["not arm_folded"]


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("brewery", "Check and record the cold room temperature.", [["temperature_logged(cold_room)"]]),
    ("datacenter", "Pick up and bring spare 3 to the spares cage, please.",
     [["item_at(spare_3,spares_cage)"]]),
])
def test_a_lone_verb_shares_the_next_verbs_object(domain, text, goal):
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec)[-1] == goal[-1]


@pytest.mark.parametrize("text", ["I need a gravity reading from fermenter 1.",
                                  "a gravity reading from fermenter 1, please"])
def test_the_noun_of_what_a_capability_makes_is_a_request(text):
    spec = read("brewery", text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["gravity_measured(fermenter_1)"]]


def test_a_verb_made_from_a_kind_of_place_does_what_is_done_there():
    spec = read("hotel", "Drop the pillow off at 201, then dock.")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["item_at(pillow,room_201)"], ["charging"]]  # never the pillow


def test_who_hears_a_message_is_not_part_of_it():
    spec = read("theatre", "tell the cast fight call in five minutes on stage")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["announced(fight call in five minutes on stage)"]]


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("orchard", "take crate 1 to row 2 and crate 4 to the shed",
     ["crate_at(crate_1,row_2)", "crate_at(crate_4,packing_shed)"]),
    ("hotel", "Take the breakfast tray to 302 and the soup to 204.",
     ["item_at(breakfast_tray,room_302)", "item_at(soup_tray,room_204)"]),
])
def test_gapped_pairs(domain, text, goal):
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert sorted(lit for stage in stages(spec) for lit in stage) == goal


def test_a_constant_is_referred_to_by_its_name_or_a_word_of_its_capability():
    bundle = load_domain("humanoid")
    scene = RulesReader(bundle.domain, bundle.world).scene
    assert "home" not in referenced_objects(scene, "wave hello")
    assert "home" in referenced_objects(scene, "go home")
    assert "home" in referenced_objects(scene, "return to base")


def test_a_state_kept_until_a_stage_is_never_changed_before_it():
    spec = read("brewery", "Keep the beacon on until keg 4 is back in the cold room, then "
                           "switch it off.")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["beacon_on", "load_at(keg_4,cold_room)"], ["not beacon_on"]]
    # switched off only after the first stage: "not beacon_on" is forbidden until stage 1
    assert [(str(lit), k) for lit, k in spec.constraints.until] == [("not beacon_on", 1)]
    assert spec.constraints.never == ()


def test_what_acts_on_a_held_thing_is_no_take():
    """check_in needs holding(book) and makes checked_in(book): a checked-in book is not held,
    so it says nothing of which of two copies "the Hobbit" is."""
    spec = read("library", "Put the Hobbit on shelf 2.")
    assert spec.status is GoalStatus.AMBIGUOUS
    assert {c for a in spec.ambiguous for c in a.candidates} == {"hobbit_1", "hobbit_2"}


def test_who_is_told_before_that_is_no_part_of_the_message():
    spec = read("ferry", "radio the bridge that lane 3 is clear")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["reported(lane 3 is clear)"]]  # the bridge's radio, not the deck


@pytest.mark.parametrize(("domain", "text", "goal"), [
    # one hand: the pick-ups are part of putting, one at a time
    ("kitchen", "take both carrots out of the fridge and put them on the prep counter",
     [["item_at(carrot_1,counter_1)", "item_at(carrot_2,counter_1)"]]),
    # compartments: all of them on board first, then down to the kitchen
    ("hotel", "Pick up all the dirty dishes and bring them down to the kitchen.",
     [["on_board(dishes_204)", "on_board(dishes_301)"],
      ["item_at(dishes_204,kitchen)", "item_at(dishes_301,kitchen)"]]),
])
def test_taking_several_then_putting_them(domain, text, goal):
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == goal


def test_an_object_no_capability_takes_is_named_for_what_holds_it():
    """No capability takes a flown piece: "the chandelier" is the line it hangs on."""
    spec = read("theatre", "fly out the chandelier")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["not line_in(line_2)"]]
    two = read("theatre", "lower the backdrop")  # two backdrops on two lines
    assert two.status is GoalStatus.AMBIGUOUS
    assert {c for a in two.ambiguous for c in a.candidates} == {"line_5", "line_6"}


@pytest.mark.parametrize("text", ["Fly everything out except the chandelier.",
                                  "Fly out all the lines except the chandelier"])
def test_an_exception_by_what_it_holds(text):
    spec = read("theatre", text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert "not line_in(line_2)" not in stages(spec)[0]
    assert [str(lit) for lit in spec.constraints.never] == ["not line_in(line_2)"]


def test_an_exception_that_fits_nothing_is_never_dropped():
    spec = read("theatre", "fly out all the lines except the red lantern")
    assert spec.status is GoalStatus.NOT_UNDERSTOOD
    assert "red_lantern" in spec.reason


def test_but_not_another_of_the_verbs_objects():
    spec = read("aquarium", "Feed the reef tank 30 g of brine shrimp, but not the seahorse tank.")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["fed(reef_tank,brine_shrimp)"]]
    assert [str(lit) for lit in spec.constraints.never] == ["fed(seahorse_tank,brine_shrimp)"]


@pytest.mark.parametrize(("domain", "text", "goal"), [
    # release_fog(at) makes fogged(at, duration): the place is what the act is about
    ("theatre", "fog SL for half a minute", [["fogged(stage_left_wing,30)"]]),
    ("theatre", "go cue 12", [["cue_run(cue_12)"]]),
    ("hotel", "Give room 202 a knock, please.", [["knocked(room_202)"]]),
    # bag_1's `room: room_204` is no name: "to 204" is the room
    ("laundry", "Deliver the blue bag to 204 and the green one to 305.",
     [["delivered(bag_1,room_204)", "item_at(bag_1,room_204)"],
      ["delivered(bag_2,room_305)", "item_at(bag_2,room_305)"]]),
    ("station", "uh, could you go to node two and, um, check the air quality there",
     [["robot_in(node_2)"], ["air_reading(node_2)"]]),
    ("station", "When you get a moment, could you fly over to the galley? Thanks a lot.",
     [["robot_in(galley)"]]),
    ("station", "Turn the floodlight on, then off, then on again.",
     [["floodlight_on"], ["not floodlight_on"], ["floodlight_on"]]),
    ("station", "I'd like a photo of the airlock, please.", [["photo_of(airlock)"]]),
    ("station", "I need an inventory list for node 2.", [["inventory_list(node_2)"]]),
    ("station", "read the air in the galley", [["air_reading(galley)"]]),
    ("zoo", "take the blue bucket to the penguins", [["food_at(fish_bucket,penguin_pool)"]]),
])
def test_requests_of_the_sixth_round(domain, text, goal):
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == goal


def test_a_unit_after_a_choice_and_a_speed_with_a_slash():
    wash = read("laundry", "wash the king-size sheet at 60 °C")
    assert wash.status is GoalStatus.PLANNED, wash.reason
    assert "washed_at(sheet_2,60)" in stages(wash)[0]
    fly = read("station", "Fly to the lab at 15 cm/s.")
    assert fly.status is GoalStatus.PLANNED, fly.reason
    assert fly.values["fly_to"]["speed"] == pytest.approx(0.15)


@pytest.mark.parametrize(("domain", "text", "avoided"), [
    ("laundry", "Wash the king-size sheet at 60°C without using washer 2.",
     "start_wash(washer=washer_2)"),
    ("hotel", "go to room 201 but don't use the lift", "ride_lift"),  # no object is "the lift"
])
def test_what_is_not_to_be_used(domain, text, avoided):
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert avoided in [str(p) for p in spec.constraints.avoid]


def test_the_lion_one_is_the_enclosure():
    spec = read("zoo", "Clean the dirty enclosures, but not the lion one.")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["cleaned(giraffe_paddock)", "cleaned(penguin_pool)"]]
    assert [str(lit) for lit in spec.constraints.never] == ["cleaned(lion_enclosure)"]


def test_a_state_in_two_words():
    spec = read("laundry", "Keep the folding table packed away while you iron the shirt.")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert [str(lit) for lit in spec.constraints.never] == ["table_deployed"]


@pytest.mark.parametrize(("domain", "text", "typed", "meant"), [
    ("laundry", "Fold each of the pilowcases.", "pilowcases", "pillowcases"),
    ("zoo", "Check on all the girafes except the calf.", "girafes", "giraffes"),
    ("orchard", "Check all the traps exept the fly trap.", "exept", "except"),
])
def test_a_mistyped_word_is_read_and_said_so(domain, text, typed, meant):
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert f"{typed!r} read as {meant!r}" in spec.explanation


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("aquarium", "Clean the glass on quarantine tank 2 and fold your arm away when you're "
     "finished.", [["glass_clean(quarantine_tank_2)"], ["arm_folded"]]),
    # both states made sure of, together, before the drive
    ("datacenter", "Make sure the light is off and the mast is down before you head to the dock.",
     [["not light_on", "not mast_raised"], ["robot_at(loading_dock)"]]),
    # one state of two doors: no split at "and"
    ("hospital", "make sure the doors of room 12 and room 22 are closed before you go back to "
     "the dock", [["not door_open(door_12)", "not door_open(door_22)"], ["robot_at(dock)"]]),
    # the exception said after the destination
    ("brewery", "Load all the kegs in the cold room onto the truck except the black one.",
     [["on_truck(keg_1)", "on_truck(keg_2)"]]),
])
def test_closers_conjoined_states_and_late_exceptions(domain, text, goal):
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == goal


def test_a_plural_that_names_each_one_is_a_question():
    """Each slide set is called "... slides": "the slides" is one of them, not all three."""
    spec = read("classroom", "Show the slides, please.")
    assert spec.status is GoalStatus.AMBIGUOUS
    every = read("classroom", "Show all the slides")
    assert every.status is GoalStatus.PLANNED and len(stages(every)[0]) == 3


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("bakery", "Once it's at oven 2, it should set the temperature to 210 °C.",
     [["robot_at(oven_2)"], ["oven_temperature(oven_2,210)"]]),
    ("firestation", 'Once she\'s in bay 1, she should tell Marcus "Pump ladder\'s kit is loaded."',
     [["robot_at(engine_bay_1)"], ['told(marcus,"Pump ladder\'s kit is loaded.")']]),
    # "it" is what the condition named
    ("bakery", "As soon as the baguette tray is in oven 1, start a 25 min timer on it.",
     [["inside(baguette_tray,oven_1)"], ["timer_running(oven_1,25)"]]),
    ("classroom", "Give the fern 150ml of water.", [["given_water(fern,150)", "watered(fern)"]]),
    ("classroom", "Show the phonics slides on the board, then switch your projector off.",
     [["showing(phonics_slides)"], ["not projector_on"]]),
    ("classroom", "write homework due friday on the whiteboard",
     [["written(homework due friday)"]]),
    ("firestation", "I'd like a thermal image of bay 2, please.",
     [["thermal_image_read(engine_bay_2)"]]),
    ("firestation", "Reel in hose 3.", [["hose_rolled(hose_3)"]]),
    ("classroom", "Hand back the marked maths worksheets, but not Chloe's.",
     [["has(amir,maths_sheet_1)", "has(bella,maths_sheet_2)"]]),
    ("bakery", "mix the baguete dough for 12 mins", [["mixed(baguette_dough,12)"]]),
])
def test_requests_of_the_seventh_round(domain, text, goal):
    planned_as(domain, text, goal)


@pytest.mark.parametrize(("domain", "text", "never", "avoid"), [
    ("classroom", "Take tablet 2 to the blue table without touching the other tablets.",
     ["on_tray(tablet_1)", "on_tray(tablet_3)"], []),
    ("classroom", "Set a 10 minute timer and put the weather slides up, but leave the blinds "
     "alone.", [], ["open(opening=blinds)", "close(opening=blinds)"]),
    ("firestation", "Keep the bell silent while you load the spreader onto the rescue tender.",
     ["alarm_ringing"], []),
    ("classroom", "Hand back the marked maths worksheets, but not Chloe's.",
     ["has(chloe,maths_sheet_3)"], []),
])
def test_what_the_seventh_round_forbids(domain, text, never, avoid):
    spec = read(domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert sorted(str(lit) for lit in spec.constraints.never) == sorted(never)
    assert sorted(str(p) for p in spec.constraints.avoid) == sorted(avoid)


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("dental", "Tuck your arm in and make sure the suction is off.",
     [["arm_folded"], ["not suction_running"]]),
    ("dental", "make sure the light is off in surgery 1", [["not light_on(light_1)"]]),
    ("dental", "turn the lights off in surgery 1", [["not light_on(light_1)"]]),
    ("dental", "Keep the operating light in surgery 3 off while you raise the chair there to "
     "70 cm.", [["chair_height(chair_3,70)"]]),
    ("postoffice", "Before you bin it, stamp the brown letter.",
     [["stamped(letter_3)"], ["in_bin(letter_3,south_bin)"]]),
    ("postoffice", "Make sure her warning beacon is on before she drives to van bay 1.",
     [["beacon_on"], ["robot_at(bay_1)"]]),
    ("postoffice", "before she drives to van bay 1, make sure her beacon is on",
     [["beacon_on"], ["robot_at(bay_1)"]]),
    ("postoffice", "Put the letter for Mr Ahmed in box 101 and the one for Mrs Lee in box 102.",
     [["in_po_box(letter_1,box_101)"], ["in_po_box(letter_2,box_102)"]]),
    ("skirental", "give the blue skis a fresh coat of wax", [["waxed(blue_skis)"]]),
    ("skirental", "rack the yellow skis", [["item_at(yellow_skis,ski_racks)"]]),
    ("skirental", "shelve the black helmet", [["item_at(black_helmet,helmet_shelf)"]]),
])
def test_requests_of_the_eighth_round(domain, text, goal):
    planned_as(domain, text, goal)


@pytest.mark.parametrize(("domain", "text"), [
    ("dental", "lights off in surgery one"),  # never "switch on the suction"
    ("dental", "lights on"),
    ("postoffice", "make sure the beacon is on before the robot drives to van bay 1"),
])
def test_no_plan_that_drops_or_turns_around_words(domain, text):
    spec = read(domain, text)
    assert spec.status is not GoalStatus.PLANNED, stages(spec)


def test_she_is_a_person_when_one_is_named():
    spec = read("skirental", "Give Anna her skis before she leaves.")
    assert not (spec.status is GoalStatus.PLANNED and any(
        "robot_at" in lit for stage in stages(spec) for lit in stage)), stages(spec)


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("carwash", "can u go and grab the leather cream", [["holding(leather_conditioner)"]]),
    ("florist", "wrap teh tiny bouquet in cellophane", [["wrapped_in(bouquet_2,cellophane)"]]),
    ("florist", "head to the cold room, drop the temp to 5 deg C and grab the white lily",
     [["robot_at(cold_room)"], ["cold_room_temp(5)"], ["holding(white_lily)"]]),
    ("florist", "go to the cold room and set it to 4 degrees",
     [["robot_at(cold_room)"], ["cold_room_temp(4)"]]),
    ("carwash", "hoover the white saloon", [["vacuumed(white_saloon)"]]),
    ("carwash", "um, grab the glass cleaner and, er, leave it in valet bay three",
     [["stocked_at(glass_cleaner,valet_bay_3)"]]),
    ("observatory", "put the red filter in the north dome and the blue one in the south dome",
     [["item_at(red_filter,north_dome)"], ["item_at(blue_filter,south_dome)"]]),
    ("observatory", "make sure the light is off", [["not headlamp_on"]]),
    ("carwash", "As soon as the van's washed, message Dave \"All done - see you at the till.\"",
     [["washed(blue_van)"], ["messaged(dave,All done - see you at the till.)"]]),
])
def test_requests_of_the_ninth_round(domain, text, goal):
    planned_as(domain, text, goal)


def test_a_state_said_with_her_part_goes_with_the_request():
    spec = read("florist", "Can she drive to the front door with her arm tucked in?")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec)[-1] == ["not arm_raised", "robot_at(entrance)"]


@pytest.mark.parametrize(("domain", "text"), [
    # "it" is not the wax fetched: never the pick-up said again
    ("carwash", "Before you wash the van, fetch the paste wax, and then wax it"),
    ("carwash", "fetch the paste wax and then wax it"),
    # a question is asked only when the rest of the words were read
    ("vetclinic", "Feed Rex y luego limpia su jaula."),
])
def test_a_pronoun_nothing_takes_is_no_plan(domain, text):
    if domain == "vetclinic":
        bundle = load_domain(FRESH / "round2" / "vetclinic.yaml")
        reader = RulesReader(bundle.domain, bundle.world)
        spec = reader.read(text, DialogueContext(world=reader.scene.world))
        assert spec.status is GoalStatus.NOT_UNDERSTOOD, spec.reason
        return
    spec = read(domain, text)
    assert spec.status is not GoalStatus.PLANNED, stages(spec)


def test_the_er_of_a_place_is_no_hesitation():
    from lingua_pddl.goals.clauses import split_instruction
    said = [w for c in split_instruction("take the patient to the ER, then wait",
                                         lambda w: w in ("take", "wait")) for w in c.words]
    assert "er" in said
    said = [w for c in split_instruction("take it and, er, wait",
                                         lambda w: w in ("take", "wait")) for w in c.words]
    assert "er" not in said


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("carwash", "after you've hoovered it, move the white saloon to valet bay 3",
     [["vacuumed(white_saloon)"],
      ["robot_at(valet_bay_3)", "vehicle_in(white_saloon,valet_bay_3)"]]),
    ("florist", "When you're done wrapping the large bouquet in cellophane, hand it to the "
     "customer it's for.", [["wrapped_in(bouquet_1,cellophane)"], ["given_to(bouquet_1,ines)"]]),
    ("observatory", "image the Pleaides with the refractor", [["image_taken(m45,refractor)"]]),
    ("observatory", "Take the star atlas to the gallery and the rest of the stuff in the control "
     "room to the lab, except Okafor's mug.",
     [["item_at(star_atlas,visitor_gallery)"],
      ["item_at(eyepiece_10mm,instrument_lab)", "item_at(eyepiece_25mm,instrument_lab)"]]),
])
def test_more_requests_of_the_ninth_round(domain, text, goal):
    spec = planned_as(domain, text, goal)
    if "Okafor" in text:
        assert [str(lit) for lit in spec.constraints.never] == [
            "item_at(okafor_mug,instrument_lab)"]


def test_keep_it_switched_off_forbids_switching_it_on():
    spec = read("printshop", "trim the business cards but keep the guillotine switched off")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert [str(lit) for lit in spec.constraints.never] == ["powered(guillotine)"]


def test_give_it_to_a_dog_is_no_put_where_the_dog_is():
    spec = read("kennel", "Pick up the blue bowl, fill it with kibble and give it to Max")
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert "fed(max)" in stages(spec)[-1]
    assert not any(lit.startswith("item_at(kibble") for s in stages(spec) for lit in s)


def test_up_after_the_copula_is_a_state_no_relation_can_drop():
    spec = read("cinema", 'As soon as the Moonfall Express poster is up in frame 1, announce '
                '"Moonfall Express opens Friday!"')
    assert not (spec.status is GoalStatus.PLANNED and any(
        lit.startswith("item_in") for s in stages(spec) for lit in s)), stages(spec)


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("printshop", "as soon as the flyers are printed hand them to ana",
     [["printed(flyers)"], ["handed(flyers,ana)"]]),
    ("printshop", "uh so could you like go to the binder and um switch it off",
     [["robot_at(binder)"], ["not powered(binder)"]]),
    ("kennel", "um, so, could you, like, go to the kitchen and uh grab the green bowl",
     [["robot_at(kitchen)"], ["holding(bowl_3)"]]),
    ("kennel", "I'd love a photo of the tiny gray dog", [["photo_of(pepper)"]]),
])
def test_requests_of_the_tenth_round(domain, text, goal):
    planned_as(domain, text, goal)


@pytest.mark.parametrize("text", [
    "resurface the main rink and as soon as you've finished switch the warning light off",
    "resurface the main rink, and once you're done, switch the warning light off",
])
def test_as_soon_as_you_have_finished_is_after_the_act_before(text):
    spec = read("icerink", text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == [["resurfaced(main_rink)"], ["not beacon_lit"]]


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("brewery", "make sure the beacon's off", [["not beacon_on"]]),
    ("boatyard", "make sure your light's off and your arm is down",
     [["not arm_raised", "not work_light_on"]]),
])
def test_an_s_before_a_particle_is_is(domain, text, goal):
    planned_as(domain, text, goal)


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("icerink", "resurface the practice rink when you get a chance",
     [["resurfaced(practice_rink)"]]),
    ("brewery", "turn the beacon on, when you have a moment please", [["beacon_on"]]),
])
def test_an_aside_at_the_end_is_no_condition(domain, text, goal):
    planned_as(domain, text, goal)


@pytest.mark.parametrize("text", ["take a photo of everyone except Ines",
                                  "take a photo of everybody but Ines"])
def test_everyone_but_one_person(text):
    spec = planned_as("icerink", text, [["photographed(coach_dan)", "photographed(maya)",
                                         "photographed(tom)"]])
    assert [str(n) for n in spec.constraints.never] == ["photographed(ines)"]


def test_everywhere_but_one_place():
    spec = planned_as("gym", "turn off the lights everywhere except at the front desk", [[
        "not lights_on(cardio_zone)", "not lights_on(locker_room)",
        "not lights_on(stretch_zone)", "not lights_on(weights_area)"]])
    assert [str(n) for n in spec.constraints.never] == ["not lights_on(reception)"]


@pytest.mark.parametrize(("domain", "text", "goal", "avoided"), [
    ("icerink", "show 'Rink closed' on the scoreboard and don't make any announcements",
     [["displayed(Rink closed)"]], ["announce"]),
    ("icerink", "don't announce anything", [], ["announce"]),
])
def test_a_prohibition_with_no_message_forbids_the_act(domain, text, goal, avoided):
    spec = planned_as(domain, text, goal)
    assert [str(p) for p in spec.constraints.avoid] == avoided


def test_not_leaving_a_place_keeps_the_robot_there():
    spec = read("gym", "stop treadmill 3, but don't leave the front desk")
    assert [str(n) for n in spec.constraints.never] == ["not robot_at(reception)"]
    assert stages(spec) == [["not treadmill_running(treadmill_3)"]]


@pytest.mark.parametrize(("text", "goal"), [
    ("rack the black kettlebell", [["gear_at(kettlebell_1,kettlebell_rack)"]]),
    ("shelve the purple mat", [["gear_at(mat_1,mat_shelf)"]]),
])
def test_a_denominal_verb_picks_the_place_named_for_the_thing(text, goal):
    planned_as("gym", text, goal)


def test_an_exception_holds_where_the_destination_reads_as_a_relation():
    planned_as("gym", "rerack all the dumbbells on the dumbbell rack but not the red one",
               [["gear_at(dumbbell_2,dumbbell_rack)", "gear_at(dumbbell_3,dumbbell_rack)"]])


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("bowling", "Grab the fries, drive over to lane 1 and put them down.",
     [["holding(fries)"], ["robot_at(lane_1)"], ["item_at(fries,lane_1)"]]),
    ("tailor", "pick up the black spool, go to the cutting table and put it down",
     [["holding(black_spool)"], ["robot_at(cutting_table)"],
      ["item_at(black_spool,cutting_table)"]]),
])
def test_put_it_down_is_the_thing_named_never_the_robots_own_part(domain, text, goal):
    planned_as(domain, text, goal)


def test_keeping_a_state_while_you_do_it_is_kept_through_the_act_before():
    spec = read("bowling", "Oil lane 3, but keep your beacon off while you do it.")
    assert [str(n) for n in spec.constraints.never] == ["beacon_on"]
    assert stages(spec) == [["lane_oiled(lane_3)"]]


@pytest.mark.parametrize(("domain", "text"), [
    ("bowling", "Oil lane 3 and keep the beacon off while you wax it"),
    ("campsite", "Get a fire going in the lakeside pit, but stay away from the woodshed."),
])
def test_words_a_kept_state_or_a_cut_cannot_read_are_never_dropped(domain, text):
    assert read(domain, text).status is not GoalStatus.PLANNED


def test_the_rest_of_his_things_are_his():
    planned_as("tailor", "Give Mr Lee his grey jacket and put the rest of his clothes on the "
               "counter.", [["with_customer(grey_jacket,lee)"],
                            ["item_at(navy_trousers,counter)", "item_at(white_shirt,counter)"]])


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("bowling", "Lane 4 needs a fresh oiling.", [["lane_oiled(lane_4)"]]),
    ("tailor", "The navy trousers need a 4 cm hem.", [["hemmed(navy_trousers,4)"]]),
    ("tailor", "the ivory gown could do with a ten-minute steam",
     [["steamed(ivory_gown,10)"]]),
])
def test_what_something_needs_said_as_the_noun_of_the_act(domain, text, goal):
    planned_as(domain, text, goal)


@pytest.mark.parametrize(("text", "goal"), [
    ("Before you measure Mr Lee, tell him 'one moment please'",
     [["told(lee,one moment please)"], ["measured(lee)"]]),
    ("hand Priya her blue shirt after you've measured her",
     [["measured(priya)"], ["with_customer(blue_shirt,priya)"]]),
])
def test_a_person_pronoun_in_the_clause_done_first_is_who_the_other_names(text, goal):
    planned_as("tailor", text, goal)


def test_a_state_described_as_holding_nothing_is_not_the_opposite_of_free():
    # gripper_empty reads "the robot's gripper holds nothing": "free" is never "not empty"
    spec = read("bowling", "make sure your gripper is free")
    assert not (spec.status is GoalStatus.PLANNED and "not gripper_empty" in str(stages(spec)))


@pytest.mark.parametrize(("text", "never"), [
    ("Without picking up Marcus's ball, carry the grey ball to the ball rack.",
     ["holding(ball_5)"]),
    ("Oil lane 2 without ever lowering the buffer pad.", ["pad_lowered"]),
])
def test_without_fronted_or_with_ever_is_a_prohibition(text, never):
    spec = read("bowling", text)
    assert [str(n) for n in spec.constraints.never] == never


@pytest.mark.parametrize(("domain", "text", "wrong"), [
    ("hairsalon", "As soon as you reach the waiting area, pop your tray out.", "gripper_empty"),
    ("hairsalon", "Wash Oscar's hair at basin 1.", "swept(basin_1)"),
    ("hairsalon", "Hand the hairspray to Jules, but keep your tray folded the whole time.",
     "tray_out"),
])
def test_round_13_misreadings_are_never_planned(domain, text, wrong):
    # a hand-over of nothing, a possessor lost, "folded" read as the tray "folded out"
    spec = read(domain, text)
    assert not (spec.status is GoalStatus.PLANNED and wrong in str(stages(spec))), stages(spec)


@pytest.mark.parametrize(("domain", "text", "goal"), [
    ("hairsalon", "Put your tray out, then tuck it back in.", [["tray_out"], ["not tray_out"]]),
    ("hairsalon", "Turn your status lamp off once you've finished sweeping around basin 1.",
     [["swept(basin_1)"], ["not status_lamp_on"]]),
    ("apiary", "Don't light the smoker until you're standing at hive 2.",
     [["robot_at(hive_2)"], ["smoker_lit"]]),
    ("bikeshop", "Give the gray mountain bike a wash", [["washed(bike_2)"]]),
    ("hairsalon", "take the white towel to chair 1, and then the rest of the towels can all go "
     "over to basin 2", [["item_at(white_towel,chair_1)"], [
         "item_at(black_towel,basin_2)", "item_at(grey_towel,basin_2)",
         "item_at(purple_towel,basin_2)"]]),
])
def test_requests_of_the_thirteenth_round(domain, text, goal):
    planned_as(domain, text, goal)


def test_a_catch_then_a_release_back_where_it_was_keeps_both():
    planned_as("aquarium", "scoop up the piranha and then let it go again",
               [["in_net(piranha)"], ["fish_in(piranha,amazon_tank)"]])


def test_the_possessor_of_a_phrase_word_fills_the_parameter():
    planned_as("bikeshop", "Pump the red bike's tyres up to 100psi.", [["inflated(bike_1,100)"]])


@pytest.mark.parametrize(("text", "goal"), [
    ("Keep the music off while you sweep around the front desk.", [["swept(reception_desk)"]]),
    ("make sure the music is on", [["music_playing(music_player)"]]),
])
def test_on_and_off_are_what_a_switching_phrase_changes(text, goal):
    """pause_music's "turn the music off" makes "off" the music not playing."""
    spec = planned_as("hairsalon", text, goal)
    if "keep" in text.lower():
        assert "music_playing(music_player)" in [str(lit) for lit in spec.constraints.never]


def test_off_is_never_read_as_a_capability_whose_phrases_say_on():
    spec = read("hairsalon", "music off please")
    assert not (spec.status is GoalStatus.PLANNED and
                "music_playing(music_player)" in str(stages(spec))), stages(spec)


def test_how_a_message_is_said_is_no_part_of_it():
    planned_as("apiary", 'Say "QUEEN SPOTTED in hive 5" out loud.',
               [['said(QUEEN SPOTTED in hive 5)']])


@pytest.mark.parametrize(("domain", "text", "goal"), [
    # a near word fits what it names no better than what it describes
    ("valet", "move the grey car to charger 2", [["car_at(grey_leaf,charge_point_2)"]]),
    ("valet", "Print a ticket for the mini and photograph the rest of the small cars.",
     [["ticket_printed(silver_mini)"], ["photographed(yellow_fiat)"]]),
    # a particle is no partial name ("ph down" is the jug)
    ("pool", "she needs to skim the spa, and put her arm down after",
     [["skimmed(spa)"], ["not arm_raised"]]),
    # a mistyped attribute value, a doubled letter moved
    ("pottery", "take the porcelian clay to the wedging table",
     [["item_at(clay_2,wedging_table)"]]),
    ("pool", "vaccum lane 4 plese", [["vacuumed(lane_4)"]]),
    ("pottery", "fire bowl 1 to 1,000 degrees", [["fired(bowl_1)"]]),
    # the robot's own part by a word of its state's description, "her light"
    ("valet", "Make sure your warning light is off, then announce \"Closing in 10 minutes.\"",
     [["not beacon_lit"], ['announced(Closing in 10 minutes.)']]),
    ("pottery", "She should photograph bowl 3 and make sure her light's off when she's done.",
     [["photographed(bowl_3)"], ["not light_on"]]),
    ("valet", "fetch and bring the mini round to the pick-up zone",
     [["car_at(silver_mini,pick_up_zone)"]]),
    # what a capability makes, said as the noun of its effect's verb
    ("pottery", "I'd like a photo of the large vase, please.", [["photographed(vase_1)"]]),
    # "do" for the verb said before
    ("pool", "vacuum lane 1, then do lane 3 too", [["vacuumed(lane_1)"], ["vacuumed(lane_3)"]]),
    # "the one" of an exception is of the kind just named
    ("pottery", "photograph each tile except the one on the glaze bench",
     [["photographed(tile_1)", "photographed(tile_2)"]]),
    # "them" of a statement, with an exception
    ("pool", "The skimmers are a mess. Empty all of them except skimmer 2.",
     [["emptied(skimmer_1)", "emptied(skimmer_3)", "emptied(skimmer_4)", "emptied(skimmer_5)"]]),
])
def test_requests_of_the_fourteenth_round(domain, text, goal):
    planned_as(domain, text, goal)


def test_a_near_word_that_fits_two_objects_asks():
    assert read("valet", "pick up the tiny car").status is GoalStatus.AMBIGUOUS


def test_a_place_to_stay_off_is_what_a_fact_ties_to_it():
    """Levels are no places the robot drives to; their bays (`on_level`) are."""
    spec = read("valet", "stay off level 2 and park the red golf in bay 301")
    assert spec.status is GoalStatus.PLANNED
    assert sorted(str(lit) for lit in spec.constraints.never) == [
        "robot_at(bay_201)", "robot_at(bay_202)", "robot_at(charge_point_2)"]


def test_do_alone_is_no_request():
    assert read("pool", "do lane 3").status is not GoalStatus.PLANNED


@pytest.mark.parametrize(("domain", "text", "goal"), [
    # "in" before where is no state ("plugged in"); a place the fact of one object cannot hold
    ("valet", "make sure the red golf is parked in bay 103", [["car_at(red_golf,bay_103)"]]),
    # ", just not X" / ", not X" take X out of what was named before
    ("pool", "Add 300 grams of chlorine to the spa, just not the big bucket.",
     [["dosed(chlorine_small,spa,300)"]]),
    # "X and as soon as it's in, Y": the time clause restates X and belongs to Y
    ("pottery", "Put Theo's little bowl in the test kiln and as soon as it's in, close the lid "
     "and fire it at 950 degrees.",
     [["item_at(bowl_2,kiln_2)"], ["lid_closed(kiln_2)"], ["fired(bowl_2)"]]),
    ("bikeshop", "Get the blue bike down off the stand, and as soon as it's down, clamp the "
     "red road bike in.", [["on_wheels(bike_3)"], ["on_stand(bike_1)"]]),
])
def test_requests_of_the_fourteenth_round_2(domain, text, goal):
    planned_as(domain, text, goal)


@pytest.mark.parametrize(("domain", "text", "goal"), [
    # "put it back": where the object was, not where the robot began
    ("archive", "Take box 4 off shelf 3, scan it at 600 dpi and put it back.",
     [["carrying(box_4)"], ["scanned(box_4)"], ["box_at(box_4,shelf_3)"]]),
    # nothing is on itself: "the rest of the toppings on it" are the toppings
    ("icecream", "Top the large cup with nuts, then put the rest of the toppings on it too.",
     [["topped(large_cup,crushed_nuts)"], [
         "topped(large_cup,caramel_sauce)", "topped(large_cup,chocolate_sauce)",
         "topped(large_cup,sprinkles)", "topped(large_cup,whipped_cream)"]]),
    # a state of the robot alone leaves no one and nothing named
    ("icecream", "Once she's handed Leo the waffle cone, she should say 'Mind the drips!'",
     [["served(waffle_cone,leo)"], ["said(Mind the drips!)"]]),
    # what the robot "has" is what it holds; "once she's done"
    ("archive", "As soon as it has box 9, it should switch its beacon on.",
     [["carrying(box_9)"], ["beacon_on"]]),
    # an exception by whose it is
    ("stable", "take every bucket except Shadow's to the feed room",
     [["item_at(blue_bucket,feed_room)", "item_at(red_bucket,feed_room)",
       "item_at(yellow_bucket,feed_room)"]]),
    # a quote that ends its own sentence
    ("stable", "call out \"Dinner time!\" Then open the south gate.",
     [['announced(Dinner time!)'], ["gate_open(south_gate)"]]),
    ("stable", "snap a pic of the gray mare", [["photographed(misty)"]]),
    ("stable", "fill Bella's bucket w/ 1.5kg of oats",
     [["feed_in(red_bucket,oats)", "ration_of(red_bucket,1.5)"]]),
    ("icecream", "um, can you turn the freezer down to minus 20 deg",
     [["freezer_temperature(-20)"]]),
    # "the black one" is of the `kind` named before
    ("stable", "put the brown saddle in the wash bay and the black one in the tack room",
     [["item_at(brown_saddle,wash_bay)"], ["item_at(black_saddle,tack_room)"]]),
    # a message's introducer is no object ("reading" is no reading room)
    ("archive", 'print a label reading "O\'Brien\'s letters, 1987" for box 3',
     [['labelled(box_3,"O\'Brien\'s letters, 1987")']]),
    ("archive", "I need a scan of the green box on shelf 6", [["scanned(box_9)"]]),
    # what a prohibited act does to where the robot is, is not prohibited
    ("stable", "don't put misty out in the north paddock until you've filled its trough",
     [["trough_full(north_trough)", "water_added(north_trough,100)"],
      ["horse_in(misty,north_paddock)"]]),
])
def test_requests_of_the_fifteenth_round(domain, text, goal):
    planned_as(domain, text, goal)


def test_bring_it_back_here_is_where_the_robot_began():
    planned_as("mine", "Pick up the blue pod and bring it back here.",
               [["pod_at(pod_3,charging_bay)"]])


@pytest.mark.parametrize(("domain", "text", "goal"), [
    # an owner named is who "her" is, even where people are places
    ("tennis", "Take Maya's racket to her and the rest of the rackets to the shed.",
     [["item_at(racket_1,maya)"], ["item_at(racket_2,equipment_shed)",
                                   "item_at(racket_3,equipment_shed)",
                                   "item_at(racket_4,equipment_shed)"]]),
    # "in" of a relation of two; the van itself, not the bay a fact puts it in
    ("depot", "As soon as parcel 44 is in the yellow van, announce \"Express van loaded.\"",
     [["in_van(parcel_44,van_c)"], ["announced(Express van loaded.)"]]),
    # what is "for" the parcels is none of them
    ("depot", "print a label for each parcel on the intake belt",
     [["labelled(parcel_43)", "labelled(parcel_44)", "labelled(parcel_46)"]]),
    # the phrase's own words took "the balls": the court that narrowed them fills its slot
    ("tennis", "collect the balls on court 1", [["court_cleared(court_1)"]]),
    ("tennis", "sweep up the balls on each of the hard courts",
     [["court_cleared(court_1)", "court_cleared(court_2)"]]),
])
def test_requests_of_the_sixteenth_round(domain, text, goal):
    planned_as(domain, text, goal)


@pytest.mark.parametrize(("domain", "text"), [
    ("tennis", "pick up racket 2 and give it to her"),  # nobody "her" can be
])
def test_a_pronoun_nobody_is_never_dropped(domain, text):
    assert read(domain, text).status is not GoalStatus.PLANNED


def test_a_pronoun_nobody_is_never_dropped_on_a_bundled_domain():
    bundle = load_domain("household")
    reader = RulesReader(bundle.domain, bundle.world)
    spec = reader.read("take the red cup to her", DialogueContext(world=reader.scene.world))
    assert spec.status is not GoalStatus.PLANNED, stages(spec)


def test_leave_it_where_it_already_is_keeps_it_there():
    spec = read("boatyard", "refuel the Blue Heron but leave her on her cradle")
    assert [str(lit) for lit in spec.constraints.never] == ["not boat_on(blue_heron,cradle_1)"]
    spec = planned_as("bikeshop", "Move the brake pads and the new chain to the workbench; leave "
                      "the rest of the parts on the shelf.",
                      [["item_at(brake_pads,workbench)"], ["item_at(new_chain,workbench)"]])
    assert len(spec.constraints.never) == 4


def test_a_prohibited_act_whose_destination_no_word_names_is_avoided():
    spec = read("carwash", "hoover out the van, but don't tow it anywhere")
    assert [str(p) for p in spec.constraints.avoid] == ["tow_vehicle(vehicle=blue_van)"]
