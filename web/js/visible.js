// Whether a figure is on screen: work a reader only sees there (w15.3's
// timing batches and size sweep) waits for it, and pauses while the figure
// is scrolled away.

/** Per element: { visible, known, waiters }. */
const visibility = new WeakMap();
let observer = null;

/** Resolves once `el` is on screen (at once if it is). */
export function whenVisible(el) {
  let entry = visibility.get(el);
  if (!entry) {
    entry = { visible: false, known: false, waiters: [] };
    visibility.set(el, entry);
    observer ??= new IntersectionObserver((entries) => {
      for (const e of entries) {
        const v = visibility.get(e.target);
        if (!v) continue;
        v.known = true;
        v.visible = e.isIntersecting;
        if (v.visible) for (const ok of v.waiters.splice(0)) ok();
      }
    });
    observer.observe(el);
  }
  if (entry.known && entry.visible) return Promise.resolve();
  return new Promise((ok) => entry.waiters.push(ok));
}
