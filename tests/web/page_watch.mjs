// What both browser drivers watch on a page, the same way whatever the driver (playwright-core
// and puppeteer-core pages both emit "console" and "pageerror"): console errors, uncaught
// exceptions, requests that would leave the machine, and what a timed-out wait saw.

// Collects every console message, and each console error and uncaught exception as a problem.
export function watchPage(page) {
  const problems = [];
  const messages = [];
  page.on("console", (m) => {
    messages.push(m.text());
    if (m.type() === "error") problems.push(`console: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`exception: ${e.message}`));
  return { problems, messages };
}

// True (and recorded as a problem) for a request to any host but the page's own: the driver
// aborts it.
export function leavesMachine(href, origin, problems) {
  const u = new URL(href);
  if (u.host === origin || u.protocol === "data:") return false;
  problems.push(`off-machine request: ${u.href}`);
  return true;
}

// A wait that timed out says what the page was showing and what went wrong in it.
export async function explained(wait, page, problems) {
  try {
    return await wait;
  } catch (e) {
    const status = await page.evaluate(() => `${document.getElementById("connection")?.textContent} | ${document.getElementById("clock")?.textContent}`).catch(() => "?");
    e.message += `\n  page status: ${status}\n  page problems: ${JSON.stringify(problems)}`;
    throw e;
  }
}
