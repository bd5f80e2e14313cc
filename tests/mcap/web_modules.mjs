// The npm packages of web/ (installed by scripts/setup.sh with npm ci), for the Node tests that
// live outside web/. Exits 77 (CTest's skip) when they are not installed.
import { createRequire } from "node:module";
import { existsSync } from "node:fs";
import { fileURLToPath } from "node:url";
import path from "node:path";

export const sourceDir = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const webDir = path.join(sourceDir, "web");

export function requireWeb(name) {
  if (!existsSync(path.join(webDir, "node_modules", name))) {
    console.log(`SKIP: ${name} is not installed in web/node_modules (run scripts/setup.sh)`);
    process.exit(77);
  }
  return createRequire(path.join(webDir, "package.json"))(name);
}
