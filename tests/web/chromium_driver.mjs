// Debian's Chromium driven by playwright-core (headless), as one of the dashboard scenario's
// browsers (dashboard_scenario.mjs has the interface). Exits 77 when either is missing.
import { existsSync } from "node:fs";
import { requireWeb } from "../mcap/web_modules.mjs";
import { explained, leavesMachine, watchPage } from "./page_watch.mjs";
import { startRefusingProxy } from "./refusing_proxy.mjs";

export const CHROMIUM = "/usr/bin/chromium";

export async function launchChromium() {
  if (!existsSync(CHROMIUM)) {
    console.log(`SKIP: ${CHROMIUM} is not installed (scripts/setup.sh installs chromium)`);
    process.exit(77);
  }
  const { chromium } = requireWeb("playwright-core");
  const proxy = await startRefusingProxy();
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    // SwiftShader: Rerun's viewer renders with WebGL on the CPU (no GPU here). Loopback is never
    // proxied; every other host goes to the refusing proxy.
    args: ["--no-sandbox", "--disable-background-networking", "--disable-component-update", "--no-first-run",
           "--enable-unsafe-swiftshader", "--use-angle=swiftshader", `--proxy-server=http://127.0.0.1:${proxy.port}`],
  });
  return {
    name: "chromium",
    version: browser.version(),
    offMachineAttempts: () => [...proxy.attempts],
    // Chromium's own services, which it asks for despite --disable-background-networking and
    // --disable-component-update (an on-demand component's update check, the Google account
    // check, autofill): refused by the proxy, so nothing leaves the machine.
    ownServiceHosts: ["update.googleapis.com", "accounts.google.com", "content-autofill.googleapis.com", "clients2.google.com"],
    openPage: (url) => openPage(browser, url),
    openWebGLPage: (url) => openPage(browser, url), // SwiftShader: WebGL on the CPU
    close: async () => {
      await browser.close();
      await proxy.close();
    },
  };
}

async function openPage(browser, url) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const { problems, messages } = watchPage(page);
  const origin = new URL(url).host;
  await page.route("**/*", (route) => {
    if (leavesMachine(route.request().url(), origin, problems)) return route.abort();
    return route.continue();
  });
  await page.goto(url);
  return {
    problems,
    messages,
    waitFor: (fn, arg, timeoutMs = 30000) => explained(page.waitForFunction(fn, arg, { timeout: timeoutMs }), page, problems),
    evaluate: (fn, arg) => page.evaluate(fn, arg),
    click: (selector) => page.click(selector),
    dispatchClick: (selector) => page.locator(selector).dispatchEvent("click"),
    select: (selector, value) => page.selectOption(selector, value),
    screenshot: (file) => page.screenshot({ path: file }),
    sleep: (ms) => page.waitForTimeout(ms),
    close: () => page.close(),
  };
}
