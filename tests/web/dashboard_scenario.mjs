// The dashboard in Debian's Chromium (playwright-core, headless) against the real intentd on an
// ephemeral port: agents appear as data-agent-id elements, selecting one shows its goal bars and
// posterior plot, stage latencies fill in, no console errors, no request leaves the machine; then
// a recorded session replayed by intentd --replay plays in the same page. Screenshots go to OUT_DIR.
//
//   node dashboard.mjs INTENTD OUT_DIR
import assert from "node:assert/strict";
import { existsSync, mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { requireWeb } from "../mcap/web_modules.mjs";
import { startIntentd } from "../mcap/intentd_process.mjs";

const CHROMIUM = "/usr/bin/chromium";
const { chromium } = requireWeb("playwright-core");
if (!existsSync(CHROMIUM)) {
  console.log(`SKIP: ${CHROMIUM} is not installed`);
  process.exit(77);
}
const [intentd, out] = process.argv.slice(2);
mkdirSync(out, { recursive: true });
let passed = 0;
const check = (name, fn) => Promise.resolve(fn()).then(() => (passed++, console.log(`ok ${name}`)));

const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
  // SwiftShader: Rerun's viewer renders with WebGL on the CPU (no GPU here).
  args: ["--no-sandbox", "--disable-background-networking", "--disable-component-update", "--no-first-run",
         "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
});

// A page that records console errors, uncaught exceptions and any request to another host.
async function openPage(url) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const problems = [];
  const messages = [];
  page.on("console", (m) => {
    messages.push(m.text());
    if (m.type() === "error") problems.push(`console: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`exception: ${e.message}`));
  const origin = new URL(url).host;
  await page.route("**/*", (route) => {
    const u = new URL(route.request().url());
    if (u.host !== origin && u.protocol !== "data:") {
      problems.push(`off-machine request: ${u.href}`);
      return route.abort();
    }
    return route.continue();
  });
  await page.goto(url);
  return { page, problems, messages };
}

try {
  const live = startIntentd(intentd, [], { INTENT_TOKEN: "dashboard-test" });
  const url = await live.url;
  await check("live: agents appear, selecting one shows its plot, no errors", async () => {
    const { page, problems } = await openPage(url);
    await page.waitForFunction(() => document.querySelectorAll("[data-agent-id]").length >= 3, null, { timeout: 20000 });
    const ids = await page.$$eval("[data-agent-id]", (els) => els.map((e) => e.dataset.agentId));
    assert.ok(ids.includes("youbot-1"), `the robot is drawn: ${ids}`);
    const person = ids.find((id) => id.startsWith("p"));
    await page.locator(`[data-agent-id="${person}"]`).dispatchEvent("click");
    await page.waitForSelector("#selected:not([hidden])");
    await page.waitForFunction(() => document.querySelectorAll("#posterior-plot polyline.series").length >= 3, null, { timeout: 10000 });
    await page.waitForFunction(() => document.querySelectorAll("#goal-bars .bar").length === 3);
    await page.waitForFunction(() => document.querySelectorAll("#latencies tbody tr").length >= 5, null, { timeout: 10000 });
    assert.equal(await page.textContent("#selected-id"), person);
    await page.screenshot({ path: path.join(out, "dashboard.png") });
    assert.deepEqual(problems, []);
    await page.close();
  });
  await check("live: a grid of goals (PUT /v1/goals) is drawn as a posterior heat map", async () => {
    const grid = [];
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 3; j++) grid.push({ id: 100 + 3 * i + j, name: `grid ${i},${j}`, position: [1 + 2 * i, 1 + 2 * j], radius: 0.25 });
    const { page, problems } = await openPage(url);
    await page.waitForFunction(() => document.querySelectorAll("[data-agent-id]").length >= 3, null, { timeout: 20000 });
    const put = await fetch(`${url}/v1/goals`, { method: "PUT", body: JSON.stringify({ goals: grid }), headers: { Authorization: "Bearer dashboard-test" } });
    assert.equal(put.status, 200);
    await page.waitForFunction(() => document.querySelectorAll("#floor .goals.heat-map circle[data-mass]").length === 12, null, { timeout: 15000 });
    const masses = await page.$$eval("#floor .goals circle[data-mass]", (els) => els.map((e) => Number(e.dataset.mass)));
    assert.ok(masses.reduce((a, b) => a + b, 0) > 0.9, `posterior mass on the grid: ${masses}`);
    await page.screenshot({ path: path.join(out, "dashboard-goal-grid.png") });
    assert.deepEqual(problems, []);
    await page.close();
  });
  const recording = path.join(out, "dashboard-session.mcap");
  rmSync(recording, { force: true });
  live.child.kill("SIGTERM");
  await live.exited;

  const rec = startIntentd(intentd, ["--duration", "3", "--record", recording]);
  await rec.url;
  await rec.exited;
  const replay = startIntentd(intentd, ["--replay", recording, "--speed", "0.5"]);
  const replayUrl = await replay.url;
  await check("replay: the recorded session plays in the dashboard", async () => {
    const { page, problems } = await openPage(replayUrl);
    await page.waitForFunction(() => document.querySelectorAll("[data-agent-id]").length >= 3, null, { timeout: 20000 });
    const t1 = await page.textContent("#clock");
    await page.waitForFunction((t) => document.getElementById("clock").textContent !== t, t1, { timeout: 5000 });
    await page.screenshot({ path: path.join(out, "dashboard-replay.png") });
    assert.deepEqual(problems, []);
    await page.close();
  });
  replay.child.kill("SIGTERM");
  await replay.exited;

  const server = startIntentd(intentd, ["--recordings-dir", out]);
  const serverUrl = await server.url;
  await check("recordings: listed in the dashboard, opened by the embedded Rerun viewer", async () => {
    const { page, problems } = await openPage(serverUrl);
    await page.waitForSelector('[data-recording="dashboard-session.mcap"] a[href^="rerun.html"]', { timeout: 10000 });
    await page.close();
    const viewer = await openPage(`${serverUrl}/rerun.html?recording=dashboard-session.mcap`);
    await viewer.page.waitForFunction(() => document.body.dataset.viewer === "started", null, { timeout: 60000 });
    // Rerun logs when it has read the whole source (at debug level, on the console).
    const deadline = Date.now() + 60000;
    while (!viewer.messages.some((m) => /Data source .*dashboard-session\.mcap has finished/.test(m)) && Date.now() < deadline)
      await viewer.page.waitForTimeout(250);
    assert.ok(viewer.messages.some((m) => /has finished/.test(m)), "Rerun read the recording");
    await viewer.page.waitForTimeout(3000);  // let it draw for the screenshot
    await viewer.page.screenshot({ path: path.join(out, "rerun-viewer.png") });
    assert.deepEqual([...problems, ...viewer.problems], []);
    await viewer.page.close();
  });
  server.child.kill("SIGTERM");
  await server.exited;
} finally {
  await browser.close();
}
console.log(`${passed} passed, 0 failed`);
