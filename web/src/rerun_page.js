// A recording (GET /v1/recordings/{name}) in Rerun's web viewer, served from web/node_modules
// by intentd itself: ?recording=NAME.mcap. The viewer draws with WebGPU or WebGL 2; where the
// browser has neither (headless Firefox, WebGL switched off) the page says so instead of
// failing with the viewer's own exception.
import { WebViewer } from "@rerun-io/web-viewer";

const name = new URLSearchParams(location.search).get("recording");
const state = document.getElementById("viewer-state");
document.getElementById("recording-name").textContent = name ?? "(no recording given)";

function fail(text, kind) {
  state.textContent = text;
  state.className = "status down";
  document.body.dataset.viewer = kind;
}

const canDraw = "gpu" in navigator || document.createElement("canvas").getContext("webgl2") !== null;
if (!canDraw) {
  fail("Rerun's viewer needs WebGL 2 or WebGPU, which this browser does not offer (download the recording instead)", "no-webgl");
} else {
  const viewer = new WebViewer();
  const source = name ? new URL(`/v1/recordings/${encodeURIComponent(name)}`, location.href).href : undefined;
  try {
    await viewer.start(source, document.getElementById("viewer"), { width: "100%", height: "100%", hide_welcome_screen: true });
    state.textContent = "viewer running";
    state.className = "status live";
    document.body.dataset.viewer = "started";
  } catch (e) {
    fail(`Rerun's viewer could not start: ${e.message ?? e}`, "failed");
  }
}
