// A figure's canvas: its size in device pixels, kept current, and a frame
// put into it from wasm memory.

/**
 * The largest canvas side the renderers accept, in device pixels: Rust's
 * `springs_widgets::canvas::MAX_SIDE_PX`, which the wasm facade does not
 * export yet (so it is written here a second time: issue 15, one constant per limit).
 */
const MAX_SIDE_PX = 4096;

/**
 * A canvas's size in CSS and device pixels, kept current by a
 * ResizeObserver and a devicePixelRatio watch; `onChange` runs whenever the
 * backing size moves (resizing, zooming, moving to another screen). The size
 * is known at once (measured on construction), so a figure can draw its
 * first frame without waiting for the observer; the observer's first report
 * then redraws only if it disagrees.
 */
export class CanvasSize {
  /** CSS pixels of the canvas's content box. */
  css = { w: 0, h: 0 };
  #device = null;
  #observer;
  /** The backing size last handed out: what the canvas was drawn at. */
  #last = null;

  constructor(canvas, onChange) {
    const box = canvas.getBoundingClientRect();
    this.css = { w: box.width, h: box.height };
    const changed = () => {
      const before = this.#last;
      const now = this.#compute();
      if (!before || now.w !== before.w || now.h !== before.h || now.dpr !== before.dpr) onChange();
    };
    this.#observer = new ResizeObserver(([entry]) => {
      const css = entry.contentBoxSize?.[0];
      this.css = css ? { w: css.inlineSize, h: css.blockSize } : { w: canvas.clientWidth, h: canvas.clientHeight };
      this.#device = entry.devicePixelContentBoxSize?.[0] ?? null;
      changed();
    });
    try {
      this.#observer.observe(canvas, { box: 'device-pixel-content-box' });
    } catch {
      this.#observer.observe(canvas); // Safari: no device-pixel-content-box
    }
    const watchDpr = () => {
      matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', () => {
        if (!this.#observer) return;
        watchDpr();
        onChange();
      }, { once: true });
    };
    watchDpr();
  }

  /**
   * The canvas's backing size in device pixels. The browser's own
   * device-pixel box is exact (it knows how the CSS box snaps to pixels),
   * but it is only trusted when it agrees with CSS size × devicePixelRatio:
   * emulated pixel ratios (headless, devtools) report it unscaled.
   */
  backing() {
    this.#last = this.#compute();
    return this.#last;
  }

  #compute() {
    const dpr = window.devicePixelRatio || 1;
    const { w, h } = this.css;
    let bw = Math.round(w * dpr);
    let bh = Math.round(h * dpr);
    const d = this.#device;
    if (d && Math.abs(d.inlineSize - w * dpr) < 1.5 && Math.abs(d.blockSize - h * dpr) < 1.5) {
      bw = d.inlineSize;
      bh = d.blockSize;
    }
    return { w: Math.min(bw, MAX_SIDE_PX), h: Math.min(bh, MAX_SIDE_PX), dpr };
  }

  disconnect() {
    this.#observer?.disconnect();
    this.#observer = null;
  }
}

/**
 * Draws `figure` (a wasm facade with render / pixels_ptr / pixels_len) into
 * `canvas` at `w × h` device pixels: Rust renders into wasm memory, the
 * canvas's backing store follows the size, and the straight-alpha pixels
 * are put. The view over wasm memory is made fresh each time: growing
 * memory detaches old ones. Throws what `render` throws.
 */
export function paint(canvas, figure, memory, w, h, dpr) {
  figure.render(w, h, dpr);
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  const pixels = new Uint8ClampedArray(memory.buffer, figure.pixels_ptr(), figure.pixels_len());
  canvas.getContext('2d').putImageData(new ImageData(pixels, w, h), 0, 0);
}
