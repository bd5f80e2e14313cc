// An intentd recording read back in the Node tests with @mcap/core (the independent reader) and
// fzstd: open it indexed, take one topic's messages, or the outputs two runs must agree on.
import { readFileSync } from "node:fs";
import { requireWeb } from "./web_modules.mjs";

const mcap = requireWeb("@mcap/core");
const { decompress } = requireWeb("fzstd");
export const decompressHandlers = { zstd: (d, size) => decompress(d, new Uint8Array(Number(size))) };

// The whole file through its summary (chunk indexes), as Rerun and Foxglove read it.
export async function openRecording(file) {
  const bytes = new Uint8Array(readFileSync(file));
  return mcap.McapIndexedReader.Initialize({
    readable: { size: async () => BigInt(bytes.length), read: async (o, s) => bytes.subarray(Number(o), Number(o + s)) },
    decompressHandlers,
  });
}

// One topic's messages in log-time order: {logTime, data}.
export async function topicMessages(file, topic) {
  const r = await openRecording(file);
  const out = [];
  for await (const m of r.readMessages({ topics: [topic] })) out.push({ logTime: m.logTime, data: m.data });
  return out;
}

// One JSON topic's messages, parsed.
export async function topicJson(file, topic) {
  return (await topicMessages(file, topic)).map((m) => JSON.parse(new TextDecoder().decode(m.data)));
}

// What a live session and its reprocess must agree on: each snapshot's tracks and agents
// (positions, posteriors, predicted paths) and goals.
export async function snapshotOutputs(file) {
  return (await topicJson(file, "/intent/snapshot")).map((s) => ({ tick: s.tick, stamp: s.stamp, agents: s.agents, tracks: s.tracks, goals: s.goals }));
}
