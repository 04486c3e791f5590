// The rules every figure shares, inside its shadow root; each element adds
// its own (its `static style`), after these.

export const SHARED_STYLE = `
:host { display: block; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
  color: #222; --accent: #0072b2; --line: #d9d7d0; --wash: #f6f5f1; --warn: #9c2a00; }
:host([hidden]) { display: none; }
* { box-sizing: border-box; }
.figure { border: 1px solid var(--line); border-radius: 10px; background: #fff; overflow: hidden; }
.stage { position: relative; width: 100%; min-height: 260px; background: #fff; }
/* A finger on a canvas scrolls the page, unless the figure drags something
   there (w15.4's marker sets its own touch-action); a tap names what is under it. */
canvas { display: block; width: 100%; height: 100%; touch-action: manipulation; cursor: crosshair; }
/* Until the first frame, the element's own fallback (a PNG) shows in place. */
.fallback { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; background: #fff; }
::slotted(img) { display: block !important; width: 100% !important; height: 100% !important; object-fit: contain; border: 0 !important; border-radius: 0 !important; }
::slotted(:not(img)) { display: none; }
canvas:focus-visible { outline: 3px solid var(--accent); outline-offset: -3px; }
.hint { margin: 0; padding: 6px 14px; min-height: 2.2em; font-size: 13.5px; color: #555;
  border-top: 1px solid var(--line); background: var(--wash); }
.hint b { color: #222; font-weight: 600; }
.controls { display: flex; flex-wrap: wrap; gap: 10px 18px; align-items: end; padding: 12px 14px;
  margin: 0; min-width: 0; border: 0; border-top: 1px solid var(--line); }
.group { display: flex; flex-direction: column; gap: 3px; min-width: 0; }
/* No text-transform: the labels hold math ("NNZ(L) ∝ Nᵖ" is not nnz(L) ∝ Nᵖ). */
.group > span, .group > label { font-size: 12.5px; color: #595959; }
.row { display: flex; gap: 6px; align-items: center; }
button, select, input { font: inherit; font-size: 14px; }
button { border: 1px solid #b9b6ad; background: #fff; color: #222; border-radius: 7px; padding: 6px 12px;
  cursor: pointer; min-height: 34px; }
button:hover { background: var(--wash); }
button:focus-visible, select:focus-visible, input:focus-visible { outline: 3px solid var(--accent); outline-offset: 1px; }
button[aria-pressed="true"] { background: #e7f0f7; border-color: var(--accent); color: #00507d; font-weight: 600; }
button.primary { background: var(--accent); border-color: var(--accent); color: #fff; }
button.primary:hover { background: #005f94; }
button:disabled, select:disabled, input:disabled { opacity: .45; cursor: not-allowed; }
select { border: 1px solid #b9b6ad; border-radius: 7px; padding: 5px 8px; background: #fff; min-height: 34px; }
input[type=range] { width: 150px; accent-color: var(--accent); touch-action: none; }
output { font-variant-numeric: tabular-nums; min-width: 3.6em; font-size: 14px; }
.tile { display: flex; flex-direction: column; gap: 1px; }
.tile-name { font-size: 12px; line-height: 1.25; color: #595959; }
.announce { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap; margin: 0; }
.status { margin: 0; padding: 7px 14px 9px; font-size: 13px; color: #555; }
.error { color: var(--warn); font-weight: 600; }
.stopped.status { color: var(--warn); font-weight: 600; background: #fbe9df; border-top: 1px solid var(--line); }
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
