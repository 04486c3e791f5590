// A figure's one live region: one polite announcement per settled change,
// a summary of its chosen readouts and its status line.

import { setText } from './dom.js';

/** A change is announced once nothing has changed for this long (a drag, a run). */
const ANNOUNCE_AFTER_MS = 700;

const pending = new WeakMap();

/**
 * Announces `el`'s summary once it has settled: the readouts named by
 * `ids()` (null: the figure is gone, say nothing; [] its first three) by
 * their names and shown text, then the status line, e.g. "Trajectory RMSE
 * 0.190 m, J 3.2. converged … after 6 LM trials". A later call restarts
 * the wait; only a change of summary is heard (setText keeps equal text).
 */
export function announceSoon(el, ids) {
  clearTimeout(pending.get(el));
  pending.set(el, setTimeout(() => say(el, ids()), ANNOUNCE_AFTER_MS));
}

function say(el, ids) {
  if (!ids) return;
  const readouts = [...el.shadowRoot.querySelectorAll('[role=status][data-value]')];
  const chosen = ids.length
    ? ids.map((id) => readouts.find((r) => r.dataset.testid === id)).filter(Boolean)
    : readouts.slice(0, 3);
  const parts = chosen.filter((r) => r.dataset.value !== '')
    .map((r) => `${r.getAttribute('aria-label')} ${[...r.childNodes].map((n) => n.textContent).join(' ')}`);
  const text = [parts.join(', '), el.ui.status.textContent].filter(Boolean).join('. ');
  setText(el.ui.announce, text);
}
