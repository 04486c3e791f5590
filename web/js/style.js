// The rules every figure shares, inside its shadow root; each element adds
// its own (its `static style`), after these.
//
// Colours come in pairs, light and dark, through `light-dark()`: the base
// class sets `data-theme` on the element (its `theme` attribute or an
// ancestor's, else prefers-color-scheme), which picks the colour scheme.
// `--paper` is the canvas background of each palette (springs_widgets
// canvas::LIGHT / DARK `background`), so the stage and the drawing meet
// without a seam; the accent is the palettes' estimate blue.

export const SHARED_STYLE = `
:host { display: block; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
  color-scheme: light;
  --ink: light-dark(#222, #e8e6e1); --ink-soft: light-dark(#333, #d6d4cf);
  --muted: light-dark(#595959, #a9a9a6); --faded: light-dark(#6b6b6b, #8f8f8c);
  --paper: light-dark(#fff, #17191c); --wash: light-dark(#f6f5f1, #22252a);
  --line: light-dark(#d9d7d0, #3a3d42); --edge: light-dark(#b9b6ad, #5c6066);
  --accent: light-dark(#0072b2, #3d9be0); --accent-hover: light-dark(#005f94, #62b0ea);
  --on-accent: light-dark(#fff, #17191c);
  --pressed: light-dark(#e7f0f7, #1d3346); --pressed-ink: light-dark(#00507d, #9bd0f5);
  --warn: light-dark(#9c2a00, #ffa07a); --warn-wash: light-dark(#fbe9df, #3a2219);
  --warn-edge: light-dark(#d55e00, #d55e00);
  color: var(--ink); }
:host([data-theme="dark"]) { color-scheme: dark; }
:host([hidden]) { display: none; }
* { box-sizing: border-box; }
.figure { border: 1px solid var(--line); border-radius: 10px; background: var(--paper); overflow: hidden; }
.stage { position: relative; width: 100%; min-height: 260px; background: var(--paper); }
/* A finger on a canvas scrolls the page, unless the figure drags something
   there (w15.4's marker sets its own touch-action); a tap names what is under it. */
canvas { display: block; width: 100%; height: 100%; touch-action: manipulation; cursor: crosshair; }
/* Until the first frame, the element's own fallback (a PNG) shows in place. */
.fallback { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; background: var(--paper); }
::slotted(img) { display: block !important; width: 100% !important; height: 100% !important; object-fit: contain; border: 0 !important; border-radius: 0 !important; }
::slotted(:not(img)) { display: none; }
canvas:focus-visible { outline: 3px solid var(--accent); outline-offset: -3px; }
.hint { margin: 0; padding: 6px 14px; min-height: 2.2em; font-size: 13.5px; color: var(--muted);
  border-top: 1px solid var(--line); background: var(--wash); }
.hint b { color: var(--ink); font-weight: 600; }
.controls { display: flex; flex-wrap: wrap; gap: 10px 18px; align-items: end; padding: 12px 14px;
  margin: 0; min-width: 0; border: 0; border-top: 1px solid var(--line); }
.group { display: flex; flex-direction: column; gap: 3px; min-width: 0; }
/* No text-transform: the labels hold math ("NNZ(L) ∝ Nᵖ" is not nnz(L) ∝ Nᵖ). */
.group > span, .group > label { font-size: 12.5px; color: var(--muted); }
.row { display: flex; gap: 6px; align-items: center; }
button, select, input { font: inherit; font-size: 14px; }
button { border: 1px solid var(--edge); background: var(--paper); color: var(--ink); border-radius: 7px; padding: 6px 12px;
  cursor: pointer; min-height: 34px; }
button:hover { background: var(--wash); }
button:focus-visible, select:focus-visible, input:focus-visible { outline: 3px solid var(--accent); outline-offset: 1px; }
button[aria-pressed="true"] { background: var(--pressed); border-color: var(--accent); color: var(--pressed-ink); font-weight: 600; }
button.primary { background: var(--accent); border-color: var(--accent); color: var(--on-accent); }
button.primary:hover { background: var(--accent-hover); }
button:disabled, select:disabled, input:disabled { opacity: .45; cursor: not-allowed; }
select { border: 1px solid var(--edge); border-radius: 7px; padding: 5px 8px; background: var(--paper); color: var(--ink); min-height: 34px; }
input[type=range] { width: 150px; accent-color: var(--accent); touch-action: none; }
output { font-variant-numeric: tabular-nums; min-width: 3.6em; font-size: 14px; }
.tile { display: flex; flex-direction: column; gap: 1px; }
.tile-name { font-size: 12px; line-height: 1.25; color: var(--muted); }
.announce { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap; margin: 0; }
.status { margin: 0; padding: 7px 14px 9px; font-size: 13px; color: var(--muted); }
.error { color: var(--warn); font-weight: 600; }
.stopped.status { color: var(--warn); font-weight: 600; background: var(--warn-wash); border-top: 1px solid var(--line); }
.figure.stopped canvas { opacity: .35; }
@media (max-width: 640px) {
  .controls { gap: 10px 14px; }
}
/* A fingertip is ≈ 44 CSS px: every control at least that on touch screens. */
@media (pointer: coarse) {
  button, select, input[type=file] { min-height: 44px; }
  input[type=range] { height: 44px; }
  input[type=checkbox], input[type=radio] { width: 24px; height: 44px; }
}
`;
