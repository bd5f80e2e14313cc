// The side panel's list of agents: one row per agent of the tick (data-agent-row), with its most
// likely goal and that goal's probability; rows are kept across ticks, so a click stays on its row.
export function renderAgentList(list, tick, { goals, selected, onSelect }) {
  const rows = new Map([...list.children].map((li) => [li.dataset.agentRow, li]));
  for (const a of tick.agents) {
    let li = rows.get(a.id);
    if (!li) {
      li = document.createElement("li");
      li.dataset.agentRow = a.id;
      li.addEventListener("click", () => onSelect(a.id));
      li.append(document.createElement("span"), document.createElement("span"));
      list.appendChild(li);
    }
    rows.delete(a.id);
    const best = a.goals.find((g) => g.id === a.most_likely_goal)?.p ?? 0;
    li.children[0].textContent = `${a.id}${a.kind === "robot" ? " (robot)" : ""}`;
    li.children[1].textContent = `${goals.get(a.most_likely_goal)?.name ?? a.most_likely_goal} ${best.toFixed(2)}`;
    li.classList.toggle("selected", a.id === selected);
  }
  for (const li of rows.values()) li.remove();
}
