import pytest

from lingua_pddl import options
from lingua_pddl.cli_args import build_parser, plan_settings, recovery_policy
from lingua_pddl.errors import CapabilityError


def test_serve_has_its_defaults():
    args = build_parser("serve").parse_args(["serve", "--domain", "humanoid"])
    assert (args.host, args.port, args.executor, args.fail, args.token) == (
        "127.0.0.1", 8765, "sim", [], None)
    assert (args.step_duration, args.retries, args.replans, args.step_timeout) == (
        0.5, 1, 3, 30.0)
    assert (args.planner, args.backend, args.ollama_host) == ("auto", "rules", None)


@pytest.mark.parametrize("argv", [
    ["serve", "--domain", "humanoid", "--port", "x"],
    ["serve", "--domain", "humanoid", "--executor", "real"],
    ["serve", "--domain", "humanoid", "--step-duration", "-1"],
    ["serve"],
])
def test_serve_refuses_bad_options_as_usage_errors(argv):
    with pytest.raises(CapabilityError, match="lingua-plan serve"):
        build_parser("serve").parse_args(argv)


@pytest.mark.parametrize(("argv", "host"), [
    (["plan", "x", "--domain", "humanoid", "--backend", "ollama", "--host", "h:1"], "h:1"),
    (["serve", "--domain", "humanoid", "--backend", "ollama", "--host", "0.0.0.0",
      "--ollama-host", "h:2"], "h:2"),
    (["serve", "--domain", "humanoid", "--backend", "ollama"], None),
])
def test_plan_settings_take_the_ollama_host_of_the_command(humanoid, argv, host):
    args = build_parser(argv[0]).parse_args(argv)
    settings = plan_settings(args, humanoid.domain)
    assert settings.backend_options["host"] == host
    assert settings.optimal_first == 1.0


def test_plan_settings_check_the_tags(humanoid):
    args = build_parser("chat").parse_args(["chat", "--domain", "humanoid", "--tags",
                                            "speech,balance", "--all-tags"])
    settings = plan_settings(args, humanoid.domain)
    assert (settings.tags, settings.match_all) == (("speech", "balance"), True)


@pytest.mark.parametrize(("text", "message"), [("", "--tags is empty"), (" , ", "empty"),
                                               ("flying", "unknown tag 'flying'")])
def test_parse_tags_refuses_what_no_capability_carries(humanoid, text, message):
    with pytest.raises(CapabilityError, match=message):
        options.parse_tags(text, humanoid.domain)


def test_parse_tags_without_the_option_is_no_filter(humanoid):
    assert options.parse_tags(None, humanoid.domain) == ()


def test_recovery_policy_of_serve_has_no_fallback():
    args = build_parser("serve").parse_args(["serve", "--domain", "humanoid", "--retries", "2"])
    policy = recovery_policy(args)
    assert (policy.default.retries, policy.replan_budget, policy.fallback) == (2, 3, None)
