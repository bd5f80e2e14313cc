// Small helpers for building SVG in site coordinates (metres, y up).
const NS = "http://www.w3.org/2000/svg";

export function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

export const points = (list) => list.map(([x, y]) => `${x},${y}`).join(" ");

// One colour per goal id, stable across ticks.
export function goalColour(id) {
  const hues = [210, 30, 130, 280, 0, 60, 180, 330];
  return `hsl(${hues[Math.abs(id) % hues.length]} 70% 60%)`;
}
