// A recording read in the page: the bytes of GET /v1/recordings/{name}, parsed by @mcap/core's
// stream reader (zstd chunks through fzstd), CRCs checked. Only the project's JSON channels are
// kept: the site document and every inference tick's snapshot, which has the shape of a
// WS /v1/stream tick (server/recording/session_record.h), so the page draws it unchanged.
// The stream reader, not the indexed one, so that the active recording (served as far as it has
// been written, no summary yet) plays up to its last whole chunk.
import { McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";

export const SITE_TOPIC = "/intent/site";
export const SNAPSHOT_TOPIC = "/intent/snapshot";

// bytes: Uint8Array of an MCAP file. Returns {site, frames, complete}: the recorded site document
// (null when absent), the snapshots in stamp order, each with type "tick" as the stream sends it,
// and whether the file ended properly (false for a recording still being written or cut short).
// Throws an Error naming the problem for a file that is not MCAP or has no snapshot.
export function readRecording(bytes) {
  const reader = new McapStreamReader({
    decompressHandlers: { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) },
  });
  reader.append(bytes);
  const topics = new Map(); // channel id -> topic
  const text = new TextDecoder();
  let site = null;
  const frames = [];
  for (let record; (record = reader.nextRecord()); ) {
    if (record.type === "Channel") topics.set(record.id, record.topic);
    if (record.type !== "Message") continue;
    const topic = topics.get(record.channelId);
    if (topic === SITE_TOPIC) site = JSON.parse(text.decode(record.data));
    else if (topic === SNAPSHOT_TOPIC) frames.push({ ...JSON.parse(text.decode(record.data)), type: "tick" });
  }
  if (!frames.length) throw new Error(`no ${SNAPSHOT_TOPIC} messages in the recording`);
  frames.sort((a, b) => a.stamp - b.stamp); // stable: equal stamps keep their file order
  return { site, frames, complete: reader.done() };
}
