// The start-up order: figures start one at a time, so the one in front of
// the reader is interactive first and the others do not compete with it for
// the main thread. A figure on screen (or within half a screen of it) starts
// as soon as the one before it has its first frame on screen, the first in
// the page first; one further away waits until the page is idle. The order
// is the page's whichever module the network delivers first: a figure waits
// for an earlier one near the screen whose module has not arrived (for at
// most PENDING_WAIT_MS after navigation, so a module that fails to load does
// not hold the others).


/** "Near" the screen: within this fraction of its height above or below. */
const NEAR = 0.5;

/** How long after navigation a figure waits for an earlier one's module. */
const PENDING_WAIT_MS = 3000;

/** Resolves in the first task after the next frame reaches the screen (and any input queued behind it). */
export const afterPaint = () => new Promise((ok) => requestAnimationFrame(() => setTimeout(ok, 0)));

/** The observer's test, measured now: rendered, and within NEAR screens of the viewport. */
function isNear(el) {
  const r = el.getBoundingClientRect();
  const margin = NEAR * innerHeight;
  return el.getClientRects().length > 0 && r.bottom >= -margin && r.top <= innerHeight + margin
    && r.right >= 0 && r.left <= innerWidth;
}

/**
 * A figure element before `el` in the page, near the screen, whose module
 * has not arrived yet (not defined): `el` waits for it.
 */
function earlierPending(el) {
  if (performance.now() > PENDING_WAIT_MS) return null;
  for (const p of document.querySelectorAll(':not(:defined)')) {
    if (p.localName.startsWith('springs-') && (p.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING) && isNear(p)) {
      return p;
    }
  }
  return null;
}

/** The page's queue of figures waiting for their turn (one per page: `order` below). */
class StartOrder {
  /** element → { near, known, resolve, promise }. */
  #waiting = new Map();
  /** Whether a figure is starting now. */
  #starting = false;
  #idleAsked = false;
  #pendingAsked = false;
  #observer = null;

  /** Resolves to the figure's `done()` once it is `el`'s turn. */
  turn(el) {
    let entry = this.#waiting.get(el);
    if (!entry) {
      let resolve;
      const promise = new Promise((ok) => { resolve = ok; });
      entry = { near: false, known: false, resolve, promise };
      this.#waiting.set(el, entry);
      this.#observer ??= new IntersectionObserver((entries) => {
        for (const e of entries) {
          const w = this.#waiting.get(e.target);
          if (w) {
            w.near = e.isIntersecting;
            w.known = true;
          }
        }
        this.#next();
      }, { rootMargin: `${NEAR * 100}% 0px` });
      this.#observer.observe(el); // its first report (after layout) calls #next
    }
    return entry.promise;
  }

  /**
   * Once the wasm is ready, the figures the observer has not reported on yet
   * are measured now: its first report comes with the next frame (after a
   * layout and a task of its own), and a figure on screen should not wait for
   * it to learn that it is. One forced layout, which the first figure needs
   * anyway (it measures its canvas); the same test as the observer's.
   */
  measureUnreported() {
    let measured = false;
    for (const [el, entry] of this.#waiting) {
      if (entry.known || !el.isConnected) continue;
      entry.near = isNear(el);
      entry.known = true;
      measured = true;
    }
    if (measured) this.#next();
  }

  /** The waiting figures in page order (a removed one gives up its place). */
  #inPageOrder() {
    for (const [el, entry] of this.#waiting) {
      if (!el.isConnected) {
        this.#waiting.delete(el);
        this.#observer.unobserve(el);
        entry.resolve(() => {});
      }
    }
    return [...this.#waiting.keys()].sort((a, b) =>
      (a.compareDocumentPosition(b) & Node.DOCUMENT_POSITION_FOLLOWING ? -1 : 1));
  }

  /** Starts the next figure, if none is starting: a near one now, else one when idle. */
  #next() {
    if (this.#starting) return;
    const order = this.#inPageOrder();
    const at = order.findIndex((el) => this.#waiting.get(el).near);
    const next = order[at];
    // A waiting figure before it that is not measured yet may be nearer the
    // top: the measurement (or the observer's report) calls back here.
    if (next && order.slice(0, at).some((el) => !this.#waiting.get(el).known)) return;
    const candidate = next ?? order[0];
    const pending = candidate && earlierPending(candidate);
    if (pending) {
      if (!this.#pendingAsked) {
        this.#pendingAsked = true;
        const wait = Math.max(0, PENDING_WAIT_MS - performance.now());
        Promise.race([customElements.whenDefined(pending.localName), new Promise((ok) => setTimeout(ok, wait))])
          .then(() => {
            this.#pendingAsked = false;
            this.#next();
          });
      }
    } else if (next) {
      this.#grant(next);
    } else if (order.length && !this.#idleAsked) {
      this.#idleAsked = true;
      const later = () => {
        this.#idleAsked = false;
        if (this.#starting) return;
        const [first] = this.#inPageOrder();
        if (first) this.#grant(first);
      };
      if (typeof requestIdleCallback === 'function') requestIdleCallback(later, { timeout: 1000 });
      else setTimeout(later, 200); // Safari before 18: no requestIdleCallback
    }
  }

  #grant(el) {
    const entry = this.#waiting.get(el);
    this.#waiting.delete(el);
    this.#observer.unobserve(el);
    this.#starting = true;
    let released = false;
    entry.resolve(() => {
      if (released) return;
      released = true;
      this.#starting = false;
      // The next start waits for this figure's frame to reach the screen
      // (and for any input waiting behind it), not just for its data-ready.
      afterPaint().then(() => this.#next());
    });
  }
}

const order = new StartOrder();

/**
 * A figure's start: its wasm module's one instance (`el.constructor.wasm`), and the figure's turn.
 * Resolves to `{ exports, done }`: call `done()` once the first frame is
 * drawn (or there was nothing to draw: a hidden figure), and the next figure
 * starts. If the wasm failed to load, the turn is given back and the failure
 * thrown.
 */
export async function startFigure(el) {
  const [loaded, done] = await Promise.all([
    el.constructor.wasm.load().then((exports) => {
      order.measureUnreported();
      return { exports };
    }, (error) => ({ error })),
    order.turn(el),
  ]);
  if (loaded.error) {
    done();
    throw loaded.error;
  }
  return { exports: loaded.exports, done };
}
