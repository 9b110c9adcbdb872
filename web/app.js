// A minimal front end: lists the presets (GET /api/v1/presets), runs one
// (GET the preset, POST /api/v1/simulations with points=0: metrics only) and
// shows the Table 4 columns per law. Only render_* functions touch the DOM.
const api = "/api/v1";

async function fetch_json(url, options = {}) {
  const response = await fetch(url, options);
  const body = await response.json();
  if (!response.ok) {
    const details = (body.errors || []).map((e) => `${e.field} = ${e.value}: ${e.limit}`).join("\n");
    throw new Error(`${body.title || response.status}: ${body.detail || ""}${details ? "\n" + details : ""}`);
  }
  return body;
}

function format_number(value, digits = 4) {
  if (value === null || value === undefined) return "never";
  if (value === 0) return "0";
  const magnitude = Math.abs(value);
  return magnitude >= 1e-3 && magnitude < 1e5 ? value.toPrecision(digits) : value.toExponential(digits - 1);
}

function pair(values, digits) {
  return values.map((v) => format_number(v, digits)).join(" / ");
}

function render_status(text, is_error = false) {
  const status = document.getElementById("status");
  status.textContent = text;
  status.className = is_error ? "error" : "";
}

function render_presets(presets, on_run) {
  const list = document.getElementById("presets");
  list.replaceChildren();
  for (const preset of presets) {
    const item = document.createElement("li");
    const button = document.createElement("button");
    button.textContent = "Run";
    button.addEventListener("click", () => on_run(preset.name));
    const name = document.createElement("strong");
    name.textContent = preset.name;
    const kind = document.createElement("span");
    kind.className = "builtin";
    kind.textContent = preset.builtin ? " (built in)" : " (yours)";
    const description = document.createElement("span");
    description.className = "description";
    description.textContent = preset.description;
    item.append(button, name, kind, description);
    list.append(item);
  }
}

function render_result(name, result) {
  document.getElementById("result-title").textContent = `Comparison: ${name}`;
  document.getElementById("result-note").textContent =
    `Move of ${format_number(result.move_duration_s)} s. Errors are the tip error p - pd; ` +
    "time to precision is when the tip enters the precision band for good.";
  const headers = ["law", "status", "max |ex| (mm)", "max |ey| (mm)", "Kp", "Kd", "time to precision (s)",
    "final tip error (m)", "peak deflection (mrad)", "5 % settling (s)"];
  const table = document.createElement("table");
  const head = table.createTHead().insertRow();
  for (const h of headers) {
    const cell = document.createElement("th");
    cell.textContent = h;
    head.append(cell);
  }
  const body = table.createTBody();
  for (const law of result.laws) {
    const m = law.metrics;
    const cells = [law.label, law.status, format_number(m.max_abs_ex_m * 1e3), format_number(m.max_abs_ey_m * 1e3),
      pair(law.gains.kp, 6), pair(law.gains.kd, 6), format_number(m.time_to_precision_s),
      format_number(m.final_tip_error_m), pair(m.peak_deflection_rad.map((v) => v * 1e3)),
      format_number(m.settling_time_5pct_s)];
    const row = body.insertRow();
    for (const text of cells) row.insertCell().textContent = text;
  }
  document.getElementById("result").replaceChildren(table);
}

async function run_preset(name) {
  render_status(`Running ${name}…`);
  try {
    const scenario = await fetch_json(`${api}/presets/${encodeURIComponent(name)}`);
    const result = await fetch_json(`${api}/simulations?points=0`, {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(scenario),
    });
    render_result(name, result);
    render_status(`Ran ${name}.`);
  } catch (error) {
    render_status(error.message, true);
  }
}

async function main() {
  try {
    const { presets } = await fetch_json(`${api}/presets`);
    render_presets(presets, run_preset);
    render_status(`${presets.length} presets. Run one:`);
  } catch (error) {
    render_status(error.message, true);
  }
}

main();
