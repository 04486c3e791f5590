// A tiny DOM builder and the few ways the figures write into their DOM.

/** `h('button', { type: 'button', text: 'Run' }, ...children)`; `false`/`null` attributes are left out. */
export const h = (tag, attrs = {}, ...children) => {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === false || v == null) continue;
    if (k === 'text') el.textContent = v;
    else el.setAttribute(k, v === true ? '' : v);
  }
  el.append(...children);
  return el;
};

/** Writes `text` only when it differs: most syncs change nothing, and a write costs a style pass. */
export function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/**
 * A readout: role=status, its test id, and `data-value` (the raw number,
 * empty until there is one). Not live (aria-live=off): one slider tick
 * changes a dozen readouts, and a screen reader would read them all; the
 * figure announces one summary instead, once the change settles (figure.js).
 */
export const readout = (id, label) => h('span', { role: 'status', 'aria-live': 'off', 'data-testid': id, 'data-value': '', 'aria-label': label });

/** A readout's number: raw in `data-value` ('' when there is none), shown as `format(value)` with its unit, or "—". */
export function showNumber(el, value, format, unit = '') {
  const known = Number.isFinite(value);
  el.dataset.value = known ? String(value) : '';
  el.replaceChildren(known ? format(value) : '—');
  if (known && unit) el.append(h('span', { class: 'unit', text: unit }));
}

/** A labelled control group: `group(label, ...controls)`; a string label names the first control by its id. */
export function group(label, ...controls) {
  const name = typeof label === 'string' ? h('label', { for: controls[0].id, text: label }) : label;
  return h('div', { class: 'group' }, name, ...controls);
}

/** A caption over a row of controls (not one control's label). */
export const caption = (text) => h('span', { text });

/** Controls side by side. */
export const row = (...children) => h('div', { class: 'row' }, ...children);

/** The hint line: `label` in bold then `text`, or the how-to `idle` when there is no text. */
export function setHint(el, text, label, idle) {
  if (text) el.replaceChildren(...(label ? [h('b', { text: label })] : []), text);
  else el.textContent = idle;
}

/** A menu: `options` are [value, name] pairs. */
export const select = (id, options) => h('select', { 'data-testid': id, id },
  ...options.map(([value, text]) => h('option', { value, text })));
