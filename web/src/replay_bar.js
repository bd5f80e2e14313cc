// The header's replay controls: which recording plays, its speed and the way back to the live
// stream. Only the DOM; what a speed or "back to live" does is the caller's.
export const REPLAY_SPEEDS = [0.5, 1, 2, 5, 10];

export class ReplayBar {
  // root: the bar's element, holding #replay-name, #replay-speed (a <select>), #back-to-live.
  constructor(root, { onSpeed, onBack }) {
    this.root = root;
    this.name = root.querySelector("#replay-name");
    this.speed = root.querySelector("#replay-speed");
    this.speed.replaceChildren(...REPLAY_SPEEDS.map((s) => new Option(`${s}×`, String(s), s === 1, s === 1)));
    this.speed.addEventListener("change", () => onSpeed(Number(this.speed.value)));
    root.querySelector("#back-to-live").addEventListener("click", onBack);
  }

  show(name) {
    this.name.textContent = `replay of ${name}`;
    this.root.hidden = false;
  }

  hide() {
    this.root.hidden = true;
  }

  get selectedSpeed() {
    return Number(this.speed.value);
  }
}
