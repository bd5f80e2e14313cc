// Starts the real intentd on an ephemeral port and reads its URL from the first stdout line.
import { spawn } from "node:child_process";

export function startIntentd(binary, args, env = {}) {
  const child = spawn(binary, ["--port", "0", ...args], { stdio: ["ignore", "pipe", "pipe"], env: { ...process.env, ...env } });
  let stderr = "";
  child.stderr.on("data", (d) => (stderr += d));
  const exited = new Promise((resolve) => child.on("exit", (code, signal) => resolve({ code, signal })));
  const url = new Promise((resolve, reject) => {
    let out = "";
    child.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/listening on (http:\/\/\S+)/);
      if (m) resolve(m[1]);
    });
    exited.then((e) => reject(new Error(`intentd exited (${e.code ?? e.signal}) before listening:\n${stderr}`)));
  });
  return { child, url, exited, stderr: () => stderr };
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
