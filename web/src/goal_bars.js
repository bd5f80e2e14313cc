// One agent's posterior over the goals as horizontal bars.
import { goalColour } from "./svg.js";

export function renderGoalBars(container, agent, goals) {
  container.replaceChildren();
  for (const { id, p } of agent.goals) {
    const row = document.createElement("div");
    row.className = "bar";
    row.dataset.goalId = id;
    const name = document.createElement("span");
    name.textContent = goals.get(id)?.name ?? `goal ${id}`;
    const track = document.createElement("div");
    track.className = "track";
    const fill = document.createElement("div");
    fill.className = "fill";
    fill.style.width = `${(100 * p).toFixed(1)}%`;
    fill.style.background = goalColour(id);
    track.appendChild(fill);
    const value = document.createElement("span");
    value.textContent = p.toFixed(3);
    row.append(name, track, value);
    container.appendChild(row);
  }
}
