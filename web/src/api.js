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

// Calls onTick with every tick message of WS /v1/stream; reconnects after a drop (a restart of
// intentd, a replay that was restarted). onState gets "live" | "down".
export function openStream(onTick, onState) {
  let retryMs = 500;
  const connect = () => {
    const ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/v1/stream`);
    ws.onopen = () => {
      retryMs = 500;
      onState("live");
    };
    ws.onmessage = (e) => {
      const msg = JSON.parse(e.data);
      if (msg.type === "tick") onTick(msg);
    };
    ws.onclose = () => {
      onState("down");
      setTimeout(connect, retryMs);
      retryMs = Math.min(5000, retryMs * 2);
    };
  };
  connect();
}

// Stage latencies from /metrics (Prometheus text): {stage: {last, mean, max}}.
export function parseStageLatencies(text) {
  const out = {};
  const re = /^intent_stage_latency_ms\{stage="([^"]+)",stat="([^"]+)"\} ([0-9.eE+-]+)$/gm;
  for (let m; (m = re.exec(text)); ) (out[m[1]] ??= {})[m[2]] = Number(m[3]);
  return out;
}
