//! w15.3, the ordering comparer, as JavaScript sees it.
//!
//! ```text
//! const o = new Orderings("apartment");       // the four orderings' counts
//! for (let k = 0; k < o.count; k++) {          // the time is JavaScript's clock
//!   if (!o.prepare(k)) continue;               // false: too big to time live
//!   const n = o.timing_repeats(k);
//!   o.factorize(k, n);                         // warm-up: let the engine tier up
//!   for (let b = 0; b < o.timing_batches(k); b++) {
//!     const t0 = performance.now();
//!     o.factorize(k, n);                       // n numeric factorizations, nothing else
//!     o.record_time(k, performance.now() - t0, n);
//!   }
//! }
//! while (o.advance_agreement()) { … }          // one solve per task; then o.max_diff ≈ 1e-15
//! while (o.advance_series()) { … }             // one size of the sweep per frame
//! o.render(w, h, devicePixelRatio);
//! ```
//!
//! `std::time::Instant` panics on wasm32, and a figure should not own a
//! clock anyway: Rust prepares each ordering's factorization (ordering,
//! linearization, symbolic analysis, allocation), runs exactly `n` numeric
//! factorizations when asked, and turns the elapsed times the page measured
//! into the per-factorization time the bars show: the fastest batch, since
//! on a shared machine interference only ever adds time.

use springs_widgets::orderings::{
    hit_test_orderings, render_orderings, Factorization, OrderingsHover, OrderingsState, Problem,
    COMPARED, MAX_POSES, MIN_POSES,
};
use springs_widgets::sparsity::format::{count, flops, millis, scientific};
use wasm_bindgen::prelude::*;

use crate::error::{in_range, js, js_string, whole, FigureError, Text};
use crate::frame::{canvas_api, Frame, FrameSize};

/// One timed batch should cost about this many flops (a few ms of wasm),
/// well above `performance.now()`'s resolution (100 µs when the page is
/// not cross-origin isolated).
const BATCH_FLOPS: f64 = 4e6;
/// At most this many factorizations in one batch.
const MAX_REPEATS: f64 = 2000.0;
/// Timed batches per ordering: five, or two when one factorization is
/// big enough (this many flops) to keep the page busy for a while.
const BATCHES: u32 = 5;
const BIG_FLOPS: u64 = 50_000_000;

/// w15.3: nnz(L), fill edges, flops and the factorization time of four
/// orderings on one problem, their solutions' agreement, and nnz(L) against
/// size on the synthetic loop.
#[wasm_bindgen]
pub struct Orderings {
    state: OrderingsState,
    /// Prepared factorizations, per ordering, while the page times them.
    timers: Vec<Option<Factorization>>,
    /// Measured ms per factorization, per ordering.
    samples: Vec<Vec<f64>>,
    /// Bumped whenever the problem changes, so the page can drop stale work.
    generation: u32,
    hovered: Option<OrderingsHover>,
    /// The last render and its size, for hit tests.
    frame: Frame,
}

canvas_api!(Orderings);

fn refused(e: impl std::fmt::Display) -> FigureError {
    FigureError::new(e.to_string())
}

/// `synthetic:<poses>` out of range is refused, as the size control refuses
/// it, rather than clamped by the name's parser.
fn check_named_size(name: &str) -> Result<(), FigureError> {
    match name
        .trim()
        .strip_prefix("synthetic:")
        .map(|n| n.trim().parse::<usize>())
    {
        Some(Ok(poses)) if !(MIN_POSES..=MAX_POSES).contains(&poses) => Err(FigureError::new(
            format!("size must be between {MIN_POSES} and {MAX_POSES} poses, got {poses}"),
        )),
        _ => Ok(()),
    }
}

/// The plain-Rust API, tested natively.
impl Orderings {
    pub fn try_new(preset: &str) -> Result<Orderings, FigureError> {
        crate::panic_hook::install();
        check_named_size(preset)?;
        let problem: Problem = preset.parse().map_err(refused)?;
        Ok(Orderings {
            state: OrderingsState::new(problem).map_err(refused)?,
            timers: (0..COMPARED.len()).map(|_| None).collect(),
            samples: vec![Vec::new(); COMPARED.len()],
            generation: 0,
            hovered: None,
            frame: Frame::default(),
        })
    }

    pub fn state(&self) -> &OrderingsState {
        &self.state
    }

    /// After any change of problem: times, timers and hover start over.
    fn changed(&mut self) {
        self.timers.iter_mut().for_each(|t| *t = None);
        self.samples.iter_mut().for_each(Vec::clear);
        self.state.clear_times();
        self.hovered = None;
        self.generation = self.generation.wrapping_add(1);
    }

    /// `loop`, `hub`, `apartment`, `chain`, `synthetic` (at the size
    /// control's value) or `synthetic:<poses>`.
    pub fn try_set_preset(&mut self, name: &str) -> Result<(), FigureError> {
        // The state clears its times and agreement on any switch.
        check_named_size(name)?;
        self.state.set_problem(name).map_err(refused)?;
        self.changed();
        Ok(())
    }

    /// The size control: the synthetic loop with this many poses (a whole
    /// number, 50–5,000), which becomes the problem compared.
    pub fn try_set_size(&mut self, poses: f64) -> Result<(), FigureError> {
        let (lo, hi) = (MIN_POSES as f64, MAX_POSES as f64);
        let poses = in_range("size", poses, lo, hi, "poses")?;
        if poses.fract() != 0.0 {
            return Err(FigureError::new(format!(
                "size must be a whole number of poses between {lo} and {hi}, got {poses}"
            )));
        }
        let before = self.state.problem();
        self.state.set_size(poses as usize).map_err(refused)?;
        if !matches!(self.state.problem(), Problem::Synthetic { .. }) {
            self.state.set_problem("synthetic").map_err(refused)?;
        }
        if self.state.problem() != before {
            self.changed();
        }
        Ok(())
    }

    fn index(&self, k: u32) -> Result<usize, FigureError> {
        let n = self.state.rows().len();
        let k = k as usize;
        if k < n {
            Ok(k)
        } else {
            Err(FigureError::new(format!(
                "ordering index must be between 0 and {}, got {k}",
                n.saturating_sub(1)
            )))
        }
    }

    /// Prepares ordering `k` for timing; `Ok(false)` when one factorization
    /// is too costly to time live (nothing is allocated then).
    pub fn try_prepare(&mut self, k: u32) -> Result<bool, FigureError> {
        let k = self.index(k)?;
        if !self.state.rows()[k].timeable() {
            return Ok(false);
        }
        if self.timers[k].is_none() {
            self.timers[k] = Some(self.state.factorization(k).map_err(refused)?);
        }
        Ok(true)
    }

    /// How many factorizations one timed batch of ordering `k` should run.
    pub fn try_timing_repeats(&self, k: u32) -> Result<u32, FigureError> {
        let k = self.index(k)?;
        let flops = self.state.rows()[k].counts.flops.max(1) as f64;
        Ok(libm::ceil(BATCH_FLOPS / flops).clamp(1.0, MAX_REPEATS) as u32)
    }

    /// How many batches of ordering `k` the page should time.
    pub fn try_timing_batches(&self, k: u32) -> Result<u32, FigureError> {
        let k = self.index(k)?;
        Ok(if self.state.rows()[k].counts.flops > BIG_FLOPS {
            2
        } else {
            BATCHES
        })
    }

    /// Exactly `repeats` numeric factorizations of prepared ordering `k`.
    pub fn try_factorize(&mut self, k: u32, repeats: u32) -> Result<(), FigureError> {
        let k = self.index(k)?;
        if !(1..=MAX_REPEATS as u32).contains(&repeats) {
            return Err(FigureError::new(format!(
                "repeats must be between 1 and {MAX_REPEATS}, got {repeats}"
            )));
        }
        let f = self.timers[k].as_mut().ok_or_else(|| {
            FigureError::new(format!(
                "ordering {k} is not prepared: call prepare({k}) before timing it"
            ))
        })?;
        for _ in 0..repeats {
            f.factorize_once().map_err(refused)?;
        }
        Ok(())
    }

    /// The page's measurement: `elapsed_ms` for `repeats` factorizations
    /// of ordering `k`. The bar shows the fastest batch recorded, per
    /// factorization.
    pub fn try_record_time(
        &mut self,
        k: u32,
        elapsed_ms: f64,
        repeats: u32,
    ) -> Result<(), FigureError> {
        let k = self.index(k)?;
        let elapsed = in_range("elapsed time", elapsed_ms, 0.0, 600_000.0, "ms")?;
        if repeats == 0 {
            return Err(FigureError::new("repeats must be at least 1, got 0"));
        }
        self.samples[k].push(elapsed / f64::from(repeats));
        let mut times = [f64::NAN; 4];
        for (t, samples) in times.iter_mut().zip(&self.samples) {
            *t = fastest(samples);
        }
        self.state.set_times(&times);
        Ok(())
    }

    /// Frees ordering `k`'s prepared factorization (its L).
    pub fn release(&mut self, k: u32) {
        if let Some(t) = self.timers.get_mut(k as usize) {
            *t = None;
        }
    }

    pub fn try_compute_agreement(&mut self) -> Result<f64, FigureError> {
        self.state.compute_agreement().map_err(refused)
    }

    pub fn try_advance_agreement(&mut self) -> Result<bool, FigureError> {
        self.state.advance_agreement().map_err(refused)
    }

    pub fn try_advance_series(&mut self) -> Result<bool, FigureError> {
        self.state.advance_series().map_err(refused)
    }

    pub fn try_render(&mut self, width: u32, height: u32, dpr: f64) -> Result<(), FigureError> {
        let size = FrameSize::new(width, height, dpr)?;
        let pixmap = render_orderings(&self.state, width, height, size.dpr);
        self.frame.store(pixmap, size.dpr);
        Ok(())
    }

    pub fn pixels(&self) -> &[u8] {
        self.frame.pixels()
    }

    /// Names the ordering row or the plot under (x, y) of the last render.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        let FrameSize {
            width: w,
            height: h,
            dpr,
        } = self.frame.size();
        self.hovered = hit_test_orderings(&self.state, w, h, dpr, x as f32, y as f32);
        self.hovered.and_then(|h| self.state.describe(&h))
    }

    /// Keyboard: the next (+1) or previous (−1) ordering's row, then the plot.
    pub fn focus_row(&mut self, delta: i32) -> Option<String> {
        let n = self.state.rows().len() as i64 + 1; // the rows, then the plot
        let at = match self.hovered {
            Some(OrderingsHover::Row { index }) => Some(index as i64),
            Some(OrderingsHover::Plot) => Some(n - 1),
            None => None,
        };
        let next = match at {
            Some(at) => (at + delta as i64).rem_euclid(n),
            None if delta < 0 => n - 1,
            None => 0,
        };
        self.hovered = Some(if next == n - 1 {
            OrderingsHover::Plot
        } else {
            OrderingsHover::Row {
                index: next as usize,
            }
        });
        self.hovered.and_then(|h| self.state.describe(&h))
    }

    pub fn clear_focus(&mut self) {
        self.hovered = None;
    }

    /// Readout `metric` (`nnz-l`, `fill`, `flops`, `ms`) of ordering `k`, or
    /// `max-diff` (any `k`), written as the figure writes it; `None` when
    /// unknown or not measured yet.
    pub fn readout_text(&self, metric: &str, k: u32) -> Option<String> {
        if metric == "max-diff" {
            return self.state.max_diff().map(scientific);
        }
        let row = self.row(k)?;
        Some(match metric {
            "nnz-l" => count(row.counts.nnz_l as u64),
            "fill" => count(row.counts.fill_edges as u64),
            "flops" => flops(row.counts.flops),
            "ms" => millis(row.time_ms?),
            _ => return None,
        })
    }

    /// Row `k` for an index from JavaScript: `None` unless a whole number
    /// in range (a `u32` parameter would wrap 2³² to 0 silently).
    fn js_row(&self, k: f64) -> Option<&springs_widgets::orderings::OrderingRow> {
        self.row(whole("ordering index", k).ok()?)
    }

    fn row(&self, k: u32) -> Option<&springs_widgets::orderings::OrderingRow> {
        self.state.rows().get(k as usize)
    }
}

/// The smallest of `xs`, NaN when empty.
fn fastest(xs: &[f64]) -> f64 {
    xs.iter().copied().reduce(f64::min).unwrap_or(f64::NAN)
}

/// The JavaScript API. Methods taking input return `Result`, so a bad value
/// becomes an exception with the message of [`FigureError`].
#[wasm_bindgen]
impl Orderings {
    /// `new Orderings("hub")`: the four orderings' counts on a preset.
    #[wasm_bindgen(constructor)]
    pub fn new(preset: Text) -> Result<Orderings, JsError> {
        let preset = &js_string("preset", &preset).map_err(js)?;
        Orderings::try_new(preset).map_err(js)
    }

    pub fn set_preset(&mut self, name: Text) -> Result<(), JsError> {
        let name = &js_string("preset", &name).map_err(js)?;
        self.try_set_preset(name).map_err(js)
    }

    pub fn set_size(&mut self, poses: f64) -> Result<(), JsError> {
        self.try_set_size(poses).map_err(js)
    }

    pub fn prepare(&mut self, k: f64) -> Result<bool, JsError> {
        self.try_prepare(whole("ordering index", k).map_err(js)?)
            .map_err(js)
    }

    pub fn timing_repeats(&self, k: f64) -> Result<u32, JsError> {
        self.try_timing_repeats(whole("ordering index", k).map_err(js)?)
            .map_err(js)
    }

    pub fn timing_batches(&self, k: f64) -> Result<u32, JsError> {
        self.try_timing_batches(whole("ordering index", k).map_err(js)?)
            .map_err(js)
    }

    pub fn factorize(&mut self, k: f64, repeats: f64) -> Result<(), JsError> {
        let k = whole("ordering index", k).map_err(js)?;
        let repeats = whole("repeats", repeats).map_err(js)?;
        self.try_factorize(k, repeats).map_err(js)
    }

    pub fn record_time(&mut self, k: f64, elapsed_ms: f64, repeats: f64) -> Result<(), JsError> {
        let k = whole("ordering index", k).map_err(js)?;
        let repeats = whole("repeats", repeats).map_err(js)?;
        self.try_record_time(k, elapsed_ms, repeats).map_err(js)
    }

    #[wasm_bindgen(js_name = release)]
    pub fn js_release(&mut self, k: f64) {
        if let Ok(k) = whole("ordering index", k) {
            self.release(k)
        }
    }

    /// Solves in every ordering within budget; the largest difference.
    pub fn compute_agreement(&mut self) -> Result<f64, JsError> {
        self.try_compute_agreement().map_err(js)
    }

    /// The agreement check one solve per call (the page yields between
    /// calls); false once the comparison is in.
    pub fn advance_agreement(&mut self) -> Result<bool, JsError> {
        self.try_advance_agreement().map_err(js)
    }

    /// Computes the next size of the sweep; false once complete.
    pub fn advance_series(&mut self) -> Result<bool, JsError> {
        self.try_advance_series().map_err(js)
    }

    #[wasm_bindgen(js_name = hover)]
    pub fn js_hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.hover(x, y)
    }

    #[wasm_bindgen(js_name = focus_row)]
    pub fn js_focus_row(&mut self, delta: i32) -> Option<String> {
        self.focus_row(delta)
    }

    #[wasm_bindgen(js_name = readout_text)]
    pub fn js_readout_text(&self, metric: Text, k: f64) -> Option<String> {
        let metric = &js_string("metric", &metric).ok()?;
        self.readout_text(metric, whole("ordering index", k).ok()?)
    }

    #[wasm_bindgen(js_name = clear_focus)]
    pub fn js_clear_focus(&mut self) {
        self.clear_focus()
    }

    /// The best-against-worst sentence and the agreement sentence.
    pub fn status(&self) -> String {
        format!(
            "{} {}",
            self.state.summary(),
            self.state.agreement_sentence()
        )
    }

    /// `hub`, …, or `synthetic`.
    #[wasm_bindgen(getter)]
    pub fn preset(&self) -> String {
        self.state.problem().name().to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn title(&self) -> String {
        self.state.problem().title()
    }

    /// The size control's value, in poses.
    #[wasm_bindgen(getter)]
    pub fn size(&self) -> u32 {
        self.state.size() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn min_size(&self) -> u32 {
        MIN_POSES as u32
    }

    #[wasm_bindgen(getter)]
    pub fn max_size(&self) -> u32 {
        MAX_POSES as u32
    }

    #[wasm_bindgen(getter)]
    pub fn generation(&self) -> u32 {
        self.generation
    }

    /// How many orderings are compared (4).
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> u32 {
        self.state.rows().len() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn nnz_omega(&self) -> f64 {
        self.state
            .rows()
            .first()
            .map_or(0.0, |r| r.counts.nnz_omega as f64)
    }

    /// Ordering `k`'s stable name (`min-degree`, …).
    pub fn ordering_name(&self, k: f64) -> Option<String> {
        Some(self.js_row(k)?.ordering.name().to_string())
    }

    pub fn nnz_l(&self, k: f64) -> Option<f64> {
        Some(self.js_row(k)?.counts.nnz_l as f64)
    }

    pub fn density(&self, k: f64) -> Option<f64> {
        Some(self.js_row(k)?.counts.density())
    }

    pub fn fill_edges(&self, k: f64) -> Option<f64> {
        Some(self.js_row(k)?.counts.fill_edges as f64)
    }

    pub fn flops(&self, k: f64) -> Option<f64> {
        Some(self.js_row(k)?.counts.flops as f64)
    }

    /// The time of one factorization (fastest batch), ms; `undefined` until measured.
    pub fn ms(&self, k: f64) -> Option<f64> {
        self.js_row(k)?.time_ms
    }

    /// Whether ordering `k` is cheap enough to time live.
    pub fn timeable(&self, k: f64) -> bool {
        self.js_row(k).is_some_and(|r| r.timeable())
    }

    /// The largest difference between the solutions; `undefined` until computed.
    #[wasm_bindgen(getter)]
    pub fn max_diff(&self) -> Option<f64> {
        self.state.max_diff()
    }

    /// How many orderings the agreement check solved.
    #[wasm_bindgen(getter)]
    pub fn solved(&self) -> u32 {
        self.state.agreement().map_or(0, |a| a.num_solved() as u32)
    }

    #[wasm_bindgen(getter)]
    pub fn series_complete(&self) -> bool {
        self.state.series().is_complete()
    }

    #[wasm_bindgen(getter)]
    pub fn series_points(&self) -> u32 {
        self.state.series().points().len() as u32
    }

    /// The fitted exponent of nnz(L) ∝ nᵖ for ordering `k`, once two sizes are in.
    pub fn exponent(&self, k: f64) -> Option<f64> {
        let k = whole("ordering index", k).ok()?;
        self.state.series().exponent(k as usize)
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn names(o: &Orderings) -> Vec<String> {
        (0..o.count())
            .filter_map(|k| o.ordering_name(f64::from(k)))
            .collect()
    }

    #[test]
    fn hub_counts_and_a_timing_round() {
        let mut o = Orderings::try_new("hub").unwrap();
        assert_eq!(
            names(&o),
            [
                "min-degree",
                "chronological",
                "poses-first",
                "landmarks-first"
            ]
        );
        assert_eq!((o.nnz_l(3.0), o.fill_edges(3.0)), (Some(351.0), Some(20.0)));
        assert_eq!((o.nnz_l(2.0), o.fill_edges(2.0)), (Some(216.0), Some(5.0)));
        assert_eq!(o.ms(0.0), None);
        assert!(o
            .try_factorize(0, 1)
            .unwrap_err()
            .message()
            .contains("not prepared"));
        assert!(o.try_prepare(0).unwrap());
        let n = o.try_timing_repeats(0).unwrap();
        assert!((1..=2000).contains(&n), "{n}");
        o.try_factorize(0, n).unwrap();
        o.try_record_time(0, 3.0, 2).unwrap();
        o.try_record_time(0, 1.0, 2).unwrap();
        o.try_record_time(0, 10.0, 2).unwrap();
        assert_eq!(o.ms(0.0), Some(0.5), "the fastest batch, per factorization");
        assert_eq!(o.try_timing_batches(0).unwrap(), 5);
        assert_eq!(o.readout_text("ms", 0).as_deref(), Some("500\u{2009}µs"));
        assert_eq!(o.readout_text("ms", 1), None);
        assert_eq!(o.readout_text("nnz-l", 3).as_deref(), Some("351"));
        assert_eq!(o.ms(1.0), None);
        o.release(0);
        assert!(o.try_factorize(0, 1).is_err());
        let mut solves = 0;
        while o.try_advance_agreement().unwrap() {
            solves += 1;
        }
        assert_eq!(solves, 4);
        let stepped = o.max_diff();
        let d = o.try_compute_agreement().unwrap();
        assert_eq!(stepped, Some(d));
        assert!(d < 1e-9, "{d}");
        assert_eq!((o.max_diff(), o.solved()), (Some(d), 4));
        assert!(o.status().contains("Largest difference"), "{}", o.status());
    }

    #[test]
    fn the_size_control_compares_on_the_synthetic_loop() {
        let mut o = Orderings::try_new("apartment").unwrap();
        let g = o.generation();
        o.try_set_size(120.0).unwrap();
        assert_eq!((o.preset().as_str(), o.size()), ("synthetic", 120));
        assert_ne!(o.generation(), g);
        o.try_set_preset("hub").unwrap();
        assert_eq!((o.preset().as_str(), o.size()), ("hub", 120));
        assert!(o.try_set_size(49.0).is_err());
        assert!(o.try_set_size(5001.0).is_err());
        assert!(o.try_set_size(100.5).is_err());
        assert!(o.try_set_size(f64::NAN).is_err());
        assert_eq!(
            o.try_set_preset("synthetic:5001").unwrap_err().message(),
            "size must be between 50 and 5000 poses, got 5001"
        );
        assert!(Orderings::try_new("synthetic:49").is_err());
        assert!(o
            .try_set_preset("metis")
            .unwrap_err()
            .message()
            .contains("metis"));
        assert!(o
            .try_prepare(4)
            .unwrap_err()
            .message()
            .contains("between 0 and 3"));
        assert!(o.try_record_time(0, -1.0, 1).is_err());
        assert!(o.try_record_time(0, 1.0, 0).is_err());
        assert!(o.try_factorize(0, 0).is_err());
        assert!(Orderings::try_new("office").is_err());
        assert_eq!(o.preset(), "hub", "refusals change nothing");
    }

    #[test]
    fn the_sweep_fits_exponents() {
        let mut o = Orderings::try_new("loop").unwrap();
        assert_eq!(o.exponent(0.0), None);
        assert!(o.try_advance_series().unwrap());
        assert!(o.try_advance_series().unwrap());
        let md = o.exponent(0.0).unwrap();
        assert!(md > 0.8 && md < 1.3, "{md}");
        assert_eq!(o.series_points(), 2);
        assert!(!o.series_complete());
    }

    #[test]
    fn renders_and_names_rows() {
        let mut o = Orderings::try_new("hub").unwrap();
        o.try_render(960, 420, 1.0).unwrap();
        assert_eq!(o.pixels().len(), 960 * 420 * 4);
        let first = o.focus_row(1).unwrap();
        assert!(first.starts_with("min-degree: nnz(L) = 216"), "{first}");
        let plot = o.focus_row(-1).unwrap();
        assert!(plot.contains("synthetic loop"), "{plot}");
        let last = o.focus_row(-1).unwrap();
        assert!(last.starts_with("landmarks-first"), "{last}");
        assert_eq!(o.hover(-1.0, -1.0), None);
        assert!(o.try_render(10, 0, 1.0).is_err());
    }
}
