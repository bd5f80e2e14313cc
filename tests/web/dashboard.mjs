// The dashboard scenario (dashboard_scenario.mjs) in one of Debian's browsers, headless:
//
//   node dashboard.mjs chromium|firefox INTENTD OUT_DIR
//
// Screenshots go to OUT_DIR. Exits 77 (skipped) when the browser or its npm driver is missing.
import { mkdirSync } from "node:fs";
import { runDashboardScenario } from "./dashboard_scenario.mjs";

const launchers = {
  chromium: async () => (await import("./chromium_driver.mjs")).launchChromium(),
  firefox: async (out) => (await import("./firefox_driver.mjs")).launchFirefox(out),
};
const [name, intentd, out] = process.argv.slice(2);
if (!launchers[name] || !intentd || !out) {
  console.error("usage: node dashboard.mjs chromium|firefox INTENTD OUT_DIR");
  process.exit(2);
}
mkdirSync(out, { recursive: true });
const t0 = Date.now();
const browser = await launchers[name](out);
console.log(`${browser.name} ${browser.version}, launched in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
let results;
try {
  results = await runDashboardScenario(browser, intentd, out);
} finally {
  await browser.close();
}
console.log(`${results.length} passed, 0 failed, ${((Date.now() - t0) / 1000).toFixed(1)} s in all (${browser.name} ${browser.version})`);
