//! # From a pose-graph file to a factor graph
//!
//! [`to_factor_graph`] carries the conventions (ids, residuals, the gauge,
//! what is refused) in its docs, with a runnable example;
//! [`write_back`](super::write_back) is the way back.

use std::collections::HashMap;

use nalgebra::SMatrix;
use springs_solver::factors::{Between, FactorError, LandmarkPrior, PointObservation, PosePrior};
use springs_solver::noise::Noise;
use springs_solver::{FactorGraph, Key, Values};

use super::convert_error::{ConvertError, ConvertErrorKind};
use super::information::Information;
use super::layout as lay;
use super::model::{Edge, Format, PointVertex, PoseGraphFile, PoseVertex, VertexKind};
use super::printable::printable;

/// σ of the prior that anchors the first pose of a file with no gauge of its
/// own, on x, y (metres) and θ (radians).
pub const ANCHOR_SIGMA: f64 = 1e-3;

/// σ of the prior that stands in for a `FIX`, on every axis.
pub const FIX_SIGMA: f64 = 1e-6;

/// The two-way map between the file's vertex ids and the solver's keys.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VertexIds {
    /// `poses[k]` is the id of `Key::Pose(k)`.
    pub poses: Vec<u64>,
    /// `points[k]` is the id of `Key::Landmark(k)`.
    pub points: Vec<u64>,
    keys: HashMap<u64, Key>,
}

impl VertexIds {
    /// The key a vertex id became.
    pub fn key(&self, id: u64) -> Option<Key> {
        self.keys.get(&id).copied()
    }

    /// The vertex id a key came from (so a solver error about `x₁₇` can name
    /// the file's vertex).
    pub fn id(&self, key: Key) -> Option<u64> {
        match key {
            Key::Pose(k) => self.poses.get(k).copied(),
            Key::Landmark(k) => self.points.get(k).copied(),
            Key::Scalar(_) => None,
        }
    }
}

/// Where a factor of the converted graph came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FactorSource {
    /// `file.edges[index]`, read from `line` (0 when unknown).
    Edge { index: usize, line: usize },
    /// A `FIX` of vertex `id`, as a prior of σ = [`FIX_SIGMA`].
    Fix { id: u64 },
    /// The gauge prior of σ = [`ANCHOR_SIGMA`] on pose `id`, added because
    /// the file had neither `FIX` nor `EDGE_PRIOR_SE2`.
    Anchor { id: u64 },
}

/// What the converter did, beyond the graph itself.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Conversion {
    pub ids: VertexIds,
    /// One entry per factor of the graph, in the graph's order.
    pub sources: Vec<FactorSource>,
    /// The pose the converter anchored with σ = [`ANCHOR_SIGMA`], if the
    /// file had no gauge of its own.
    pub anchored: Option<u64>,
    /// Plain-language notes for a user: the added anchor, softened `FIX`es,
    /// skipped tags, parts of the graph nothing anchors.
    pub notes: Vec<String>,
}

/// A file as a factor graph, ready for an optimizer.
#[derive(Debug, Clone, PartialEq)]
pub struct Converted {
    pub graph: FactorGraph,
    /// The file's initial estimates, in key order.
    pub values: Values,
    pub conversion: Conversion,
}

/// Converts a file into a [`FactorGraph`], its initial [`Values`] and a
/// [`Conversion`] that remembers where every variable and factor came from.
/// [`write_back`](super::write_back) puts an estimate back into the file
/// under the original ids (what `springs solve --out RESULT.g2o` writes).
///
/// ## Variables
///
/// Vertex ids are arbitrary `u64`s shared by poses and points. Poses become
/// `Key::Pose(k)` and points `Key::Landmark(k)`, `k` dense in *file order*
/// (the k-th `VERTEX_SE2` line is `x_k`); [`VertexIds`] maps both ways.
///
/// ## Factors
///
/// With `Λ` the file's information matrix and `r̃ = S r`, `SᵀS = Λ`, every
/// edge contributes `½‖r̃‖² = ½ rᵀ Λ r` to the cost:
///
/// | line | factor | residual |
/// |---|---|---|
/// | `EDGE_SE2 i j z Λ` (TORO `EDGE2`) | [`Between`] | `r = Log(z⁻¹ xᵢ⁻¹ xⱼ)` — `z` is pose j in frame i |
/// | `EDGE_SE2_XY i p z Λ` | [`PointObservation`] | `r = R(θᵢ)ᵀ(m_p − tᵢ) − z` — `z` is the point in body frame i |
/// | `EDGE_PRIOR_SE2 i z Λ` | [`PosePrior`] | `r = Log(z⁻¹ xᵢ)` |
/// | `FIX id` | [`PosePrior`] / [`LandmarkPrior`] at the vertex's initial value | σ = [`FIX_SIGMA`] = 1e-6 on every axis |
/// | *(no `FIX`, no prior)* | [`PosePrior`] on the first pose, at its initial value | σ = [`ANCHOR_SIGMA`] = 1e-3 on x, y and θ |
///
/// The last row is the gauge: a file of relative measurements only fixes the
/// graph up to a rigid motion, so Ω would be singular along three
/// directions. Anchoring the first pose with σ = 1e-3 is what the reference
/// minima of the benchmark files include (M3500: ½Σ‖r̃‖² = 68.9574391).
/// Whenever the converter adds such a factor it says so in
/// [`Conversion::notes`].
///
/// A `FIX` is *softened* to a prior with σ = 1e-6: the solver has no fixed
/// variables, and at Λ = 10¹² I the vertex moves by ~1e-6 · (residual in σ)
/// while the Cholesky pivots stay well above the solver's relative pivot
/// tolerance.
///
/// ## Refused
///
/// A non-positive-definite information matrix, a non-finite measurement, an
/// edge whose cost at the initial estimate overflows to infinity (a
/// measurement of 1e300 m, an information entry of 1e300) and an edge from
/// a pose to itself are [`ConvertError`]s naming the file line
/// (from [`PoseGraphFile::edge_lines`]). Nothing here panics on any
/// `PoseGraphFile`, including hand-built ones with missing or duplicate ids.
///
/// ```
/// use springs_scenes::g2o::{self, FactorSource};
/// use springs_solver::Key;
///
/// let file = g2o::read("\
/// VERTEX_SE2 10 0 0 0
/// VERTEX_SE2 20 1.0 0.0 0.0
/// EDGE_SE2 10 20 1.0 0.0 0.0  100 0 0 100 0 1000
/// ")?;
/// let c = g2o::to_factor_graph(&file).unwrap();
/// assert_eq!(c.graph.len(), 2); // the edge and the anchor on vertex 10
/// assert_eq!(c.conversion.ids.key(20), Some(Key::Pose(1)));
/// assert_eq!(c.conversion.sources[1], FactorSource::Anchor { id: 10 });
/// assert_eq!(c.conversion.anchored, Some(10));
/// assert!(c.graph.cost(&c.values) < 1e-20); // the initial values agree with z
///
/// let bad = g2o::read("VERTEX_SE2 0 0 0 0\n\nEDGE_SE2 0 0 1 0 0 1 0 0 1 0 1\n")?;
/// let err = g2o::to_factor_graph(&bad).unwrap_err();
/// assert_eq!(err.line, 3);
/// assert!(err.to_string().starts_with("line 3: EDGE_SE2 joins vertex 0 to itself"));
/// # Ok::<(), g2o::G2oError>(())
/// ```
pub fn to_factor_graph(file: &PoseGraphFile) -> Result<Converted, ConvertError> {
    let ids = vertex_ids(&file.poses, &file.points)?;
    let values = initial_values(file);
    let mut graph = FactorGraph::new();
    let mut sources = Vec::with_capacity(file.edges.len() + 1);
    for (k, edge) in file.edges.iter().enumerate() {
        let line = file.edge_line(k).unwrap_or(0);
        let fail = |kind| ConvertError::edge(line, k, kind);
        match *edge {
            Edge::Se2 {
                from,
                to,
                dx,
                dy,
                dtheta,
                information,
            } => {
                let tag = se2_tag(file.format);
                let i = pose_index(&ids, tag, from).map_err(fail)?;
                let j = pose_index(&ids, tag, to).map_err(fail)?;
                if i == j {
                    return Err(fail(ConvertErrorKind::SelfLoop { tag, id: from }));
                }
                let noise = noise(tag, &information).map_err(fail)?;
                let f = Between::new(i, j, [dx, dy, dtheta], noise);
                graph.add(f.map_err(|e| fail(factor_error(tag, e)))?);
            }
            Edge::Se2Xy {
                pose,
                point,
                x,
                y,
                information,
            } => {
                let tag = lay::EDGE_SE2_XY;
                let i = pose_index(&ids, tag, pose).map_err(fail)?;
                let p = point_index(&ids, tag, point).map_err(fail)?;
                let noise = noise(tag, &information).map_err(fail)?;
                let f = PointObservation::new(i, p, [x, y], noise);
                graph.add(f.map_err(|e| fail(factor_error(tag, e)))?);
            }
            Edge::PriorSe2 {
                pose,
                x,
                y,
                theta,
                information,
            } => {
                let tag = lay::EDGE_PRIOR_SE2;
                let i = pose_index(&ids, tag, pose).map_err(fail)?;
                let noise = noise(tag, &information).map_err(fail)?;
                let f = PosePrior::new(i, [x, y, theta], noise);
                graph.add(f.map_err(|e| fail(factor_error(tag, e)))?);
            }
        }
        // A finite but huge measurement or information (1e300) overflows
        // ½‖r̃‖² to infinity: no step can be judged, so name the line here
        // rather than let the solver refuse "the cost" of the whole graph.
        let cost = graph.factors().last().map_or(0.0, |f| f.cost(&values));
        if !cost.is_finite() {
            let tag = match edge {
                Edge::Se2 { .. } => se2_tag(file.format),
                Edge::Se2Xy { .. } => lay::EDGE_SE2_XY,
                Edge::PriorSe2 { .. } => lay::EDGE_PRIOR_SE2,
            };
            return Err(fail(ConvertErrorKind::CostOverflow { tag, cost }));
        }
        sources.push(FactorSource::Edge { index: k, line });
    }

    let mut notes = Vec::new();
    for &id in &file.fixed {
        add_fix(&mut graph, &ids, &values, id)?;
        sources.push(FactorSource::Fix { id });
    }
    if !file.fixed.is_empty() {
        notes.push(format!(
            "{} FIX vertex(es) held by priors of σ = {FIX_SIGMA:e} at their initial values \
             (the solver has no fixed variables)",
            file.fixed.len()
        ));
    }
    let mut anchored = None;
    if !file.has_gauge() {
        if let Some(first) = file.first_pose() {
            let noise = Noise::isotropic(ANCHOR_SIGMA).map_err(|error| {
                ConvertError::file(ConvertErrorKind::Information {
                    tag: "anchor",
                    error,
                })
            })?;
            let f = PosePrior::new(0, [first.x, first.y, first.theta], noise).map_err(|_| {
                ConvertError::file(ConvertErrorKind::NonFiniteVertex { id: first.id })
            })?;
            graph.add(f);
            sources.push(FactorSource::Anchor { id: first.id });
            anchored = Some(first.id);
            notes.push(format!(
                "no FIX or EDGE_PRIOR_SE2: anchored the first pose (vertex {}) with a prior of \
                 σ = {ANCHOR_SIGMA:e} on x, y and θ at its initial value; the cost includes it",
                first.id
            ));
        }
    }
    for (tag, count) in &file.unknown_tags {
        // The tag is the file's: shown with its control characters escaped.
        notes.push(format!("skipped {count} line(s) tagged {}", printable(tag)));
    }
    notes.extend(connectivity_notes(&graph, &ids, &values));

    Ok(Converted {
        graph,
        values,
        conversion: Conversion {
            ids,
            sources,
            anchored,
            notes,
        },
    })
}

fn se2_tag(format: Format) -> &'static str {
    match format {
        Format::G2o => lay::EDGE_SE2,
        Format::Toro => lay::EDGE2,
    }
}

fn vertex_ids(poses: &[PoseVertex], points: &[PointVertex]) -> Result<VertexIds, ConvertError> {
    let mut keys = HashMap::with_capacity(poses.len() + points.len());
    let pose_keys = poses.iter().enumerate().map(|(k, p)| (p.id, Key::Pose(k)));
    let point_keys = points
        .iter()
        .enumerate()
        .map(|(k, p)| (p.id, Key::Landmark(k)));
    for (id, key) in pose_keys.chain(point_keys) {
        if keys.insert(id, key).is_some() {
            return Err(ConvertError::file(ConvertErrorKind::DuplicateVertex { id }));
        }
    }
    for p in poses {
        if !(p.x.is_finite() && p.y.is_finite() && p.theta.is_finite()) {
            return Err(ConvertError::file(ConvertErrorKind::NonFiniteVertex {
                id: p.id,
            }));
        }
    }
    for p in points {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Err(ConvertError::file(ConvertErrorKind::NonFiniteVertex {
                id: p.id,
            }));
        }
    }
    Ok(VertexIds {
        poses: poses.iter().map(|p| p.id).collect(),
        points: points.iter().map(|p| p.id).collect(),
        keys,
    })
}

fn initial_values(file: &PoseGraphFile) -> Values {
    Values {
        poses: file
            .poses
            .iter()
            .map(|p| springs_solver::Se2::new(p.x, p.y, p.theta))
            .collect(),
        landmarks: file
            .points
            .iter()
            .map(|p| nalgebra::Vector2::new(p.x, p.y))
            .collect(),
        scalars: Vec::new(),
    }
}

fn index_of(
    ids: &VertexIds,
    tag: &'static str,
    id: u64,
    expected: VertexKind,
) -> Result<usize, ConvertErrorKind> {
    let key = ids
        .key(id)
        .ok_or(ConvertErrorKind::MissingVertex { tag, id })?;
    let found = match key {
        Key::Landmark(_) => VertexKind::Point,
        _ => VertexKind::Pose,
    };
    if found == expected {
        Ok(key.index())
    } else {
        Err(ConvertErrorKind::WrongVertexKind {
            tag,
            id,
            expected,
            found,
        })
    }
}

fn pose_index(ids: &VertexIds, tag: &'static str, id: u64) -> Result<usize, ConvertErrorKind> {
    index_of(ids, tag, id, VertexKind::Pose)
}

fn point_index(ids: &VertexIds, tag: &'static str, id: u64) -> Result<usize, ConvertErrorKind> {
    index_of(ids, tag, id, VertexKind::Point)
}

fn noise<const N: usize>(
    tag: &'static str,
    info: &Information<N>,
) -> Result<Noise<N>, ConvertErrorKind> {
    let m = info.matrix();
    Noise::from_information(SMatrix::<f64, N, N>::from_fn(|r, c| m[r][c]))
        .map_err(|error| ConvertErrorKind::Information { tag, error })
}

fn factor_error(tag: &'static str, e: FactorError) -> ConvertErrorKind {
    match e {
        FactorError::NonFinite { field, value } => {
            ConvertErrorKind::NonFinite { tag, field, value }
        }
        FactorError::Noise(error) => ConvertErrorKind::Information { tag, error },
        // Self-loops are caught before a factor is built, with the vertex id.
        other => ConvertErrorKind::Factor { tag, error: other },
    }
}

fn add_fix(
    graph: &mut FactorGraph,
    ids: &VertexIds,
    values: &Values,
    id: u64,
) -> Result<(), ConvertError> {
    let tag = lay::FIX;
    let key = ids
        .key(id)
        .ok_or(ConvertError::file(ConvertErrorKind::MissingVertex {
            tag,
            id,
        }))?;
    let refused = |error| ConvertError::file(ConvertErrorKind::Information { tag, error });
    let non_finite = |_| ConvertError::file(ConvertErrorKind::NonFiniteVertex { id });
    match key {
        Key::Pose(k) => {
            let x = values.poses[k];
            let noise = Noise::isotropic(FIX_SIGMA).map_err(refused)?;
            graph.add(PosePrior::new(k, [x.x(), x.y(), x.theta()], noise).map_err(non_finite)?);
        }
        Key::Landmark(k) => {
            let m = values.landmarks[k];
            let noise = Noise::isotropic(FIX_SIGMA).map_err(refused)?;
            graph.add(LandmarkPrior::new(k, [m.x, m.y], noise).map_err(non_finite)?);
        }
        Key::Scalar(_) => {}
    }
    Ok(())
}

/// Notes about vertices no edge touches and connected parts nothing
/// anchors: the solver refuses both (`Unconstrained`, `MissingPrior`), and
/// the note names the file's ids where the solver can only name keys.
fn connectivity_notes(graph: &FactorGraph, ids: &VertexIds, values: &Values) -> Vec<String> {
    let n = values.num_variables();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(parent: &mut [usize], mut a: usize) -> usize {
        while parent[a] != a {
            parent[a] = parent[parent[a]];
            a = parent[a];
        }
        a
    }
    let mut touched = vec![false; n];
    let mut anchors = Vec::new();
    for f in graph.factors() {
        let vars: Vec<usize> = f.keys().iter().filter_map(|&k| values.id(k)).collect();
        for &v in &vars {
            touched[v] = true;
        }
        for w in vars.windows(2) {
            let (a, b) = (find(&mut parent, w[0]), find(&mut parent, w[1]));
            parent[a] = b;
        }
        if f.is_anchor() {
            anchors.extend(vars.first().copied());
        }
    }
    let mut anchored = vec![false; n];
    for v in anchors {
        let root = find(&mut parent, v);
        anchored[root] = true;
    }
    let mut notes = Vec::new();
    let name = |v: usize| {
        let key = values.key(v);
        ids.id(key)
            .map_or_else(|| key.to_string(), |id| id.to_string())
    };
    let untouched: Vec<usize> = (0..n).filter(|&v| !touched[v]).collect();
    if let Some(&v) = untouched.first() {
        notes.push(format!(
            "{} vertex(es) are in no edge (first: vertex {}); the solver will refuse them",
            untouched.len(),
            name(v)
        ));
    }
    let roots: Vec<usize> = (0..n).map(|v| find(&mut parent, v)).collect();
    let loose: Vec<usize> = (0..n)
        .filter(|&v| touched[v] && !anchored[roots[v]])
        .collect();
    if let Some(&first) = loose.first() {
        let mut parts: Vec<usize> = loose.iter().map(|&v| roots[v]).collect();
        parts.sort_unstable();
        parts.dedup();
        notes.push(format!(
            "{} connected part(s) have no prior or FIX (one contains vertex {}); they can move \
             freely and the solver will refuse them",
            parts.len(),
            name(first)
        ));
    }
    notes
}
