//! Every number the chapter cites, recomputed on the default scenes.
//!
//! [`chapter_numbers`] returns one [`ChapterNumber`] per figure in the prose
//! and tables — the chapter's value beside ours. Numbers that follow from
//! arithmetic or from the graph's structure (the worked example, factor and
//! unknown counts, nnz(Ω), nnz(L) and fill under chronological, poses-first
//! and landmarks-first, the hub preset) are `exact`. The rest are
//! *calibrated* — the Apartment generator was tuned so that seed 42 lands on
//! them — each with its [`Tolerance`]: within 3 % ([`CALIBRATED`]) for
//! whatever depends on the simulated noise; within 2 % for minimum degree's
//! nnz(L) (a heuristic whose ties any solver breaks its own way); the flops
//! at the precision the chapter prints them ("130 k").
//! Three of the chapter's numbers cannot be reached at all, each carrying
//! a `note` saying why: Geman–McClure's weight, inconsistent with its own
//! residual, and minimum degree's flops with the ratio they set,
//! inconsistent with its own nnz(L) (below).
//!
//! The ordering table's minimum-degree row prints as "2 563 | 14.3% | 9134 k":
//! the fill column is 91 and the flops column 34 k (the prose says "34
//! thousand floating-point operations under a minimum-degree ordering", and
//! 743 k / 34 k is the "22×" it quotes). 91 is also the only reading the
//! graph allows: the pose cycle alone needs 52 fill edges, and 2563 − 1917
//! entries of fill need at least 72.
//!
//! The naive orderings' six exact rows are two integers
//! ([`ordering_identities`](crate::ordering_identities)): chronological's and
//! poses-first's 4 821 and 480 both say the landmarks' first sightings sum
//! to Σf = 122, landmarks-first's 10 935 and 1 002 that Σmₜ = 428 — the
//! Apartment's, both. Poses-first's flops depend on the first sightings alone,
//! and "130 k" holds for 221 704 of the sorted vectors with Σf = 122 — every
//! one with a landmark first seen at x₃₇ or later and another at x₂₂ or
//! later (`examples/structure_search/`'s `bound`, counted by the symbolic
//! elimination). Minimum degree's flops aside (below), the table is not
//! self-contradictory as far as we could tell: searched over which pose sees which reflector, one incidence
//! (`examples/structure_best.txt`) meets chronological's and poses-first's
//! rows and landmarks-first's flops and density at once, three fill edges
//! short of 1 002, with minimum degree's nnz(L) inside 2 % but its fill (83)
//! and flops (35.6 k) outside; none was found with minimum degree's rows
//! too. Only 77 of its 176 sightings could be made with the reflectors in
//! the floor plan's corners (they allowed 191 pose–reflector pairs in all,
//! for the chapter's 176), which is why calibrating that geometry could not
//! reach the table. With the reflectors hung anywhere on the walls, each
//! facing one side with its aperture ([`Mount`](crate::apartment::Mount)),
//! the Apartment reaches it (`examples/calibrate_search/`): all six exact
//! rows, minimum degree's nnz(L) and fill inside their tolerance, and
//! landmarks-first's flops 3 % high (766 k against 743 k).
//!
//! Minimum degree's flops cannot be met at the printed digits, nor with
//! them the ratio: with flops = Σⱼ cⱼ² over the 189 scalar columns of L
//! and Σⱼ cⱼ = nnz(L) = 2 563, Cauchy–Schwarz gives flops ≥ 2 563² / 189 =
//! 34 757, "35 k"; and then 743 k / 34 757 ≤ 21.4, "21×", not "22×". The
//! naive orderings' flops fit the same definition (chronological's 130 k
//! from Σf = 122 above).
//!
//! How the Apartment is solved, for every number here:
//!
//! * Levenberg–Marquardt with [`LmConfig::default`], from dead reckoning;
//! * "moved" is a pose's position shift from the initial estimate to the
//!   optimum; room C's is the mean over the poses inside room C;
//! * final drift is `‖t̂₅₄ − t₅₄‖`, the estimated last pose against the true
//!   one (home): for dead reckoning, "finished 1.66 m from where he started";
//! * nnz, fill and flops are the symbolic elimination's
//!   ([`springs_solver::symbolic`]), lower triangle with the diagonal;
//! * robustness: the chapter's own setup — its factrs listing's "Loop
//!   closures get the robust kernel; odometry does not need one": the
//!   [default false closure](FalseClosure::default) (1.6 m) with the kernel
//!   on the loop closures only ([`KernelScope::LoopClosures`]; the rows say
//!   "closures robust"), solved from dead reckoning. w15.1 guards every
//!   factor instead, so that its bad start can trap Geman–McClure
//!   ([`crate::outliers`] says why; [`crate::robustness`] has its numbers);
//!   [`apartment_numbers`] with [`KernelScope::All`] computes the table
//!   that way, its residuals and weights marked as not the chapter's. The
//!   weight is `w = ρ′(e)/e` at the optimum.
//!
//! ```no_run
//! for n in springs_scenes::chapter::chapter_numbers().unwrap() {
//!     println!("{:40} {:>10.4} {:>10.4}", n.name, n.chapter, n.ours);
//! }
//! ```

use std::fmt;

use springs_solver::factors::{FactorError, LinearFactor};
use springs_solver::optimizer::{gauss_newton, levenberg_marquardt, GnConfig, LmConfig, Solution};
use springs_solver::ordering::{Ordering, OrderingError};
use springs_solver::symbolic::{eliminate, Elimination, GraphStructure};
use springs_solver::{FactorGraph, Kernel, SolverError, Values};

use crate::apartment::{ApartmentConfig, ApartmentError, DEFAULT_SEED};
pub use crate::outliers::{with_false_closure, KernelScope};
use crate::outliers::{FalseClosure, OutlierError};
use crate::presets;
use crate::scene::{pose_shifts, FactorKind, Scene, SceneError};

/// One number of the chapter, and ours.
#[derive(Clone, Debug, PartialEq)]
// Serialize only: `note` is a `&'static str` of ours, never read from text.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ChapterNumber {
    pub name: String,
    pub chapter: f64,
    pub ours: f64,
    /// True when ours must equal the chapter's (to 1e-9); otherwise it is
    /// calibrated and must land within its [`Tolerance`].
    pub exact: bool,
    /// How close a calibrated number must land (unused when `exact`).
    pub tolerance: Tolerance,
    /// Why a calibrated number cannot match, when it cannot.
    pub note: Option<&'static str>,
}

/// How close a calibrated number must land to the chapter's.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum Tolerance {
    /// Within this fraction of the chapter's: |ours / chapter − 1| ≤ f
    /// (within 0.01 when the chapter says 0).
    Relative(f64),
    /// Equal at the printed precision: ours and the chapter's round to the
    /// same multiple of `unit` ("34 k" is unit 1000: ours in [33 500, 34 500)).
    Printed { unit: f64 },
}

/// The calibration's tolerance for every number that depends on noise.
pub const CALIBRATED: Tolerance = Tolerance::Relative(0.03);

impl Tolerance {
    /// The values that agree with `chapter`, `[lo, hi]`: what
    /// [`ChapterNumber::agrees`] accepts, and what the calibration searches
    /// aim at. A printed interval ends a billionth of its unit short of the
    /// next rounding (ours rounds to the chapter's printed digits).
    pub fn interval(self, chapter: f64) -> (f64, f64) {
        match self {
            Tolerance::Relative(_) if chapter == 0.0 => (-0.01, 0.01),
            Tolerance::Relative(f) => {
                let (a, b) = ((1.0 - f) * chapter, (1.0 + f) * chapter);
                (a.min(b), a.max(b))
            }
            Tolerance::Printed { unit } => {
                let n = (chapter / unit).round();
                ((n - 0.5) * unit, (n + 0.5 - 1e-9) * unit)
            }
        }
    }
}

impl ChapterNumber {
    fn exact(name: &str, chapter: f64, ours: f64) -> Self {
        ChapterNumber {
            name: name.to_string(),
            chapter,
            ours,
            exact: true,
            tolerance: CALIBRATED,
            note: None,
        }
    }

    fn calibrated(name: &str, chapter: f64, ours: f64) -> Self {
        ChapterNumber {
            exact: false,
            ..Self::exact(name, chapter, ours)
        }
    }

    fn within(name: &str, chapter: f64, ours: f64, tolerance: Tolerance) -> Self {
        ChapterNumber {
            tolerance,
            ..Self::calibrated(name, chapter, ours)
        }
    }

    fn unreachable(name: &str, chapter: f64, ours: f64, why: &'static str) -> Self {
        ChapterNumber {
            note: Some(why),
            ..Self::calibrated(name, chapter, ours)
        }
    }

    /// ours / chapter (`None` when the chapter's value is 0).
    pub fn ratio(&self) -> Option<f64> {
        (self.chapter != 0.0).then(|| self.ours / self.chapter)
    }

    /// Exact to 1e-9, or within the [`Tolerance`].
    pub fn agrees(&self) -> bool {
        if self.exact {
            return (self.ours - self.chapter).abs() <= 1e-9;
        }
        let (lo, hi) = self.tolerance.interval(self.chapter);
        lo <= self.ours && self.ours <= hi
    }
}

/// Why the numbers could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ChapterError {
    Apartment(ApartmentError),
    Solver(SolverError),
    Scene(SceneError),
    Outlier(OutlierError),
    Ordering(OrderingError),
    Factor(FactorError),
}

impl fmt::Display for ChapterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChapterError::Apartment(e) => write!(f, "apartment: {e}"),
            ChapterError::Solver(e) => write!(f, "solver: {e}"),
            ChapterError::Scene(e) => write!(f, "scene: {e}"),
            ChapterError::Outlier(e) => write!(f, "false closure: {e}"),
            ChapterError::Ordering(e) => write!(f, "ordering: {e}"),
            ChapterError::Factor(e) => write!(f, "factor: {e}"),
        }
    }
}

impl std::error::Error for ChapterError {}

macro_rules! from_error {
    ($($t:ty => $v:ident),*) => {$(
        impl From<$t> for ChapterError {
            fn from(e: $t) -> Self {
                ChapterError::$v(e)
            }
        }
    )*};
}

from_error!(
    ApartmentError => Apartment,
    SolverError => Solver,
    SceneError => Scene,
    OutlierError => Outlier,
    OrderingError => Ordering,
    FactorError => Factor
);

/// Levenberg–Marquardt with the default configuration from `initial`.
pub fn smooth(scene: &Scene, initial: &Values) -> Result<Solution, SolverError> {
    levenberg_marquardt(scene.graph(), initial.clone(), &LmConfig::default())
}

/// Every number the chapter cites, on the default scenes.
pub fn chapter_numbers() -> Result<Vec<ChapterNumber>, ChapterError> {
    let mut out = worked_example()?;
    out.extend(apartment_numbers(
        &ApartmentConfig::default(),
        DEFAULT_SEED,
        &FalseClosure::default(),
        KernelScope::LoopClosures,
    )?);
    out.extend(hub_numbers()?);
    Ok(out)
}

/// The 1-D worked example: prior y₀ = 0, odometry +1, +1, a fix y₂ = 1.5.
pub fn worked_example() -> Result<Vec<ChapterNumber>, ChapterError> {
    let mut g = FactorGraph::new();
    let f = |k: &[usize], a: &[f64], z: f64| LinearFactor::new(k, a, z, 1.0);
    let factors = [
        f(&[0], &[1.0], 0.0),
        f(&[0, 1], &[-1.0, 1.0], 1.0),
        f(&[1, 2], &[-1.0, 1.0], 1.0),
        f(&[2], &[1.0], 1.5),
    ];
    for factor in factors {
        g.add(factor?);
    }
    let start = Values::from_scalars(vec![0.0; 3]);
    let j0 = g.cost(&start);
    let s = gauss_newton(&g, start, &GnConfig::default())?;
    let y = &s.values.scalars;
    Ok(vec![
        ChapterNumber::exact("worked example: J at y = 0", 2.125, j0),
        ChapterNumber::exact("worked example: ŷ₀", -0.125, y[0]),
        ChapterNumber::exact("worked example: ŷ₁", 0.75, y[1]),
        ChapterNumber::exact("worked example: ŷ₂", 1.625, y[2]),
        ChapterNumber::exact("worked example: ŷ₁ − ŷ₀", 0.875, y[1] - y[0]),
        ChapterNumber::exact("worked example: final J", 1.0 / 32.0, s.report.final_cost()),
    ])
}

/// The four orderings of the chapter's table, in its order.
pub const TABLE_ORDERINGS: [Ordering; 4] = [
    Ordering::MinimumDegree,
    Ordering::Chronological,
    Ordering::PosesFirst,
    Ordering::LandmarksFirst,
];

/// One row of the chapter's ordering table, as printed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrderingRow {
    /// The ordering's name as `springs chapter` prints it.
    pub name: &'static str,
    pub nnz_l: f64,
    /// nnz(L) as a percentage of the dense lower triangle.
    pub percent: f64,
    pub fill: f64,
    /// Printed to the thousand ("34 k"): ours must round to it
    /// ([`FLOPS_PRINTED`]).
    pub flops: f64,
    /// How close our nnz(L) must land: `None`, exactly (the naive
    /// orderings leave no tie to break otherwise).
    pub nnz_tolerance: Option<Tolerance>,
    /// How close our fill must land: `None`, exactly.
    pub fill_tolerance: Option<Tolerance>,
}

/// The ordering table prints its flops to the thousand.
pub const FLOPS_PRINTED: Tolerance = Tolerance::Printed { unit: 1e3 };

/// The chapter's ordering table, one row per [`TABLE_ORDERINGS`] entry. Its
/// minimum-degree row prints as "2 563 | 14.3% | 9134 k": fill 91, flops
/// 34 k (see the module doc).
pub const ORDERING_TABLE: [OrderingRow; 4] = [
    OrderingRow {
        name: "min-degree",
        nnz_l: 2563.0,
        percent: 14.3,
        fill: 91.0,
        flops: 34e3,
        // A heuristic whose ties the chapter's solver may break otherwise:
        // nnz(L) within 2 %, the fill as calibrated.
        nnz_tolerance: Some(Tolerance::Relative(0.02)),
        fill_tolerance: Some(CALIBRATED),
    },
    OrderingRow {
        name: "chronological",
        nnz_l: 4821.0,
        percent: 26.9,
        fill: 480.0,
        flops: 130e3,
        nnz_tolerance: None,
        fill_tolerance: None,
    },
    OrderingRow {
        name: "poses-first",
        nnz_l: 4821.0,
        percent: 26.9,
        fill: 480.0,
        flops: 130e3,
        nnz_tolerance: None,
        fill_tolerance: None,
    },
    OrderingRow {
        name: "landmarks-first",
        nnz_l: 10935.0,
        percent: 60.9,
        fill: 1002.0,
        flops: 743e3,
        nnz_tolerance: None,
        fill_tolerance: None,
    },
];

/// The symbolic cost of each of [`TABLE_ORDERINGS`] on `structure`.
pub fn ordering_table(structure: &GraphStructure) -> Result<Vec<Elimination>, OrderingError> {
    TABLE_ORDERINGS
        .iter()
        .map(|o| Ok(eliminate(structure, &o.variable_order(structure)?)))
        .collect()
}

const SETUP_RESIDUAL: &str = "computed with the kernel on every factor (w15.1's scope); the \
     chapter's factrs listing guards only the loop closures, and with every factor robust the \
     false factor's residual and weight are not the chapter's";

const MD_FLOPS: &str = "inconsistent with its own nnz(L): flops = Σ c² over L's 189 columns, \
     with Σ c = 2 563, is at least 2 563² / 189 = 34 757 for any order (Cauchy–Schwarz): 35 k, not 34 k";

const FLOPS_RATIO: &str = "inconsistent with its own table: 743 k over minimum degree's flops, at \
     least 34 757 beside its nnz(L) of 2 563, is at most 21.4: 21×, not 22×";

const GM_WEIGHT: &str = "inconsistent with its own residual: Geman–McClure(1) at 34.7σ weighs \
     1/(1 + 34.7²)² ≈ 7e-7, not 2e-5";

/// The Apartment's numbers: Putting it together, the map that could not
/// be fixed, sparsity, the ordering table and the robustness table.
pub fn apartment_numbers(
    config: &ApartmentConfig,
    seed: u64,
    false_closure: &FalseClosure,
    scope: KernelScope,
) -> Result<Vec<ChapterNumber>, ChapterError> {
    let scene = config.build(seed)?;
    let mut out = Vec::new();
    let c = |name: &str, chapter: f64, ours: f64| ChapterNumber::calibrated(name, chapter, ours);
    let e =
        |name: &str, chapter: f64, ours: usize| ChapterNumber::exact(name, chapter, ours as f64);

    out.push(e("factors", 232.0, scene.graph().len()));
    out.push(e("unknowns", 189.0, scene.num_unknowns()));
    out.push(e("poses", 55.0, scene.initial.poses.len()));
    out.push(e("landmarks", 12.0, scene.initial.landmarks.len()));
    out.push(e("sightings", 176.0, scene.count(FactorKind::Sighting)));
    out.push(e(
        "odometry factors",
        54.0,
        scene.count(FactorKind::Odometry),
    ));

    let dr = &scene.initial;
    out.push(c(
        "dead reckoning: trajectory RMSE (m)",
        0.581,
        scene.trajectory_rmse(dr)?,
    ));
    out.push(c(
        "dead reckoning: final drift (m)",
        1.66,
        scene.final_drift(dr)?,
    ));

    let s = smooth(&scene, dr)?;
    let y = &s.values;
    out.push(c(
        "smoothed: trajectory RMSE (m)",
        0.197,
        scene.trajectory_rmse(y)?,
    ));
    out.push(c(
        "smoothed: landmark RMSE (m)",
        0.208,
        scene.landmark_rmse(y)?,
    ));
    out.push(c("smoothed: final drift (m)", 0.05, scene.final_drift(y)?));
    let closure = scene.indices_of(FactorKind::LoopClosure);
    let closure_e = closure
        .first()
        .and_then(|&k| scene.graph().factor(k))
        .map_or(f64::NAN, |f| f.error(y));
    out.push(c("smoothed: loop closure residual (σ)", 0.31, closure_e));
    let history = s.report.cost_history();
    let at = |k: usize| history.get(k).copied().unwrap_or(f64::NAN);
    out.push(c("J initial", 3780.0, at(0)));
    out.push(c("J after LM step 1", 599.0, at(1)));
    out.push(c("J after LM step 2", 161.0, at(2)));
    out.push(c("J after LM step 3", 117.0, at(3)));
    out.push(c("J final", 116.5, s.report.final_cost()));
    out.push(c("LM steps", 7.0, s.report.steps().len() as f64));
    out.push(c("mean residual (σ)", 0.88, scene.mean_error(y)?));
    out.push(c("worst factor (σ)", 2.6, scene.worst_factor(y)?.1));

    let shifts = pose_shifts(dr, y)?;
    let truth = scene.truth.as_ref().ok_or(SceneError::NoTruth)?;
    let room_mean = config.room_c_mean(&shifts, truth);
    out.push(c("pose 0 moves (m)", 0.0, shifts[0]));
    out.push(c("room C poses move (m, mean)", 0.4, room_mean));
    out.push(c(
        "last pose moves (m)",
        1.65,
        shifts.last().copied().unwrap_or(f64::NAN),
    ));

    let structure = scene.graph().structure(dr)?;
    let table = ordering_table(&structure)?;
    let dense = structure.total_dim() * (structure.total_dim() + 1) / 2;
    out.push(e("nnz(Ω) lower triangle", 1917.0, table[0].nnz_omega));
    out.push(e("dense lower triangle", 17955.0, dense));
    out.push(c(
        "nnz(Ω) density (%)",
        11.0,
        100.0 * table[0].nnz_omega as f64 / dense as f64,
    ));
    // A row's nnz(L) or fill: within its tolerance, or exact without one.
    let row_number =
        |name: &str, chapter: f64, ours: usize, tolerance: Option<Tolerance>| match tolerance {
            Some(t) => ChapterNumber::within(name, chapter, ours as f64, t),
            None => e(name, chapter, ours),
        };
    for (k, (el, row)) in table.iter().zip(&ORDERING_TABLE).enumerate() {
        let n = row.name;
        let (nnz_name, fill_name) = (format!("{n}: nnz(L)"), format!("{n}: fill edges"));
        out.push(row_number(
            &nnz_name,
            row.nnz_l,
            el.nnz_l,
            row.nnz_tolerance,
        ));
        out.push(row_number(
            &fill_name,
            row.fill,
            el.fill_edges,
            row.fill_tolerance,
        ));
        out.push(c(
            &format!("{n}: nnz(L) % of dense"),
            row.percent,
            100.0 * el.density(),
        ));
        // Printed as "130 k": equal when ours rounds to the same thousand;
        // minimum degree's "34 k" cannot be (MD_FLOPS).
        let flops_name = format!("{n}: flops");
        out.push(if k == 0 {
            ChapterNumber::unreachable(&flops_name, row.flops, el.flops as f64, MD_FLOPS)
        } else {
            ChapterNumber::within(&flops_name, row.flops, el.flops as f64, FLOPS_PRINTED)
        });
    }
    out.push(ChapterNumber::unreachable(
        "flops ratio, worst / best ordering",
        22.0,
        table[3].flops as f64 / table[0].flops as f64,
        FLOPS_RATIO,
    ));

    out.extend(robustness_numbers(
        &scene,
        false_closure,
        scope,
        scene.trajectory_rmse(y)?,
    )?);
    Ok(out)
}

/// The kernels of the robustness table, scale 1 each.
pub fn table_kernels() -> [(&'static str, Kernel); 4] {
    [
        ("L2", Kernel::L2),
        ("Huber", Kernel::Huber(unit_scale())),
        ("Cauchy", Kernel::Cauchy(unit_scale())),
        ("Geman–McClure", Kernel::GemanMcClure(unit_scale())),
    ]
}

fn unit_scale() -> springs_solver::kernels::Scale {
    springs_solver::kernels::Scale::new(1.0).expect("1 is a valid kernel scale")
}

fn robustness_numbers(
    scene: &Scene,
    spec: &FalseClosure,
    scope: KernelScope,
    clean_rmse: f64,
) -> Result<Vec<ChapterNumber>, ChapterError> {
    let rmse = [0.765, 0.534, 0.211, 0.199];
    let weight = [1.0, 0.052, 0.0009, 0.00002];
    let residual = [6.6, 19.2, 34.0, 34.7];
    let mut out = vec![ChapterNumber::calibrated(
        "robustness: clean RMSE (m)",
        0.197,
        clean_rmse,
    )];
    let guarded = match scope {
        KernelScope::LoopClosures => "closures robust",
        KernelScope::All => "every factor robust",
    };
    for (i, (kernel_name, kernel)) in table_kernels().into_iter().enumerate() {
        let name = format!("{kernel_name} ({guarded})");
        let (bad, k) = with_false_closure(scene, spec, kernel, scope)?;
        let s = smooth(&bad, &bad.initial)?;
        let e = bad
            .graph()
            .factor(k)
            .map_or(f64::NAN, |f| f.error(&s.values));
        out.push(ChapterNumber::calibrated(
            &format!("robustness {name}: RMSE (m)"),
            rmse[i],
            bad.trajectory_rmse(&s.values)?,
        ));
        let w_name = format!("robustness {name}: weight on false factor");
        let w = bad.weight(k, &s.values)?;
        let e_name = format!("robustness {name}: false factor residual (σ)");
        // L2's residual and weight do not depend on the scope.
        let setup = |n: &str, chapter: f64, ours: f64| match (i, scope) {
            (0, _) | (_, KernelScope::LoopClosures) => ChapterNumber::calibrated(n, chapter, ours),
            _ => ChapterNumber::unreachable(n, chapter, ours, SETUP_RESIDUAL),
        };
        out.push(if i == 3 {
            ChapterNumber::unreachable(&w_name, weight[i], w, GM_WEIGHT)
        } else {
            setup(&w_name, weight[i], w)
        });
        out.push(setup(&e_name, residual[i], e));
    }
    Ok(out)
}

/// The "One landmark, seen by all" preset ([`presets::hub`]): hub first
/// against hub last.
pub fn hub_numbers() -> Result<Vec<ChapterNumber>, ChapterError> {
    let scene = presets::hub();
    let s = scene.graph().structure(&scene.initial)?;
    let hub = s.num_variables() - 1;
    let first: Vec<usize> = std::iter::once(hub).chain(0..hub).collect();
    let last: Vec<usize> = (0..=hub).collect();
    let (a, b) = (eliminate(&s, &first), eliminate(&s, &last));
    Ok(vec![
        ChapterNumber::exact("hub first: nnz(L)", 351.0, a.nnz_l as f64),
        ChapterNumber::exact("hub first: fill edges", 20.0, a.fill_edges as f64),
        ChapterNumber::exact("hub last: nnz(L)", 216.0, b.nnz_l as f64),
        ChapterNumber::exact("hub last: fill edges", 5.0, b.fill_edges as f64),
        ChapterNumber::calibrated(
            "hub: extra storage, first vs last (%)",
            63.0,
            100.0 * (a.nnz_l as f64 / b.nnz_l as f64 - 1.0),
        ),
    ])
}
