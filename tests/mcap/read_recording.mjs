// A recording made by the real intentd, read by @mcap/core (an independent MCAP reader): the
// summary, chunk indexes, message indexes and CRCs; message counts against the statistics; a
// Foxglove message decoded by protobufjs against the schema stored in the file. Then a recording
// killed with SIGKILL: readable up to its last chunk, repaired by intent-mcap, then indexed.
//
//   node read_recording.mjs INTENTD INTENT_MCAP WORK_DIR
import assert from "node:assert/strict";
import { readFileSync, mkdirSync, copyFileSync, rmSync } from "node:fs";
import { execFileSync } from "node:child_process";
import path from "node:path";
import { requireWeb } from "./web_modules.mjs";
import { startIntentd, sleep } from "./intentd_process.mjs";
import { assertPublishedFoxgloveSchema } from "./foxglove_schemas.mjs";

const mcap = requireWeb("@mcap/core");
const protobuf = requireWeb("protobufjs");
const descriptor = requireWeb("protobufjs/ext/descriptor");
const { decompress } = requireWeb("fzstd");

const [intentd, intentMcap, work] = process.argv.slice(2);
mkdirSync(work, { recursive: true });
const decompressHandlers = { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) };
let passed = 0;
const check = (name, fn) => Promise.resolve(fn()).then(() => (passed++, console.log(`ok ${name}`)));

function readable(bytes) {
  return {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
}

async function indexed(file) {
  const bytes = new Uint8Array(readFileSync(file));
  return mcap.McapIndexedReader.Initialize({ readable: readable(bytes), decompressHandlers });
}

// Every record front to back, CRCs checked (chunks and, where present, data and summary).
function streamed(file) {
  const reader = new mcap.McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(new Uint8Array(readFileSync(file)));
  const records = [];
  for (let r; (r = reader.nextRecord()); ) records.push(r);
  return { records, done: reader.done() };
}

const file = path.join(work, "session.mcap");
rmSync(file, { force: true });
const run = startIntentd(intentd, ["--duration", "3", "--record", file]);
await run.url;
const end = await run.exited;
assert.equal(end.code, 0, run.stderr());

await check("indexed reader: summary, chunk indexes, statistics", async () => {
  const r = await indexed(file);
  assert.ok(r.chunkIndexes.length >= 3, `3 s at <= 1 s per chunk: ${r.chunkIndexes.length} chunks`);
  for (const c of r.chunkIndexes) {
    assert.equal(c.compression, "zstd");
    assert.ok(c.messageEndTime - c.messageStartTime < 1_000_000_000n, "a chunk spans less than 1 s");
    assert.ok(c.messageIndexOffsets.size > 0);
  }
  const topics = [...r.channelsById.values()].map((c) => c.topic);
  for (const t of ["/tf", "/agents/people", "/agents/robots", "/agents/points", "/scene", "/log", "/intent/inputs", "/intent/snapshot", "/intent/site",
                   "/intent/commands", "/robots/commands"])
    assert.ok(topics.includes(t), `channel ${t}`);
  let n = 0;
  const perChannel = new Map();
  for await (const m of r.readMessages({ validateCrcs: true })) {
    n++;
    perChannel.set(m.channelId, (perChannel.get(m.channelId) ?? 0) + 1);
  }
  assert.equal(BigInt(n), r.statistics.messageCount);
  for (const [id, count] of r.statistics.channelMessageCounts) assert.equal(BigInt(perChannel.get(id) ?? 0), count);
  const inputs = [...r.channelsById.values()].find((c) => c.topic === "/intent/inputs");
  assert.ok(perChannel.get(inputs.id) >= 60, "about 30 input ticks per second");
});

await check("stream reader: every record, chunk/data/summary CRCs, message indexes", () => {
  const { records, done } = streamed(file);
  assert.ok(done, "the stream ends with the footer and magic");
  const ops = new Set(records.map((r) => r.type));
  for (const t of ["Header", "Schema", "Channel", "Message", "MessageIndex", "DataEnd", "ChunkIndex", "Statistics", "SummaryOffset", "Footer"])
    assert.ok(ops.has(t), `record ${t}`);
});

await check("protobufjs decodes foxglove messages with the schema in the file", async () => {
  const r = await indexed(file);
  const decoded = {};
  for (const topic of ["/tf", "/agents/people", "/scene", "/robots/commands"]) {
    const channel = [...r.channelsById.values()].find((c) => c.topic === topic);
    const schema = r.schemasById.get(channel.schemaId);
    assert.equal(schema.encoding, "protobuf");
    const root = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data));
    const type = root.lookupType(schema.name);
    for await (const m of r.readMessages({ topics: [topic] })) {
      decoded[topic] = type.toObject(type.decode(m.data), { defaults: true });
      // The demo robot's first commands may be a stop while it has no plan yet: take a moving one.
      if (topic !== "/robots/commands" || decoded[topic].entities[0].arrows.length) break;
    }
  }
  // Field names as the .proto spells them (protobufjs keeps a descriptor's names).
  assert.equal(decoded["/tf"].parent_frame_id, "tf#/");
  assert.equal(decoded["/tf"].child_frame_id, "world");
  assert.equal(decoded["/tf"].rotation.w, 1);
  assert.equal(decoded["/agents/people"].frame_id, "world");
  assert.ok(decoded["/agents/people"].poses.length >= 1, "people tracked");
  const ids = decoded["/scene"].entities.map((e) => e.id);
  assert.ok(ids.includes("floor") && ids.some((i) => i.startsWith("goal/")) && ids.some((i) => i.startsWith("camera/")));
  const command = decoded["/robots/commands"].entities[0];
  assert.equal(command.id, "command/youbot-1");
  assert.equal(command.frame_id, "world");
  assert.equal(command.arrows.length, 1, "the robot's command as an arrow");
  assert.ok(command.arrows[0].shaft_length > 0 && command.arrows[0].head_length > 0);
  assert.equal(Number(command.lifetime.seconds), 1);
});

await check("every foxglove.* schema in the file is Foxglove's published one, field by field", async () => {
  const r = await indexed(file);
  const names = [];
  let types = 0;
  for (const schema of r.schemasById.values()) {
    if (!schema.name.startsWith("foxglove.")) continue;
    types += assertPublishedFoxgloveSchema(schema);
    names.push(schema.name);
  }
  for (const n of ["foxglove.FrameTransform", "foxglove.PosesInFrame", "foxglove.PointCloud", "foxglove.SceneUpdate", "foxglove.Log"])
    assert.ok(names.includes(n), `schema ${n} in the recording`);
  assert.ok(types >= 20, `${types} message and enum types compared`);
});

const crashed = path.join(work, "crashed.mcap");
rmSync(crashed, { force: true });
await check("kill -9: readable up to the last chunk, repaired with a summary", async () => {
  const live = startIntentd(intentd, ["--record", crashed]);
  const liveUrl = await live.url;
  // 3.5 s of site time (35 inference ticks), however loaded the machine is.
  while ((await (await fetch(`${liveUrl}/v1/health`)).json()).tick < 35) await sleep(100);
  live.child.kill("SIGKILL");
  await live.exited;
  const { records, done } = streamed(crashed);
  assert.ok(!done, "no footer after a crash");
  const messages = records.filter((r) => r.type === "Message");
  // Chunks close every second of site time, so at least 2 of the 3.5 s are there.
  const inputs = records.find((r) => r.type === "Channel" && r.topic === "/intent/inputs");
  assert.ok(messages.filter((m) => m.channelId === inputs.id).length >= 60, `${messages.length} messages survived`);
  await assert.rejects(indexed(crashed), "no summary: the indexed reader refuses the file");
  const cut = path.join(work, "crashed-cut.mcap");
  copyFileSync(crashed, cut);
  execFileSync(intentMcap, ["repair", cut]);
  const r = await indexed(cut);
  let n = 0;
  for await (const _ of r.readMessages({ validateCrcs: true })) n++;
  assert.equal(n, messages.length, "every message that survived is in the repaired file");
  assert.equal(BigInt(n), r.statistics.messageCount);
});

await check("a full disk stops the recording with an error, never the pipeline", async () => {
  const p = startIntentd(intentd, ["--record", "/dev/full"]);
  const url = await p.url;
  await sleep(800);
  const a = await (await fetch(`${url}/v1/health`)).json();
  await sleep(800);
  const b = await (await fetch(`${url}/v1/health`)).json();
  assert.ok(b.tick > a.tick && a.tick > 0, `the pipeline ticks on (${a.tick} -> ${b.tick})`);
  assert.match(p.stderr(), /ERROR recording stopped: cannot write \/dev\/full: No space left on device/);
  p.child.kill("SIGTERM");
  assert.equal((await p.exited).code, 0);
});

await check("POST /v1/recordings starts and stops a recording (token), GET lists it", async () => {
  const dir = path.join(work, "recordings");
  rmSync(dir, { recursive: true, force: true });
  const p = startIntentd(intentd, ["--recordings-dir", dir], { INTENT_TOKEN: "secret" });
  const url = await p.url;
  const post = (body, token = "secret") =>
    fetch(`${url}/v1/recordings`, { method: "POST", body: JSON.stringify(body), headers: token ? { Authorization: `Bearer ${token}` } : {} });
  assert.equal((await post({ action: "start", name: "x" }, null)).status, 401);
  assert.equal((await post({ action: "start", name: "../escape" })).status, 400);
  assert.equal((await post({ action: "stop" })).status, 409);
  const started = await post({ action: "start", name: "session-1" });
  assert.equal(started.status, 200);
  assert.equal((await post({ action: "start", name: "session-2" })).status, 409, "one recording at a time");
  await sleep(2200);
  const listed = await (await fetch(`${url}/v1/recordings`)).json();
  assert.ok(listed.active.endsWith("session-1.mcap"));
  assert.deepEqual(listed.recordings.map((r) => r.name), ["session-1.mcap"]);
  assert.equal((await post({ action: "stop" })).status, 200);
  const r = await indexed(path.join(dir, "session-1.mcap"));
  assert.ok(r.chunkIndexes.length >= 2 && r.statistics.messageCount > 100n);
  p.child.kill("SIGTERM");
  assert.equal((await p.exited).code, 0);
});

console.log(`${passed} passed, 0 failed`);
