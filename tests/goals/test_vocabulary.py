"""A domain's vocabulary: templates from phrases, names and descriptions, roles, synonyms."""

from pathlib import Path

from lingua_pddl.goals.vocabulary import build_vocabulary, robot_location
from lingua_pddl.loading import load_domain

WORKSHOP = Path(__file__).with_name("workshop.yaml")


def test_templates_from_phrases_names_and_descriptions():
    vocab = build_vocabulary(load_domain(WORKSHOP).domain)
    texts = {(t.capability, t.source, t.verb) for t in vocab.templates}
    assert ("put_tool", "phrase", ("put",)) in texts
    assert ("dust_bench", "name", ("dust",)) in texts
    assert ("dust_bench", "description", ("vacuum",)) in texts  # "Vacuums the dust off ..."
    phrase = next(t for t in vocab.templates if t.text == "give the {tool} to {worker}")
    assert phrase.slots == (("tool", ""), ("worker", "to"))


def test_roles_come_from_the_effects():
    vocab = build_vocabulary(load_domain(WORKSHOP).domain)
    assert vocab.roles["drive_to"].move == "destination"
    assert vocab.roles["fetch_tool"].take == "tool"
    assert vocab.roles["put_tool"].put == ("tool", "place")
    assert vocab.roles["hand_over"].put == ("tool", "worker")
    assert vocab.robot_at == "robot_at" and vocab.holding == {"holding"}


def test_synonyms_reach_capabilities_and_keep_their_particles():
    vocab = build_vocabulary(load_domain(WORKSHOP).domain)
    assert any(e.template.capability == "stop_machine" and e.words == ("switch", "off")
               for e in vocab.entries("switch"))
    assert not any(e.template.capability == "stop_machine" and e.words == ("switch", "on")
                   for e in vocab.entries("switch"))
    assert any(e.template.capability == "fetch_tool" for e in vocab.entries("grab"))


def test_state_words_of_unary_predicates():
    vocab = build_vocabulary(load_domain(WORKSHOP).domain)
    assert "dusty" in vocab.state_words["dusty"]
    assert "run" in vocab.state_words["running"]


def test_robot_location():
    bundle = load_domain(WORKSHOP)
    vocab = build_vocabulary(bundle.domain)
    assert robot_location(vocab, bundle.world.facts) == "charger"
