// Replay and reprocess through the real intentd:
//   - a live session is recorded, with a goal change (PUT /v1/goals, token) half-way;
//   - --replay --speed 0 plays it back faster than real time and serves it over the same API;
//   - --reprocess, twice, with --record: the same recording gives the same outputs, and they
//     equal the live session's own (the pipeline is a function of its site and inputs: the
//     goal change is one of the recorded inputs, applied again at its tick, and arrival ticks
//     for posted detections are reproduced);
//   - the demo robot's commands are on /intent/commands, one per clock tick.
//
//   node replay.mjs INTENTD WORK_DIR
import assert from "node:assert/strict";
import { mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { snapshotOutputs, topicJson } from "./recording_file.mjs";
import { startIntentd, sleep } from "./intentd_process.mjs";

const [intentd, work] = process.argv.slice(2);
mkdirSync(work, { recursive: true });
let passed = 0;
const check = (name, fn) => Promise.resolve(fn()).then(() => (passed++, console.log(`ok ${name}`)));

async function runToEnd(args) {
  const p = startIntentd(intentd, args);
  await p.url;
  const e = await p.exited;
  assert.equal(e.code, 0, p.stderr());
  return p.stderr();
}

// How many recorded ticks were arrival ticks (between the clock's ticks, for posted data).
async function arrivalTicks(file) {
  return (await topicJson(file, "/intent/inputs")).filter((i) => i.on_clock === false).length;
}

// Two live sessions at once: a plain one (the replay's speed is measured on it), and one with a
// detector posting to cam-west now and then, so that it has arrival ticks (and clock ticks that
// took posts) for the reprocess to reproduce, and a goal change half-way.
const plain = path.join(work, "plain.mcap");
const live = path.join(work, "live.mcap");
rmSync(plain, { force: true });
rmSync(live, { force: true });
const newGoals = { goals: [{ id: 5, name: "north", position: [4, 5.5] }, { id: 6, name: "south", position: [4, 0.5] }] };
const plainRun = runToEnd(["--duration", "4", "--record", plain]);
{
  const token = "replay-token";
  const auth = { Authorization: `Bearer ${token}` };
  const p = startIntentd(intentd, ["--duration", "4", "--record", live], { INTENT_TOKEN: token });
  const url = await p.url;
  for (let i = 0; i < 40; i++) {
    await sleep(20 + ((i * 37) % 60));
    if (i === 20) {
      const put = await fetch(`${url}/v1/goals`, { method: "PUT", body: JSON.stringify(newGoals), headers: auth }).catch(() => null);
      if (!put) break;  // the run ended
      assert.equal(put.status, 200);
    }
    const r = await fetch(`${url}/v1/detections`, {
      method: "POST",
      headers: auth,
      body: JSON.stringify({ camera: "cam-west", stamp: 1000 + i, points: [[2.0 + 0.02 * i, 3.0]] }),
    }).catch(() => null);
    if (!r) break;  // the run ended
    assert.equal(r.status, 202);
  }
  const e = await p.exited;
  assert.equal(e.code, 0, p.stderr());
}
await plainRun;

await check("the goal change and the demo robot's commands are in the recording", async () => {
  const inputs = await topicJson(live, "/intent/inputs");
  const changes = inputs.filter((i) => i.goals);
  assert.equal(changes.length, 1, "one tick carries the new goal set");
  assert.deepEqual(changes[0].goals.map((g) => g.id), [5, 6]);
  const clock = inputs.filter((i) => i.on_clock !== false);
  const commands = await topicJson(live, "/intent/commands");
  assert.equal(commands.length, clock.length, "one command per clock tick for the demo's one robot");
  assert.ok(commands.every((c) => c.robot === "youbot-1" && c.source === "simulated" && c.plan === "cycle"));
  assert.deepEqual(commands.map((c) => c.stamp), clock.map((i) => i.stamp), "each with its clock tick's stamp");
  assert.ok(commands.some((c) => Math.hypot(...c.velocity) > 0.1), "commands that move the robot");
});

// Only that it runs free and reports its speed: the >= 50x goal is measured by
// tests/bench/replay_speed.sh, not asserted here (a timed test fails whenever the machine is busy).
await check("--replay --speed 0 plays every tick as fast as it can and reports its speed", async () => {
  const log = await runToEnd(["--replay", plain, "--speed", "0", "--exit-at-end"]);
  const m = log.match(/replay finished: (\d+) ticks, ([\d.]+) s of site time in ([\d.]+) s \((\d+)x real time\)/);
  assert.ok(m, log);
  assert.ok(Number(m[1]) >= 100, "every recorded tick played");
  assert.ok(Number(m[4]) > 1, `${m[4]}x real time: faster than the recording's own pace`);
});

await check("--replay serves the recorded session over the REST API", async () => {
  const p = startIntentd(intentd, ["--replay", live, "--speed", "1"]);
  const url = await p.url;
  await sleep(1500);
  const agents = await (await fetch(`${url}/v1/agents`)).json();
  assert.ok(agents.agents.length >= 1, "agents from the recording");
  const one = await (await fetch(`${url}/v1/agents/${encodeURIComponent(agents.agents[0].id)}`)).json();
  assert.ok(one.history.entries.length >= 2, "posterior history rebuilt");
  const site = await (await fetch(`${url}/v1/site`)).json();
  assert.equal(site.name, "demo-lab");
  p.child.kill("SIGTERM");
  assert.equal((await p.exited).code, 0);
});

await check("--reprocess is deterministic and reproduces the live outputs", async () => {
  const runs = [];
  for (const name of ["reprocess-1.mcap", "reprocess-2.mcap"]) {
    const f = path.join(work, name);
    rmSync(f, { force: true });
    await runToEnd(["--replay", live, "--reprocess", "--speed", "0", "--exit-at-end", "--record", f]);
    runs.push(await snapshotOutputs(f));
  }
  const original = await snapshotOutputs(live);
  assert.ok(original.length >= 30, `${original.length} snapshots recorded`);
  assert.ok((await arrivalTicks(live)) >= 10, "the live session had arrival ticks");
  assert.deepEqual(runs[0], runs[1], "two reprocessings of one recording agree");
  assert.ok(original.some((s) => s.goals[0].id === 1) && original.at(-1).goals[0].id === 5, "goals changed mid-way");
  assert.deepEqual(runs[0], original, "the reprocessed outputs are the live session's");
});

console.log(`${passed} passed, 0 failed`);
