//! w15.1's robustness setup as numbers: a back end's RMSE on the Apartment
//! with a lie, from dead reckoning and from the bad start, against its own
//! clean map; and exercise 5's two answers.
//!
//! The setup (why, in [`outliers`](crate::outliers)): the kernel on every
//! factor ([`KernelScope::All`]), the false closure of
//! [`FalseClosure::default`] with its lie dialled, and the bad start
//! [`Start::Relocalized`] — the front end that believed the lie. A back
//! end's **clean** RMSE is the same back end on the graph without the false
//! closure, from dead reckoning; it *fails* where its RMSE is at least
//! twice that.
//!
//! Exercise 5, as a reader does it on w15.1's slider (0 to
//! [`MAX_LIE`] m in steps of [`LIE_STEP`]): the first lie at which Huber(1)'s
//! RMSE from dead reckoning has doubled, and the first at which
//! Geman–McClure(1)'s from the bad start has failed.
//!
//! ```no_run
//! use springs_scenes::robustness::exercise_5;
//! let answers = exercise_5(42).unwrap();
//! println!("{answers}"); // Huber doubles at … m; GM fails from the bad start at … m
//! ```

use std::fmt;

use springs_solver::{Kernel, Values};

use crate::apartment::{initial_estimate, ApartmentConfig, Start};
use crate::chapter::{smooth, ChapterError};
use crate::outliers::{with_false_closure, FalseClosure, KernelScope};
use crate::scene::Scene;

/// The largest lie w15.1's slider reaches, m.
pub const MAX_LIE: f64 = 5.0;
/// The slider's step, m.
pub const LIE_STEP: f64 = 0.1;

/// Where a solve starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolveFrom {
    DeadReckoning,
    /// [`Start::Relocalized`].
    BadStart,
}

/// RMSE of LM with `kernel` on every factor, from `from`, with `closure`
/// (`None`: no false closure, the clean graph).
pub fn rmse(
    scene: &Scene,
    kernel: Kernel,
    closure: Option<&FalseClosure>,
    from: SolveFrom,
) -> Result<f64, ChapterError> {
    let graph = match closure {
        Some(spec) => with_false_closure(scene, spec, kernel, KernelScope::All)?.0,
        None => {
            let mut clean = scene.clone();
            clean.set_kernel(kernel);
            clean
        }
    };
    let start: Values = match from {
        SolveFrom::DeadReckoning => graph.initial.clone(),
        SolveFrom::BadStart => initial_estimate(&graph, Start::Relocalized)
            .map_err(|e| ChapterError::Apartment(e.into()))?,
    };
    let s = smooth(&graph, &start)?;
    Ok(graph.trajectory_rmse(&s.values)?)
}

/// The first slider position (0, 0.1, …, [`MAX_LIE`]) at which `kernel`
/// from `from` has an RMSE at least twice its clean one, with that RMSE
/// and the clean one; `None` if it never does. The slider dials the lie of
/// `closure` (its poses and direction stay).
pub fn first_doubling(
    scene: &Scene,
    closure: &FalseClosure,
    kernel: Kernel,
    from: SolveFrom,
) -> Result<Option<Doubling>, ChapterError> {
    let clean = rmse(scene, kernel, None, SolveFrom::DeadReckoning)?;
    let steps = (MAX_LIE / LIE_STEP).round() as usize;
    for i in 0..=steps {
        let lie = i as f64 * LIE_STEP;
        let spec = FalseClosure {
            error: lie,
            ..closure.clone()
        };
        let r = rmse(scene, kernel, Some(&spec), from)?;
        if r >= 2.0 * clean {
            return Ok(Some(Doubling {
                lie,
                rmse: r,
                clean,
            }));
        }
    }
    Ok(None)
}

/// Where an RMSE first doubled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Doubling {
    /// The lie, m.
    pub lie: f64,
    pub rmse: f64,
    /// The back end's clean RMSE.
    pub clean: f64,
}

/// Exercise 5's answers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exercise5 {
    /// Huber(1), from dead reckoning.
    pub huber: Option<Doubling>,
    /// Geman–McClure(1), from the bad start.
    pub gm: Option<Doubling>,
}

impl fmt::Display for Exercise5 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let at = |d: &Option<Doubling>| {
            d.map_or_else(
                || format!("no lie up to {MAX_LIE} m"),
                |d| format!("{:.1} m", d.lie),
            )
        };
        write!(
            f,
            "Huber doubles at {}; GM fails from the bad start at {}",
            at(&self.huber),
            at(&self.gm)
        )
    }
}

/// Exercise 5 on the Apartment for `seed`.
pub fn exercise_5(seed: u64) -> Result<Exercise5, ChapterError> {
    let scene = ApartmentConfig::default().build(seed)?;
    let one = |k: Result<Kernel, _>| k.expect("1 is a valid kernel scale");
    let closure = FalseClosure::default();
    Ok(Exercise5 {
        huber: first_doubling(
            &scene,
            &closure,
            one(Kernel::huber(1.0)),
            SolveFrom::DeadReckoning,
        )?,
        gm: first_doubling(
            &scene,
            &closure,
            one(Kernel::geman_mcclure(1.0)),
            SolveFrom::BadStart,
        )?,
    })
}
