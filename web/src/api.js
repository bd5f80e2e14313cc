// The server's REST and WebSocket endpoints, relative to the page's own origin (the dashboard
// is served by intentd itself, so no address is configured and nothing leaves the machine).

export async function getJson(path) {
  const r = await fetch(path, { cache: "no-store" });
  if (!r.ok) throw new Error(`${path}: HTTP ${r.status}`);
  return r.json();
}

export async function getText(path) {
  const r = await fetch(path, { cache: "no-store" });
  if (!r.ok) throw new Error(`${path}: HTTP ${r.status}`);
  return r.text();
}

export async function getBytes(path) {
  const r = await fetch(path, { cache: "no-store" });
  if (!r.ok) throw new Error(`${path}: HTTP ${r.status}`);
  return new Uint8Array(await r.arrayBuffer());
}

// Calls onTick with every tick message of WS /v1/stream; reconnects after a drop (a restart of
// intentd, a replay that was restarted). onState gets "live" | "down" | "paused". pause() closes
// the socket (no reconnection, no ticks: a replay in the page has the screen), resume() opens it.
export function openStream(onTick, onState) {
  let retryMs = 500;
  let ws = null;
  let retry = null;
  const connect = () => {
    retry = null;
    const socket = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/v1/stream`);
    ws = socket;
    socket.onopen = () => {
      retryMs = 500;
      onState("live");
    };
    socket.onmessage = (e) => {
      const msg = JSON.parse(e.data);
      if (msg.type === "tick" && ws === socket) onTick(msg);
    };
    socket.onclose = () => {
      if (ws !== socket) return; // closed by pause()
      onState("down");
      retry = setTimeout(connect, retryMs);
      retryMs = Math.min(5000, retryMs * 2);
    };
  };
  connect();
  return {
    pause() {
      clearTimeout(retry);
      retry = null;
      const socket = ws;
      ws = null;
      socket?.close();
      onState("paused");
    },
    resume() {
      if (ws || retry) return;
      retryMs = 500;
      connect();
    },
  };
}

// Stage latencies from /metrics (Prometheus text): {stage: {last, mean, max}}.
export function parseStageLatencies(text) {
  const out = {};
  const re = /^intent_stage_latency_ms\{stage="([^"]+)",stat="([^"]+)"\} ([0-9.eE+-]+)$/gm;
  for (let m; (m = re.exec(text)); ) (out[m[1]] ??= {})[m[2]] = Number(m[3]);
  return out;
}
