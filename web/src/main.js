// The dashboard: the site from GET /v1/site, live ticks from WS /v1/stream, the selected agent's
// history from GET /v1/agents/{id}, stage latencies from /metrics.
import { getJson, getText, openStream, parseStageLatencies } from "./api.js";
import { FloorView } from "./floor_view.js";
import { renderGoalBars } from "./goal_bars.js";
import { renderPosteriorPlot } from "./posterior_plot.js";
import { renderRecordings } from "./recordings_panel.js";

const DETAIL_PERIOD_MS = 1000;
const METRICS_PERIOD_MS = 2000;
const RECORDINGS_PERIOD_MS = 5000;

const $ = (id) => document.getElementById(id);
const state = { selected: null, last: null, goals: new Map() };

function select(id) {
  state.selected = id;
  view.select(id);
  $("selected").hidden = !id;
  $("selected-id").textContent = id ?? "";
  for (const li of $("agent-list").children) li.classList.toggle("selected", li.dataset.agentRow === id);
  refreshDetail();
}

function renderAgentList(tick) {
  const list = $("agent-list");
  const rows = new Map([...list.children].map((li) => [li.dataset.agentRow, li]));
  for (const a of tick.agents) {
    let li = rows.get(a.id);
    if (!li) {
      li = document.createElement("li");
      li.dataset.agentRow = a.id;
      li.addEventListener("click", () => select(a.id));
      li.append(document.createElement("span"), document.createElement("span"));
      list.appendChild(li);
    }
    rows.delete(a.id);
    const best = a.goals.find((g) => g.id === a.most_likely_goal)?.p ?? 0;
    li.children[0].textContent = `${a.id}${a.kind === "robot" ? " (robot)" : ""}`;
    li.children[1].textContent = `${state.goals.get(a.most_likely_goal)?.name ?? a.most_likely_goal} ${best.toFixed(2)}`;
    li.classList.toggle("selected", a.id === state.selected);
  }
  for (const li of rows.values()) li.remove();
}

// Goals replaced (PUT /v1/goals): the tick names goals this page does not know.
async function refreshGoals() {
  const goals = await getJson("/v1/goals");
  state.goals = new Map(goals.goals.map((g) => [g.id, g]));
  view.setGoals(goals.goals);
}

function onTick(tick) {
  state.last = tick;
  if (!state.refreshingGoals && tick.agents.some((a) => a.goals.some((g) => !state.goals.has(g.id)))) {
    state.refreshingGoals = true;
    refreshGoals().finally(() => (state.refreshingGoals = false));
  }
  view.update(tick);
  renderAgentList(tick);
  $("clock").textContent = `t = ${tick.stamp.toFixed(1)} s · tick ${tick.tick}`;
  if (state.selected) {
    const a = tick.agents.find((x) => x.id === state.selected);
    if (a) renderGoalBars($("goal-bars"), a, state.goals);
  }
  const live = tick.cameras.filter((c) => c.status === "live").length;
  $("rates").textContent = `${tick.agents.length} agents · ${tick.tracks.length} tracks · cameras ${live}/${tick.cameras.length} live · ` +
    tick.cameras.map((c) => `${c.id} ${c.rate_hz.toFixed(0)} Hz`).join(", ");
}

async function refreshDetail() {
  const id = state.selected;
  if (!id) return;
  try {
    const detail = await getJson(`/v1/agents/${encodeURIComponent(id)}`);
    if (id !== state.selected) return;
    renderGoalBars($("goal-bars"), detail, state.goals);
    renderPosteriorPlot($("posterior-plot"), detail);
  } catch {
    // The agent left (404): keep the last plot until another is selected.
  }
}

async function refreshLatencies() {
  try {
    const stages = parseStageLatencies(await getText("/metrics"));
    const body = $("latencies").tBodies[0];
    body.replaceChildren();
    for (const [stage, v] of Object.entries(stages)) {
      const tr = body.insertRow();
      tr.dataset.stage = stage;
      for (const cell of [stage, v.last, v.mean, v.max]) tr.insertCell().textContent = typeof cell === "number" ? cell.toFixed(2) : cell;
    }
  } catch {
    // Shown stale until the server answers again.
  }
}

const site = await getJson("/v1/site");
const goals = await getJson("/v1/goals");
state.goals = new Map(goals.goals.map((g) => [g.id, g]));
$("site-name").textContent = site.name;
const view = new FloorView($("floor"), { ...site, goals: goals.goals }, select);
openStream(onTick, (s) => {
  $("connection").textContent = s === "live" ? "live" : "reconnecting…";
  $("connection").className = `status ${s}`;
});
setInterval(refreshDetail, DETAIL_PERIOD_MS);
setInterval(refreshLatencies, METRICS_PERIOD_MS);
refreshLatencies();
renderRecordings($("recordings"));
setInterval(() => renderRecordings($("recordings")), RECORDINGS_PERIOD_MS);
