// A recording (GET /v1/recordings/{name}) in Rerun's web viewer, served from web/node_modules
// by intentd itself: ?recording=NAME.mcap.
import { WebViewer } from "@rerun-io/web-viewer";

const name = new URLSearchParams(location.search).get("recording");
const state = document.getElementById("viewer-state");
document.getElementById("recording-name").textContent = name ?? "(no recording given)";
const viewer = new WebViewer();
const source = name ? new URL(`/v1/recordings/${encodeURIComponent(name)}`, location.href).href : undefined;
await viewer.start(source, document.getElementById("viewer"), { width: "100%", height: "100%", hide_welcome_screen: true });
state.textContent = "viewer running";
state.className = "status live";
document.body.dataset.viewer = "started";
