//! The ordering table of an incidence, scored against the chapter's.

use springs_scenes::chapter::{Tolerance, FLOPS_PRINTED, ORDERING_TABLE, TABLE_ORDERINGS};
use springs_solver::symbolic::{column_counts, GraphStructure};
use springs_solver::Key;

use crate::{Incidence, POSES, REFLECTORS, SIGHTINGS};

/// Builds the graph structure [`ApartmentConfig::build`] would build for
/// this incidence: variables x₀…x₅₄ then the landmarks by first sighting
/// (ties in floor-plan order, as `simulate` numbers them); factors the
/// prior, the odometry chain, the closure x₅₄–x₀, then sightings by pose.
pub fn structure(seen: &Incidence) -> GraphStructure {
    let mut pairs: Vec<(usize, usize)> = seen
        .iter()
        .enumerate()
        .flat_map(|(j, ts)| ts.iter().map(move |&t| (t, j)))
        .collect();
    pairs.sort_unstable();
    let mut order: Vec<usize> = Vec::new();
    for &(_, j) in &pairs {
        if !order.contains(&j) {
            order.push(j);
        }
    }
    let mut rank = [usize::MAX; REFLECTORS];
    for (k, &j) in order.iter().enumerate() {
        rank[j] = k;
    }
    let mut keys: Vec<Key> = (0..POSES).map(Key::Pose).collect();
    keys.extend((0..order.len()).map(Key::Landmark));
    let mut factors = vec![vec![0]];
    factors.extend((0..POSES - 1).map(|t| vec![t, t + 1]));
    factors.push(vec![POSES - 1, 0]);
    factors.extend(pairs.iter().map(|&(t, j)| vec![t, POSES + rank[j]]));
    GraphStructure { keys, factors }
}

/// The four orderings' (nnz(L), fill, flops), counted by the crate.
pub fn table(s: &GraphStructure) -> Option<[(usize, usize, u64); 4]> {
    let mut out = [(0, 0, 0); 4];
    for (k, o) in TABLE_ORDERINGS.iter().enumerate() {
        let order = o.variable_order(s).ok()?;
        let c = column_counts(s, &order).ok()?.counts;
        out[k] = (c.nnz_l, c.fill_edges, c.flops);
    }
    Some(out)
}

/// How far `x` is outside `[lo, hi]`.
pub fn outside(x: f64, lo: f64, hi: f64) -> f64 {
    (lo - x).max(x - hi).max(0.0)
}

/// The printed interval of a number printed to `unit`.
pub fn printed(target: f64, unit: f64) -> (f64, f64) {
    Tolerance::Printed { unit }.interval(target)
}

/// The rows of the ordering table a candidate misses, each with its miss in
/// the row's own unit (an entry of L, a fill edge, a thousand flops, 1× of
/// ratio); empty when every structural row holds.
pub fn misses(seen: &Incidence) -> Vec<(String, f64)> {
    let n: usize = seen.iter().map(Vec::len).sum();
    let mut out = Vec::new();
    if n != SIGHTINGS {
        out.push(("sightings".to_string(), n.abs_diff(SIGHTINGS) as f64));
    }
    // A landmark needs two sightings to be more than a guess.
    let thin: usize = seen.iter().map(|s| 2usize.saturating_sub(s.len())).sum();
    if thin > 0 {
        out.push(("landmarks seen twice".to_string(), thin as f64));
    }
    let Some(t) = table(&structure(seen)) else {
        out.push(("no structure".to_string(), 1e6));
        return out;
    };
    // As the table's own tolerances say (none: exactly).
    let band =
        |t: f64, tolerance: Option<Tolerance>| tolerance.map_or((t, t), |tol| tol.interval(t));
    for (row, &(nnz, fill, flops)) in ORDERING_TABLE.iter().zip(&t) {
        let (nnz, fill, flops) = (nnz as f64, fill as f64, flops as f64);
        let ((nl, nh), (fl, fh)) = (
            band(row.nnz_l, row.nnz_tolerance),
            band(row.fill, row.fill_tolerance),
        );
        let miss = outside(nnz, nl, nh);
        if miss > 0.0 {
            out.push((format!("{}: nnz(L) {nnz}", row.name), miss));
        }
        let miss = outside(fill, fl.ceil(), fh.floor());
        if miss > 0.0 {
            out.push((format!("{}: fill {fill}", row.name), miss));
        }
        let (lo, hi) = FLOPS_PRINTED.interval(row.flops);
        let miss = outside(flops, lo, hi) / 1e3;
        if miss > 0.0 {
            out.push((format!("{}: flops {flops}", row.name), miss));
        }
    }
    let ratio = t[3].2 as f64 / t[0].2 as f64;
    let (lo, hi) = printed(22.0, 1.0);
    let miss = outside(ratio, lo, hi);
    if miss > 0.0 {
        out.push((format!("ratio {ratio:.2}"), miss));
    }
    out
}

/// The loss annealing lowers: sightings off weigh most, then an entry of L
/// (÷ 9: a pose–pose block), a fill edge, a thousand flops, a tenth of ×.
pub fn loss(seen: &Incidence) -> f64 {
    misses(seen)
        .iter()
        .map(|(name, m)| {
            let w = if name == "sightings" || name == "landmarks seen twice" {
                5.0
            } else if name.contains("nnz") {
                1.0 / 9.0
            } else if name.starts_with("ratio") {
                10.0
            } else if name.contains("flops") && !name.starts_with("min-degree") {
                3.0
            } else {
                1.0
            };
            w * m
        })
        .sum()
}
