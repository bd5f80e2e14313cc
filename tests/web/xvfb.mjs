// A private virtual X display (Debian's Xvfb) for a browser that needs WebGL where its headless
// mode has none (Firefox: Mozilla bug 1375585). Xvfb picks a free display number itself
// (-displayfd) and listens on no TCP port. null when Xvfb is not installed.
import { spawn } from "node:child_process";
import { existsSync } from "node:fs";

export const XVFB = "/usr/bin/Xvfb";

export async function startXvfb({ width = 1400, height = 900 } = {}) {
  if (!existsSync(XVFB)) return null;
  const child = spawn(XVFB, ["-displayfd", "3", "-screen", "0", `${width}x${height}x24`, "-nolisten", "tcp"],
                      { stdio: ["ignore", "ignore", "pipe", "pipe"] });
  let stderr = "";
  child.stderr.on("data", (d) => (stderr += d));
  const exited = new Promise((resolve) => child.on("exit", resolve));
  const display = await new Promise((resolve, reject) => {
    let out = "";
    child.stdio[3].on("data", (d) => {
      out += d;
      if (out.includes("\n")) resolve(`:${out.trim()}`);
    });
    exited.then((code) => reject(new Error(`Xvfb exited (${code}) before it had a display:\n${stderr}`)));
  });
  return {
    display,
    close: async () => {
      child.kill("SIGTERM");
      await exited;
    },
  };
}
