//! w15.3's figure: the [`OrderingsView`] a reader changes (problem, size),
//! the timing it runs on the caller's clock, and what the pointer and the
//! keyboard name.
//!
//! `std::time::Instant` panics on wasm32, and a figure should not own a
//! clock anyway: the figure prepares each ordering's factorization
//! (ordering, linearization, symbolic analysis, allocation), runs exactly
//! `n` numeric factorizations when asked, and turns the elapsed times the
//! caller measured into the per-factorization time the bars show: the
//! fastest batch, since on a shared machine interference only ever adds
//! time. It also says how large a batch is worth timing.
//!
//! ```
//! use springs_widgets::orderings::OrderingsFigure;
//! let mut fig = OrderingsFigure::new("hub")?;
//! for k in 0..fig.view().rows().len() {
//!     if !fig.prepare(k)? {
//!         continue; // too big to time live
//!     }
//!     let n = fig.timing_repeats(k)?;
//!     for _ in 0..fig.timing_batches(k)? {
//!         let t0 = 0.0; // the caller's clock, e.g. performance.now()
//!         fig.factorize(k, n)?;
//!         fig.record_time(k, t0 + 1.0, n)?;
//!     }
//! }
//! while fig.advance_agreement()? {} // one solve per call
//! assert!(fig.view().max_diff().unwrap() < 1e-9);
//! assert!(fig.readout_text("ms", 0).is_some());
//! # Ok::<(), springs_widgets::orderings::OrderingsError>(())
//! ```

use tiny_skia::Pixmap;

use super::{
    hit_test_orderings, Factorization, OrderingRow, OrderingsError, OrderingsFrames,
    OrderingsHover, OrderingsView, Problem, COMPARED, MAX_POSES, MIN_POSES,
};
use crate::canvas::Theme;
use crate::format::{count, exponent, flops, millis, scientific_in_text};
use crate::input::{in_range, CanvasSize, OutOfRange};

/// One timed batch should cost about this many flops (a few ms of wasm),
/// well above `performance.now()`'s resolution (100 µs when the page is
/// not cross-origin isolated).
const BATCH_FLOPS: f64 = 4e6;
/// At most this many factorizations in one batch.
pub const MAX_REPEATS: u32 = 2000;
/// Timed batches per ordering: five, or two when one factorization is
/// big enough (this many flops) to keep the page busy for a while.
const BATCHES: u32 = 5;
const BIG_FLOPS: u64 = 50_000_000;
/// The longest batch a caller may report, ms.
const MAX_ELAPSED_MS: f64 = 600_000.0;

/// w15.3: nnz(L), fill edges, flops and the factorization time of four
/// orderings on one problem, their solutions' agreement, and nnz(L) against
/// size on the synthetic loop.
pub struct OrderingsFigure {
    view: OrderingsView,
    /// Prepared factorizations, per ordering, while the caller times them.
    timers: Vec<Option<Factorization>>,
    /// Measured ms per factorization, per batch, per ordering.
    samples: Vec<Vec<f64>>,
    /// Bumped whenever the problem changes, so a caller can drop stale work.
    generation: u32,
    hovered: Option<OrderingsHover>,
    /// The last render's size, for hit tests.
    drawn: CanvasSize,
    /// The cached layer a size drag draws over.
    frames: OrderingsFrames,
}

/// `synthetic:<poses>` out of range is refused, as the size control refuses
/// it, rather than clamped by the name's parser.
fn check_named_size(name: &str) -> Result<(), OrderingsError> {
    match name
        .trim()
        .strip_prefix("synthetic:")
        .map(|n| n.trim().parse::<usize>())
    {
        Some(Ok(poses)) if !(MIN_POSES..=MAX_POSES).contains(&poses) => {
            Err(OrderingsError::OutOfRange(OutOfRange {
                what: "size",
                value: poses as f64,
                lo: MIN_POSES as f64,
                hi: MAX_POSES as f64,
                unit: "poses",
            }))
        }
        _ => Ok(()),
    }
}

impl OrderingsFigure {
    /// The four orderings' counts on a problem: `loop`, `hub`, `apartment`,
    /// `chain`, `synthetic` or `synthetic:<poses>`.
    pub fn new(problem: &str) -> Result<OrderingsFigure, OrderingsError> {
        check_named_size(problem)?;
        let problem: Problem = problem.parse()?;
        Ok(OrderingsFigure {
            view: OrderingsView::new(problem)?,
            timers: (0..COMPARED.len()).map(|_| None).collect(),
            samples: vec![Vec::new(); COMPARED.len()],
            generation: 0,
            hovered: None,
            drawn: CanvasSize::UNDRAWN,
            frames: OrderingsFrames::default(),
        })
    }

    /// What is drawn.
    pub fn view(&self) -> &OrderingsView {
        &self.view
    }

    /// The problem's number: it changes whenever the problem does.
    pub fn generation(&self) -> u32 {
        self.generation
    }

    /// After any change of problem: times, timers and hover start over.
    fn changed(&mut self) {
        self.timers.iter_mut().for_each(|t| *t = None);
        self.samples.iter_mut().for_each(Vec::clear);
        self.view.clear_times();
        self.hovered = None;
        self.generation = self.generation.wrapping_add(1);
    }

    /// `loop`, `hub`, `apartment`, `chain`, `synthetic` (at the size
    /// control's value) or `synthetic:<poses>`.
    pub fn set_problem(&mut self, name: &str) -> Result<(), OrderingsError> {
        check_named_size(name)?;
        // The view clears its times and agreement on any switch.
        self.view.set_problem(name)?;
        self.changed();
        Ok(())
    }

    /// The size control: the synthetic loop with this many poses (a whole
    /// number, 50–5,000), which becomes the problem compared.
    pub fn set_size(&mut self, poses: f64) -> Result<(), OrderingsError> {
        let (lo, hi) = (MIN_POSES as f64, MAX_POSES as f64);
        let poses = in_range("size", poses, lo, hi, "poses")?;
        if poses.fract() != 0.0 {
            return Err(OrderingsError::SizeNotWhole { poses });
        }
        let before = self.view.problem();
        self.view.set_size(poses as usize)?;
        if !matches!(self.view.problem(), Problem::Synthetic { .. }) {
            self.view.set_problem("synthetic")?;
        }
        if self.view.problem() != before {
            self.changed();
        }
        Ok(())
    }

    fn index(&self, k: usize) -> Result<usize, OrderingsError> {
        if k < self.view.rows().len() {
            Ok(k)
        } else {
            Err(OrderingsError::NoSuchOrdering { index: k })
        }
    }

    /// Ordering `k`'s row, if there is one.
    pub fn row(&self, k: usize) -> Option<&OrderingRow> {
        self.view.rows().get(k)
    }

    /// Prepares ordering `k` for timing; `Ok(false)` when one factorization
    /// is too costly to time live (nothing is allocated then).
    pub fn prepare(&mut self, k: usize) -> Result<bool, OrderingsError> {
        let k = self.index(k)?;
        if !self.view.rows()[k].timeable() {
            return Ok(false);
        }
        if self.timers[k].is_none() {
            self.timers[k] = Some(self.view.factorization(k)?);
        }
        Ok(true)
    }

    /// How many factorizations one timed batch of ordering `k` should run.
    pub fn timing_repeats(&self, k: usize) -> Result<u32, OrderingsError> {
        let k = self.index(k)?;
        let flops = self.view.rows()[k].counts.flops.max(1) as f64;
        Ok(libm::ceil(BATCH_FLOPS / flops).clamp(1.0, f64::from(MAX_REPEATS)) as u32)
    }

    /// How many batches of ordering `k` the caller should time.
    pub fn timing_batches(&self, k: usize) -> Result<u32, OrderingsError> {
        let k = self.index(k)?;
        Ok(if self.view.rows()[k].counts.flops > BIG_FLOPS {
            2
        } else {
            BATCHES
        })
    }

    /// Exactly `repeats` numeric factorizations of prepared ordering `k`.
    pub fn factorize(&mut self, k: usize, repeats: u32) -> Result<(), OrderingsError> {
        let k = self.index(k)?;
        if !(1..=MAX_REPEATS).contains(&repeats) {
            return Err(OrderingsError::Repeats { repeats });
        }
        let f = self.timers[k]
            .as_mut()
            .ok_or(OrderingsError::NotPrepared { index: k })?;
        for _ in 0..repeats {
            f.factorize_once()?;
        }
        Ok(())
    }

    /// The caller's measurement: `elapsed_ms` for `repeats` factorizations
    /// of ordering `k`. The bar shows the fastest batch recorded, per
    /// factorization.
    pub fn record_time(
        &mut self,
        k: usize,
        elapsed_ms: f64,
        repeats: u32,
    ) -> Result<(), OrderingsError> {
        let k = self.index(k)?;
        let elapsed = in_range("elapsed time", elapsed_ms, 0.0, MAX_ELAPSED_MS, "ms")?;
        if repeats == 0 {
            return Err(OrderingsError::NoRepeats);
        }
        self.samples[k].push(elapsed / f64::from(repeats));
        let mut times = [f64::NAN; 4];
        for (t, samples) in times.iter_mut().zip(&self.samples) {
            *t = fastest(samples);
        }
        self.view.set_times(&times);
        Ok(())
    }

    /// Frees ordering `k`'s prepared factorization (its L).
    pub fn release(&mut self, k: usize) {
        if let Some(t) = self.timers.get_mut(k) {
            *t = None;
        }
    }

    /// Solves in every ordering within budget; the largest difference.
    pub fn compute_agreement(&mut self) -> Result<f64, OrderingsError> {
        self.view.compute_agreement()
    }

    /// The agreement check one solve per call; false once it is in.
    pub fn advance_agreement(&mut self) -> Result<bool, OrderingsError> {
        self.view.advance_agreement()
    }

    /// Computes the next size of the sweep; false once complete.
    pub fn advance_series(&mut self) -> Result<bool, OrderingsError> {
        self.view.advance_series()
    }

    /// The palette the figure is drawn in (a reader's colour scheme).
    pub fn set_theme(&mut self, theme: Theme) {
        self.view.set_theme(theme);
    }

    /// The figure, `width × height` device pixels at `dpr`, remembered for
    /// the hit tests that follow.
    pub fn render(&mut self, width: u32, height: u32, dpr: f64) -> Result<Pixmap, OrderingsError> {
        let size = CanvasSize::new(width, height, dpr)?;
        let pixmap = self.frames.render(&self.view, width, height, size.dpr);
        self.drawn = size;
        Ok(pixmap)
    }

    /// Names the ordering row or the plot under (x, y) of the last render.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        let CanvasSize { width, height, dpr } = self.drawn;
        self.hovered = hit_test_orderings(&self.view, width, height, dpr, x as f32, y as f32);
        self.describe_hovered()
    }

    /// Keyboard: the next (+1) or previous (−1) ordering's row, then the plot.
    pub fn focus_row(&mut self, delta: i32) -> Option<String> {
        let n = self.view.rows().len() as i64 + 1; // the rows, then the plot
        let at = match self.hovered {
            Some(OrderingsHover::Row { index }) => Some(index as i64),
            Some(OrderingsHover::Plot) => Some(n - 1),
            None => None,
        };
        let next = match at {
            Some(at) => (at + i64::from(delta)).rem_euclid(n),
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
        self.describe_hovered()
    }

    fn describe_hovered(&self) -> Option<String> {
        self.hovered.and_then(|h| self.view.describe(&h))
    }

    pub fn clear_focus(&mut self) {
        self.hovered = None;
    }

    /// Readout `metric` (`nnz-l`, `fill`, `flops`, `ms`, `exponent`) of ordering `k`, or
    /// `max-diff` (any `k`), written as the figure writes it; `None` when
    /// unknown or not measured yet.
    pub fn readout_text(&self, metric: &str, k: usize) -> Option<String> {
        if metric == "max-diff" {
            return self.view.max_diff().map(|d| scientific_in_text(d, 2));
        }
        if metric == "exponent" {
            return self.view.series().exponent(k).map(exponent);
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

    /// The best-against-worst sentence and the agreement sentence.
    pub fn status(&self) -> String {
        format!("{} {}", self.view.summary(), self.view.agreement_sentence())
    }
}

/// The smallest of `xs`, NaN when empty.
fn fastest(xs: &[f64]) -> f64 {
    xs.iter().copied().reduce(f64::min).unwrap_or(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(o: &OrderingsFigure) -> Vec<&'static str> {
        o.view().rows().iter().map(|r| r.ordering.name()).collect()
    }

    #[test]
    fn hub_counts_and_a_timing_round() {
        let mut o = OrderingsFigure::new("hub").unwrap();
        assert_eq!(
            names(&o),
            [
                "min-degree",
                "chronological",
                "poses-first",
                "landmarks-first"
            ]
        );
        let counts = |o: &OrderingsFigure, k| {
            let r = o.row(k).unwrap();
            (r.counts.nnz_l, r.counts.fill_edges)
        };
        assert_eq!((counts(&o, 3), counts(&o, 2)), ((351, 20), (216, 5)));
        assert_eq!(o.row(0).unwrap().time_ms, None);
        assert!(o
            .factorize(0, 1)
            .unwrap_err()
            .to_string()
            .contains("not prepared"));
        assert!(o.prepare(0).unwrap());
        let n = o.timing_repeats(0).unwrap();
        assert!((1..=2000).contains(&n), "{n}");
        o.factorize(0, n).unwrap();
        o.record_time(0, 3.0, 2).unwrap();
        o.record_time(0, 1.0, 2).unwrap();
        o.record_time(0, 10.0, 2).unwrap();
        assert_eq!(
            o.row(0).unwrap().time_ms,
            Some(0.5),
            "the fastest batch, per factorization"
        );
        assert_eq!(o.timing_batches(0).unwrap(), 5);
        assert_eq!(o.readout_text("ms", 0).as_deref(), Some("500\u{2009}µs"));
        assert_eq!(o.readout_text("ms", 1), None);
        assert_eq!(o.readout_text("nnz-l", 3).as_deref(), Some("351"));
        o.release(0);
        assert!(o.factorize(0, 1).is_err());
        let mut solves = 0;
        while o.advance_agreement().unwrap() {
            solves += 1;
        }
        assert_eq!(solves, 4);
        let stepped = o.view().max_diff();
        let d = o.compute_agreement().unwrap();
        assert_eq!(stepped, Some(d));
        assert!(d < 1e-9, "{d}");
        assert!(o.status().contains("Largest difference"), "{}", o.status());
    }

    #[test]
    fn the_size_control_compares_on_the_synthetic_loop() {
        let mut o = OrderingsFigure::new("apartment").unwrap();
        let g = o.generation();
        o.set_size(120.0).unwrap();
        assert_eq!(o.view().problem(), Problem::Synthetic { poses: 120 });
        assert_ne!(o.generation(), g);
        o.set_problem("hub").unwrap();
        assert_eq!((o.view().problem().name(), o.view().size()), ("hub", 120));
        assert!(o.set_size(49.0).is_err());
        assert!(o.set_size(5001.0).is_err());
        assert_eq!(
            o.set_size(100.5).unwrap_err().to_string(),
            "size must be a whole number of poses between 50 and 5000, got 100.5"
        );
        assert!(o.set_size(f64::NAN).is_err());
        assert_eq!(
            o.set_problem("synthetic:5001").unwrap_err().to_string(),
            "size must be between 50 and 5000 poses, got 5001"
        );
        assert!(OrderingsFigure::new("synthetic:49").is_err());
        assert!(o
            .set_problem("metis")
            .unwrap_err()
            .to_string()
            .contains("metis"));
        assert_eq!(
            o.prepare(4).unwrap_err().to_string(),
            "ordering index must be between 0 and 3, got 4"
        );
        assert!(o.record_time(0, -1.0, 1).is_err());
        assert_eq!(
            o.record_time(0, 1.0, 0).unwrap_err().to_string(),
            "repeats must be at least 1, got 0"
        );
        assert_eq!(
            o.factorize(0, 0).unwrap_err().to_string(),
            "repeats must be between 1 and 2000, got 0"
        );
        assert!(OrderingsFigure::new("office").is_err());
        assert_eq!(o.view().problem().name(), "hub", "refusals change nothing");
    }

    #[test]
    fn renders_and_names_rows() {
        let mut o = OrderingsFigure::new("hub").unwrap();
        let pixmap = o.render(960, 420, 1.0).unwrap();
        assert_eq!((pixmap.width(), pixmap.height()), (960, 420));
        let first = o.focus_row(1).unwrap();
        assert!(first.starts_with("min-degree: nnz(L) = 216"), "{first}");
        let plot = o.focus_row(-1).unwrap();
        assert!(plot.contains("synthetic loop"), "{plot}");
        let last = o.focus_row(-1).unwrap();
        assert!(last.starts_with("landmarks-first"), "{last}");
        assert_eq!(o.hover(-1.0, -1.0), None);
        assert!(o.render(10, 0, 1.0).is_err());
    }
}
