// Stills for figures whose live version has not landed yet.

import { STYLE, h } from './common.js';

/**
 * w15.2–w15.4 until their issues land: the element's still (a PNG rendered
 * by `springs render`), labelled as such.
 */
class ComingSoon extends HTMLElement {
  static figure = '';
  static title = '';
  connectedCallback() {
    if (this.shadowRoot) return;
    const { figure, title } = this.constructor;
    this.attachShadow({ mode: 'open' }).append(
      h('style', { text: STYLE }),
      h('div', { class: 'figure' },
        h('div', { class: 'still' }, h('slot')),
        h('p', { class: 'soon', role: 'note' },
          h('strong', { text: `${figure} · ${title}` }),
          ' — a still of the figure; the live version is coming soon.')),
    );
    this.setAttribute('data-ready', '');
  }
}

