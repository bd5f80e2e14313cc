// GET /v1/recordings as a list: each recording with its size, a button that replays it in this
// page (onReplay(name)), a link to open it in the embedded Rerun viewer and one to download it
// (for Foxglove, or `intentd --replay`). `replaying` names the recording the page is playing.
import { getJson } from "./api.js";

export async function renderRecordings(list, { onReplay, replaying = null }) {
  let data;
  try {
    data = await getJson("/v1/recordings");
  } catch {
    list.replaceChildren(Object.assign(document.createElement("li"), { textContent: "no recordings (replay)" }));
    return;
  }
  list.replaceChildren();
  for (const r of data.recordings) {
    const li = document.createElement("li");
    li.dataset.recording = r.name;
    const active = data.active && data.active.endsWith(`/${r.name}`);
    const notes = [`${(r.bytes / 1e6).toFixed(1)} MB`, active && "recording", r.name === replaying && "replaying"].filter(Boolean);
    li.append(`${r.name} (${notes.join(", ")}) `);
    const replay = Object.assign(document.createElement("button"), { type: "button", className: "replay", textContent: "replay" });
    replay.addEventListener("click", () => onReplay(r.name));
    const rerun = Object.assign(document.createElement("a"), { href: `rerun.html?recording=${encodeURIComponent(r.name)}`, textContent: "Rerun" });
    const file = Object.assign(document.createElement("a"), { href: `/v1/recordings/${encodeURIComponent(r.name)}`, textContent: "download", download: r.name });
    li.append(replay, " · ", rerun, " · ", file);
    list.appendChild(li);
  }
  if (!data.recordings.length)
    list.append(Object.assign(document.createElement("li"), { textContent: data.directory ? `none yet in ${data.directory}` : "none (a replay)" }));
}
