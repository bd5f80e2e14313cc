// GET /v1/recordings as a list: each recording with its size, a link to open it in the
// embedded Rerun viewer and one to download it (for Foxglove, or `intentd --replay`).
import { getJson } from "./api.js";

export async function renderRecordings(list) {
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
    li.append(`${r.name} (${(r.bytes / 1e6).toFixed(1)} MB${active ? ", recording" : ""}) `);
    const rerun = Object.assign(document.createElement("a"), { href: `rerun.html?recording=${encodeURIComponent(r.name)}`, textContent: "Rerun" });
    const file = Object.assign(document.createElement("a"), { href: `/v1/recordings/${encodeURIComponent(r.name)}`, textContent: "download", download: r.name });
    li.append(rerun, " · ", file);
    list.appendChild(li);
  }
  if (!data.recordings.length)
    list.append(Object.assign(document.createElement("li"), { textContent: data.directory ? `none yet in ${data.directory}` : "none (a replay)" }));
}
