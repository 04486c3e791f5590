//! What is under the pointer in the ordering comparer, and the sentence
//! that names it: an ordering's row of bars, or the log–log plot.

use crate::format::{count, flops, millis, percent};

use super::bars::grid;
use super::layout::layout;
use super::OrderingsView;

/// Something the pointer can be over.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OrderingsHover {
    /// Ordering `index`'s row of bars (in [`COMPARED`](super::COMPARED) order).
    Row { index: usize },
    /// The log–log plot of nnz(L) against size.
    Plot,
}

/// The row or plot under the CSS-pixel point `(x_css, y_css)`, measured
/// under exactly the layout [`render_orderings`](super::render_orderings)
/// used for the same size and `dpr`.
pub fn hit_test_orderings(
    state: &OrderingsView,
    width_px: u32,
    height_px: u32,
    dpr: f32,
    x_css: f32,
    y_css: f32,
) -> Option<OrderingsHover> {
    if !(x_css.is_finite() && y_css.is_finite()) {
        return None;
    }
    let lay = layout(state, width_px, height_px, dpr);
    if lay.plot.contains(x_css, y_css) {
        return Some(OrderingsHover::Plot);
    }
    if !lay.table.contains(x_css, y_css) {
        return None;
    }
    let g = grid(state, &lay)?;
    let at = (y_css - g.top) / g.row_h;
    let index = at.floor();
    (at >= 0.0 && (index as usize) < state.rows().len()).then_some(OrderingsHover::Row {
        index: index as usize,
    })
}

impl OrderingsView {
    /// One line naming what `hover` points at; `None` for a row out of
    /// range.
    pub fn describe(&self, hover: &OrderingsHover) -> Option<String> {
        match *hover {
            OrderingsHover::Row { index } => {
                let row = self.rows().get(index)?;
                let c = &row.counts;
                let time = match row.time_ms {
                    Some(ms) => format!("one factorization {}", millis(ms)),
                    None if !row.timeable() => "too big to time live".to_string(),
                    None => "not timed yet".to_string(),
                };
                Some(format!(
                    "{}: nnz(L) = {} ({} of dense), {} fill edge{}, {} flops, {time}",
                    row.ordering.name(),
                    count(c.nnz_l as u64),
                    percent(c.density()),
                    count(c.fill_edges as u64),
                    if c.fill_edges == 1 { "" } else { "s" },
                    flops(c.flops),
                ))
            }
            OrderingsHover::Plot => {
                let s = self.series();
                let fitted: Vec<String> = s
                    .orderings()
                    .iter()
                    .enumerate()
                    .filter_map(|(k, o)| {
                        Some(format!(
                            "{} {}",
                            o.name(),
                            crate::format::exponent(s.exponent(k)?)
                        ))
                    })
                    .collect();
                Some(if fitted.is_empty() {
                    "nnz(L) against poses on the synthetic loop: the sweep is still running"
                        .to_string()
                } else {
                    format!(
                        "nnz(L) ∝ nᵖ on the synthetic loop ({} of {} sizes): p = {}",
                        s.points().len(),
                        s.sizes().len(),
                        fitted.join(", ")
                    )
                })
            }
        }
    }

    /// "poses-first against min-degree: 2.2× the storage, 8.5× the flops."
    pub fn summary(&self) -> String {
        super::bars::summary(self).unwrap_or_default()
    }

    /// The agreement sentence: the largest difference between the
    /// solutions, or why it is not there.
    pub fn agreement_sentence(&self) -> String {
        super::bars::agreement_texts(self)
            .into_iter()
            .next()
            .unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orderings::Problem;
    use crate::sparsity::Preset;

    #[test]
    fn rows_and_the_plot_are_found_and_named() {
        let s = OrderingsView::new(Problem::Preset(Preset::Hub)).unwrap();
        for dpr in [1.0f32, 2.0] {
            let (w, h) = ((960.0 * dpr) as u32, (420.0 * dpr) as u32);
            let lay = layout(&s, w, h, dpr);
            let g = grid(&s, &lay).unwrap();
            let x = lay.table.x + 20.0;
            for index in 0..4 {
                let y = g.top + (index as f32 + 0.5) * g.row_h;
                assert_eq!(
                    hit_test_orderings(&s, w, h, dpr, x, y),
                    Some(OrderingsHover::Row { index })
                );
            }
            let p = lay.plot;
            assert_eq!(
                hit_test_orderings(&s, w, h, dpr, p.x + 0.5 * p.w, p.y + 0.5 * p.h),
                Some(OrderingsHover::Plot)
            );
        }
        assert_eq!(hit_test_orderings(&s, 960, 420, 1.0, f32::NAN, 1.0), None);
        assert_eq!(hit_test_orderings(&s, 960, 420, 1.0, 1.0, 1.0), None);
        let lf = s.describe(&OrderingsHover::Row { index: 3 }).unwrap();
        assert!(
            lf.starts_with(
                "landmarks-first: nnz(L) = 351 (100.0\u{2009}% of dense), 20 fill edges"
            ),
            "{lf}"
        );
        assert!(lf.ends_with("not timed yet"), "{lf}");
        assert_eq!(s.describe(&OrderingsHover::Row { index: 4 }), None);
        assert!(s
            .describe(&OrderingsHover::Plot)
            .unwrap()
            .contains("still running"));
        assert!(s.agreement_sentence().contains("not computed yet"));
        assert!(
            s.summary()
                .starts_with("landmarks-first against min-degree"),
            "{}",
            s.summary()
        );
    }
}
