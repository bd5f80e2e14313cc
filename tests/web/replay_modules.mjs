// The in-page replay's modules in Node, without a browser: ReplayPlayer's schedule on an injected
// clock, agentHistoryAt on frames made here, and readRecording on a recording the real intentd
// writes (whole, cut short, not MCAP at all). Counts are checked against @mcap/core's indexed
// reader, which the page does not use.
//
//   node replay_modules.mjs INTENTD OUT_DIR
import assert from "node:assert/strict";
import { mkdirSync, readFileSync, rmSync } from "node:fs";
import path from "node:path";
import { requireWeb, sourceDir } from "../mcap/web_modules.mjs";
import { startIntentd } from "../mcap/intentd_process.mjs";

const { McapIndexedReader } = requireWeb("@mcap/core");
const { decompress } = requireWeb("fzstd");
const web = (m) => import(path.join(sourceDir, "web/src", m));
const { ReplayPlayer } = await web("replay_player.js");
const { agentHistoryAt } = await web("replay_history.js");
const { readRecording, SNAPSHOT_TOPIC } = await web("recording_reader.js");

const [intentd, out] = process.argv.slice(2);
mkdirSync(out, { recursive: true });
let passed = 0;
const check = async (name, fn) => {
  await fn();
  passed++;
  console.log(`ok ${name}`);
};

// A clock and timers under the test's control.
function fakeTime() {
  let now = 0;
  let timers = [];
  let next = 1;
  return {
    now: () => now,
    setTimer: (fn, ms) => (timers.push({ id: next, at: now + ms, fn }), next++),
    clearTimer: (id) => (timers = timers.filter((t) => t.id !== id)),
    advance(ms) {
      const end = now + ms;
      for (;;) {
        timers.sort((a, b) => a.at - b.at);
        if (!timers.length || timers[0].at > end) break;
        const t = timers.shift();
        now = t.at;
        t.fn();
      }
      now = end;
    },
  };
}

const tenFrames = () => Array.from({ length: 10 }, (_, k) => ({ stamp: 0.1 * (k + 1), tick: k + 1 }));

await check("player: 1× shows each frame at its stamp, a speed change keeps the position", () => {
  const time = fakeTime();
  const shown = [];
  let ended = 0;
  const player = new ReplayPlayer(tenFrames(), { ...time, onFrame: (f) => shown.push(f.tick), onEnd: () => ended++ });
  player.play();
  assert.deepEqual(shown, [1]); // the first frame at once
  time.advance(350);            // site time 0.45
  assert.deepEqual(shown, [1, 2, 3, 4]);
  assert.ok(Math.abs(player.position() - 0.45) < 1e-9, `position ${player.position()}`);
  player.setSpeed(2);
  assert.ok(Math.abs(player.position() - 0.45) < 1e-9, "no jump on a speed change");
  time.advance(100);            // 0.2 s of site time at 2×: 0.65
  assert.deepEqual(shown, [1, 2, 3, 4, 5, 6]);
  time.advance(10000);
  assert.deepEqual(shown, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
  assert.equal(ended, 1);
  assert.equal(player.playing, false);
  assert.ok(Math.abs(player.position() - 1.0) < 1e-9, "stays on the last frame");
});

await check("player: frames due together are drawn once, the newest; stop() stops", () => {
  const time = fakeTime();
  const shown = [];
  const player = new ReplayPlayer(tenFrames(), { ...time, speed: 10, onFrame: (f) => shown.push(f.tick) });
  player.play();
  time.advance(25); // 0.25 s of site time at 10×: the timer wakes for each frame as it falls due
  assert.deepEqual(shown, [1, 2, 3]);
  player.stop();
  time.advance(10000);
  assert.deepEqual(shown, [1, 2, 3], "nothing after stop()");
  // A tab that slept: the clock runs 0.45 s past the start before the timer fires once.
  const late = fakeTime();
  const jumped = [];
  let wake = null;
  const sleepy = new ReplayPlayer(tenFrames(), { ...late, onFrame: (f) => jumped.push(f.tick), setTimer: (fn) => (wake = fn, 1), clearTimer() {} });
  sleepy.play();
  late.advance(450);
  wake();
  assert.deepEqual(jumped, [1, 5]);
});

await check("player: bad arguments are errors that name them", () => {
  assert.throws(() => new ReplayPlayer([], { onFrame() {} }), /nothing to replay/);
  assert.throws(() => new ReplayPlayer(tenFrames(), { onFrame() {}, speed: 0 }), /speed must be > 0, got 0/);
  const player = new ReplayPlayer(tenFrames(), { ...fakeTime(), onFrame() {} });
  assert.throws(() => player.setSpeed(-1), /speed must be > 0, got -1/);
});

await check("history: the agent's posteriors over the frames that have it, oldest first, at most `length`", () => {
  const agent = (id, pA) => ({ id, kind: "person", goals: [{ id: 7, p: pA }, { id: 9, p: 1 - pA }], most_likely_goal: 7 });
  const frames = [
    { stamp: 1, agents: [agent("a", 0.1)] },
    { stamp: 2, agents: [agent("b", 0.5)] },                 // a absent: its history restarts after
    { stamp: 3, agents: [agent("a", 0.2), agent("b", 0.6)] },
    { stamp: 4, agents: [agent("a", 0.3)] },
    { stamp: 5, agents: [agent("a", 0.4)] },
  ];
  const d = agentHistoryAt(frames, 4, "a", 50);
  assert.equal(d.id, "a");
  assert.equal(d.stamp, 5);
  assert.deepEqual(d.history.goal_ids, [7, 9]);
  assert.deepEqual(d.history.entries.map((e) => e.stamp), [3, 4, 5]);
  assert.deepEqual(d.history.entries.map((e) => e.p[0]), [0.2, 0.3, 0.4]);
  assert.deepEqual(agentHistoryAt(frames, 4, "a", 2).history.entries.map((e) => e.stamp), [4, 5]);
  assert.equal(agentHistoryAt(frames, 4, "b"), null, "not in that frame");
});

const recording = path.join(out, "replay-modules.mcap");
rmSync(recording, { force: true });
const rec = startIntentd(intentd, ["--duration", "2", "--record", recording]);
await rec.url;
assert.equal((await rec.exited).code, 0, rec.stderr());
const bytes = new Uint8Array(readFileSync(recording));

async function snapshotCount(data) {
  const readable = { size: async () => BigInt(data.length), read: async (o, n) => data.subarray(Number(o), Number(o + n)) };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers: { zstd: (d, n) => decompress(d, new Uint8Array(Number(n))) } });
  const channel = [...reader.channelsById.values()].find((c) => c.topic === SNAPSHOT_TOPIC);
  return Number(reader.statistics.channelMessageCounts.get(channel.id));
}

await check("reader: a recording by intentd, every snapshot in stamp order with the stream's shape", async () => {
  const r = readRecording(bytes);
  assert.equal(r.complete, true);
  assert.equal(r.site.name, "demo-lab");
  assert.equal(r.frames.length, await snapshotCount(bytes));
  assert.ok(r.frames.length >= 15, `${r.frames.length} snapshots in 2 s at 10 Hz`);
  for (let k = 1; k < r.frames.length; k++) assert.ok(r.frames[k].stamp > r.frames[k - 1].stamp);
  for (const f of r.frames) {
    assert.equal(f.type, "tick");
    for (const key of ["tick", "agents", "tracks", "cameras", "goals", "latencies"]) assert.ok(key in f, key);
  }
  assert.ok(r.frames.at(-1).agents.length >= 3);
});

await check("reader: a file cut short plays up to its last whole chunk; not MCAP is an error", () => {
  const whole = readRecording(bytes).frames.length;
  const cut = readRecording(bytes.subarray(0, Math.floor(bytes.length * 0.6)));
  assert.equal(cut.complete, false);
  assert.ok(cut.frames.length > 0 && cut.frames.length < whole, `${cut.frames.length} of ${whole}`);
  assert.throws(() => readRecording(new TextEncoder().encode("<html>not a recording</html>")), /magic/i);
  assert.throws(() => readRecording(bytes.subarray(0, 8)), /no \/intent\/snapshot messages/);
});

console.log(`${passed} passed, 0 failed`);
