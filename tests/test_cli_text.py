from lingua_pddl import cli_text
from lingua_pddl.executors import ExecutionReport, ExecutionStatus
from lingua_pddl.lint import Finding


def test_findings_text_is_one_line_each_or_no_findings():
    findings = [Finding(kind="shadowed-phrase", item="go", message="'go' is read as walk",
                        severity="warning"),
                Finding(kind="unused-type", item="x", message="type x is never used")]
    assert cli_text.findings_text("d.yaml", findings) == (
        "d.yaml: warning: shadowed-phrase: 'go' is read as walk\n"
        "d.yaml: unused-type: type x is never used")
    assert cli_text.findings_text("d.yaml", []) == "d.yaml: no findings"


def test_execution_text_names_the_status_the_reason_and_the_replans():
    report = ExecutionReport(status=ExecutionStatus.FAILED, events=(), replans=3,
                             final_facts=frozenset(), reason="step 2 timed out")
    assert cli_text.execution_text(report) == (
        "execution: failed (step 2 timed out), 3 replans")
