// Pointer and keys on a figure's canvas, the same way in every figure: the
// hint names what is under the pointer, the arrow keys walk what the figure
// lists (springs, variables, rows).

/**
 * The keys that walk a list on the canvas (springs, variables, rows):
 * arrows one at a time, Page Up/Down ten (`pages`); `walk(figure, delta)`.
 */
export function walkKeys(walk, { pages = true } = {}) {
  const moves = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1, ...(pages ? { PageDown: 10, PageUp: -10 } : {}) };
  return Object.fromEntries(Object.entries(moves).map(([key, delta]) => [key, (figure) => walk(figure, delta)]));
}

/**
 * The hint of `el` (a SpringsFigure) names what is under the pointer:
 * `hover(figure, x, y)` returns its name (undefined or null over nothing),
 * `leave(figure)` forgets it. `redraws`: the picture marks it too.
 * `ignore()`: the canvas shows something else for now (w15.1's file view).
 */
export function namePointed(el, { hover, leave, redraws = true, ignore = () => false }) {
  const c = el.ui.canvas;
  const point = (e) => {
    if (!el.figure || ignore()) return;
    const named = hover(el.figure, e.offsetX, e.offsetY) ?? null;
    if (named === el.hovered) return; // the same thing (or none): nothing to redraw
    el.hovered = named;
    el.hint(named);
    if (redraws) el.invalidate();
  };
  c.addEventListener('pointermove', (e) => {
    if (e.pointerType === 'mouse') point(e);
  });
  // A tap (touch or pen) names what is under it, and the sentence stays
  // until the next tap: a finger has no hover, and lifting it is no leave.
  // A swipe scrolls the page (the canvas's touch-action lets it): the
  // browser cancels the pointer, and nothing is named.
  c.addEventListener('pointerup', (e) => {
    if (e.pointerType !== 'mouse') point(e);
  });
  c.addEventListener('pointerleave', (e) => {
    if (!el.figure || e.pointerType !== 'mouse') return;
    el.hovered = null;
    leave(el.figure);
    el.hint(null);
    if (redraws) el.invalidate();
  });
}

/**
 * Keys on the focused canvas of `el`: `keys[key](figure, event)`, letters in lower
 * case. A key it knows is not the page's any more, forgets what the
 * pointer named, and redraws when `redraws`.
 */
export function onKeys(el, keys, { redraws = true, ignore = () => false } = {}) {
  el.ui.canvas.addEventListener('keydown', (e) => {
    if (!el.figure || ignore()) return;
    const act = keys[e.key.length === 1 ? e.key.toLowerCase() : e.key];
    if (!act) return;
    act(el.figure, e);
    e.preventDefault();
    el.hovered = null;
    if (redraws) el.invalidate();
  });
}

