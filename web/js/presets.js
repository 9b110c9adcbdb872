// The preset picker: lists the presets (built in and the user's), starts
// one, and saves the current settings as a user preset (PUT, with If-Match
// when it replaces a preset this page read, so another tab's change is not
// overwritten silently).
import { get_preset, list_presets, put_preset } from "./rest_api.js";

const kNamePattern = /^[a-z0-9-]{1,64}$/;

export class PresetPicker {
  /**
   * @param {object} elements {select, start, name, save, status, overlay_select}
   * @param {{on_load: (name, scenario) => void, current_scenario: () => object}} handlers
   */
  constructor(elements, handlers) {
    this.e_ = elements;
    this.handlers_ = handlers;
    this.etags_ = new Map();  // user preset name -> ETag this page last read or wrote
    this.presets_ = [];       // the last list: {name, builtin, description, etag}
    elements.start.addEventListener("click", () => this.load(elements.select.value));
    elements.save.addEventListener("click", () => this.save());
    elements.name.addEventListener("keydown", (event) => { if (event.key === "Enter") this.save(); });
  }

  /** Fills the pickers; keeps `selected` selected. */
  async refresh(selected = this.e_.select.value) {
    const presets = await list_presets();
    this.presets_ = presets;
    for (const select of [this.e_.select, this.e_.overlay_select].filter(Boolean)) {
      const keep = select === this.e_.select ? selected : select.value;
      select.replaceChildren(...presets.map((p) => {
        const option = document.createElement("option");
        option.value = p.name;
        option.textContent = `${p.name}${p.builtin ? "" : " (yours)"}`;
        option.title = p.description;
        return option;
      }));
      if (presets.some((p) => p.name === keep)) select.value = keep;
    }
    for (const p of presets) if (!p.builtin) this.etags_.set(p.name, p.etag);
    return presets;
  }

  async load(name) {
    this.status_(`Loading ${name}…`);
    try {
      const { scenario, etag } = await get_preset(name);
      if (etag) this.etags_.set(name, etag);
      this.e_.select.value = name;
      this.handlers_.on_load(name, scenario, (this.presets_ ?? []).find((p) => p.name === name) ?? null);
      this.status_(`Loaded ${name}.`);
    } catch (error) {
      this.status_(error.message, true);
    }
  }

  async save() {
    const name = this.e_.name.value.trim();
    if (!kNamePattern.test(name)) {
      this.e_.name.setAttribute("aria-invalid", "true");
      this.status_(`name = "${name}": must match [a-z0-9-]{1,64} (lower-case letters, digits, -)`, true);
      this.e_.name.focus();
      return;
    }
    this.e_.name.setAttribute("aria-invalid", "false");
    const scenario = this.handlers_.current_scenario();
    scenario.name = name;
    try {
      const saved = await put_preset(name, scenario, this.etags_.get(name) ?? null);
      this.etags_.set(name, saved.etag);
      await this.refresh(name);
      this.status_(`Saved ${name}.`);
    } catch (error) {
      const hint = error.status === 412 ? " (it was changed elsewhere since this page read it: load it again first)" : "";
      this.status_(error.message + hint, true);
    }
  }

  status_(text, is_error = false) {
    this.e_.status.textContent = text;
    this.e_.status.classList.toggle("error", is_error);
  }
}
