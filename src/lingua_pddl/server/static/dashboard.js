// SPDX-License-Identifier: MIT
// The lingua-plan serve dashboard: the domain, the world, the conversation, the plan and its run.
//
// Everything that comes from the user or the API reaches the page through textContent and
// createElement only (never innerHTML), so an instruction such as <img onerror=...> stays text.
// The event stream is read with fetch() (EventSource cannot send the Authorization header).
"use strict";

(() => {
  const TOKEN_KEY = "lingua-pddl-token";
  const NAME = /^[a-z][a-z0-9_-]*$/;
  const DETERMINER = /^(the|a|an|this|that|these|those|my|your|our)$/i;

  // What the page knows. Plans and executions are keyed by their server ids.
  const state = {
    token: sessionStorage.getItem(TOKEN_KEY),
    capabilities: [],
    plans: new Map(), // plan id -> plan object, in the order first seen
    turns: [], // the conversation: {plan} or {text, pending} or {text, error}
    shownPlanId: null, // the plan in the plan panel
    executions: new Map(), // execution id -> {id, plan_id, status, reason, events: []}
    currentExecutionId: null, // the execution the log and the step states follow
    worldFacts: new Set(),
    worldVersion: null,
  };

  const $ = (id) => document.getElementById(id);

  // ---- DOM helpers: text only -------------------------------------------------------------

  /** An element with a class and children (strings become text nodes). */
  function el(tag, className, ...children) {
    const node = document.createElement(tag);
    if (className) node.className = className;
    for (const child of children) {
      if (child === null || child === undefined || child === false) continue;
      node.append(typeof child === "string" || typeof child === "number" ? String(child) : child);
    }
    return node;
  }

  function svg(tag, attributes) {
    const node = document.createElementNS("http://www.w3.org/2000/svg", tag);
    for (const [key, value] of Object.entries(attributes || {})) node.setAttribute(key, String(value));
    return node;
  }

  function formatValue(value) {
    if (typeof value === "string") return value;
    return JSON.stringify(value);
  }

  function formatArgs(args) {
    const entries = Object.entries(args || {});
    return entries.map(([key, value]) => `${key}=${formatValue(value)}`).join(", ");
  }

  // ---- errors -----------------------------------------------------------------------------

  class ApiError extends Error {
    constructor(status, message) {
      super(message);
      this.status = status;
    }
  }

  function showError(message) {
    const line = $("error");
    line.textContent = message;
    line.hidden = false;
  }

  function clearError() {
    const line = $("error");
    line.textContent = "";
    line.hidden = true;
  }

  function report(error) {
    if (error instanceof ApiError) {
      showError(error.status ? `${error.status}: ${error.message}` : error.message);
    } else {
      showError(String(error && error.message ? error.message : error));
    }
  }

  // ---- the token --------------------------------------------------------------------------

  let tokenWait = null; // {promise, resolve} while the token form is open

  /** Open the token form (once for all waiting requests); resolves when a token is entered. */
  function askToken(refused) {
    if (!tokenWait) {
      let resolve;
      const promise = new Promise((r) => { resolve = r; });
      tokenWait = { promise, resolve };
      $("token-message").textContent = refused ? "That token was refused; try again." : "";
      $("token-form").hidden = false;
      $("token-input").focus();
    }
    return tokenWait.promise;
  }

  function submitToken(event) {
    event.preventDefault();
    const value = $("token-input").value.trim();
    if (!value) return;
    state.token = value;
    sessionStorage.setItem(TOKEN_KEY, value);
    $("token-input").value = "";
    $("token-form").hidden = true;
    const wait = tokenWait;
    tokenWait = null;
    if (wait) wait.resolve();
  }

  function headers(extra) {
    const head = Object.assign({}, extra);
    if (state.token) head.Authorization = `Bearer ${state.token}`;
    return head;
  }

  /** One JSON request to the API; asks for the token on 401 and retries. Throws ApiError. */
  async function api(method, path, body) {
    for (let attempt = 0; ; attempt += 1) {
      const type = body === undefined ? {} : { "Content-Type": "application/json" };
      const init = { method, headers: headers(type) };
      if (body !== undefined) init.body = JSON.stringify(body);
      let response;
      try {
        response = await fetch(path, init);
      } catch (error) {
        throw new ApiError(0, `cannot reach the server (${method} ${path})`);
      }
      if (response.status === 401 && attempt < 5) {
        await askToken(Boolean(state.token));
        continue;
      }
      let data = null;
      try {
        data = await response.json();
      } catch (error) {
        data = null;
      }
      if (!response.ok) {
        const message = data && typeof data.error === "string" ? data.error
          : `${response.status} ${response.statusText || "error"} (${method} ${path})`;
        throw new ApiError(response.status, message);
      }
      return data;
    }
  }

  // ---- capabilities -----------------------------------------------------------------------

  function renderDomain(domain) {
    $("domain-name").textContent = domain.name || "";
    $("domain-description").textContent = domain.description || "";
    document.title = `lingua-pddl · ${domain.name || ""}`;
    state.capabilities = Array.isArray(domain.capabilities) ? domain.capabilities : [];
    const groups = new Map();
    for (const capability of state.capabilities) {
      const tags = Array.isArray(capability.tags) && capability.tags.length ? capability.tags : ["other"];
      for (const tag of new Set(tags)) {
        if (!groups.has(tag)) groups.set(tag, []);
        groups.get(tag).push(capability);
      }
    }
    const names = [...groups.keys()].sort((a, b) => (a === "other") - (b === "other") || a.localeCompare(b));
    const box = $("capabilities");
    box.replaceChildren();
    for (const tag of names) {
      const group = el("section", "capability-group");
      group.dataset.tag = tag;
      group.append(el("h3", "tag-title", tag));
      for (const capability of groups.get(tag)) group.append(renderCapability(capability));
      box.append(group);
    }
    filterCapabilities();
  }

  function formatParameter(parameter) {
    let text = `${parameter.name}: ${parameter.type}`;
    if (Array.isArray(parameter.choices) && parameter.choices.length) {
      text += ` (${parameter.choices.map(formatValue).join("|")})`;
    }
    if (parameter.default !== null && parameter.default !== undefined) {
      text += ` = ${formatValue(parameter.default)}`;
    }
    return text;
  }

  function factList(className, label, facts) {
    const row = el("div", `cap-row ${className}`, el("span", "cap-label", label));
    const list = el("ul", "inline-list");
    if (!facts || !facts.length) list.append(el("li", "muted", "none"));
    for (const fact of facts || []) {
      const text = String(fact);
      list.append(el("li", text.startsWith("not ") ? "fact negated" : "fact", text));
    }
    row.append(list);
    return row;
  }

  function renderCapability(capability) {
    const card = el("article", "capability");
    card.dataset.name = capability.name;
    const tags = Array.isArray(capability.tags) ? capability.tags : [];
    // What the search box matches against.
    card.dataset.search = [capability.name, capability.description || "", ...tags].join("\n").toLowerCase();
    const head = el("header", "cap-head", el("code", "cap-name", capability.name));
    if (capability.cost !== undefined && capability.cost !== null) {
      head.append(el("span", "muted", `cost ${capability.cost}`));
    }
    card.append(head);
    if (capability.description) card.append(el("p", "cap-description", capability.description));
    const parameters = el("ul", "inline-list params");
    const params = Array.isArray(capability.parameters) ? capability.parameters : [];
    if (!params.length) parameters.append(el("li", "muted", "none"));
    for (const parameter of params) {
      const item = el("li", "param", formatParameter(parameter));
      if (parameter.planning_only) {
        item.classList.add("planning-only");
        item.title = "planning only: not sent to the robot";
      }
      parameters.append(item);
    }
    card.append(el("div", "cap-row", el("span", "cap-label", "parameters"), parameters));
    card.append(factList("pre", "needs", capability.preconditions));
    card.append(factList("eff", "makes", capability.effects));
    if (tags.length) {
      const tagList = el("ul", "inline-list tags");
      for (const tag of tags) tagList.append(el("li", "tag", tag));
      card.append(tagList);
    }
    return card;
  }

  function filterCapabilities() {
    const words = $("capability-search").value.toLowerCase().split(/\s+/).filter(Boolean);
    let shown = 0;
    for (const group of $("capabilities").querySelectorAll(".capability-group")) {
      let inGroup = 0;
      for (const card of group.querySelectorAll(".capability")) {
        const match = words.every((word) => card.dataset.search.includes(word));
        card.hidden = !match;
        if (match) inGroup += 1;
      }
      group.hidden = inGroup === 0;
      shown += inGroup;
    }
    $("capabilities-empty").hidden = shown > 0 || state.capabilities.length === 0;
  }

  // ---- the world --------------------------------------------------------------------------

  function renderWorld(world) {
    if (!world || !Array.isArray(world.facts)) return;
    // An answer can arrive after a newer stream message: never go back to an older world.
    if (typeof world.version === "number" && state.worldVersion !== null &&
        world.version < state.worldVersion) return;
    const before = state.worldFacts;
    const first = state.worldVersion === null;
    state.worldFacts = new Set(world.facts.map(String));
    state.worldVersion = world.version ?? state.worldVersion ?? 0;
    $("world-version").textContent = world.version !== undefined ? `v${world.version}` : "";
    const list = $("world-facts");
    list.replaceChildren();
    for (const fact of [...state.worldFacts].sort()) {
      const item = el("li", "fact", fact);
      item.dataset.fact = fact;
      if (!first && !before.has(fact)) item.classList.add("added");
      list.append(item);
    }
    if (!state.worldFacts.size) list.append(el("li", "muted", "no facts"));
    // What the plans so far would change, before they run (the next instruction is planned on it).
    const planned = $("world-planned");
    planned.replaceChildren();
    const after = new Set((world.planned_facts || world.facts).map(String));
    for (const fact of [...after].sort()) {
      if (!state.worldFacts.has(fact)) planned.append(el("li", "fact planned", `+ ${fact}`));
    }
    for (const fact of [...state.worldFacts].sort()) {
      if (!after.has(fact)) planned.append(el("li", "fact planned", `− ${fact}`));
    }
    $("world-planned-title").hidden = planned.childElementCount === 0;
  }

  // ---- the conversation -------------------------------------------------------------------

  function addPlan(plan) {
    if (!plan || !plan.id) return false;
    const known = state.plans.has(plan.id);
    state.plans.set(plan.id, plan);
    if (!known) {
      // A pending turn for the same text (our own POST still in flight) becomes this plan.
      const pending = state.turns.find(
        (turn) => turn.pending && !turn.planId && turn.text === plan.instruction);
      if (pending) {
        pending.planId = plan.id;
      } else {
        state.turns.push({ planId: plan.id });
      }
    }
    return !known;
  }

  /** Replace the mention in the instruction by the chosen object ("the cup" -> "the red_cup"). */
  function resolveMention(text, mention, candidate) {
    const words = String(mention).trim().split(/\s+/);
    const determiner = words.length > 1 && DETERMINER.test(words[0]) ? `${words[0]} ` : "";
    const replacement = determiner + candidate;
    const escaped = String(mention).trim().replace(/[.*+?^${}()|[\]\\]/g, "\\$&");
    const pattern = new RegExp(`(^|[^A-Za-z0-9_])${escaped}(?![A-Za-z0-9_])`, "i");
    const match = pattern.exec(text);
    if (match) {
      const start = match.index + match[1].length;
      return text.slice(0, start) + replacement + text.slice(start + String(mention).trim().length);
    }
    return `${text} (${candidate})`;
  }

  function renderAnswer(plan) {
    const answer = el("div", "answer");
    answer.dataset.status = plan.status;
    const badge = el("span", `status status-${plan.status}`, plan.status.replace("_", " "));
    const head = el("div", "answer-head", badge);
    answer.append(head);
    if (plan.status === "planned") {
      const steps = Array.isArray(plan.steps) ? plan.steps.length : 0;
      const summary = steps ? `${steps} step${steps === 1 ? "" : "s"} · cost ${plan.cost} · ${plan.planner}`
        : "the goal already holds";
      head.append(el("span", "muted", summary));
      const show = el("button", "link show-plan", plan.id === state.shownPlanId ? "shown" : "show plan");
      show.type = "button";
      show.disabled = plan.id === state.shownPlanId;
      show.addEventListener("click", () => showPlan(plan.id));
      head.append(show);
    }
    if (plan.reason) answer.append(el("p", "reason", plan.reason));
    if (plan.status === "ambiguous" && Array.isArray(plan.ambiguous)) {
      const box = el("div", "ambiguous");
      for (const entry of plan.ambiguous) {
        const row = el("div", "ambiguous-mention", el("span", "muted", `${entry.mention}: `));
        row.dataset.mention = entry.mention;
        for (const candidate of entry.candidates || []) {
          const button = el("button", "candidate", candidate);
          button.type = "button";
          button.dataset.candidate = candidate;
          button.addEventListener("click", () => {
            sendInstruction(resolveMention(plan.instruction, entry.mention, candidate));
          });
          row.append(button);
        }
        box.append(row);
      }
      answer.append(box);
    }
    return answer;
  }

  function renderHistory() {
    const list = $("history");
    list.replaceChildren();
    let lastAmbiguous = null;
    for (const turn of state.turns) {
      const plan = turn.planId ? state.plans.get(turn.planId) : null;
      const text = plan ? plan.instruction : turn.text;
      const item = el("li", "turn", el("p", "said", text ?? ""));
      if (plan) {
        item.dataset.planId = plan.id;
        item.dataset.status = plan.status;
        if (plan.id === state.shownPlanId) item.classList.add("shown");
        const answer = renderAnswer(plan);
        item.append(answer);
        if (plan.status === "ambiguous") lastAmbiguous = answer.querySelector(".ambiguous");
      } else if (turn.error) {
        item.dataset.status = "error";
        item.append(el("div", "answer", el("p", "reason error-text", turn.error)));
      } else {
        item.dataset.status = "pending";
        item.append(el("div", "answer muted", "planning…"));
      }
      list.append(item);
    }
    // The latest question is the one the tests (and the user) answer.
    if (lastAmbiguous) lastAmbiguous.id = "ambiguous";
    list.scrollTop = list.scrollHeight;
  }

  async function sendInstruction(text) {
    text = text.trim();
    if (!text) return;
    clearError();
    const turn = { text, pending: true };
    state.turns.push(turn);
    renderHistory();
    $("plan-button").disabled = true;
    try {
      const plan = await api("POST", "/api/plan", { text });
      turn.pending = false;
      if (plan && plan.id && state.plans.has(plan.id) && turn.planId !== plan.id) {
        // The stream delivered it first, as another turn: keep one.
        state.turns.splice(state.turns.indexOf(turn), 1);
      } else if (plan && plan.id) {
        turn.planId = plan.id;
        state.plans.set(plan.id, plan);
      }
      if (plan && plan.status === "planned") state.shownPlanId = plan.id;
      renderHistory();
      renderPlan();
      // "stop" while the robot runs means: stop it.
      const current = state.currentExecutionId ? state.executions.get(state.currentExecutionId) : null;
      if (plan && plan.status === "stop" && current && current.status === "running") await cancel();
    } catch (error) {
      turn.pending = false;
      turn.error = error.message;
      renderHistory();
      report(error);
    } finally {
      $("plan-button").disabled = false;
    }
  }

  function submitInstruction(event) {
    event.preventDefault();
    const input = $("instruction");
    const text = input.value;
    if (!text.trim()) return;
    input.value = "";
    sendInstruction(text);
  }

  // ---- the plan and its run -----------------------------------------------------------------

  function showPlan(planId) {
    state.shownPlanId = planId;
    renderHistory();
    renderPlan();
  }

  function freshSteps(steps) {
    return (steps || []).map((step) => ({
      capability: step.capability,
      args: step.args || {},
      prerequisite: Boolean(step.prerequisite),
      state: "pending",
      attempt: 1,
      retries: 0,
      progress: "",
      error: "",
    }));
  }

  /** The steps of a run and their states, replayed from its events. */
  function replay(plan, execution) {
    // `replaced`: the plans a replan or a fallback replaced, with their steps' last states.
    const view = { steps: freshSteps(plan.steps), original: true, replaced: [] };
    for (const event of execution.events) {
      const step = typeof event.step === "number" ? view.steps[event.step - 1] : undefined;
      switch (event.event) {
        case "plan_started":
          if (Array.isArray(event.plan)) view.steps = freshSteps(event.plan);
          break;
        case "step_started":
          if (step) {
            step.state = "running";
            step.attempt = event.attempt || step.attempt;
            step.progress = "";
          }
          break;
        case "step_progress":
          if (step) step.progress = event.error || "";
          break;
        case "step_succeeded":
          if (step) {
            step.state = "succeeded";
            step.progress = "";
          }
          break;
        case "step_failed":
        case "step_timed_out":
          if (step) {
            step.state = "failed";
            step.error = event.error || (event.event === "step_timed_out" ? "timed out" : "failed");
            step.progress = "";
          }
          break;
        case "retrying":
          if (step) {
            step.state = "retried";
            step.retries += 1;
            step.attempt = event.attempt || step.attempt + 1;
          }
          break;
        case "replanning":
        case "fallback":
          view.replaced.push({
            steps: view.steps,
            note: event.event === "replanning" ? `replanned after: ${event.error || "a failure"}`
              : `fallback ${event.capability || ""} ${event.error || ""}`.trim(),
          });
          view.steps = freshSteps(event.plan);
          view.original = false;
          break;
        case "cancelled":
          for (const each of view.steps) if (each.state === "running") each.state = "cancelled";
          break;
        default:
          break;
      }
    }
    return view;
  }

  function stepBadge(text, className) {
    return el("span", `badge ${className}`, text);
  }

  function stateText(step) {
    switch (step.state) {
      case "running":
        return step.progress ? `running · ${step.progress}` : "running";
      case "retried":
        return `retried · attempt ${step.attempt} next`;
      case "failed":
        return `failed · ${step.error}`;
      default:
        return step.state;
    }
  }

  function renderPlan() {
    const plan = state.shownPlanId ? state.plans.get(state.shownPlanId) : null;
    const panel = $("plan");
    if (!plan) {
      panel.hidden = true;
      return;
    }
    panel.hidden = false;
    $("plan-id").textContent = plan.id;
    $("plan-cost").textContent = plan.cost ?? "";
    $("plan-planner").textContent = plan.planner ?? "";
    const execution = state.currentExecutionId ? state.executions.get(state.currentExecutionId) : null;
    const running = execution && execution.plan_id === plan.id ? execution : null;
    const view = running ? replay(plan, running)
      : { steps: freshSteps(plan.steps), original: true, replaced: [] };
    renderReplaced(view.replaced);
    const links = view.original && Array.isArray(plan.links) ? plan.links : [];

    const list = $("plan-steps");
    list.replaceChildren();
    view.steps.forEach((step, i) => {
      const index = i + 1;
      const item = el("li", "step");
      item.dataset.state = step.state;
      item.dataset.capability = step.capability;
      item.dataset.step = String(index);
      const what = el("span", "step-what",
        el("code", "step-capability", step.capability), " ",
        el("span", "step-args", formatArgs(step.args)));
      if (step.prerequisite) what.append(" ", stepBadge("prerequisite", "prerequisite"));
      if (step.attempt > 1 || step.retries > 0) {
        const attempts = el("span", "badge attempts", `attempt ${step.attempt}`);
        attempts.dataset.attempt = String(step.attempt);
        what.append(" ", attempts);
      }
      item.append(el("div", "step-head", el("span", "step-number", `${index}`), what,
        el("span", `step-state state-${step.state}`, stateText(step))));
      const needs = links.filter((link) => link.to === index);
      if (needs.length) {
        const why = el("ul", "why");
        for (const link of needs) {
          const source = link.from > 0 ? view.steps[link.from - 1] : null;
          const from = source ? `step ${link.from} ${source.capability}` : "held at the start";
          const row = el("li", "", "needs ", el("code", "fact", link.fact), " ← ",
            el("span", "why-from", from));
          row.dataset.from = String(link.from);
          row.dataset.fact = link.fact;
          why.append(row);
        }
        item.append(why);
      }
      list.append(item);
    });
    if (!view.steps.length) list.append(el("li", "muted empty", "no steps: the goal already holds"));

    renderGoals(plan, links, view);
    const lines = Array.isArray(plan.explanation) ? plan.explanation : [];
    $("plan-explanation").hidden = !lines.length;
    $("plan-explanation-lines").replaceChildren(...lines.map((line) => el("li", "", String(line))));
    requestAnimationFrame(() => drawLinks(links));

    const current = execution && execution.status === "running";
    $("cancel").disabled = !current;
    $("execute").disabled = plan.status !== "planned";
    renderExecutionStatus(running);
  }

  /** The plans a run left behind, small, above the plan it runs now. */
  function renderReplaced(replaced) {
    const box = $("plan-replaced");
    box.replaceChildren();
    for (const { steps, note } of replaced) {
      const list = el("ol", "replaced-steps");
      steps.forEach((step, i) => {
        const item = el("li", "", el("span", "step-number", `${i + 1}`), el("code", "", step.capability),
          " ", el("span", `step-state state-${step.state}`, step.state));
        item.dataset.state = step.state;
        list.append(item);
      });
      box.append(list, el("p", "replan-note", note));
    }
  }

  function renderGoals(plan, links, view) {
    const box = $("plan-goals");
    box.replaceChildren();
    const stages = Array.isArray(plan.goals) ? plan.goals : [];
    if (!stages.length) return;
    box.append(el("h3", "", "Goal"));
    const achievedBy = new Map();
    for (const link of links) if (link.to === "goal") achievedBy.set(link.fact, link.from);
    const list = el("ol", "goal-stages");
    for (const stage of stages) {
      const facts = el("ul", "inline-list");
      for (const fact of stage) {
        const item = el("li", "goal-fact", el("code", "fact", fact));
        item.dataset.fact = fact;
        if (achievedBy.has(fact)) {
          const from = achievedBy.get(fact);
          const source = from > 0 ? view.steps[from - 1] : null;
          const by = source ? `step ${from} ${source.capability}` : "held at the start";
          item.append(" ← ", el("span", "why-from", by));
        }
        facts.append(item);
      }
      list.append(el("li", "", facts));
    }
    box.append(list);
  }

  /** Arcs left of the steps: from the step whose effect is needed to the step that needs it. */
  function drawLinks(links) {
    const list = $("plan-steps");
    let diagram = $("why-diagram");
    if (!diagram) {
      diagram = svg("svg", { id: "why-diagram", class: "why-diagram", "aria-hidden": "true" });
      list.parentElement.insertBefore(diagram, list);
    }
    diagram.replaceChildren();
    const items = [...list.querySelectorAll("li.step")];
    const arcs = links.filter((link) => link.from > 0 && typeof link.to === "number"
      && items[link.from - 1] && items[link.to - 1]);
    if (!arcs.length) {
      diagram.setAttribute("height", "0");
      return;
    }
    const top = list.offsetTop;
    const middle = (item) => item.offsetTop - top + 14;
    const height = list.offsetHeight;
    diagram.setAttribute("width", "34");
    diagram.setAttribute("height", String(height));
    diagram.setAttribute("viewBox", `0 0 34 ${height}`);
    diagram.style.top = `${top}px`;
    const seen = new Set();
    for (const link of arcs) {
      const key = `${link.from}-${link.to}`;
      if (seen.has(key)) continue;
      seen.add(key);
      const y1 = middle(items[link.from - 1]);
      const y2 = middle(items[link.to - 1]);
      const bend = Math.max(4, 30 - 6 * Math.min(4, link.to - link.from));
      const path = svg("path", { d: `M 32 ${y1} C ${bend} ${y1}, ${bend} ${y2}, 30 ${y2}`, class: "arc" });
      const facts = links.filter((l) => l.from === link.from && l.to === link.to).map((l) => l.fact);
      const title = svg("title");
      title.textContent = `step ${link.from} → step ${link.to}: ${facts.join(", ")}`;
      path.append(title);
      diagram.append(path);
      diagram.append(svg("path", { d: `M 26 ${y2 - 3} L 31 ${y2} L 26 ${y2 + 3}`, class: "arrow" }));
    }
  }

  function renderExecutionStatus(execution) {
    const status = $("execution-status");
    const reason = $("execution-reason");
    if (!execution) {
      status.textContent = "";
      status.dataset.status = "";
      reason.textContent = "";
      return;
    }
    status.textContent = execution.status;
    status.dataset.status = execution.status;
    const parts = [];
    if (execution.reason) parts.push(execution.reason);
    if (execution.replans) parts.push(`${execution.replans} replan${execution.replans === 1 ? "" : "s"}`);
    reason.textContent = parts.join(" · ");
  }

  /** Parse the inject-failure box: "pick_up_object:2, place_object" -> {pick_up_object: 2, ...}. */
  function parseFailures(text) {
    const fail = {};
    for (const part of text.split(/[\s,]+/).filter(Boolean)) {
      const [name, count, extra] = part.split(":");
      const times = count === undefined ? 1 : Number(count);
      if (extra !== undefined || !NAME.test(name) || !Number.isInteger(times) || times < 1) {
        throw new Error(`inject failure: "${part}" is not capability[:N] (N a positive whole number)`);
      }
      fail[name] = times;
    }
    return Object.keys(fail).length ? fail : null;
  }

  function executionRecord(id) {
    if (!state.executions.has(id)) {
      // `keys`: the events held, to drop one that both the stream and an API answer delivered.
      state.executions.set(id, { id, plan_id: null, status: "running", reason: null, replans: 0,
        events: [], keys: new Set() });
    }
    return state.executions.get(id);
  }

  const eventKey = (event) => JSON.stringify(event);

  /** Follow this execution in the log and the step states. */
  function follow(id) {
    if (state.currentExecutionId === id) return;
    state.currentExecutionId = id;
    const record = state.executions.get(id);
    if (record && record.plan_id && state.plans.has(record.plan_id) && state.shownPlanId !== record.plan_id) {
      state.shownPlanId = record.plan_id;
      renderHistory();
    }
    rebuildLog();
  }

  const ENDED = new Set(["completed", "failed", "cancelled"]);

  /** Merge an execution object from the API or the stream into its record.

  A run that has ended stays ended: an answer written before its end (the POST that started a
  run of quick steps arrives after the stream told the end) changes only its events. */
  function mergeExecution(execution) {
    if (!execution || !execution.id) return null;
    const record = executionRecord(execution.id);
    const stale = ENDED.has(record.status) && !ENDED.has(execution.status);
    for (const key of ["plan_id", "status", "reason", "replans", "final_state"]) {
      if (execution[key] !== undefined && (!stale || key === "plan_id")) record[key] = execution[key];
    }
    // The server's list is complete up to its answer (ours may have missed events during a
    // reconnect); what the stream brought after it follows.
    let rebuilt = false;
    if (Array.isArray(execution.events)) {
      const keys = new Set(execution.events.map(eventKey));
      const later = record.events.filter((event) => !keys.has(eventKey(event)));
      const events = execution.events.concat(later);
      if (events.length !== record.events.length) {
        record.events = events;
        record.keys = new Set(events.map(eventKey));
        rebuilt = true;
      }
    }
    return { record, rebuilt };
  }

  async function execute() {
    const plan = state.shownPlanId ? state.plans.get(state.shownPlanId) : null;
    if (!plan) return;
    clearError();
    let fail;
    try {
      fail = parseFailures($("fail-input").value);
    } catch (error) {
      report(error);
      return;
    }
    const body = { plan_id: plan.id };
    if (fail) body.fail = fail;
    $("execute").disabled = true;
    try {
      const execution = await api("POST", "/api/executions", body);
      const merged = mergeExecution(execution);
      if (merged) {
        if (!merged.record.plan_id) merged.record.plan_id = plan.id;
        if (state.currentExecutionId !== merged.record.id) follow(merged.record.id);
        else if (merged.rebuilt) rebuildLog();
      }
    } catch (error) {
      report(error);
    } finally {
      renderPlan();
    }
  }

  async function cancel() {
    const id = state.currentExecutionId;
    if (!id) return;
    clearError();
    $("cancel").disabled = true;
    try {
      const execution = await api("POST", `/api/executions/${encodeURIComponent(id)}/cancel`);
      const merged = mergeExecution(execution);
      if (merged && merged.rebuilt && state.currentExecutionId === id) rebuildLog();
    } catch (error) {
      report(error);
    } finally {
      renderPlan();
    }
  }

  // ---- the event log ----------------------------------------------------------------------

  function logEntry(event) {
    const item = el("li", `log-entry log-${event.event}`);
    item.dataset.event = event.event;
    if (typeof event.step === "number") item.dataset.step = String(event.step);
    const body = el("span", "log-body");
    if (typeof event.step === "number") body.append(el("span", "log-step", `#${event.step} `));
    if (event.capability) body.append(el("code", "log-capability", event.capability), " ");
    if (event.attempt > 1) body.append(el("span", "muted", `attempt ${event.attempt} `));
    if (event.error) body.append(el("span", "log-detail", event.error));
    if (Array.isArray(event.plan)) {
      const label = event.event === "plan_started" ? "plan" : "new plan";
      body.append(el("span", "log-detail", `${label}: ${event.plan.map((s) => s.capability).join(" → ")}`));
    }
    item.append(el("span", "log-name", event.event), body);
    return item;
  }

  function rebuildLog() {
    const log = $("event-log");
    log.replaceChildren();
    const record = state.currentExecutionId ? state.executions.get(state.currentExecutionId) : null;
    if (record) {
      log.dataset.execution = record.id;
      for (const event of record.events) log.append(logEntry(event));
      log.scrollTop = log.scrollHeight;
    }
    renderPlan();
  }

  // ---- the event stream -------------------------------------------------------------------

  /** A run this page did not see start (opened late, or the stream came back): its start,
  plan and events so far come from the API, once. */
  async function catchUpExecution(id) {
    try {
      const merged = mergeExecution(await api("GET", `/api/executions/${encodeURIComponent(id)}`));
      if (!merged || state.currentExecutionId !== id) return;
      const planId = merged.record.plan_id;
      if (planId && state.plans.has(planId) && state.shownPlanId !== planId) {
        state.shownPlanId = planId;
        renderHistory();
      }
      rebuildLog();
    } catch (error) {
      report(error);
    }
  }

  function onExecutorEvent(event) {
    if (!event || typeof event.event !== "string") return;
    const id = event.execution;
    if (!id) return;
    const unseen = !state.executions.has(id);
    const record = executionRecord(id);
    if (unseen) catchUpExecution(id);
    const key = eventKey(event);
    if (record.keys.has(key)) return; // an API answer brought it already
    record.keys.add(key);
    record.events.push(event);
    const current = state.currentExecutionId ? state.executions.get(state.currentExecutionId) : null;
    if (id !== state.currentExecutionId) {
      if (!current || current.status !== "running") follow(id);
      return;
    }
    const log = $("event-log");
    log.append(logEntry(event));
    log.scrollTop = log.scrollHeight;
    renderPlan();
  }

  function onExecutionMessage(execution) {
    const merged = mergeExecution(execution);
    if (!merged) return;
    const { record, rebuilt } = merged;
    const current = state.currentExecutionId ? state.executions.get(state.currentExecutionId) : null;
    if (record.id !== state.currentExecutionId) {
      if (record.status === "running" || !current || current.status !== "running") follow(record.id);
      return;
    }
    if (rebuilt) rebuildLog();
    else renderPlan();
  }

  function onPlanMessage(plan) {
    if (addPlan(plan)) renderHistory();
  }

  function dispatch(name, data) {
    let value;
    try {
      value = JSON.parse(data);
    } catch (error) {
      return; // not JSON: a keep-alive or something this page does not know
    }
    switch (name) {
      case "":
      case "message":
        onExecutorEvent(value);
        break;
      case "execution":
        onExecutionMessage(value);
        break;
      case "plan":
        onPlanMessage(value);
        break;
      case "world":
        renderWorld(value);
        break;
      default:
        break;
    }
  }

  /** A server-sent-events parser fed with text chunks; calls onEvent(name, data). */
  function sseParser(onEvent, onRetry) {
    let buffer = "";
    let name = "";
    let data = [];
    function line(text) {
      if (text === "") {
        if (data.length) onEvent(name, data.join("\n"));
        name = "";
        data = [];
        return;
      }
      if (text.startsWith(":")) return; // a comment (keep-alive)
      const colon = text.indexOf(":");
      const field = colon < 0 ? text : text.slice(0, colon);
      let value = colon < 0 ? "" : text.slice(colon + 1);
      if (value.startsWith(" ")) value = value.slice(1);
      if (field === "event") name = value;
      else if (field === "data") data.push(value);
      else if (field === "retry" && /^\d+$/.test(value)) onRetry(Number(value));
    }
    return (chunk) => {
      buffer += chunk;
      const end = /\r\n|\n|\r/g;
      let start = 0;
      let match;
      while ((match = end.exec(buffer)) !== null) {
        // A lone \r at the end may be the first half of \r\n split across chunks.
        if (match[0] === "\r" && match.index === buffer.length - 1) break;
        line(buffer.slice(start, match.index));
        start = match.index + match[0].length;
      }
      buffer = buffer.slice(start);
    };
  }

  function setConnection(text) {
    const badge = $("connection");
    badge.textContent = text;
    badge.dataset.state = text;
  }

  const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

  /** Read /api/events for ever; after a drop, wait, reconnect and catch up. */
  async function listen() {
    let delay = 1000;
    let connectedBefore = false;
    for (;;) {
      try {
        const response = await fetch("/api/events", {
          headers: headers({ Accept: "text/event-stream" }), cache: "no-store" });
        if (response.status === 401) {
          setConnection("needs token");
          await askToken(Boolean(state.token));
          continue;
        }
        if (!response.ok || !response.body) throw new Error(`events: ${response.status}`);
        setConnection("live");
        if (connectedBefore) catchUp();
        connectedBefore = true;
        delay = 1000;
        const reader = response.body.pipeThrough(new TextDecoderStream()).getReader();
        const feed = sseParser(dispatch, (ms) => { delay = ms; });
        for (;;) {
          const { value, done } = await reader.read();
          if (done) break;
          feed(value);
        }
      } catch (error) {
        // dropped or unreachable: reconnect below
      }
      setConnection("reconnecting");
      await sleep(delay);
      delay = Math.min(delay * 2, 15000);
    }
  }

  /** After a reconnect: what changed while the stream was down. */
  async function catchUp() {
    try {
      renderWorld(await api("GET", "/api/world"));
      const answer = await api("GET", "/api/plans");
      let added = false;
      for (const plan of answer.plans || []) added = addPlan(plan) || added;
      if (added) renderHistory();
      const id = state.currentExecutionId;
      if (id) {
        const merged = mergeExecution(await api("GET", `/api/executions/${encodeURIComponent(id)}`));
        if (merged && state.currentExecutionId === id) rebuildLog();
      }
    } catch (error) {
      report(error);
    }
  }

  // ---- start ------------------------------------------------------------------------------

  async function load() {
    const [domain, world, plans, executions] = await Promise.all([
      api("GET", "/api/domain"), api("GET", "/api/world"), api("GET", "/api/plans"),
      api("GET", "/api/executions"),
    ]);
    renderDomain(domain);
    renderWorld(world);
    for (const plan of plans.plans || []) addPlan(plan);
    const planned = [...state.plans.values()].filter((plan) => plan.status === "planned");
    if (!state.shownPlanId && planned.length) state.shownPlanId = planned[planned.length - 1].id;
    // The runs before this page opened: it follows the last (the one running, if any).
    const runs = (executions.executions || []).map(mergeExecution).filter(Boolean);
    if (runs.length && !state.currentExecutionId) follow(runs[runs.length - 1].record.id);
    renderHistory();
    renderPlan();
    document.body.dataset.ready = "true"; // the domain, the world and the conversation are in
  }

  function start() {
    $("token-form").addEventListener("submit", submitToken);
    $("instruction-form").addEventListener("submit", submitInstruction);
    $("capability-search").addEventListener("input", filterCapabilities);
    $("execute").addEventListener("click", execute);
    $("cancel").addEventListener("click", cancel);
    window.addEventListener("resize", () => renderPlan());
    load().catch(report);
    listen();
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
