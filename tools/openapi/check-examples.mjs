// Checks every example of api/openapi.yaml against its schema (JSON Schema
// 2020-12, with api/schemas/*.schema.json for the $refs into them), and that
// every example under components/examples is used by some media type.
// Usage: node check-examples.mjs [path/to/openapi.yaml]; exit status 1 on any failure.
import { readFileSync, readdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import Ajv2020 from "ajv/dist/2020.js";
import yaml from "js-yaml";

const here = dirname(fileURLToPath(import.meta.url));
const openapi_path = resolve(process.argv[2] ?? join(here, "../../api/openapi.yaml"));
const document = yaml.load(readFileSync(openapi_path, "utf8"));
const base = "https://flextune.invalid/api/";

// OpenAPI keywords inside schemas (example) are annotations here.
const ajv = new Ajv2020({ strict: false, allErrors: true, inlineRefs: false });
const schema_dir = join(dirname(openapi_path), "schemas");
for (const file of readdirSync(schema_dir).filter((f) => f.endsWith(".schema.json"))) {
  // The files carry no $id; give each its URL so relative $refs resolve.
  const schema = JSON.parse(readFileSync(join(schema_dir, file), "utf8"));
  schema.$id = base + "schemas/" + file;
  ajv.addSchema(schema);
}
ajv.addSchema(document, base + "openapi.yaml");

const escape_pointer = (key) => String(key).replaceAll("~", "~0").replaceAll("/", "~1");
const used = new Set();
let checked = 0;
let failures = 0;

function example_value(example) {
  if (example && typeof example.$ref === "string") {
    const name = example.$ref.replace("#/components/examples/", "");
    used.add(name);
    return document.components.examples[name].value;
  }
  return example.value;
}

function check(pointer, media) {
  if (!media.schema) return;
  const validate = ajv.compile({ $ref: base + "openapi.yaml#" + pointer + "/schema" });
  const cases = [];
  if ("example" in media) cases.push(["example", media.example]);
  for (const [name, example] of Object.entries(media.examples ?? {})) cases.push([name, example_value(example)]);
  for (const [name, value] of cases) {
    checked++;
    if (!validate(value)) {
      failures++;
      console.error(`FAIL ${pointer} example ${name}:`);
      for (const e of validate.errors) console.error(`  ${e.instancePath || "/"} ${e.message} ${JSON.stringify(e.params)}`);
    }
  }
}

function walk_content(pointer, content) {
  for (const [type, media] of Object.entries(content ?? {})) check(`${pointer}/content/${escape_pointer(type)}`, media);
}

for (const [path, item] of Object.entries(document.paths)) {
  for (const [method, operation] of Object.entries(item)) {
    if (typeof operation !== "object" || !operation.responses) continue;
    const op = `/paths/${escape_pointer(path)}/${method}`;
    if (operation.requestBody) walk_content(`${op}/requestBody`, operation.requestBody.content);
    for (const [code, response] of Object.entries(operation.responses)) {
      if (!response.$ref) walk_content(`${op}/responses/${code}`, response.content);
    }
  }
}
for (const [name, response] of Object.entries(document.components.responses ?? {})) {
  walk_content(`/components/responses/${escape_pointer(name)}`, response.content);
}

for (const name of Object.keys(document.components.examples ?? {})) {
  if (!used.has(name)) {
    failures++;
    console.error(`FAIL components/examples/${name} is used by no media type, so it is never checked`);
  }
}
console.log(`${checked - failures} passed, ${failures} failed`);
process.exit(failures === 0 && checked > 0 ? 0 : 1);
