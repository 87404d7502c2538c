"""The llama.cpp work of tests/goals/test_llamacpp.py, run in a child process so that a native
crash of llama-cpp-python (a library built for another CPU) cannot take pytest down with it.

Usage: python llamacpp_child.py REQUEST_JSON, where the request is {"model": PATH} plus, to
interpret, {"domain": NAME, "text": TEXT}. The last line of stdout is the answer as JSON:
{"replies": [...], "status": STATUS, "stages": N}, or {"error": TYPE, "message": MESSAGE} when
lingua_pddl raised one of its errors. Anything else is a traceback and a nonzero exit.
"""

import json
import resource
import sys

from lingua_pddl.errors import LinguaPddlError
from lingua_pddl.goals.backend import get_backend, interpret_with_model
from lingua_pddl.loading import load_domain


class Recorder:
    """Keeps every reply the model gave."""

    name = "llamacpp"

    def __init__(self, inner):
        self.inner = inner
        self.replies = []

    def complete(self, messages, schema):
        reply = self.inner.complete(messages, schema)
        self.replies.append(reply)
        return reply


def answer(request):
    try:
        backend = get_backend("llamacpp", model=request["model"], max_tokens=256)
        if "domain" not in request:
            return {}
        bundle = load_domain(request["domain"])
        recorder = Recorder(backend)
        spec = interpret_with_model(recorder, request["text"], bundle.domain, bundle.world,
                                    repairs=1)
    except LinguaPddlError as e:
        return {"error": type(e).__name__, "message": str(e)}
    return {"replies": recorder.replies, "status": spec.status.value, "stages": len(spec.stages)}


if __name__ == "__main__":
    # A crash should be reported by the parent, not leave a core file in the work tree.
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    print(json.dumps(answer(json.loads(sys.argv[1]))), flush=True)
