# SPDX-License-Identifier: MIT
"""The built-in English lexicon: robot verbs, noun synonyms, opposites and small words.

Everything here is domain-independent English. Which capability a verb means in a domain is
decided from the domain's own words (phrases, capability names and descriptions, predicate names,
object names, aliases and attributes): a synonym set only says that two verbs can mean the same
thing, so that a domain that writes "refill" also understands "top up".
"""

from __future__ import annotations

# Verbs that can mean the same act. A verb may sit in several sets ("check" looks or measures,
# "take off" removes, discounts or leaves the ground): the objects a clause names decide. Members
# with a particle ("pick up") also match when the particle follows the object ("pick it up").
SYNSETS: dict[str, tuple[str, ...]] = {
    "go": ("go", "move", "head", "walk", "drive", "navigate", "travel", "proceed", "come",
           "send", "roll", "take yourself", "park",
           "get", "approach", "visit", "run", "go over", "come over", "make way",
           "return", "go back", "come back", "get back", "head back", "drive back",
           "walk back", "move back", "reach", "enter", "step"),
    "take": ("take", "pick up", "pick", "grab", "get", "lift", "collect", "grasp", "hold",
             "touch", "handle",
             "retrieve", "fetch", "take out", "pull out", "get out", "pick out", "seize",
             "take hold", "lift up", "obtain", "gather", "remove"),
    "put": ("put", "place", "set", "set down", "put down", "lay", "lay down", "leave", "drop",
            "drop off", "deposit", "store", "release", "put away", "put back", "set back",
            "return", "stow", "stand", "rest", "unload", "insert", "load", "throw", "toss",
            "chuck", "dump", "throw away", "dispose", "discard", "bin", "pop", "slip", "tuck",
            "shove", "shelve", "stash"),
    "bring": ("bring", "carry", "deliver", "transport", "take", "move", "fetch", "get",
              "ferry", "haul", "shift", "relocate", "transfer", "bring back", "take back",
              "send"),
    "give": ("give", "hand", "hand over", "pass", "hand out", "offer", "serve", "present",
             "provide", "bring", "deliver", "return", "give back", "hand back"),
    "open": ("open", "open up", "unlatch", "unseal", "prop open", "raise", "draw back",
             "pull up", "roll up", "draw up"),
    "close": ("close", "shut", "close up", "seal", "latch", "shut tight", "lower", "draw",
              "pull down", "roll down", "let down", "draw down"),
    "lock": ("lock", "lock up", "secure", "bolt", "padlock"),
    "unlock": ("unlock", "unbolt", "unsecure", "open up"),
    "start": ("start", "begin", "turn on", "switch on", "power on", "power up", "activate",
              "enable", "run", "launch", "fire up", "start up", "kick off", "engage", "boot",
              "boot up", "resume", "commence", "set off", "trigger", "light", "ignite",
              "kindle"),
    "stop": ("stop", "end", "turn off", "switch off", "power off", "power down", "shut off",
             "shut down", "deactivate", "disable", "halt", "kill", "cut off", "disengage",
             "finish", "cease", "terminate", "pause", "extinguish", "blow out",
             "put out"),
    "switch": ("switch", "turn", "toggle", "flip", "set"),
    "set": ("set", "adjust", "change", "raise", "lower", "increase", "decrease", "reduce",
            "heat", "warm", "cool", "limit", "cap",
            "turn up", "turn down", "bring up", "bring down", "dial", "tune"),
    "change": ("change", "replace", "swap", "swap out", "exchange", "switch out", "renew",
               "refresh", "freshen", "freshen up", "put fresh"),
    "fill": ("fill", "refill", "fill up", "top up", "top off", "replenish", "reload",
             "recharge", "restock", "resupply", "load"),
    "empty": ("empty", "drain", "pour out", "dump", "unload", "clear", "clear out"),
    "clean": ("clean", "wash", "wipe", "wipe down", "scrub", "rinse", "sanitize",
              "disinfect", "mop", "sweep", "vacuum", "dust", "tidy", "tidy up", "clean up",
              "polish", "hose down", "muck out", "hose", "scour", "muck"),
    "look": ("look", "look at", "inspect", "examine", "check", "check on", "observe", "view",
             "watch", "see", "locate", "find", "spot", "survey", "study", "look over",
             "have a look", "take a look", "glance"),
    "measure": ("measure", "check", "test", "gauge", "read", "probe", "sample", "monitor",
                "assess", "determine", "take a reading", "meter", "weigh"),
    "scan": ("scan", "read", "check", "survey", "inventory", "audit", "count", "scan in"),
    "report": ("report", "send", "log", "record", "submit", "file", "upload", "notify",
               "send a report", "send in"),
    "say": ("say", "tell", "announce", "speak", "utter", "state", "shout", "call out",
            "declare", "broadcast", "read out", "proclaim", "voice", "relay", "repeat",
            "let know", "inform", "leave a message", "send a message", "pass on",
            "give a message", "radio"),
    "greet": ("greet", "welcome", "say hello", "salute", "hail"),
    "wait": ("wait", "pause", "hold on", "stay", "sleep", "idle", "rest", "hang on",
             "stand by", "wait around", "linger", "stand still"),
    "wave": ("wave", "wave hello", "wave goodbye", "gesture"),
    "feed": ("feed", "fertilize", "nourish", "nurture", "dose", "give food"),
    "water": ("water", "irrigate", "hydrate", "sprinkle", "soak", "moisten"),
    "spray": ("spray", "mist", "spritz", "atomize", "fog", "sprinkle", "hose", "hose down",
              "wet", "damp down"),
    "harvest": ("harvest", "pick", "gather", "reap", "collect", "crop", "pluck"),
    "cut": ("cut", "trim", "prune", "chop", "slice", "dice", "mince", "snip", "clip"),
    "cook": ("cook", "heat", "heat up", "warm", "warm up", "boil", "fry", "bake", "roast",
             "grill", "simmer", "preheat", "microwave", "toast", "reheat"),
    "cool": ("cool", "cool down", "chill", "refrigerate", "freeze", "ice"),
    "cover": ("cover", "cover up", "put the lid on", "cap", "close", "shield", "wrap"),
    "uncover": ("uncover", "take the lid off", "uncap", "open", "unwrap", "expose"),
    "wrap": ("wrap", "gift wrap", "wrap up", "package", "pack", "box", "box up",
             "giftwrap"),
    "unwrap": ("unwrap", "unpack", "unbox"),
    "remove": ("remove", "take off", "take away", "detach", "strip", "pull off", "peel off",
               "get rid", "clear", "untag", "unmount", "unplug", "disconnect"),
    "attach": ("attach", "fix", "fasten", "mount", "put on", "connect", "plug in", "clip on",
               "tag", "label", "stick"),
    "discount": ("discount", "mark down", "reduce", "take off", "lower the price",
                 "cut the price", "reduce the price", "knock off", "price down"),
    "charge": ("charge", "recharge", "plug in", "top up", "power up", "refuel"),
    "land": ("land", "touch down", "set down", "come down", "descend"),
    "takeoff": ("takeoff", "take off", "launch", "lift off", "ascend", "go up", "fly up"),
    "press": ("press", "push", "hit", "tap", "click", "punch"),
    "raise": ("raise", "lift", "elevate", "hoist", "increase", "turn up", "pull up",
              "roll up", "tilt up", "lift up", "put up", "bring up"),
    "lower": ("lower", "drop", "decrease", "reduce", "turn down", "pull down", "roll down",
              "let down", "tilt down", "dip", "bring down", "put down", "let down"),
    "unfold": ("unfold", "extend", "stretch", "stretch out", "deploy", "spread", "open up",
               "straighten", "reach out"),
    "call": ("call", "page", "summon", "notify", "alert", "ring", "phone", "contact",
             "buzz"),
    "mute": ("mute", "silence", "turn off", "switch off", "turn down", "cut"),
    "unmute": ("unmute", "turn on", "switch on", "turn up"),
    "answer": ("answer", "respond", "attend", "attend to", "see to", "deal with", "handle",
               "reply"),
    "guide": ("guide", "escort", "lead", "accompany", "show", "take", "walk", "follow", "let",
              "let in", "let out", "herd", "drive", "usher", "move"),
    "dock": ("dock", "park", "berth"),
    "photograph": ("photograph", "take a picture", "take a photo", "snap", "capture",
                   "film", "record", "image", "photo", "shoot", "take a snap", "get a photo",
                   "get a picture"),
    "compact": ("compact", "compress", "crush", "squash", "press", "squeeze", "bale",
                "press down"),
    "stabilize": ("stabilize", "balance", "steady", "stand up", "stand", "level"),
    "mix": ("mix", "stir", "blend", "whisk", "beat", "combine", "shake"),
    "pour": ("pour", "pour out", "dispense", "serve", "fill"),
    "sort": ("sort", "arrange", "organize", "order", "stack", "tidy", "line up"),
    "fold": ("fold", "fold up", "crease", "retract", "tuck", "tuck in", "stow", "pull in",
             "fold away", "fold in"),
    "print": ("print", "print out"),
    "vacuum": ("vacuum", "hoover", "hoover out", "vacuum out", "hoover up", "vacuum up"),
    "roll": ("roll", "roll up", "reel in", "wind in", "wind up", "coil", "coil up"),
    "unroll": ("unroll", "roll out", "reel out", "unwind", "uncoil", "lay out", "run out"),
    "deliver": ("deliver", "bring", "drop off", "hand over", "distribute", "dispatch"),
    "restock": ("restock", "shelve", "put back", "replenish", "refill", "stock"),
    "mark": ("mark", "label", "tag", "flag", "sign"),
    "show": ("show", "display", "write", "put up", "print", "post", "flash", "present",
             "put on screen"),
    "lay": ("lay", "lay out", "set out", "arrange"),
}

# Verbs that mean the opposite act: never synonyms of each other, even where one synonym set
# holds both ("set" holds raise and lower: both set a level, in opposite directions).
OPPOSITE_VERBS: tuple[tuple[str, str], ...] = (
    ("raise", "lower"), ("raise", "drop"), ("raise", "reduce"), ("raise", "decrease"),
    ("lift", "lower"), ("lift", "drop"), ("increase", "decrease"), ("increase", "reduce"),
    ("increase", "lower"), ("turn up", "turn down"), ("bring up", "bring down"),
    ("pull up", "pull down"), ("roll up", "roll down"), ("open", "close"), ("open", "shut"),
    ("lock", "unlock"), ("start", "stop"), ("fold", "unfold"), ("cover", "uncover"),
    ("wrap", "unwrap"), ("load", "unload"), ("attach", "detach"), ("mount", "unmount"),
    ("connect", "disconnect"), ("plug in", "unplug"), ("pick up", "put down"),
    ("enable", "disable"), ("mute", "unmute"), ("arm", "disarm"), ("extend", "retract"),
    ("show", "hide"), ("fill", "empty"), ("switch on", "switch off"), ("turn on", "turn off"),
    ("elevate", "lower"), ("hoist", "lower"), ("put on", "take off"), ("tag", "untag"),
    ("seal", "unseal"), ("pack", "unpack"), ("box", "unbox"), ("deploy", "retract"),
    ("stretch", "fold"), ("extend", "fold"),
)

# Nouns (and a few fixed compounds) that can name the same thing in an instruction.
NOUN_SYNONYMS: tuple[tuple[str, ...], ...] = (
    ("book", "novel", "volume"),
    ("cabinet", "case", "cupboard", "showcase", "display case", "closet"),
    ("gift", "present"),
    ("cup", "mug"),
    ("bottle", "flask"),
    ("box", "crate", "carton"),
    ("bin", "container", "tub"),
    ("table", "desk"),
    ("couch", "sofa"),
    ("fridge", "refrigerator"),
    ("stove", "cooker", "hob"),
    ("lift", "elevator"),
    ("trash", "rubbish", "garbage", "waste"),
    ("phone", "telephone", "mobile"),
    ("tv", "television"),
    ("lab", "laboratory"),
    ("medicine", "medication", "drug", "meds", "pills"),
    ("doctor", "physician"),
    ("nurse", "carer"),
    ("science fiction", "sci fi", "scifi", "sf"),
    ("non fiction", "nonfiction"),
    ("person", "people", "customer", "client", "guest", "visitor"),
    ("plant", "pot plant", "potted plant"),
    ("light", "lamp", "lighting"),
    ("irrigation", "sprinkler", "sprinklers"),
    ("charger", "charging station", "charging dock", "dock"),
    ("room", "chamber"),
    ("corridor", "hallway", "hall"),
    ("door", "doorway", "gate"),
    ("photo", "picture", "photograph", "image", "pic", "snapshot"),
    ("message", "announcement", "notice"),
    ("food", "feed", "fertilizer", "nutrient", "nutrients"),
    ("dish", "plate"),
    ("pan", "skillet"),
    ("pot", "saucepan"),
    ("bag", "sack", "pouch"),
    ("tray", "platter"),
    ("sample", "specimen"),
    ("bed", "cot"),
    ("garment", "clothes", "clothing", "apparel"),
    ("battery", "charge"),
    # near words for the values attributes often have: colours and sizes
    ("red", "crimson", "scarlet"), ("blue", "navy", "azure"), ("grey", "silver"),
    ("yellow", "golden"), ("green", "olive"), ("purple", "violet"), ("brown", "tan"),
    ("small", "little", "tiny", "mini", "smaller"), ("large", "big", "huge", "bigger", "larger"),
    ("orange", "ginger"),
    ("tall", "high"), ("short", "low"), ("heavy", "hefty"), ("light", "lightweight"),
    # units as attribute values are written short ("20ft", "5kg") and said in full
    ("ft", "foot", "feet"), ("m", "metre", "meter"), ("kg", "kilo", "kilogram"),
    ("cm", "centimetre", "centimeter"), ("mm", "millimetre", "millimeter"), ("l", "litre"),
    ("window", "pane"),
)

# Adjectives and participles with their opposites: "closed" is "not open" where a domain only
# declares `open`.
OPPOSITES: tuple[tuple[str, str], ...] = (
    ("open", "closed"), ("open", "shut"), ("locked", "unlocked"), ("on", "off"),
    ("full", "empty"), ("covered", "uncovered"), ("tagged", "untagged"),
    ("wrapped", "unwrapped"), ("running", "stopped"), ("active", "inactive"),
    ("enabled", "disabled"), ("connected", "disconnected"), ("plugged", "unplugged"),
    ("clean", "dirty"), ("clean", "soiled"), ("clean", "filthy"), ("clean", "mucky"),
    ("clean", "unclean"), ("wet", "dry"), ("hot", "cold"), ("up", "down"), ("raised", "lowered"),
    ("loaded", "unloaded"), ("occupied", "free"), ("occupied", "vacant"), ("busy", "free"),
    ("lit", "dark"), ("present", "absent"), ("attached", "detached"), ("mounted", "unmounted"),
    ("charged", "flat"), ("charged", "discharged"), ("awake", "asleep"), ("ready", "unready"),
    ("sealed", "unsealed"), ("packed", "unpacked"), ("filled", "empty"), ("labeled", "unlabeled"),
    ("safe", "unsafe"), ("secure", "insecure"), ("visible", "hidden"), ("available", "unavailable"),
    ("armed", "disarmed"), ("balanced", "unbalanced"), ("flying", "landed"),
    ("holding", "free"), ("ringing", "silent"), ("ringing", "quiet"), ("sounding", "silent"),
    ("loud", "quiet"), ("noisy", "quiet"),
)

# Words for one state: "the hoist is up" is what `hoist_raised` says.
STATE_SYNONYMS: tuple[tuple[str, ...], ...] = (
    ("up", "raised", "lifted", "high", "elevated"), ("down", "lowered", "low", "dropped"),
    ("shut", "closed"), ("on", "lit", "switched on", "turned on", "running"),
    ("off", "switched off", "turned off", "out", "stopped"),
    ("folded", "retracted", "stowed", "tucked", "packed away", "put away", "tucked away",
     "folded away", "tucked in"),
    ("unfolded", "extended", "deployed", "out"), ("full", "filled"), ("empty", "emptied"),
    ("charged", "full"), ("plugged", "connected", "powered"), ("unplugged", "disconnected"),
)



def _state_tables() -> tuple[dict[str, tuple[str, ...]], dict[str, frozenset[str]]]:
    same: dict[str, tuple[str, ...]] = {}
    for group in STATE_SYNONYMS:
        for word in group:
            same[word] = tuple(dict.fromkeys((*same.get(word, (word,)), *group)))
    opposite: dict[str, set[str]] = {}
    # "unfolded" is the opposite of "folded"
    pairs = [*OPPOSITES, *((w[2:], w) for group in STATE_SYNONYMS for w in group
                           if w.startswith("un") and len(w) > 4),
             ("extended", "retracted"), ("deployed", "stowed")]
    for a, b in pairs:
        for x, y in ((a, b), (b, a)):
            opposite.setdefault(x, set()).add(y)
    return same, {w: frozenset(o) for w, o in opposite.items()}


# A state word -> the words for the same state ("up" -> raised, lifted ...), itself included;
# a state word -> its opposites ("folded" -> unfolded).
SAME_STATE, OPPOSITE_STATE = _state_tables()

# What a "how ADJ is it" question asks about: "check how dry the orchid is" measures moisture.
QUALITY_NOUNS: dict[str, tuple[str, ...]] = {
    "dry": ("moisture", "humidity", "water"), "wet": ("moisture", "humidity", "water"),
    "moist": ("moisture",), "damp": ("moisture", "humidity"), "humid": ("humidity",),
    "hot": ("temperature", "heat"), "cold": ("temperature",), "warm": ("temperature",),
    "cool": ("temperature",), "heavy": ("weight",), "light": ("weight", "light"),
    "full": ("level", "stock", "fill"), "empty": ("level", "stock", "fill"),
    "bright": ("light", "brightness"), "dark": ("light", "brightness"),
    "loud": ("noise", "volume", "sound"), "quiet": ("noise", "volume", "sound"),
    "fast": ("speed",), "slow": ("speed",), "far": ("distance",), "close": ("distance",),
    "big": ("size",), "small": ("size",), "tall": ("height", "size"), "high": ("height", "level"),
    "low": ("height", "level"), "old": ("age",), "ripe": ("ripeness",), "healthy": ("health",),
    "clean": ("cleanliness", "dirt"), "dirty": ("cleanliness", "dirt"),
    "charged": ("battery", "charge"), "acidic": ("ph", "acidity"), "salty": ("salt", "salinity"),
    "stocked": ("stock", "inventory"), "busy": ("occupancy",), "crowded": ("occupancy",),
}

# Nouns of a measurement or check, said after what it is of ("a gravity reading", "the
# temperature check on rack 1"): the act of the capability that makes that noun's fact.
ACT_NOUNS = frozenset({"reading", "readings", "measurement", "measurements", "check",
                       "checks", "test", "tests", "sample", "samples", "level", "levels",
                       "value", "values", "inspection", "count", "survey", "report",
                       "reports", "record", "records", "log", "scan", "scans"})
# Light verbs with a noun that names the act: "make an announcement" announces.
LIGHT_VERBS = frozenset({"make", "do", "give", "send", "take", "have", "run", "perform",
                         "carry", "conduct", "issue", "put", "place", "what", "how"})
# Suffixes that turn a verb into the noun of its act ("announcement", "inspection").
NOMINAL_SUFFIXES = ("ment", "tion", "sion", "ation", "ition", "al", "ing", "ance", "ence",
                    "age", "ure", "y", "")

# Asides that ask for nothing, at either end of a request ("... when you get a chance").
ASIDES: tuple[str, ...] = (
    *(f"{when} you {get} a {moment}" for when in ("when", "if", "whenever")
      for get in ("get", "have", "find") for moment in (
          "moment", "sec", "second", "minute", "min", "chance", "mo")),
    "when you can", "at some point")
# Words that start a request without meaning anything: "could you", "please", "I want you to".
POLITE_OPENERS: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in (
    "would you mind", "would you please", "could you please", "can you please",
    "will you please", "could you", "can you", "would you", "will you", "i would like you to",
    "can she", "could she", "can he", "could he", "can the robot", "could the robot",
    "could you like", "can you like", "would you like to", "i would love", "i'd love",
    "i would like", "i'd like", "we would like", "we need",
    "i'd like you to", "i want you to", "i need you to", "you should", "you need to",
    "you must", "you can", "please", "kindly", "go ahead and", "now", "ok", "okay", "hey",
    "so", "just", "also", "and", "then", "first", "firstly", "first of all", "next",
    "finally", "lastly", "afterwards", "after that", "then please", "and then", "to start",
    "to begin", "second", "secondly", "third", "thirdly", "robot", "let's", "lets",
    "let us", "be sure to", "remember to", "try to", "i need", "quickly", "carefully",
    "i'd like", "i would like", "we need", "we'd like", "we would like", "can i have",
    "could i have", "can i get", "could i get", "can we get", "could we get",
    "immediately", "right away",
    # fillers of speech
    "um", "uh", "er", "erm", "hmm", "well", "oh", "right", "alright", "all right",
    # greetings and thanks said before or as a request
    "good morning", "morning", "good afternoon", "afternoon", "good evening", "evening",
    "hi", "hello", "hello there", "hey there", "thanks", "thank you", "cheers", "pls", "plz",
    "thanks a lot", "thanks so much", "thank you so much", "thanks very much", "many thanks",
    "thank you very much", "much appreciated",
    *ASIDES,
    "whatever you do", "whatever happens", "no matter what", "if you would",
    # "(drive to the dock, and) once you're there ...": after the clause before, as it is
    *(f"{when} {there}" for when in ("once", "when") for there in (
        "you are there", "you get there", "you arrive", "there")),
    # the robot as the one who is to do it ("could it bring ...", "she needs to ...")
    *(f"{who} {modal}" for who in ("it", "she", "he", "the robot", "we")
      for modal in ("can", "could", "will", "would", "should", "must", "needs to",
                    "need to", "has to", "have to", "is to", "ought to")),
    *(f"{modal} {who}" for who in ("it", "she", "he", "the robot", "we")
      for modal in ("can", "could", "will", "would", "should", "shall")),
))
# Words that open a goal said as a state: "make sure the vent is closed", "keep the fan off".
CONDITION_OPENERS: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in (
    "make sure that", "make sure", "ensure that", "ensure", "see to it that", "be sure that",
    "make certain that", "make certain", "check that", "verify that", "confirm that",
    "double check that", "i want", "leave", "keep"))
# Words that open a prohibition: what follows is not to be done ("don't touch the cup"). The
# contractions are already two words ("don't" is "do not").
PROHIBITION_OPENERS: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in (
    "make sure you do not", "make sure that you do not", "make sure you never",
    "make sure not to", "be sure not to", "be careful not to", "take care not to",
    "remember not to", "try not to", "please do not", "do not ever", "do not", "dont",
    "never ever", "never", "must not", "should not", "shall not", "can not", "cannot",
    "may not", "will not", "are not to", "is not to", "not to", "no need to",
    "there is no need to", "refrain from", "avoid", "stay away from", "keep away from",
    "keep clear of", "steer clear of", "stay out of", "keep out of", "stay off", "keep off",
    "under no circumstances",
    "on no account", "by no means", "not",
))
# Openers whose object is a place to keep away from ("stay away from stack A", "avoid the
# kitchen"): the prohibited act is going there.
PROHIBITED_PLACES = frozenset({("avoid",), ("stay", "away", "from"), ("keep", "away", "from"),
                               ("keep", "clear", "of"), ("steer", "clear", "of"),
                               ("stay", "out", "of"), ("keep", "out", "of"),
                               ("stay", "off"), ("keep", "off")})
# Words that say a request is made again ("wave again", "once more").
AGAIN: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in (
    "again", "once more", "one more time", "another time", "a second time", "once again",
    "all over again", "over again",
))
# A clause that is only this (with "it", "that", "the same"...) repeats what came before.
REPEAT_VERBS = frozenset({"do", "repeat", "redo"})

# Words before a noun phrase that take objects out of a set ("every shelf except shelf 3").
EXCEPTIONS: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in (
    "except for", "except", "but not", "other than", "apart from", "aside from", "excluding",
    "not including", "save for", "leaving out", "leave out", "besides", "but", "just not",
    "but just not", "only not",
))

# How long a state is kept or a prohibition holds, said at the end of its clause ("keep the
# beacon off the whole way"): the whole plan, which is what keeping and forbidding mean.
SPANS: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in (
    "the whole way", "the whole time", "the whole while", "all the way", "all the time",
    "at all times", "the entire time", "the entire way", "throughout", "on the way",
    "on your way", "along the way", "the whole way there", "all the way there", "meanwhile",
    "in the meantime", "as you go", "while you are at it", "while you're at it",
    "for the whole trip", "for the entire trip", "during the trip", "on the way there",
    # "(oil lane 3, but keep your beacon off) while you do it": while the act said before
    *(f"{when} {doing} {it}" for when in ("while", "whilst", "as", "when")
      for doing in ("you do", "you are doing", "doing") for it in ("it", "that", "this", "so")),
))
KEEPING_VERBS = frozenset({"keep", "leave", "hold", "stay", "keeping", "leaving", "holding",
                           "staying"})

POLITE_CLOSERS: tuple[tuple[str, ...], ...] = tuple(tuple(p.split()) for p in (
    "please", "pls", "plz", "thx", "cheers", "ta", "ok thanks", "thanks a lot",
    "much appreciated", "thanks", "thank you", "thank you very much", "if you can", "if you could",
    "afterwards", "after that", "afterward", "at the end", "at the same time", "first",
    "next", "then", "later",
    "if possible", "for me", "right now", "now", "asap", "as soon as possible", "again",
    # "... when you're finished": after the rest, as the clause already is
    *(f"{when} {done}" for when in ("when", "once", "after") for done in (
        "you are finished", "you are done", "you have finished", "you are through",
        "finished", "done", "that is done", "you have done that",
        *(f"{who} {state}" for who in ("she", "he", "it") for state in (
            "is done", "is finished", "has finished", "is through")))),
    "when you can", "quickly", "carefully", "right away", "too", "as well", "immediately",
    "at once", "straight away", "ok", "okay", *ASIDES,
    # how a message is said: 'say "doors closing" out loud'
    "out loud", "aloud", "loudly", "loud and clear",
))

# Words that carry no content of their own: determiners, pronouns, auxiliaries, prepositions,
# particles and discourse words. Every other word of an instruction must be explained.
FUNCTION_WORDS = frozenset({
    "a", "an", "the", "this", "that", "these", "those", "some", "any", "my", "your", "our",
    "its", "their", "his", "her", "it", "them", "they", "him", "me", "us", "you", "i", "we",
    "myself", "yourself", "itself", "themselves", "one", "ones",
    "is", "are", "am", "was", "were", "be", "been", "being", "do", "does", "did", "done",
    "have", "has", "had", "will", "would", "shall", "should", "can", "could", "may", "might",
    "must", "to", "of", "for", "with", "at", "on", "in", "into", "onto", "from", "by", "up",
    "down", "over", "off", "out", "inside", "outside", "within", "under", "underneath",
    "below", "above", "upon", "near", "next", "beside", "behind", "through", "across",
    "around", "round", "along", "toward", "towards", "back", "away", "there", "here", "then",
    "and",
    "also", "now", "please", "just", "again", "too", "so", "as", "well", "very", "really",
    "quickly", "slowly", "carefully", "gently", "right", "straight", "immediately", "soon",
    "quick",
    "first", "finally", "afterwards", "after", "before", "once", "when", "while",
    "thanks", "thank", "okay", "ok", "hey", "kindly", "let", "lets", "want", "need", "like",
    "robot", "all", "every", "each", "both", "whole", "entire", "same", "other", "another",
    "how", "what", "which", "where", "whether", "if", "way",
    "still", "already", "yet", "longer",
    "nothing", "none", "either", "or", "but", "than", "about", "lot", "bit",
    "little", "more", "less", "enough", "own",
    "please,", "anything", "something", "everything", "thing", "things", "stuff", "item",
    "items", "object", "objects", "place", "spot", "location", "e", "g",
    "ie", "etc", "instead", "together", "separately", "alone", "mine", "yours",
    "currently", "presently", "later", "today", "tonight", "tomorrow", "someone", "anyone",
    "everyone", "everybody", "somebody", "anybody", "nobody",
    # titles before a name ("Mr. Garcia" for an object called garcia)
    "mr", "mrs", "ms", "miss", "mx", "dr", "prof", "sir", "madam", "mister", "missus",
    # words around a number that do not change it
    "max", "maximum", "min", "minimum", "approximately", "approx", "circa", "ca", "roughly",
    "exactly", "precisely",
    "least", "most", "limit", "total",
})

PREPOSITIONS_GOAL = frozenset({"to", "into", "onto", "on", "in", "at", "towards", "toward",
                               "inside", "under", "beside", "next", "near", "by", "over",
                               "upon", "behind", "within"})
PREPOSITIONS_SOURCE = frozenset({"from", "off", "out"})
PREPOSITIONS_RELATION = frozenset({"on", "in", "at", "inside", "by", "near", "beside", "under",
                                   "behind", "next", "of", "from", "within", "above", "below",
                                   "with", "off", "underneath", "there", "here", "outside",
                                   "between", "opposite", "across", "for"})
# Words after a noun that relate it to another object: "the case containing the vase", "the
# case that holds the coin" (relative verbs are skipped).
RELATIVE_WORDS = frozenset({"containing", "holding", "showing", "displaying", "carrying",
                            "housing", "storing", "that", "which", "where", "whose", "who"})
RELATIVE_VERBS = frozenset({"is", "are", "holds", "contains", "has", "have", "sits", "stands",
                            "lies", "hangs", "keeps", "shows", "displays", "houses", "stores",
                            "carries", "belongs", "was", "were", "in", "on", "at", "to"})
PARTICLES = frozenset({"up", "down", "off", "on", "out", "in", "back", "over", "away",
                       "around", "through", "aside", "together", "apart"})
NEGATIONS = frozenset({"not", "no", "never", "nothing", "none", "nobody", "nowhere"})
COPULAS = frozenset({"is", "are", "be", "am", "was", "were", "been", "being", "stays", "stay",
                     "remains", "remain", "gets", "get", "becomes", "become", "looks",
                     "seems", "keeps", "keep"})
# How the robot is where it is: "standing at", "parked in", "waiting by".
POSTURES = frozenset({"standing", "sitting", "waiting", "parked", "stationed", "positioned",
                      "located", "stopped", "idling", "hovering"})
# Words for all the objects of a kind: the people, or the places.
EVERY_PERSON = frozenset({"everyone", "everybody"})
EVERY_KIND = EVERY_PERSON | {"everywhere"}
QUANTIFIERS_ALL = frozenset({"all", "every", "each", "both", "everything", "whole"})
PRONOUNS_ONE = frozenset({"it", "that", "this", "him", "her"})
PRONOUNS_MANY = frozenset({"them", "they", "those", "these"})
SELF_WORDS = frozenset({"me", "myself", "us"})
STOP_WORDS = frozenset({"stop", "halt", "cancel", "abort", "freeze", "quit"})

NUMBER_WORDS: dict[str, float] = {
    "zero": 0, "once": 1, "twice": 2, "thrice": 3, "one": 1, "two": 2, "three": 3, "four": 4,
    "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13,
    "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18,
    "nineteen": 19, "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60,
    "seventy": 70, "eighty": 80, "ninety": 90, "hundred": 100, "dozen": 12,
}
ORDINALS: dict[str, int] = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
    "eighth": 8, "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12,
}
FRACTIONS: dict[str, float] = {"half": 0.5, "quarter": 0.25, "third": 1 / 3,
                               "couple": 2, "few": 3}

# Units by dimension, with their factor to the dimension's base unit (seconds, metres, percent,
# degrees).
UNITS: dict[str, tuple[str, float]] = {
    "second": ("time", 1), "seconds": ("time", 1), "sec": ("time", 1), "secs": ("time", 1),
    "s": ("time", 1), "moment": ("time", 1),
    "minute": ("time", 60), "minutes": ("time", 60), "min": ("time", 60),
    "mins": ("time", 60), "m": ("length", 1),
    "hour": ("time", 3600), "hours": ("time", 3600), "hr": ("time", 3600),
    "hrs": ("time", 3600), "h": ("time", 3600), "day": ("time", 86400),
    "days": ("time", 86400),
    "millisecond": ("time", 0.001), "milliseconds": ("time", 0.001), "ms": ("time", 0.001),
    "metre": ("length", 1), "metres": ("length", 1), "meter": ("length", 1),
    "meters": ("length", 1), "centimetre": ("length", 0.01), "centimetres": ("length", 0.01),
    "centimeter": ("length", 0.01), "centimeters": ("length", 0.01), "cm": ("length", 0.01),
    "millimetre": ("length", 0.001), "millimetres": ("length", 0.001),
    "millimeter": ("length", 0.001), "millimeters": ("length", 0.001), "mm": ("length", 0.001),
    "kilometre": ("length", 1000), "kilometres": ("length", 1000), "km": ("length", 1000),
    "kilometer": ("length", 1000), "kilometers": ("length", 1000),
    "foot": ("length", 0.3048), "feet": ("length", 0.3048), "ft": ("length", 0.3048),
    "inch": ("length", 0.0254), "inches": ("length", 0.0254), "yard": ("length", 0.9144),
    "yards": ("length", 0.9144), "yd": ("length", 0.9144), "mile": ("length", 1609.344),
    "miles": ("length", 1609.344),
    "km h": ("speed", 1 / 3.6), "kmh": ("speed", 1 / 3.6), "kph": ("speed", 1 / 3.6),
    "km hr": ("speed", 1 / 3.6), "m s": ("speed", 1), "mph": ("speed", 0.44704),
    "knot": ("speed", 0.514444), "knots": ("speed", 0.514444),
    "percent": ("percent", 1), "per cent": ("percent", 1), "pct": ("percent", 1),
    "degree": ("degrees", 1), "degrees": ("degrees", 1), "deg": ("degrees", 1),
    "celsius": ("degrees", 1), "c": ("degrees", 1), "fahrenheit": ("degrees", 1),
    "deg c": ("degrees", 1), "degrees c": ("degrees", 1), "degrees celsius": ("degrees", 1),
    "deg celsius": ("degrees", 1), "degree c": ("degrees", 1),
    "litre": ("volume", 1), "litres": ("volume", 1), "liter": ("volume", 1),
    "liters": ("volume", 1), "l": ("volume", 1), "millilitre": ("volume", 0.001),
    "millilitres": ("volume", 0.001), "milliliter": ("volume", 0.001),
    "milliliters": ("volume", 0.001), "ml": ("volume", 0.001),
    "gram": ("mass", 1), "grams": ("mass", 1), "g": ("mass", 1), "kilogram": ("mass", 1000),
    "kilograms": ("mass", 1000), "kg": ("mass", 1000), "kilo": ("mass", 1000),
    "kilos": ("mass", 1000),
    "rpm": ("rate", 1), "times": ("count", 1), "time": ("count", 1),
    "newton metres": ("torque", 1), "newton meters": ("torque", 1), "nm": ("torque", 1),
    "newton metre": ("torque", 1), "newton meter": ("torque", 1),
    "microlitre": ("volume", 1e-6), "microlitres": ("volume", 1e-6),
    "microliter": ("volume", 1e-6), "microliters": ("volume", 1e-6), "ul": ("volume", 1e-6),
    "watt": ("power", 1), "watts": ("power", 1), "w": ("power", 1), "volt": ("voltage", 1),
    "volts": ("voltage", 1), "v": ("voltage", 1), "bar": ("pressure", 1),
    "lux": ("light", 1), "decibels": ("sound", 1), "db": ("sound", 1),
}

# Irregular inflections: form -> base forms.
IRREGULAR: dict[str, tuple[str, ...]] = {
    "went": ("go",), "gone": ("go",), "goes": ("go",), "going": ("go",), "doing": ("do",),
    "took": ("take",), "taken": ("take",),
    "brought": ("bring",), "gave": ("give",), "given": ("give",), "left": ("leave",),
    "held": ("hold",), "kept": ("keep",), "fed": ("feed",), "lit": ("light",),
    "ran": ("run",), "came": ("come",), "got": ("get",), "gotten": ("get",),
    "made": ("make",), "told": ("tell",), "said": ("say",), "sent": ("send",),
    "bought": ("buy",), "caught": ("catch",), "threw": ("throw",), "thrown": ("throw",),
    "swept": ("sweep",), "hung": ("hang",), "dug": ("dig",), "wrote": ("write",),
    "written": ("write",), "drove": ("drive",), "driven": ("drive",), "flew": ("fly",),
    "flown": ("fly",), "rode": ("ride",), "ridden": ("ride",), "chose": ("choose",),
    "chosen": ("choose",), "began": ("begin",), "begun": ("begin",), "broke": ("break",),
    "broken": ("break",), "froze": ("freeze",), "frozen": ("freeze",), "sat": ("sit",),
    "stood": ("stand",), "spun": ("spin",), "stuck": ("stick",), "struck": ("strike",),
    "woke": ("wake",), "woken": ("wake",), "laid": ("lay",), "found": ("find",),
    "ground": ("grind",), "shook": ("shake",), "shaken": ("shake",), "wound": ("wind",),
    "fell": ("fall",), "fallen": ("fall",), "rose": ("rise",), "risen": ("rise",),
    "saw": ("see",), "seen": ("see",), "done": ("do",), "did": ("do",), "hid": ("hide",),
    "hidden": ("hide",), "led": ("lead",), "met": ("meet",), "paid": ("pay",),
    "sold": ("sell",), "taught": ("teach",), "thought": ("think",), "won": ("win",),
    "wore": ("wear",), "worn": ("wear",), "bent": ("bend",), "spent": ("spend",),
    "built": ("build",), "dealt": ("deal",), "fought": ("fight",), "grew": ("grow",),
    "grown": ("grow",), "knew": ("know",), "known": ("know",), "drew": ("draw",),
    "drawn": ("draw",), "blew": ("blow",), "blown": ("blow",), "threw up": ("throw up",),
    "men": ("man",), "women": ("woman",), "children": ("child",), "people": ("person",),
    "feet": ("foot",), "teeth": ("tooth",), "mice": ("mouse",), "geese": ("goose",),
    "leaves": ("leaf", "leave"), "knives": ("knife",), "lives": ("life",),
    "wives": ("wife",), "halves": ("half",), "shelves": ("shelf",), "loaves": ("loaf",),
    "potatoes": ("potato",), "tomatoes": ("tomato",), "heroes": ("hero",),
    "weight": ("weigh",), "aluminum": ("aluminium",),
    "echoes": ("echo",), "boxes": ("box",), "data": ("datum", "data"),
    "criteria": ("criterion",), "indices": ("index",), "matrices": ("matrix",),
    "analyses": ("analysis",), "bases": ("base", "basis"), "buses": ("bus",),
    "glasses": ("glass",), "dishes": ("dish",), "benches": ("bench",),
}

# British and American spellings ("fertilise" / "fertilize", "colour" / "color").
SPELLINGS: tuple[tuple[str, str], ...] = (
    ("ise", "ize"), ("ised", "ized"), ("ising", "izing"), ("isation", "ization"),
    ("yse", "yze"), ("our", "or"), ("tre", "ter"), ("ogue", "og"), ("grey", "gray"),
    ("lled", "led"), ("lling", "ling"),
)
