//! The certificate in one sentence, as a reader meets it: after `springs
//! solve --certify`, and under w15.1's map (the Apartment, or a dropped
//! file, certified in the worker that solved it).
//!
//! It always uses the lower-bound weights ([`Weighting::Bound`]), so a
//! certified verdict speaks of the chapter's own cost J: "no map has J
//! below 255.968811, and this one has J = 255.993725 (0.0097 % above that
//! bound)" (city10000). The bound is as tight as the weights allow: nearly
//! exact on pose graphs, loose by up to 2× on range–bearing sightings
//! (`weights.rs`), so the Apartment's map is certified 66 % above it. Graphs the relaxation does not cover
//! (landmarks, robust kernels, several priors: [`CertifyError::about_the_graph`])
//! are "not certifiable", with the reason; a failed computation (a NaN in
//! the estimate) is "no certificate".

use std::fmt;

use super::{certify, CertifyError, Weighting};
use crate::graph::FactorGraph;
use crate::variables::Values;

/// What the certificate says about one estimate.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// The global minimum J* of the chapter's cost is at least
    /// `lower_bound`, and this estimate's J is within `gap` of it
    /// (relative: `(J − bound) / bound`).
    Certified {
        lower_bound: f64,
        gap: f64,
        cost: f64,
    },
    /// S has the negative eigenvalue `eigenvalue`: a lower minimum may exist.
    NotCertified { eigenvalue: f64 },
    /// The relaxation does not cover this graph.
    NotCertifiable(CertifyError),
    /// The computation failed on this estimate.
    Failed(CertifyError),
}

impl Verdict {
    /// The verdict's kind, for `data-value` and JSON: `certified`,
    /// `not-certified`, `not-certifiable` or `failed`.
    pub fn kind(&self) -> &'static str {
        match self {
            Verdict::Certified { .. } => "certified",
            Verdict::NotCertified { .. } => "not-certified",
            Verdict::NotCertifiable(_) => "not-certifiable",
            Verdict::Failed(_) => "failed",
        }
    }
}

/// Certifies `values` as a minimum of `graph`'s cost J (lower-bound
/// weights; the estimate is refined to the chordal critical point first).
pub fn verdict(graph: &FactorGraph, values: &Values) -> Verdict {
    match certify(graph, values, Weighting::Bound) {
        Ok(c) if c.certified => Verdict::Certified {
            lower_bound: c.lower_bound,
            // Bound weights and certified: the gap is defined unless the
            // bound is not positive (a graph solved exactly: J* = 0).
            gap: c.geodesic_gap().unwrap_or(f64::INFINITY).max(0.0),
            cost: c.geodesic_cost,
        },
        Ok(c) => Verdict::NotCertified {
            eigenvalue: c.escape.map_or(f64::NAN, |(l, _)| l),
        },
        Err(e) if e.about_the_graph() => Verdict::NotCertifiable(e),
        Err(e) => Verdict::Failed(e),
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Verdict::Certified {
                lower_bound,
                gap,
                cost,
            } if *lower_bound > 0.0 => write!(
                f,
                "certified: no map has J below {lower_bound:.6}, and this one has J = {cost:.6} \
                 ({:.4} % above that bound)",
                100.0 * gap
            ),
            // J* ≥ 0 always; a bound at or below it says J − J* ≤ J.
            Verdict::Certified { cost, .. } => write!(
                f,
                "certified: this map's J = {cost:.3e} is within that of the best possible"
            ),
            Verdict::NotCertified { eigenvalue } => write!(
                f,
                "not certified: a lower minimum may exist (S has the eigenvalue {eigenvalue:.3e})"
            ),
            // The error's own words begin "not certifiable: …".
            Verdict::NotCertifiable(e) => write!(f, "{e}"),
            Verdict::Failed(e) => write!(f, "no certificate: {e}"),
        }
    }
}
