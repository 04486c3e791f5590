// Number formatting that is still done in JS.
//
// It should not be: a number should print one way on the canvas, in the
// tiles and in the CLI, from one format module in Rust (issue 15, item 4).
// w15.2, w15.3 and w15.4 already take their readouts' text from the facade
// (`readout_text`, `Kernels.format`). What is left here, until the Smoother
// facade offers the same: w15.1's tiles and slider outputs (smoother.js,
// READOUTS and sync), w15.3's fitted exponent (orderings.js, `toFixed(2)`).

const SUPERSCRIPT = { '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };

/** 8.7×10⁻⁷, as the figure writes small numbers. */
export const scientific = (v) => {
  const [m, e] = v.toExponential(1).split('e');
  return `${m}×10${[...e.replace('+', '')].map((c) => SUPERSCRIPT[c]).join('')}`;
};
