//! The ordering comparer's state: one problem, the four orderings' costs,
//! the times the caller measured, how far apart their solutions are, and
//! the size sweep.

use std::fmt;

use springs_scenes::scene::Scene;
use springs_solver::ordering::{Ordering, OrderingError};
use springs_solver::symbolic::GraphStructure;
use springs_solver::SolverError;

use springs_solver::Values;

use super::agreement::{agreement, compare, solve_in, Agreement};
use super::factorize::Factorization;
use super::figure::MAX_REPEATS;
use super::problem::{ParseProblemError, Problem, MAX_POSES, MIN_POSES};
use super::series::{ScalingSeries, SERIES_SIZES};
use super::{count_elimination, Counts};
use crate::canvas::Theme;
use crate::input::{CanvasError, OutOfRange};

/// The four orderings compared, in the chapter's table order.
pub const COMPARED: [Ordering; 4] = [
    Ordering::MinimumDegree,
    Ordering::Chronological,
    Ordering::PosesFirst,
    Ordering::LandmarksFirst,
];

/// An ordering is timed only if one factorization costs at most this many
/// flops (≈ a second of wasm); beyond it the bar says so instead. The
/// poses-first factor of the 2,000-pose loop is 4.5 G.
pub const TIMING_FLOP_BUDGET: u64 = 1_000_000_000;
/// An ordering joins the agreement check only if one factorization costs at
/// most this many flops (a solve is a few dozen of them).
pub const SOLVE_FLOP_BUDGET: u64 = 100_000_000;

/// Why a request was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum OrderingsError {
    Problem(ParseProblemError),
    Ordering(OrderingError),
    Solver(SolverError),
    /// An ordering index outside `0..4`.
    NoSuchOrdering {
        index: usize,
    },
    /// A size or a measured time outside its range.
    OutOfRange(OutOfRange),
    /// A size between two whole numbers of poses.
    SizeNotWhole {
        poses: f64,
    },
    /// A timed batch of no factorizations, or of too many.
    Repeats {
        repeats: u32,
    },
    /// A time recorded for no factorization.
    NoRepeats,
    /// A batch asked of an ordering that was not prepared.
    NotPrepared {
        index: usize,
    },
    Canvas(CanvasError),
}

impl fmt::Display for OrderingsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OrderingsError::Problem(e) => e.fmt(f),
            OrderingsError::Ordering(e) => e.fmt(f),
            OrderingsError::Solver(e) => e.fmt(f),
            OrderingsError::NoSuchOrdering { index } => write!(
                f,
                "ordering index must be between 0 and {}, got {index}",
                COMPARED.len() - 1
            ),
            OrderingsError::OutOfRange(e) => e.fmt(f),
            OrderingsError::SizeNotWhole { poses } => write!(
                f,
                "size must be a whole number of poses between {MIN_POSES} and {MAX_POSES}, got {poses}"
            ),
            OrderingsError::Repeats { repeats } => write!(
                f,
                "repeats must be between 1 and {MAX_REPEATS}, got {repeats}"
            ),
            OrderingsError::NoRepeats => f.write_str("repeats must be at least 1, got 0"),
            OrderingsError::NotPrepared { index } => write!(
                f,
                "ordering {index} is not prepared: call prepare({index}) before timing it"
            ),
            OrderingsError::Canvas(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for OrderingsError {}

impl From<ParseProblemError> for OrderingsError {
    fn from(e: ParseProblemError) -> Self {
        OrderingsError::Problem(e)
    }
}

impl From<OrderingError> for OrderingsError {
    fn from(e: OrderingError) -> Self {
        OrderingsError::Ordering(e)
    }
}

impl From<OutOfRange> for OrderingsError {
    fn from(e: OutOfRange) -> Self {
        OrderingsError::OutOfRange(e)
    }
}

impl From<CanvasError> for OrderingsError {
    fn from(e: CanvasError) -> Self {
        OrderingsError::Canvas(e)
    }
}

impl From<SolverError> for OrderingsError {
    fn from(e: SolverError) -> Self {
        OrderingsError::Solver(e)
    }
}

/// One ordering's bar group.
#[derive(Clone, Debug, PartialEq)]
pub struct OrderingRow {
    pub ordering: Ordering,
    pub counts: Counts,
    /// One numeric factorization, as measured by the caller, in ms.
    pub time_ms: Option<f64>,
}

impl OrderingRow {
    /// Whether the caller should time this ordering (see
    /// [`TIMING_FLOP_BUDGET`]).
    pub fn timeable(&self) -> bool {
        self.counts.flops <= TIMING_FLOP_BUDGET
    }
}

/// The w15.3 figure's state.
#[derive(Clone, Debug)]
pub struct OrderingsView {
    problem: Problem,
    size: usize,
    scene: Scene,
    structure: GraphStructure,
    rows: Vec<OrderingRow>,
    agreement: Option<Agreement>,
    /// The solutions of an agreement check in progress, one per ordering
    /// (`None`: not solved yet, or over the budget).
    solving: Vec<Option<(Values, usize)>>,
    series: ScalingSeries,
    theme: Theme,
}

impl OrderingsView {
    /// The four orderings' costs on `problem`. Neither the agreement check
    /// nor the size sweep is computed yet: call
    /// [`compute_agreement`](Self::compute_agreement) and
    /// [`advance_series`](Self::advance_series) (or
    /// [`complete_series`](Self::complete_series)) when there is time.
    pub fn new(problem: Problem) -> Result<Self, OrderingsError> {
        let size = match problem {
            Problem::Synthetic { poses } => poses,
            Problem::Preset(_) => 500,
        };
        let (scene, structure, rows) = build(problem)?;
        Ok(OrderingsView {
            problem,
            size,
            scene,
            structure,
            rows,
            agreement: None,
            solving: Vec::new(),
            series: ScalingSeries::new(&COMPARED, &SERIES_SIZES),
            theme: Theme::Light,
        })
    }

    /// The palette it is drawn in.
    pub fn theme(&self) -> Theme {
        self.theme
    }

    pub fn set_theme(&mut self, theme: Theme) {
        self.theme = theme;
    }

    pub fn problem(&self) -> Problem {
        self.problem
    }

    /// Switches problem by name: `loop`, `hub`, `apartment`, `chain`, or
    /// `synthetic` (at the current [`size`](Self::size)) /
    /// `synthetic:<poses>`. Times and the agreement are cleared; the size
    /// sweep is kept.
    pub fn set_problem(&mut self, name: &str) -> Result<(), OrderingsError> {
        let problem = match name.trim() {
            "synthetic" => Problem::synthetic(self.size),
            other => other.parse()?,
        };
        self.switch(problem)
    }

    /// The size control, in poses, clamped to 50–5,000. It marks the size
    /// on the log–log plot and, when the problem is the synthetic loop,
    /// rebuilds it at that size.
    pub fn set_size(&mut self, poses: usize) -> Result<(), OrderingsError> {
        self.size = poses.clamp(MIN_POSES, MAX_POSES);
        match self.problem {
            Problem::Synthetic { poses } if poses != self.size => {
                self.switch(Problem::synthetic(self.size))
            }
            _ => Ok(()),
        }
    }

    /// The size control's value.
    pub fn size(&self) -> usize {
        self.size
    }

    fn switch(&mut self, problem: Problem) -> Result<(), OrderingsError> {
        let (scene, structure, rows) = build(problem)?;
        if let Problem::Synthetic { poses } = problem {
            self.size = poses;
        }
        self.problem = problem;
        self.scene = scene;
        self.structure = structure;
        self.rows = rows;
        self.agreement = None;
        self.solving.clear();
        Ok(())
    }

    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    pub fn structure(&self) -> &GraphStructure {
        &self.structure
    }

    /// The four orderings, in [`COMPARED`] order.
    pub fn rows(&self) -> &[OrderingRow] {
        &self.rows
    }

    /// The row of the ordering named `name` (`min-degree`, …).
    pub fn row(&self, name: &str) -> Option<&OrderingRow> {
        self.rows.iter().find(|r| r.ordering.name() == name)
    }

    /// The measured time of one factorization per ordering, in ms, in
    /// [`COMPARED`] order. Non-finite or negative entries mean "not
    /// measured".
    pub fn set_times(&mut self, ms: &[f64; 4]) {
        for (row, &t) in self.rows.iter_mut().zip(ms) {
            row.time_ms = (t.is_finite() && t >= 0.0).then_some(t);
        }
    }

    pub fn clear_times(&mut self) {
        for row in &mut self.rows {
            row.time_ms = None;
        }
    }

    /// A factorization of the current problem in ordering `index` (in
    /// [`COMPARED`] order), ready to be timed: prepare it once, time
    /// `factorize_once` as often as you like. Check
    /// [`OrderingRow::timeable`] first: preparing allocates all of L.
    pub fn factorization(&self, index: usize) -> Result<Factorization, OrderingsError> {
        let row = self
            .rows
            .get(index)
            .ok_or(OrderingsError::NoSuchOrdering { index })?;
        Ok(Factorization::prepare(&self.scene, &row.ordering)?)
    }

    /// Solves the problem in every ordering within [`SOLVE_FLOP_BUDGET`]
    /// and compares the solutions; returns the largest difference.
    pub fn compute_agreement(&mut self) -> Result<f64, OrderingsError> {
        let include: Vec<bool> = self
            .rows
            .iter()
            .map(|r| r.counts.flops <= SOLVE_FLOP_BUDGET)
            .collect();
        let orderings: Vec<Ordering> = self.rows.iter().map(|r| r.ordering.clone()).collect();
        let a = agreement(&self.scene, &orderings, &include)?;
        let d = a.max_diff;
        self.agreement = Some(a);
        Ok(d)
    }

    /// The agreement check one solve at a time, so a page can stay
    /// responsive between solves: solves the next ordering within
    /// [`SOLVE_FLOP_BUDGET`] and returns `Ok(true)`, or, when none is left,
    /// compares the solutions, installs the [`agreement`](Self::agreement)
    /// and returns `Ok(false)` (also once it is there).
    pub fn advance_agreement(&mut self) -> Result<bool, OrderingsError> {
        if self.agreement.is_some() {
            return Ok(false);
        }
        let next = self
            .rows
            .iter()
            .enumerate()
            .skip(self.solving.len())
            .find(|(_, r)| r.counts.flops <= SOLVE_FLOP_BUDGET)
            .map(|(k, _)| k);
        match next {
            Some(k) => {
                let solution = solve_in(&self.scene, &self.rows[k].ordering)?;
                self.solving.resize(k, None);
                self.solving.push(Some(solution));
                Ok(true)
            }
            None => {
                self.solving.resize(self.rows.len(), None);
                self.agreement = Some(compare(&self.solving));
                self.solving.clear();
                Ok(false)
            }
        }
    }

    /// Installs an agreement computed elsewhere (a worker, a cache, a
    /// test that must not depend on the last bits of a floating-point
    /// solve); ignored unless it has one flag per ordering.
    pub fn set_agreement(&mut self, agreement: Agreement) {
        if agreement.solved.len() == self.rows.len() {
            self.agreement = Some(agreement);
        }
    }

    /// The last agreement check, if any.
    pub fn agreement(&self) -> Option<&Agreement> {
        self.agreement.as_ref()
    }

    /// The `max-diff` readout, once computed.
    pub fn max_diff(&self) -> Option<f64> {
        self.agreement.as_ref().map(|a| a.max_diff)
    }

    pub fn series(&self) -> &ScalingSeries {
        &self.series
    }

    /// Computes the next size of the sweep; `false` once complete.
    pub fn advance_series(&mut self) -> Result<bool, OrderingsError> {
        Ok(self.series.advance()?)
    }

    pub fn complete_series(&mut self) -> Result<(), OrderingsError> {
        Ok(self.series.complete()?)
    }
}

type Built = (Scene, GraphStructure, Vec<OrderingRow>);

fn build(problem: Problem) -> Result<Built, OrderingsError> {
    let scene = problem.scene();
    let structure = scene.graph().structure(&scene.initial)?;
    let rows = COMPARED
        .iter()
        .map(|o| {
            let order = o.variable_order(&structure)?;
            Ok(OrderingRow {
                ordering: o.clone(),
                counts: count_elimination(&structure, &order)?,
                time_ms: None,
            })
        })
        .collect::<Result<Vec<_>, OrderingError>>()?;
    Ok((scene, structure, rows))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparsity::Preset;

    #[test]
    fn times_are_validated_and_problems_switch() {
        let mut s = OrderingsView::new(Problem::Preset(Preset::Hub)).unwrap();
        s.set_times(&[0.5, f64::NAN, -1.0, 2.0]);
        let t: Vec<Option<f64>> = s.rows().iter().map(|r| r.time_ms).collect();
        assert_eq!(t, [Some(0.5), None, None, Some(2.0)]);
        assert!(s.set_problem("metis").is_err());
        assert_eq!(s.problem(), Problem::Preset(Preset::Hub));
        s.set_size(7).unwrap();
        assert_eq!(s.size(), MIN_POSES);
        s.set_problem("synthetic").unwrap();
        assert_eq!(s.problem(), Problem::Synthetic { poses: 50 });
        s.set_size(120).unwrap();
        assert_eq!(s.problem(), Problem::Synthetic { poses: 120 });
        assert!(s.rows().iter().all(|r| r.time_ms.is_none()));
        assert!(matches!(
            s.factorization(4),
            Err(OrderingsError::NoSuchOrdering { index: 4 })
        ));
    }

    #[test]
    fn the_agreement_one_solve_at_a_time_equals_all_at_once() {
        let mut s = OrderingsView::new(Problem::Preset(Preset::Loop)).unwrap();
        let mut solves = 0;
        while s.advance_agreement().unwrap() {
            solves += 1;
            assert!(s.agreement().is_none());
        }
        assert_eq!(solves, 4);
        let stepped = s.agreement().unwrap().clone();
        assert!(!s.advance_agreement().unwrap(), "done stays done");
        s.compute_agreement().unwrap();
        assert_eq!(s.agreement(), Some(&stepped));
        // A switch mid-way starts over.
        s.set_problem("hub").unwrap();
        assert!(s.advance_agreement().unwrap());
        s.set_problem("loop").unwrap();
        assert!(s.agreement().is_none());
        while s.advance_agreement().unwrap() {}
        assert_eq!(s.agreement().unwrap().num_solved(), 4);
    }
}
