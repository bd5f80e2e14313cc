// The pipeline panel's stage latencies, {stage: {last, mean, max}} in ms: from /metrics when
// live, from the recorded snapshot's latencies during a replay in the page.
export function renderLatencies(table, stages) {
  const body = table.tBodies[0];
  body.replaceChildren();
  for (const [stage, v] of Object.entries(stages)) {
    const tr = body.insertRow();
    tr.dataset.stage = stage;
    for (const cell of [stage, v.last, v.mean, v.max]) tr.insertCell().textContent = typeof cell === "number" ? cell.toFixed(2) : cell;
  }
}

// A recorded snapshot's latencies ([{stage, last_ms, mean_ms, max_ms, runs}]) in that shape.
export const recordedLatencies = (list) =>
  Object.fromEntries(list.map((l) => [l.stage, { last: l.last_ms, mean: l.mean_ms, max: l.max_ms }]));
