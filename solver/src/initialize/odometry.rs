//! The chained-odometry start (dead reckoning): each pose is its
//! predecessor composed with the between factor that joins them.

use crate::factors::FactorModel;
use crate::geometry::{LieGroup, Se2};
use crate::graph::FactorGraph;
use crate::variables::Values;

/// Chains the poses in place. A pose prior fixes its pose to the prior's
/// mean; pose k then follows from pose k − 1 by the first between factor
/// joining them (in either direction), else from the first between factor
/// joining it to any pose already placed; a pose no factor reaches that way
/// keeps its value.
pub(crate) fn chain_odometry(graph: &FactorGraph, values: &mut Values) {
    let n = values.poses.len();
    let mut placed = vec![false; n];
    for f in graph.factors() {
        if let FactorModel::PosePrior(p) = &f.model {
            if !placed[p.pose()] {
                values.poses[p.pose()] = p.mean;
                placed[p.pose()] = true;
            }
        }
    }
    let mut by_pose: Vec<Vec<(usize, Se2)>> = vec![Vec::new(); n];
    for f in graph.factors() {
        if let FactorModel::Between(e) = &f.model {
            let (i, j) = e.poses();
            by_pose[j].push((i, e.delta));
            by_pose[i].push((j, e.delta.inverse()));
        }
    }
    if n > 0 && !placed[0] {
        placed[0] = true;
    }
    for k in 1..n {
        if placed[k] {
            continue;
        }
        let edges = &by_pose[k];
        let step = edges
            .iter()
            .find(|&&(from, _)| from == k - 1 && placed[from])
            .or_else(|| edges.iter().find(|&&(from, _)| placed[from]))
            .copied();
        if let Some((from, d)) = step {
            values.poses[k] = values.poses[from].compose(&d);
            placed[k] = true;
        }
    }
}
