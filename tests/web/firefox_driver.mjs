// Debian's Firefox ESR driven over WebDriver BiDi by puppeteer-core (which never downloads a
// browser of its own), headless, as one of the dashboard scenario's browsers
// (dashboard_scenario.mjs has the interface). A fresh profile under the build tree, preferences
// that keep Firefox's own services (updates, telemetry, safe browsing, ...) quiet, and every
// host but loopback sent to a proxy that refuses and lists it. Exits 77 when Firefox or
// puppeteer-core is missing.
import { existsSync, mkdirSync, rmSync } from "node:fs";
import path from "node:path";
import { requireWeb } from "../mcap/web_modules.mjs";
import { explained, leavesMachine, watchPage } from "./page_watch.mjs";
import { startRefusingProxy } from "./refusing_proxy.mjs";
import { startXvfb, XVFB } from "./xvfb.mjs";

export const FIREFOX = "/usr/bin/firefox-esr";

// On top of puppeteer's own test preferences (@puppeteer/browsers), stated here so that the
// promise "nothing leaves the machine" does not rest on another package's defaults.
function quietPreferences(proxyPort) {
  return {
    "app.update.auto": false,
    "app.update.enabled": false,
    "app.update.disabledForTesting": true,
    "app.normandy.enabled": false,
    "app.shield.optoutstudies.enabled": false,
    "browser.safebrowsing.malware.enabled": false,
    "browser.safebrowsing.phishing.enabled": false,
    "browser.safebrowsing.downloads.enabled": false,
    "browser.safebrowsing.downloads.remote.enabled": false,
    "browser.safebrowsing.provider.mozilla.updateURL": "",
    "browser.safebrowsing.provider.google4.updateURL": "",
    "browser.region.network.url": "",
    "browser.region.update.enabled": false,
    "browser.search.geoip.url": "",
    "browser.newtabpage.activity-stream.feeds.telemetry": false,
    "browser.ping-centre.telemetry": false,
    "captivedetect.canonicalURL": "",
    "datareporting.healthreport.uploadEnabled": false,
    "datareporting.policy.dataSubmissionEnabled": false,
    "dom.push.connection.enabled": false,
    "dom.push.serverURL": "",
    "extensions.blocklist.enabled": false,
    "extensions.getAddons.cache.enabled": false,
    "extensions.systemAddon.update.enabled": false,
    "extensions.update.enabled": false,
    "geo.provider.network.url": "",
    "media.gmp-gmpopenh264.enabled": false,
    "media.gmp-manager.url": "",
    "network.captive-portal-service.enabled": false,
    "network.connectivity-service.enabled": false,
    "network.dns.disablePrefetch": true,
    "network.predictor.enabled": false,
    "network.prefetch-next": false,
    "network.trr.mode": 5, // no DNS over HTTPS
    "toolkit.telemetry.enabled": false,
    "toolkit.telemetry.unified": false,
    "toolkit.telemetry.server": "",
    "toolkit.telemetry.archive.enabled": false,
    // Remote Settings (blocklists, experiments, ...): release builds take this server only with
    // MOZ_REMOTE_SETTINGS_DEVTOOLS=1 in the environment (set at launch); a closed loopback port.
    "services.settings.server": "http://127.0.0.1:9/v1",
    "services.settings.poll_interval": 86400 * 365,
    // Every host but loopback through the refusing proxy; loopback stays direct.
    "network.proxy.type": 1,
    "network.proxy.http": "127.0.0.1",
    "network.proxy.http_port": proxyPort,
    "network.proxy.ssl": "127.0.0.1",
    "network.proxy.ssl_port": proxyPort,
    "network.proxy.socks": "",
    "network.proxy.no_proxies_on": "",
    "network.proxy.allow_hijacking_localhost": false,
  };
}

// Firefox with a fresh profile in outDir/name, its own services quiet, other hosts refused.
async function startFirefox(puppeteer, outDir, name, proxy, { headless, env = {} }) {
  const profile = path.join(outDir, name);
  rmSync(profile, { recursive: true, force: true });
  mkdirSync(profile, { recursive: true });
  return puppeteer.launch({
    browser: "firefox",
    executablePath: FIREFOX,
    headless,
    userDataDir: profile,
    extraPrefsFirefox: quietPreferences(proxy.port),
    env: { ...process.env, MOZ_REMOTE_SETTINGS_DEVTOOLS: "1", ...env },
  });
}

export async function launchFirefox(outDir) {
  if (!existsSync(FIREFOX)) {
    console.log(`SKIP: ${FIREFOX} is not installed (scripts/setup.sh installs firefox-esr)`);
    process.exit(77);
  }
  const puppeteer = requireWeb("puppeteer-core");
  const proxy = await startRefusingProxy();
  const browser = await startFirefox(puppeteer, outDir, "profile", proxy, { headless: true });
  // Headless Firefox has no WebGL (Mozilla bug 1375585): pages that need it (Rerun's viewer) open
  // in a second Firefox, not headless, on a private Xvfb display, started when first needed.
  let webgl = null; // {xvfb, browser}
  const webglBrowser = async () => {
    if (webgl) return webgl.browser;
    const xvfb = await startXvfb();
    if (!xvfb) return null;
    webgl = { xvfb, browser: await startFirefox(puppeteer, outDir, "profile-webgl", proxy, { headless: false, env: { DISPLAY: xvfb.display } }) };
    return webgl.browser;
  };
  return {
    name: "firefox",
    version: await browser.version(),
    offMachineAttempts: () => [...proxy.attempts],
    ownServiceHosts: [],
    openPage: (url) => openPage(browser, url),
    // {unavailable: why} when there is no way to give the page WebGL here.
    openWebGLPage: async (url) => {
      const b = await webglBrowser();
      return b ? openPage(b, url) : { unavailable: `headless Firefox has no WebGL and ${XVFB} is not installed` };
    },
    close: async () => {
      await browser.close();
      if (webgl) {
        await webgl.browser.close();
        await webgl.xvfb.close();
      }
      await proxy.close();
    },
  };
}

async function openPage(browser, url) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 900 });
  const { problems, messages } = watchPage(page);
  const origin = new URL(url).host;
  await page.setRequestInterception(true);
  page.on("request", (request) => {
    if (leavesMachine(request.url(), origin, problems)) return request.abort();
    return request.continue();
  });
  await page.goto(url);
  return {
    problems,
    messages,
    waitFor: (fn, arg, timeoutMs = 30000) => explained(page.waitForFunction(fn, { timeout: timeoutMs }, arg), page, problems),
    evaluate: (fn, arg) => page.evaluate(fn, arg),
    click: (selector) => page.click(selector),
    dispatchClick: (selector) => page.$eval(selector, (e) => e.dispatchEvent(new MouseEvent("click", { bubbles: true }))),
    select: (selector, value) => page.select(selector, value),
    screenshot: (file) => page.screenshot({ path: file }),
    sleep: (ms) => new Promise((r) => setTimeout(r, ms)),
    close: () => page.close(),
  };
}
