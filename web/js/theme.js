// Which palette a figure is drawn in: its own `theme` attribute or the
// nearest ancestor's ("light" or "dark"; `<html theme="dark">` sets the
// page), else the reader's colour scheme. The name goes to the wasm figure
// as it is (`set_theme`), which refuses anything else with a message; the
// palettes themselves are Rust's (springs_widgets::canvas::LIGHT / DARK).

const DARK_SCHEME = '(prefers-color-scheme: dark)';

/** The theme named for `el` now: an attribute's value as written, or "light" / "dark" from the colour scheme. */
export function themeOf(el) {
  const named = el.closest('[theme]')?.getAttribute('theme');
  if (typeof named === 'string') return named;
  return matchMedia(DARK_SCHEME).matches ? 'dark' : 'light';
}

const listeners = new Set();
let observer = null;
let scheme = null;

const notify = () => { for (const f of listeners) f(); };

/**
 * Calls `onChange` whenever a `theme` attribute changes anywhere in the
 * document or the colour scheme flips; one observer and one media listener
 * serve every figure. Returns the function that stops it.
 */
export function watchTheme(onChange) {
  if (!observer) {
    observer = new MutationObserver(notify);
    observer.observe(document.documentElement, { subtree: true, attributes: true, attributeFilter: ['theme'] });
    scheme = matchMedia(DARK_SCHEME);
    scheme.addEventListener('change', notify);
  }
  listeners.add(onChange);
  return () => {
    listeners.delete(onChange);
    if (listeners.size || !observer) return;
    observer.disconnect();
    scheme.removeEventListener('change', notify);
    observer = null;
    scheme = null;
  };
}

/**
 * Keeps an element on its theme: the CSS follows at once (`data-theme`,
 * only for a name it knows), the wasm figure through `apply(name)` while
 * `ready()`, once per different name (accepted or refused: the next
 * different name is tried again; a refusal shows like any refused
 * attribute). `take()` is the name handed over before the first frame.
 */
export class ThemeFollower {
  #name = null;
  #unwatch = null;

  constructor(el, ready, apply) {
    Object.assign(this, { el, ready, apply });
  }

  connect() {
    this.#unwatch ??= watchTheme(() => this.#changed());
    this.#changed();
  }

  disconnect() {
    this.#unwatch?.();
    this.#unwatch = null;
    this.#name = null;
  }

  take() {
    this.#name = themeOf(this.el);
    return this.#name;
  }

  #changed() {
    const theme = themeOf(this.el);
    if (theme === 'light' || theme === 'dark') this.el.dataset.theme = theme;
    if (!this.ready() || theme === this.#name) return;
    this.#name = theme;
    this.apply(theme);
  }
}
