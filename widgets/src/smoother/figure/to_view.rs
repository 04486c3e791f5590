//! The scene and the current estimate as a [`SmootherView`]: plain data for
//! the renderer.

use springs_scenes::apartment::FloorPlan;
use springs_scenes::scene::FactorKind;
use springs_solver::{FactorGraph, Key, Marginals, Values};

use super::error::SmootherError;
use super::run::Run;
use super::text::label;
use crate::canvas::body_to_world;
use crate::smoother::{Pose, SmootherView, Spring, SpringKind, Trial};

/// Everything the figure draws for `run`, with the floor plan behind it.
pub(crate) fn smoother_view(
    run: &Run,
    plan: &FloorPlan,
    selected: Option<usize>,
    ellipses: bool,
) -> Result<SmootherView, SmootherError> {
    let (scene, values, graph) = (&run.scene, run.values(), run.graph());
    let springs = graph
        .factors()
        .iter()
        .zip(scene.factors())
        .enumerate()
        .map(|(k, (f, info))| {
            let from = info
                .keys
                .first()
                .map_or([f64::NAN; 2], |&key| point(values, key));
            let to = info.keys.get(1).map_or(from, |&key| point(values, key));
            let e = f.error(values);
            Spring {
                from,
                to,
                kind: spring_kind(info.kind),
                e,
                weight: f.kernel.weight(e),
                label: label(scene, k),
            }
        })
        .collect();
    let walls: Vec<[[f64; 2]; 2]> = plan
        .walls
        .iter()
        .map(|w| [[w.a.x, w.a.y], [w.b.x, w.b.y]])
        .collect();
    let (initial_cost, trials) = run.trials();
    let mut view = SmootherView {
        world: bounds(&walls, 0.6),
        walls,
        truth: scene.truth.as_ref().map(poses).unwrap_or_default(),
        dead_reckoning: scene.dead_reckoning.as_ref().map(poses).unwrap_or_default(),
        estimate: poses(values),
        landmarks_truth: scene
            .truth
            .as_ref()
            .map(|t| t.landmarks.iter().map(|m| [m.x, m.y]).collect())
            .unwrap_or_default(),
        landmarks: values.landmarks.iter().map(|m| [m.x, m.y]).collect(),
        springs,
        initial_cost: Some(initial_cost),
        trials: trials
            .iter()
            .map(|t| Trial {
                cost: t.cost,
                accepted: t.accepted,
            })
            .collect(),
        hovered: selected,
        ..SmootherView::default()
    };
    view.layers.ellipses = ellipses;
    if ellipses {
        let (poses, landmarks) = covariances(graph, values)?;
        view.pose_covariances = poses;
        view.landmark_covariances = landmarks;
    }
    Ok(view)
}

pub(crate) fn poses(v: &Values) -> Vec<Pose> {
    v.poses
        .iter()
        .map(|p| Pose::new(p.x(), p.y(), p.theta()))
        .collect()
}

/// Where a variable sits, NaN when it has no position.
pub(crate) fn point(values: &Values, key: Key) -> [f64; 2] {
    match key {
        Key::Pose(i) => values
            .poses
            .get(i)
            .map_or([f64::NAN; 2], |p| [p.x(), p.y()]),
        Key::Landmark(j) => values
            .landmarks
            .get(j)
            .map_or([f64::NAN; 2], |m| [m.x, m.y]),
        Key::Scalar(_) => [f64::NAN; 2],
    }
}

type Covariances = Vec<Option<[[f64; 2]; 2]>>;

/// Position marginals of every pose (rotated to the world frame) and
/// landmark, from Ω at the current estimate.
fn covariances(
    graph: &FactorGraph,
    values: &Values,
) -> Result<(Covariances, Covariances), SmootherError> {
    let mut marginals = Marginals::new(graph, values)?;
    let mut poses = Vec::with_capacity(values.poses.len());
    for (i, p) in values.poses.iter().enumerate() {
        let c = marginals.covariance(Key::Pose(i))?;
        poses.push(Some(body_to_world(block(&c), p.theta())));
    }
    let mut landmarks = Vec::with_capacity(values.landmarks.len());
    for j in 0..values.landmarks.len() {
        landmarks.push(Some(block(&marginals.covariance(Key::Landmark(j))?)));
    }
    Ok((poses, landmarks))
}

/// The position block of a marginal covariance.
fn block<M: std::ops::Index<(usize, usize), Output = f64>>(m: &M) -> [[f64; 2]; 2] {
    [[m[(0, 0)], m[(0, 1)]], [m[(1, 0)], m[(1, 1)]]]
}

/// The extent of `segments` plus `pad`, so the view stays put while the
/// estimate moves.
pub(crate) fn bounds(segments: &[[[f64; 2]; 2]], pad: f64) -> Option<[[f64; 2]; 2]> {
    let mut b: Option<[[f64; 2]; 2]> = None;
    for &p in segments.iter().flatten() {
        let [lo, hi] = b.get_or_insert([p, p]);
        *lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        *hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    b.map(|[lo, hi]| [[lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad]])
}

pub(crate) fn spring_kind(kind: FactorKind) -> SpringKind {
    match kind {
        FactorKind::Prior => SpringKind::Prior,
        FactorKind::Odometry | FactorKind::Other => SpringKind::Odometry,
        FactorKind::LoopClosure => SpringKind::LoopClosure,
        FactorKind::Sighting => SpringKind::Sighting,
        FactorKind::FalseLoopClosure => SpringKind::FalseClosure,
    }
}
