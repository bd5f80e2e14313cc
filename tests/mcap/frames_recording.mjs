// A recording of the frames site (PETS09-S2L1 view 1's JPEGs through the background detector),
// read by @mcap/core: /camera/view-001/image carries the files' JPEG bytes as read, and
// /camera/view-001/calibration an approximate pinhole model, both decoded by protobufjs with the
// schemas stored in the file; the recording reprocesses without the frames. Skips (77) without the PETS frames or web/node_modules.
//
//   node frames_recording.mjs INTENTD WORK_DIR DATA_DIR
import assert from "node:assert/strict";
import { readFileSync, mkdirSync, rmSync, existsSync } from "node:fs";
import path from "node:path";
import { requireWeb, sourceDir } from "./web_modules.mjs";
import { startIntentd } from "./intentd_process.mjs";
import { openRecording } from "./recording_file.mjs";
import { assertPublishedFoxgloveSchema } from "./foxglove_schemas.mjs";

const [intentd, work, data] = process.argv.slice(2);
const img1 = path.join(data ?? "", "pets09_s2l1", "img1");
if (!data || !existsSync(path.join(img1, "000001.jpg"))) {
  console.log(`SKIP: no PETS09-S2L1 frames in ${img1}`);
  process.exit(77);
}
const protobuf = requireWeb("protobufjs");
const descriptor = requireWeb("protobufjs/ext/descriptor");

mkdirSync(work, { recursive: true });
const file = path.join(work, "frames.mcap");
rmSync(file, { force: true });
const site = path.join(sourceDir, "server/sites/pets09_s2l1_frames.json");
const run = startIntentd(intentd, ["--site", site, "--data", data, "--duration", "3", "--record", file]);
await run.url;
assert.equal((await run.exited).code, 0, run.stderr());

const r = await openRecording(file);
const decoded = {};
for (const topic of ["/camera/view-001/image", "/camera/view-001/calibration"]) {
  const channel = [...r.channelsById.values()].find((c) => c.topic === topic);
  assert.ok(channel, `channel ${topic}`);
  const schema = r.schemasById.get(channel.schemaId);
  assert.equal(schema.encoding, "protobuf");
  assertPublishedFoxgloveSchema(schema);  // the project's .proto is Foxglove's, field by field
  const type = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data)).lookupType(schema.name);
  decoded[topic] = [];
  for await (const m of r.readMessages({ topics: [topic], validateCrcs: true }))
    decoded[topic].push(type.toObject(type.decode(m.data), { defaults: true }));
}
const images = decoded["/camera/view-001/image"];
// 3 s at 7 fps, every frame recorded (record_every 1); a loaded machine may fall a little behind.
assert.ok(images.length >= 12 && images.length <= 22, `${images.length} images`);
const first = images[0];
assert.equal(first.format, "jpeg");
assert.equal(first.frame_id, "view-001");
// Site time 1/7 s at the first tick: frame 2 (frame k is fed at (k - 1) / 7 s, looped).
assert.deepEqual(Buffer.from(first.data), readFileSync(path.join(img1, "000002.jpg")), "the file's bytes as read");
assert.equal(first.data[0], 0xff);
assert.equal(first.data[1], 0xd8);
const calibrations = decoded["/camera/view-001/calibration"];
assert.equal(calibrations.length, images.length, "a calibration with every image");
const k = calibrations[0];
assert.equal(k.width, 768);
assert.equal(k.height, 576);
assert.equal(k.K.length, 9);
assert.ok(k.K[0] > 100 && k.K[4] > 100, `focal lengths in pixels: ${k.K[0]}, ${k.K[4]}`);
assert.ok(k.K[2] > 0 && k.K[2] < 768 && k.K[5] > 0 && k.K[5] < 576, "principal point inside the image");
// The recorded detections reprocess without the frames (a recording moved to another machine).
const again = startIntentd(intentd, ["--replay", file, "--reprocess", "--speed", "0", "--exit-at-end", "--data", "/nonexistent"]);
again.url.catch(() => {});  // it may finish before a client could connect
const done = await again.exited;
assert.equal(done.code, 0, again.stderr());
assert.match(again.stderr(), /replay finished/);
console.log(`ok frames recording: ${images.length} images, fx ${k.K[0].toFixed(1)} fy ${k.K[4].toFixed(1)} px`);
