// The top-down view: floor, walls, camera footprints and goals drawn once from GET /v1/site;
// agents (with trails, predicted paths, a line to their most likely goal, their velocity) and
// robots (also with their planner's velocity command, when the site plans for them) redrawn on
// every stream tick. Every agent is an SVG group carrying
// data-agent-id, so it is an element of the page (screen readers, tests) and not just pixels.
import { el, points, goalColour } from "./svg.js";

const TRAIL_LENGTH = 60; // positions kept per agent (6 s at 10 Hz inference)
// With this many goals or more they are a sampled grid: drawn as a heat map of the posterior
// mass summed over agents, not as places with names.
const HEAT_MAP_GOALS = 10;

export class FloorView {
  constructor(svg, site, onSelect) {
    this.svg = svg;
    this.onSelect = onSelect;
    this.trails = new Map(); // id -> [[x, y], ...]
    this.groups = new Map(); // id -> <g>
    this.selected = null;
    const [x0, y0] = site.floor.min;
    const [x1, y1] = site.floor.max;
    // Site y points up, SVG y down: flip about the floor's middle.
    this.flip = ([x, y]) => [x, y0 + y1 - y];
    const m = 0.5;
    svg.setAttribute("viewBox", `${x0 - m} ${y0 - m} ${x1 - x0 + 2 * m} ${y1 - y0 + 2 * m}`);
    svg.replaceChildren();
    const base = el("g", { class: "static" }, svg);
    el("rect", { x: x0, y: y0, width: x1 - x0, height: y1 - y0, fill: "#1a1f27", stroke: "#666", "stroke-width": 0.04 }, base);
    for (const c of site.cameras ?? []) {
      const v = c.simulated?.field_of_view;
      if (!v) continue;
      const corners = [v.min, [v.max[0], v.min[1]], v.max, [v.min[0], v.max[1]]].map(this.flip);
      el("polygon", { points: points(corners), fill: "rgba(79,163,255,0.06)", stroke: "rgba(79,163,255,0.5)",
                      "stroke-width": 0.02, "stroke-dasharray": "0.1 0.06", "data-camera-id": c.id }, base);
      const foot = c.simulated.foot ? this.flip(c.simulated.foot) : corners[0];
      el("text", { x: foot[0], y: foot[1], "font-size": 0.18, fill: "#4fa3ff", "fill-opacity": 0.7, "text-anchor": "middle" }, base).textContent = c.id;
    }
    for (const w of site.walls ?? []) {
      const [a, b] = [this.flip(w.a), this.flip(w.b)];
      el("line", { x1: a[0], y1: a[1], x2: b[0], y2: b[1], stroke: "#aaa", "stroke-width": 0.08 }, base);
    }
    this.goalLayer = el("g", { class: "goals" }, svg);
    this.setGoals(site.goals ?? []);
    this.trailLayer = el("g", { class: "trails" }, svg);
    this.agentLayer = el("g", { class: "agents" }, svg);
  }

  setGoals(goals) {
    this.goals = new Map(goals.map((g) => [g.id, g]));
    this.goalLayer.replaceChildren();
    this.goalCircles = new Map();
    const grid = goals.length >= HEAT_MAP_GOALS;
    this.goalLayer.classList.toggle("heat-map", grid);
    for (const g of goals) {
      if (grid) {
        const [x, y] = this.flip(g.position);
        const c = el("circle", { cx: x, cy: y, r: g.radius ?? 0.25, fill: "#ff7b00", "fill-opacity": 0.05, "data-goal-id": g.id }, this.goalLayer);
        this.goalCircles.set(g.id, c);
        continue;
      }
      const [x, y] = this.flip(g.position);
      const c = el("circle", { cx: x, cy: y, r: g.radius ?? 0.5, fill: goalColour(g.id), "fill-opacity": 0.15,
                               stroke: goalColour(g.id), "stroke-width": 0.03, "data-goal-id": g.id }, this.goalLayer);
      el("text", { x, y: y + 0.08, "font-size": 0.25, fill: goalColour(g.id), "text-anchor": "middle" }, this.goalLayer)
        .textContent = g.name ?? `goal ${g.id}`;
      this.goalCircles.set(g.id, c);
    }
  }

  select(id) {
    this.selected = id;
    for (const [aid, g] of this.groups) g.classList.toggle("selected", aid === id);
  }

  update(tick) {
    const seen = new Set();
    const heading = new Map();
    for (const a of tick.agents) {
      seen.add(a.id);
      heading.set(a.most_likely_goal, (heading.get(a.most_likely_goal) ?? 0) + 1);
      const trail = this.trails.get(a.id) ?? [];
      trail.push(a.position);
      if (trail.length > TRAIL_LENGTH) trail.shift();
      this.trails.set(a.id, trail);
      this.drawAgent(a, trail);
    }
    for (const [id, g] of this.groups) {
      if (seen.has(id)) continue;
      g.remove();
      this.groups.delete(id);
      this.trails.delete(id);
    }
    if (this.goals.size >= HEAT_MAP_GOALS) {
      const mass = new Map();
      for (const a of tick.agents) for (const g of a.goals) mass.set(g.id, (mass.get(g.id) ?? 0) + g.p);
      const top = Math.max(1e-9, ...mass.values());
      for (const [id, c] of this.goalCircles) {
        const m = mass.get(id) ?? 0;
        c.dataset.mass = m.toFixed(4);
        c.setAttribute("fill-opacity", (0.05 + 0.85 * (m / top)).toFixed(3));
      }
      return;
    }
    // Goals: more agents heading there, more opaque.
    for (const [id, c] of this.goalCircles) c.setAttribute("fill-opacity", Math.min(0.7, 0.15 + 0.15 * (heading.get(id) ?? 0)));
  }

  drawAgent(a, trail) {
    let g = this.groups.get(a.id);
    if (!g) {
      g = el("g", { class: `agent ${a.kind}`, "data-agent-id": a.id, "data-kind": a.kind, tabindex: 0, role: "button" }, this.agentLayer);
      g.addEventListener("click", () => this.onSelect(a.id));
      g.addEventListener("keydown", (e) => e.key === "Enter" && this.onSelect(a.id));
      el("polyline", { class: "trail", fill: "none", stroke: "#888", "stroke-opacity": 0.5, "stroke-width": 0.03 }, g);
      el("polyline", { class: "path", fill: "none", stroke: "#ffd166", "stroke-width": 0.03, "stroke-dasharray": "0.08 0.05" }, g);
      el("line", { class: "to-goal", "stroke-width": 0.015, "stroke-dasharray": "0.04 0.06" }, g);
      el("line", { class: "velocity", stroke: "#ff6b6b", "stroke-width": 0.04 }, g);
      if (a.kind === "robot") el("line", { class: "command", stroke: "#3a86ff", "stroke-width": 0.05, "stroke-linecap": "round" }, g);
      if (a.kind === "robot") el("rect", { class: "body", width: 0.5, height: 0.5, fill: "#ff9f1c" }, g);
      else el("circle", { class: "body", r: 0.2 }, g);
      el("title", {}, g);
      g.classList.toggle("selected", a.id === this.selected);
      this.groups.set(a.id, g);
    }
    const [x, y] = this.flip(a.position);
    const colour = goalColour(a.most_likely_goal);
    g.querySelector(".trail").setAttribute("points", points(trail.map(this.flip)));
    g.querySelector(".path").setAttribute("points", points([a.position, ...a.predicted_path].map(this.flip)));
    const goal = this.goals.get(a.most_likely_goal);
    const line = g.querySelector(".to-goal");
    if (goal) {
      const [gx, gy] = this.flip(goal.position);
      Object.entries({ x1: x, y1: y, x2: gx, y2: gy, stroke: colour }).forEach(([k, v]) => line.setAttribute(k, v));
    }
    // Velocity (estimated for people, reached for robots) and a robot's commanded velocity, 1 s
    // ahead; a robot without a command (one the site does not plan for) shows none.
    const ahead = (v) => this.flip([a.position[0] + v[0], a.position[1] + v[1]]);
    const [vx, vy] = ahead(a.velocity);
    Object.entries({ x1: x, y1: y, x2: vx, y2: vy }).forEach(([k, v]) => g.querySelector(".velocity").setAttribute(k, v));
    const command = g.querySelector(".command");
    if (command) {
      const [cx, cy] = a.command ? ahead(a.command) : [x, y];
      Object.entries({ x1: x, y1: y, x2: cx, y2: cy }).forEach(([k, v]) => command.setAttribute(k, v));
      command.dataset.command = a.command ? a.command.join(",") : "";
    }
    const body = g.querySelector(".body");
    if (a.kind === "robot") {
      body.setAttribute("x", x - 0.25);
      body.setAttribute("y", y - 0.25);
    } else {
      body.setAttribute("cx", x);
      body.setAttribute("cy", y);
      body.setAttribute("fill", colour);
    }
    const best = Math.max(...a.goals.map((p) => p.p), 0);
    g.querySelector("title").textContent = `${a.id} → goal ${a.most_likely_goal} (p ${best.toFixed(2)})`;
  }
}
