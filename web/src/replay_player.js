// Plays recorded frames in site time: at speed s, frame k is shown once (wall time since the
// anchor) · s has reached (stamp_k − stamp at the anchor). Changing the speed re-anchors at the
// current position, so the replay neither jumps nor restarts. The clock and the timer are
// injected (performance.now, setTimeout by default) so that the schedule is plain arithmetic.
export class ReplayPlayer {
  // frames: [{stamp (s), ...}] in stamp order. onFrame(frame, index) for each frame shown;
  // onEnd() after the last one. speed: site seconds per wall second (1 = real time).
  constructor(frames, { onFrame, onEnd = () => {}, speed = 1, now = () => performance.now(),
                        setTimer = (fn, ms) => setTimeout(fn, ms), clearTimer = (t) => clearTimeout(t) }) {
    if (!frames.length) throw new Error("nothing to replay");
    if (!(speed > 0)) throw new Error(`speed must be > 0, got ${speed}`);
    Object.assign(this, { frames, onFrame, onEnd, speed, now, setTimer, clearTimer });
    this.index = -1;   // the frame on screen
    this.timer = null;
    this.anchor = null; // {wallMs, stamp}: where the clock was last set
  }

  get first() { return this.frames[0].stamp; }
  get last() { return this.frames[this.frames.length - 1].stamp; }
  get playing() { return this.timer !== null; }

  // Site time now (s), between the first and the last frame's stamps.
  position() {
    if (!this.anchor) return this.first;
    const t = this.anchor.stamp + ((this.now() - this.anchor.wallMs) / 1000) * this.speed;
    return Math.min(this.last, t);
  }

  play() {
    this.stop();
    this.anchor = { wallMs: this.now(), stamp: this.index < 0 ? this.first : this.frames[this.index].stamp };
    this.step();
  }

  stop() {
    if (this.timer !== null) this.clearTimer(this.timer);
    this.timer = null;
  }

  setSpeed(speed) {
    if (!(speed > 0)) throw new Error(`speed must be > 0, got ${speed}`);
    const at = this.position();
    this.speed = speed;
    if (!this.playing) return;
    this.stop();
    this.anchor = { wallMs: this.now(), stamp: at };
    this.step();
  }

  // Shows every frame that is due, then sleeps until the next one.
  step() {
    this.timer = null;
    const t = this.position();
    let shown = false;
    while (this.index + 1 < this.frames.length && this.frames[this.index + 1].stamp <= t + 1e-9) {
      this.index++;
      shown = true;
    }
    // Frames that fell due together (a slow tab, a high speed): only the newest is drawn.
    if (shown) this.onFrame(this.frames[this.index], this.index);
    if (this.index + 1 >= this.frames.length) {
      this.onEnd();
      return;
    }
    const waitMs = ((this.frames[this.index + 1].stamp - t) / this.speed) * 1000;
    this.timer = this.setTimer(() => this.step(), Math.max(0, waitMs));
  }
}
