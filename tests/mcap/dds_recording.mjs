// A DDS session recorded and reprocessed, with real processes on loopback: intentd on the PETS
// DDS site, two intent-camera nodes publishing beliefs, an intent-youbot-sim robot publishing
// its pose and following intentd's commands; a robot goal and a goal-set change (PUT /v1/goals,
// token) made while recording. Then:
//   - the live file holds the DDS beliefs, the robot's poses and the goal change as tick inputs,
//     and the fleet's commands on /intent/commands (and as arrows on /robots/commands);
//   - --reprocess, twice, gives identical outputs, equal to the live session's: everything the
//     pipeline took from DDS and the API was recorded and is fed back at its tick.
//
//   node dds_recording.mjs BIN_DIR WORK_DIR DATA_DIR
// Exit 77 (skip) without web/node_modules, without the PETS09-S2L1 data, or when DDS cannot start.
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { mkdirSync, rmSync, existsSync } from "node:fs";
import path from "node:path";
import { sourceDir } from "./web_modules.mjs";
import { snapshotOutputs, topicJson, topicMessages } from "./recording_file.mjs";
import { startIntentd, sleep } from "./intentd_process.mjs";

const [bin, work, data] = process.argv.slice(2);
const pets = path.join(data, "pets09_s2l1");
if (!existsSync(pets)) {
  console.log(`SKIP: no PETS09-S2L1 data in ${data}`);
  process.exit(77);
}
mkdirSync(work, { recursive: true });
const env = {
  CYCLONEDDS_URI: "file://" + path.join(sourceDir, "tests/dds/cyclonedds-loopback.xml"),
  INTENT_TOKEN: "dds-record-token",
};
const site = path.join(sourceDir, "server/sites/pets09_s2l1_dds.json");
const intentd = path.join(bin, "intentd");
const children = [];
const started = (p) => (children.push(p.child ?? p), p);
process.on("exit", () => children.forEach((c) => c.exitCode === null && c.kill("SIGTERM")));
let passed = 0;
const check = (name, fn) => Promise.resolve(fn()).then(() => (passed++, console.log(`ok ${name}`)));

const live = path.join(work, "dds-live.mcap");
rmSync(live, { force: true });
const d = started(startIntentd(intentd, ["--site", site, "--data", data, "--record", live, "--log-level", "info"], env));
let url;
try {
  url = await d.url;
} catch (e) {
  if (/dds_create_participant/.test(d.stderr())) {
    console.log("SKIP: DDS cannot start here: " + d.stderr().trim());
    process.exit(77);
  }
  throw e;
}
const spawnNode = (name, args) => started(spawn(path.join(bin, name), args, { stdio: "ignore", env: { ...process.env, ...env } }));
spawnNode("intent-camera", ["--pets", pets, "--view", "1", "--speed", "1"]);
spawnNode("intent-camera", ["--pets", pets, "--view", "3", "--speed", "1"]);
spawnNode("intent-youbot-sim", ["--name", "youbot_1", "--x", "-5", "--y", "-5"]);

const get = async (p) => (await fetch(url + p)).json();
const call = (method, p, body) =>
  fetch(url + p, { method, body: JSON.stringify(body), headers: { Authorization: `Bearer ${env.INTENT_TOKEN}` } });
const until = async (what, pred, seconds) => {
  const end = Date.now() + seconds * 1000;
  while (Date.now() < end) {
    if (await pred()) return;
    await sleep(100);
  }
  throw new Error(`timed out waiting for ${what}`);
};
await until("the robot's pose", async () => (await get("/v1/robots/youbot_1")).connected, 10);
await until("both camera nodes", async () => (await get("/v1/cameras")).cameras.filter((c) => c.status === "live").length >= 2, 10);
assert.equal((await call("POST", "/v1/robots/youbot_1/goal", { position: [-3, -5] })).status, 202);
await sleep(2000);
const goals = { goals: [{ id: 11, name: "west", position: [-15, -5] }, { id: 12, name: "east", position: [5, 0] }] };
assert.equal((await call("PUT", "/v1/goals", goals)).status, 200);
await sleep(2000);
d.child.kill("SIGTERM");
assert.equal((await d.exited).code, 0, d.stderr());

await check("the live recording holds the DDS inputs, the goal change and the bridge's commands", async () => {
  const inputs = await topicJson(live, "/intent/inputs");
  const beliefs = inputs.flatMap((i) => i.beliefs ?? []);
  const poses = inputs.flatMap((i) => i.robot_poses ?? []);
  const changes = inputs.filter((i) => i.goals);
  assert.ok(beliefs.length >= 20, `${beliefs.length} beliefs recorded`);
  assert.deepEqual([...new Set(beliefs.map((b) => b.camera_id))].sort(), ["view-001", "view-003"]);
  assert.ok(beliefs.some((b) => b.components.length > 0), "beliefs with people in them");
  assert.ok(poses.length >= 20 && poses.every((p) => p.robot === "youbot_1"), `${poses.length} robot poses`);
  assert.equal(changes.length, 1, "one goal change, on one tick");
  assert.deepEqual(changes[0].goals.map((g) => g.name), ["west", "east"]);

  const all = await topicJson(live, "/intent/commands");
  assert.ok(all.every((c) => c.source === "dds"));
  assert.deepEqual([...new Set(all.map((c) => c.robot))].sort(), ["youbot_1", "youbot_2"], "the site's two DDS robots");
  const commands = all.filter((c) => c.robot === "youbot_1");
  // One a clock tick: the PETS09 DDS site ticks at 7 Hz (tracking_hz), about 4 s of them.
  assert.ok(commands.length >= 20, `${commands.length} commands (7 Hz for about 4 s)`);
  const driving = commands.filter((c) => c.plan === "single" && Math.hypot(...c.velocity) > 0.05);
  assert.ok(driving.length >= 5, "commands that drive the robot to its goal");
  assert.deepEqual(driving[0].goal, [-3, -5]);
  assert.equal(commands.at(-1).plan, "stop", "intentd's clean stop sends, and records, a last zero command");
  assert.equal((await topicMessages(live, "/robots/commands")).length, all.length, "an arrow per command");
});

await check("--reprocess twice equals itself and the live session", async () => {
  const runs = [];
  for (const name of ["dds-reprocess-1.mcap", "dds-reprocess-2.mcap"]) {
    const f = path.join(work, name);
    rmSync(f, { force: true });
    const p = started(startIntentd(intentd, ["--replay", live, "--reprocess", "--speed", "0", "--exit-at-end", "--data", data, "--record", f], env));
    await p.url;
    assert.equal((await p.exited).code, 0, p.stderr());
    assert.match(p.stderr(), /DDS not started for a replay/);
    runs.push(await snapshotOutputs(f));
  }
  const original = await snapshotOutputs(live);
  assert.ok(original.length >= 10, `${original.length} inference ticks`);
  assert.ok(original.some((s) => s.agents.some((a) => a.id === "youbot_1")), "the DDS robot is an agent");
  assert.ok(original.some((s) => s.tracks.length > 0), "people tracked from the camera nodes");
  assert.ok(original.at(-1).goals.some((g) => g.name === "west"), "the new goals by the end");
  assert.deepEqual(runs[0], runs[1], "two reprocessings agree");
  assert.deepEqual(runs[0], original, "the reprocess is the live session");
});

console.log(`${passed} passed, 0 failed`);
process.exit(0);  // the camera nodes and the robot run until killed (the exit handler does it)
