// The dashboard scenario, the same in every browser: against the real intentd on an ephemeral
// port, agents appear as data-agent-id elements, selecting one shows its goal bars and posterior
// plot, stage latencies fill in; a goal grid is drawn as a heat map; a recorded session replayed
// by intentd --replay plays in the page; the recordings panel lists it, replays it in the page
// itself (the live stream paused, speed changes, back to live) and Rerun's viewer opens it. No
// console error, no uncaught exception, no request leaves the machine. Screenshots go to `out`.
//
// A browser (chromium_driver.mjs, firefox_driver.mjs) is
//   {name, version, openPage(url) -> page, openWebGLPage(url) -> page | {unavailable: why},
//    offMachineAttempts() -> [request line], ownServiceHosts: [host], close()}
// where offMachineAttempts lists what the browser asked its refusing proxy for (every host but
// loopback goes there), and ownServiceHosts names the browser's own services allowed to try.
// and a page
//   {problems: [string], messages: [string], waitFor(fn, arg, timeoutMs), evaluate(fn, arg),
//    click(selector), dispatchClick(selector), select(selector, value), screenshot(file),
//    sleep(ms), close()}
// with problems collecting console errors, exceptions and off-machine requests (aborted).
import assert from "node:assert/strict";
import { readFileSync, rmSync } from "node:fs";
import path from "node:path";
import { requireWeb } from "../mcap/web_modules.mjs";
import { startIntentd } from "../mcap/intentd_process.mjs";

const RECORDING = "dashboard-session.mcap";
const RECORDED_SECONDS = 6;

// The recording's snapshots, read here with @mcap/core itself (not the page's code), to check
// that what the page shows during its replay is the recording's.
function recordedSnapshots(file) {
  const { McapStreamReader } = requireWeb("@mcap/core");
  const { decompress } = requireWeb("fzstd");
  const reader = new McapStreamReader({ decompressHandlers: { zstd: (d, n) => decompress(d, new Uint8Array(Number(n))) } });
  reader.append(readFileSync(file));
  const topics = new Map();
  const frames = [];
  for (let r; (r = reader.nextRecord()); ) {
    if (r.type === "Channel") topics.set(r.id, r.topic);
    if (r.type === "Message" && topics.get(r.channelId) === "/intent/snapshot") frames.push(JSON.parse(Buffer.from(r.data).toString()));
  }
  return frames;
}

// WS /v1/stream clients intentd counts (/metrics), waited for until it is `want`: the page's
// stream is paused during its replay.
async function waitForStreamClients(url, want, timeoutMs = 5000) {
  const deadline = Date.now() + timeoutMs;
  let n;
  do {
    const text = await (await fetch(`${url}/metrics`)).text();
    n = Number(text.match(/^intent_stream_clients (\d+)$/m)?.[1]);
    if (n === want) return;
    await new Promise((r) => setTimeout(r, 100));
  } while (Date.now() < deadline);
  assert.fail(`intentd counts ${n} stream clients, not ${want}`);
}

// What the page shows of a replay, read in one go: the replayed stamp, the page's clock (ms) and
// the agents drawn.
const replayState = () => ({
  stamp: Number(document.body.dataset.replayStamp),
  wallMs: performance.now(),
  ids: [...document.querySelectorAll("#floor [data-agent-id]")].map((e) => e.dataset.agentId).sort(),
});

export async function runDashboardScenario(browser, intentd, out) {
  const started = [];
  try {
    return await scenario(browser, out, (args, env) => {
      const p = startIntentd(intentd, args, env);
      started.push(p);
      return p;
    });
  } finally {
    for (const p of started) p.child.kill("SIGTERM"); // a failed check leaves its intentd running
  }
}

async function scenario(browser, out, intentd) {
  const results = [];
  const check = async (name, fn) => {
    const t0 = Date.now();
    await fn();
    const s = (Date.now() - t0) / 1000;
    results.push({ name, s });
    console.log(`ok ${name} (${s.toFixed(1)} s)`);
  };

  const live = intentd([], { INTENT_TOKEN: "dashboard-test" });
  const url = await live.url;
  await check("live: agents appear, selecting one shows its plot, no errors", async () => {
    const page = await browser.openPage(url);
    await page.waitFor(() => document.querySelectorAll("[data-agent-id]").length >= 3, null, 20000);
    const ids = await page.evaluate(() => [...document.querySelectorAll("[data-agent-id]")].map((e) => e.dataset.agentId));
    assert.ok(ids.includes("youbot-1"), `the robot is drawn: ${ids}`);
    // The demo robot's planner command, drawn as its own arrow (not the velocity it reached).
    await page.waitFor(() => /\d/.test(document.querySelector('[data-agent-id="youbot-1"] .command')?.dataset.command ?? ""), null, 10000);
    const person = ids.find((id) => id.startsWith("p"));
    await page.dispatchClick(`[data-agent-id="${person}"]`);
    await page.waitFor(() => !document.getElementById("selected").hidden, null, 5000);
    await page.waitFor(() => document.querySelectorAll("#posterior-plot polyline.series").length >= 3, null, 10000);
    await page.waitFor(() => document.querySelectorAll("#goal-bars .bar").length === 3, null, 5000);
    await page.waitFor(() => document.querySelectorAll("#latencies tbody tr").length >= 5, null, 10000);
    assert.equal(await page.evaluate(() => document.getElementById("selected-id").textContent), person);
    await page.screenshot(path.join(out, "dashboard.png"));
    assert.deepEqual(page.problems, []);
    await page.close();
  });
  await check("live: a grid of goals (PUT /v1/goals) is drawn as a posterior heat map", async () => {
    const grid = [];
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 3; j++) grid.push({ id: 100 + 3 * i + j, name: `grid ${i},${j}`, position: [1 + 2 * i, 1 + 2 * j], radius: 0.25 });
    const page = await browser.openPage(url);
    await page.waitFor(() => document.querySelectorAll("[data-agent-id]").length >= 3, null, 20000);
    const put = await fetch(`${url}/v1/goals`, { method: "PUT", body: JSON.stringify({ goals: grid }), headers: { Authorization: "Bearer dashboard-test" } });
    assert.equal(put.status, 200);
    await page.waitFor(() => document.querySelectorAll("#floor .goals.heat-map circle[data-mass]").length === 12, null, 15000);
    const masses = await page.evaluate(() => [...document.querySelectorAll("#floor .goals circle[data-mass]")].map((e) => Number(e.dataset.mass)));
    assert.ok(masses.reduce((a, b) => a + b, 0) > 0.9, `posterior mass on the grid: ${masses}`);
    await page.screenshot(path.join(out, "dashboard-goal-grid.png"));
    assert.deepEqual(page.problems, []);
    await page.close();
  });
  live.child.kill("SIGTERM");
  await live.exited;

  const recording = path.join(out, RECORDING);
  rmSync(recording, { force: true });
  const rec = intentd(["--duration", String(RECORDED_SECONDS), "--record", recording]);
  await rec.url;
  assert.equal((await rec.exited).code, 0, rec.stderr());
  const replay = intentd(["--replay", recording, "--speed", "0.5"]);
  const replayUrl = await replay.url;
  await check("intentd --replay: the recorded session plays in the dashboard", async () => {
    const page = await browser.openPage(replayUrl);
    await page.waitFor(() => document.querySelectorAll("[data-agent-id]").length >= 3, null, 20000);
    const t1 = await page.evaluate(() => document.getElementById("clock").textContent);
    await page.waitFor((t) => document.getElementById("clock").textContent !== t, t1, 5000);
    await page.screenshot(path.join(out, "dashboard-replay.png"));
    assert.deepEqual(page.problems, []);
    await page.close();
  });
  replay.child.kill("SIGTERM");
  await replay.exited;

  const server = intentd(["--recordings-dir", out]);
  const serverUrl = await server.url;
  await check("in-page replay: the page plays a recording itself, at 1× and 5×, then goes back to live", async () => {
    const frames = recordedSnapshots(recording);
    const page = await browser.openPage(serverUrl);
    await page.waitFor(() => document.querySelectorAll("[data-agent-id]").length >= 3 && document.body.dataset.mode === "live", null, 20000);
    await page.waitFor((n) => document.querySelector(`[data-recording="${n}"] button.replay`), RECORDING, 10000);
    await waitForStreamClients(serverUrl, 1);
    // A synthetic click: the panel moves while agents come and go, a click by position could miss.
    await page.dispatchClick(`[data-recording="${RECORDING}"] button.replay`);
    await page.waitFor(() => document.body.dataset.replayStamp && document.querySelectorAll("#floor [data-agent-id]").length >= 3, null, 20000);
    assert.match(await page.evaluate(() => document.getElementById("connection").textContent), /^replaying \d+ ticks$/);
    await waitForStreamClients(serverUrl, 0);

    // 1×: site time advances with the wall clock, and the agents drawn are the recorded ones.
    const a = await page.evaluate(replayState);
    await page.sleep(1500);
    const b = await page.evaluate(replayState);
    const rate1 = (b.stamp - a.stamp) / ((b.wallMs - a.wallMs) / 1000);
    assert.ok(rate1 > 0.5 && rate1 < 1.5, `1× replay advances ${rate1.toFixed(2)} site s per s (${a.stamp} → ${b.stamp})`);
    for (const s of [a, b]) {
      const frame = frames.find((f) => Math.abs(f.stamp - s.stamp) < 1e-9);
      assert.ok(frame, `the page shows recorded stamp ${s.stamp}`);
      assert.deepEqual(s.ids, frame.agents.map((x) => x.id).sort(), `agents at ${s.stamp}`);
    }
    const clock = await page.evaluate(() => document.getElementById("clock").textContent);
    assert.match(clock, /^replay t = \d+\.\d s of /);

    // 5×.
    await page.select("#replay-speed", "5");
    const c = await page.evaluate(replayState);
    await page.sleep(500);
    const d = await page.evaluate(replayState);
    const rate5 = (d.stamp - c.stamp) / ((d.wallMs - c.wallMs) / 1000);
    assert.ok(rate5 > 3 && rate5 < 7, `5× replay advances ${rate5.toFixed(2)} site s per s (${c.stamp} → ${d.stamp})`);

    // Selecting a replayed agent: its bars and its posterior history from the recording.
    const person = d.ids.find((id) => id.startsWith("p"));
    await page.dispatchClick(`#floor [data-agent-id="${person}"]`);
    await page.waitFor(() => document.querySelectorAll("#posterior-plot polyline.series").length >= 3 &&
                             Number(document.getElementById("posterior-plot").dataset.entries) >= 2, null, 5000);
    await page.waitFor(() => document.querySelectorAll("#latencies tbody tr").length >= 5, null, 5000);
    await page.screenshot(path.join(out, "dashboard-in-page-replay.png"));
    await page.waitFor(() => document.getElementById("connection").textContent.startsWith("replay ended"), null, 10000);
    assert.equal(await page.evaluate(() => Number(document.body.dataset.replayStamp)), frames.at(-1).stamp);

    // Back to live: the stream again, the replay controls gone.
    await page.click("#back-to-live");
    await page.waitFor(() => document.body.dataset.mode === "live" && document.getElementById("connection").textContent === "live" &&
                             document.getElementById("replay-bar").hidden, null, 10000);
    const l1 = await page.evaluate(() => document.getElementById("clock").textContent);
    assert.match(l1, /^t = /);
    await waitForStreamClients(serverUrl, 1);
    await page.waitFor((t) => document.getElementById("clock").textContent !== t, l1, 5000);
    assert.deepEqual(page.problems, []);
    await page.close();
  });
  await check("recordings: opened by the embedded Rerun viewer", async () => {
    const rerunUrl = `${serverUrl}/rerun.html?recording=${RECORDING}`;
    const viewer = await browser.openWebGLPage(rerunUrl);
    if (viewer.unavailable) {
      // No WebGL here: the page must say so plainly, without errors.
      const page = await browser.openPage(rerunUrl);
      await page.waitFor(() => document.body.dataset.viewer === "no-webgl", null, 20000);
      assert.match(await page.evaluate(() => document.getElementById("viewer-state").textContent), /needs WebGL 2/);
      assert.deepEqual(page.problems, []);
      await page.close();
      console.log(`note: Rerun's viewer not drawn: ${viewer.unavailable}; its page reports it`);
      return;
    }
    await viewer.waitFor(() => document.body.dataset.viewer === "started", null, 60000);
    // Rerun logs when it has read the whole source (at debug level, on the console).
    const deadline = Date.now() + 60000;
    const finished = new RegExp(`Data source .*${RECORDING.replace(".", "\\.")} has finished`);
    while (!viewer.messages.some((m) => finished.test(m)) && Date.now() < deadline) await viewer.sleep(250);
    assert.ok(viewer.messages.some((m) => finished.test(m)), "Rerun read the recording");
    await viewer.sleep(3000); // let it draw for the screenshot
    await viewer.screenshot(path.join(out, "rerun-viewer.png"));
    assert.deepEqual(viewer.problems, []);
    await viewer.close();
  });
  server.child.kill("SIGTERM");
  await server.exited;
  await check("nothing left the machine: the browser asked for no other host but its own services, all refused", () => {
    const attempts = browser.offMachineAttempts();
    const hosts = [...new Set(attempts.map((a) => new URL(a.startsWith("CONNECT") ? `https://${a.split(" ")[1]}` : a.split(" ")[1]).hostname))];
    if (hosts.length) console.log(`note: ${attempts.length} connections refused by the proxy, to ${hosts.join(", ")}`);
    assert.deepEqual(hosts.filter((h) => !browser.ownServiceHosts.includes(h)), [], attempts.join("\n"));
  });
  return results;
}
