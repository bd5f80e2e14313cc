// GET /v1/agents/{id}'s answer rebuilt from recorded frames, so that the posterior plot and the
// goal bars show a replayed agent exactly as they show a live one: the agent as in frame `index`,
// with the history of its posteriors over the `length` frames up to it that have it (the server
// keeps the site's params.history_length inference ticks, 50 by default).
export function agentHistoryAt(frames, index, id, length = 50) {
  const agent = frames[index]?.agents.find((a) => a.id === id);
  if (!agent) return null;
  const goalIds = agent.goals.map((g) => g.id);
  const entries = [];
  for (let k = index; k >= 0 && entries.length < length; k--) {
    const a = frames[k].agents.find((x) => x.id === id);
    if (!a) break; // it left and came back: the server starts a new history too
    const p = new Map(a.goals.map((g) => [g.id, g.p]));
    entries.push({ stamp: frames[k].stamp, p: goalIds.map((g) => p.get(g) ?? 0) });
  }
  entries.reverse();
  return { ...agent, stamp: frames[index].stamp, history: { goal_ids: goalIds, entries } };
}
