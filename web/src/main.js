// The dashboard: the site from GET /v1/site, live ticks from WS /v1/stream, the selected agent's
// history from GET /v1/agents/{id}, stage latencies from /metrics. While a recording is replayed
// in the page, the live stream is paused and all of it comes from the recording's frames instead,
// drawn by the same floor view, bars and plot.
import { getBytes, getJson, getText, openStream, parseStageLatencies } from "./api.js";
import { renderAgentList } from "./agent_list.js";
import { FloorView } from "./floor_view.js";
import { renderGoalBars } from "./goal_bars.js";
import { recordedLatencies, renderLatencies } from "./latency_table.js";
import { renderPosteriorPlot } from "./posterior_plot.js";
import { renderRecordings } from "./recordings_panel.js";
import { ReplayBar } from "./replay_bar.js";
import { ReplayPlayer } from "./replay_player.js";
import { agentHistoryAt } from "./replay_history.js";

const DETAIL_PERIOD_MS = 1000;
const METRICS_PERIOD_MS = 2000;
const RECORDINGS_PERIOD_MS = 5000;
const DEFAULT_HISTORY_LENGTH = 50; // the server's params.history_length default

const $ = (id) => document.getElementById(id);
const state = {
  selected: null,
  goals: new Map(), // id -> goal, of what is on screen
  view: null,       // the FloorView of the site on screen
  liveSite: null,
  // While a recording plays in the page: {name, frames, player, index, historyLength}; player is
  // null while the file loads. null when live.
  replay: null,
};

function setConnection(kind, text) {
  $("connection").textContent = text;
  $("connection").className = `status ${kind}`;
}

function select(id) {
  state.selected = id;
  state.view.select(id);
  $("selected").hidden = !id;
  $("selected-id").textContent = id ?? "";
  for (const li of $("agent-list").children) li.classList.toggle("selected", li.dataset.agentRow === id);
  refreshDetail();
}

// A fresh floor view and agent list: at start, and on switching between live and a replay (whose
// recorded site may not be the live one).
function showSite(site, goals) {
  state.goals = new Map(goals.map((g) => [g.id, g]));
  $("site-name").textContent = site.name;
  state.view = new FloorView($("floor"), { ...site, goals }, select);
  state.view.select(state.selected);
  $("agent-list").replaceChildren();
}

// Goals replaced (PUT /v1/goals): the tick names goals this page does not know.
async function refreshGoals() {
  const goals = await getJson("/v1/goals");
  if (state.replay) return;
  state.goals = new Map(goals.goals.map((g) => [g.id, g]));
  state.view.setGoals(goals.goals);
}

// One tick on screen, live or replayed: floor, agent list, the selected agent's bars, rates.
function showTick(tick) {
  state.view.update(tick);
  renderAgentList($("agent-list"), tick, { goals: state.goals, selected: state.selected, onSelect: select });
  if (state.selected) {
    const a = tick.agents.find((x) => x.id === state.selected);
    if (a) renderGoalBars($("goal-bars"), a, state.goals);
  }
  const live = tick.cameras.filter((c) => c.status === "live").length;
  $("rates").textContent = `${tick.agents.length} agents · ${tick.tracks.length} tracks · cameras ${live}/${tick.cameras.length} live · ` +
    tick.cameras.map((c) => `${c.id} ${c.rate_hz.toFixed(0)} Hz`).join(", ");
}

function onLiveTick(tick) {
  if (state.replay) return;
  if (!state.refreshingGoals && tick.agents.some((a) => a.goals.some((g) => !state.goals.has(g.id)))) {
    state.refreshingGoals = true;
    refreshGoals().finally(() => (state.refreshingGoals = false));
  }
  showTick(tick);
  $("clock").textContent = `t = ${tick.stamp.toFixed(1)} s · tick ${tick.tick}`;
}

function onReplayFrame(frame, index) {
  const r = state.replay;
  r.index = index;
  // The recorded goals travel with every snapshot; redraw them when they change (PUT /v1/goals
  // during the recording).
  const ids = frame.goals.map((g) => g.id).join(",");
  if (ids !== [...state.goals.keys()].join(",")) {
    state.goals = new Map(frame.goals.map((g) => [g.id, g]));
    state.view.setGoals(frame.goals);
  }
  showTick(frame);
  renderLatencies($("latencies"), recordedLatencies(frame.latencies));
  $("clock").textContent = `replay t = ${frame.stamp.toFixed(1)} s of ${r.frames[0].stamp.toFixed(1)}–${r.frames.at(-1).stamp.toFixed(1)} s · tick ${frame.tick}`;
  document.body.dataset.replayStamp = frame.stamp;
  document.body.dataset.replayTick = frame.tick;
}

async function startReplay(name) {
  stopReplay();
  const replay = { name, frames: null, player: null, index: -1, historyLength: DEFAULT_HISTORY_LENGTH };
  state.replay = replay;
  stream.pause();
  document.body.dataset.mode = "replay";
  delete document.body.dataset.replayStamp;
  replayBar.show(name);
  setConnection("replay", `loading ${name}…`);
  refreshRecordings();
  let recording;
  try {
    // Loaded on first use: the live page needs no MCAP code.
    const { readRecording } = await import("./recording_reader.js");
    recording = readRecording(await getBytes(`/v1/recordings/${encodeURIComponent(name)}`));
  } catch (e) {
    if (state.replay === replay) setConnection("down", `cannot replay ${name}: ${e.message}`);
    return;
  }
  if (state.replay !== replay) return; // back to live, or another replay, while it loaded
  const site = recording.site ?? state.liveSite;
  replay.frames = recording.frames;
  replay.historyLength = site.params?.history_length ?? DEFAULT_HISTORY_LENGTH;
  showSite(site, recording.frames[0].goals);
  replay.player = new ReplayPlayer(recording.frames, {
    speed: replayBar.selectedSpeed,
    onFrame: onReplayFrame,
    onEnd: () => setConnection("replay", `replay ended${recording.complete ? "" : " (the file ends early: still recording, or cut short)"}`),
  });
  setConnection("replay", `replaying ${recording.frames.length} ticks`);
  replay.player.play();
}

function stopReplay() {
  state.replay?.player?.stop();
  state.replay = null;
}

async function backToLive() {
  stopReplay();
  replayBar.hide();
  document.body.dataset.mode = "live";
  delete document.body.dataset.replayStamp;
  setConnection("", "connecting…");
  try {
    showSite(state.liveSite, (await getJson("/v1/goals")).goals);
  } catch {
    showSite(state.liveSite, [...state.goals.values()]);
  }
  refreshRecordings();
  refreshLatencies();
  stream.resume();
}

async function refreshDetail() {
  const id = state.selected;
  if (!id) return;
  const r = state.replay;
  if (r) {
    const detail = r.index >= 0 ? agentHistoryAt(r.frames, r.index, id, r.historyLength) : null;
    if (!detail) return;
    renderGoalBars($("goal-bars"), detail, state.goals);
    renderPosteriorPlot($("posterior-plot"), detail);
    return;
  }
  try {
    const detail = await getJson(`/v1/agents/${encodeURIComponent(id)}`);
    if (id !== state.selected || state.replay) return;
    renderGoalBars($("goal-bars"), detail, state.goals);
    renderPosteriorPlot($("posterior-plot"), detail);
  } catch {
    // The agent left (404): keep the last plot until another is selected.
  }
}

async function refreshLatencies() {
  if (state.replay) return; // the replayed frames carry their own
  try {
    const stages = parseStageLatencies(await getText("/metrics"));
    if (!state.replay) renderLatencies($("latencies"), stages);
  } catch {
    // Shown stale until the server answers again.
  }
}

const refreshRecordings = () => renderRecordings($("recordings"), { onReplay: startReplay, replaying: state.replay?.name });

state.liveSite = await getJson("/v1/site");
showSite(state.liveSite, (await getJson("/v1/goals")).goals);
document.body.dataset.mode = "live";
const replayBar = new ReplayBar($("replay-bar"), {
  onSpeed: (speed) => state.replay?.player?.setSpeed(speed),
  onBack: backToLive,
});
const stream = openStream(onLiveTick, (s) => {
  if (s === "paused" || state.replay) return; // a replay shows its own state
  setConnection(s, s === "live" ? "live" : "reconnecting…");
});
setInterval(refreshDetail, DETAIL_PERIOD_MS);
setInterval(refreshLatencies, METRICS_PERIOD_MS);
refreshLatencies();
refreshRecordings();
setInterval(refreshRecordings, RECORDINGS_PERIOD_MS);
