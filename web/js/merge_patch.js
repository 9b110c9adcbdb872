// JSON Merge Patch (RFC 7386), the semantics of the live protocol's `update`:
// objects merge, arrays and other values replace, null removes. No DOM.

function is_object(value) {
  return value !== null && typeof value === "object" && !Array.isArray(value);
}

/** Returns target with patch applied; neither argument is modified. */
export function apply_merge_patch(target, patch) {
  if (!is_object(patch)) return structuredClone(patch);
  const result = is_object(target) ? structuredClone(target) : {};
  for (const [key, value] of Object.entries(patch)) {
    if (value === null) delete result[key];
    else result[key] = apply_merge_patch(result[key], value);
  }
  return result;
}

/**
 * Combines two patches into one with the effect of applying `first` then
 * `second`. A null in `second` stays null (a removal), so the result can be
 * sent as one patch.
 */
export function compose_merge_patches(first, second) {
  if (!is_object(second) || !is_object(first)) return structuredClone(second);
  const result = structuredClone(first);
  for (const [key, value] of Object.entries(second)) {
    result[key] = is_object(value) && is_object(result[key]) ? compose_merge_patches(result[key], value)
      : structuredClone(value);
  }
  return result;
}
