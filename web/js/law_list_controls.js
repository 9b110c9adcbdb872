// The controls that change the law list: per law box a Duplicate and a
// Remove button, and below the boxes a law picker with an Add button, which
// says the cap (web/js/law_list.js). Real buttons with accessible names
// (the law's label). DOM only; the edits themselves are ScenarioState's.
import { el } from "./dom.js";

/**
 * The buttons of one law box.
 * @param {{prefix: string, label: string, count: number, max: number, on_duplicate(), on_remove()}} spec
 *   count the laws on the page now, max the cap
 */
export function law_box_actions({ prefix, label, count, max, on_duplicate, on_remove }) {
  const duplicate = el("button", { type: "button", id: `${prefix}-duplicate`, class: "law-action", text: "Duplicate",
    "aria-label": `Duplicate ${label}`, title: count >= max ? `Up to ${max} laws: remove one first` : `Add a copy of ${label} after it`,
    disabled: count >= max });
  const remove = el("button", { type: "button", id: `${prefix}-remove`, class: "law-action", text: "Remove",
    "aria-label": `Remove ${label}`, title: count <= 1 ? "A scenario needs at least one law" : `Remove ${label} from the comparison`,
    disabled: count <= 1 });
  duplicate.addEventListener("click", on_duplicate);
  remove.addEventListener("click", on_remove);
  return el("span", { class: "law-actions" }, [duplicate, remove]);
}

/**
 * The picker of a law to add and its button.
 * @param {{options: [name, label, title][], count: number, max: number, on_add(name)}} spec
 */
export function add_law_row({ options, count, max, on_add }) {
  const select = el("select", { id: "law-add-kind" }, options.map(([value, text, title]) => el("option", { value, text, title })));
  const full = count >= max;
  const button = el("button", { type: "button", id: "law-add", text: "Add law", disabled: full || options.length === 0 });
  const note = el("small", { id: "law-add-note", class: "hint",
    text: full ? `${count} of up to ${max} laws: remove one to add another` : `${count} of up to ${max} laws` });
  button.setAttribute("aria-describedby", "law-add-note");
  button.addEventListener("click", () => on_add(select.value));
  return el("div", { class: "law-add" }, [el("label", { for: "law-add-kind", text: "Law to add" }), select, button, note]);
}
