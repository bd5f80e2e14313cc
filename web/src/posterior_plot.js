// P(goal) over time for one agent, from GET /v1/agents/{id}'s history: one line per goal.
import { el, points, goalColour } from "./svg.js";

export function renderPosteriorPlot(svg, detail) {
  const { goal_ids: ids, entries } = detail.history;
  svg.replaceChildren();
  svg.setAttribute("viewBox", "0 0 100 40");
  svg.setAttribute("preserveAspectRatio", "none");
  svg.dataset.entries = entries.length;
  if (entries.length < 2) return;
  const t0 = entries[0].stamp;
  const span = Math.max(1e-6, entries[entries.length - 1].stamp - t0);
  for (const level of [0.25, 0.5, 0.75]) el("line", { x1: 0, x2: 100, y1: 40 * (1 - level), y2: 40 * (1 - level), stroke: "#333", "stroke-width": 0.3 }, svg);
  ids.forEach((id, k) => {
    const line = entries.map((e) => [(100 * (e.stamp - t0)) / span, 40 * (1 - e.p[k])]);
    el("polyline", { class: "series", "data-goal-id": id, points: points(line), fill: "none", stroke: goalColour(id),
                     "stroke-width": 2, "vector-effect": "non-scaling-stroke" }, svg);
  });
}
