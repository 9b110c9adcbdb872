// index.html preloads every module app.js imports, directly or not (so the
// browser fetches them in one round, not import by import), and nothing else.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../../web");

function imports_of(file) {
  const text = readFileSync(path.join(web, file), "utf8");
  return [...text.matchAll(/^import [^;]*? from "(\.[^"]+)";/gms)].map((m) => path.normalize(path.join(path.dirname(file), m[1])));
}

test("index.html preloads exactly the modules app.js needs", () => {
  const needed = new Set();
  const queue = ["app.js"];
  while (queue.length) {
    const file = queue.pop();
    if (needed.has(file)) continue;
    needed.add(file);
    queue.push(...imports_of(file));
  }
  const html = readFileSync(path.join(web, "index.html"), "utf8");
  const preloaded = new Set([...html.matchAll(/<link rel="modulepreload"(?: fetchpriority="low")? href="([^"]+)">/g)].map((m) => path.normalize(m[1])));
  assert.deepEqual([...preloaded].sort(), [...needed].sort());
});
