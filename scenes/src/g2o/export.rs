//! A factor graph as a g2o file: `springs scene apartment --out FILE.g2o`.
//!
//! Poses become `VERTEX_SE2 i` (ids = pose indices), landmarks `VERTEX_XY`
//! with ids after the poses, between factors `EDGE_SE2`, pose priors
//! `EDGE_PRIOR_SE2`, body-frame points `EDGE_SE2_XY`, all with information
//! `SᵀS`. g2o has no 2-D range–bearing edge, so a sighting `(r, b)` is
//! written as the body-frame point `(r cos b, r sin b)` with its information
//! carried through the polar→Cartesian Jacobian `G` at the measurement:
//! `Λ_xy = G⁻ᵀ Λ_rb G⁻¹` — exact at the measurement, first-order away from it.

use std::fmt;

use nalgebra::Matrix2;
use springs_solver::factors::FactorModel;
use springs_solver::geometry::sin_cos;
use springs_solver::{FactorGraph, Values};

use super::{Edge, Format, Information, PointVertex, PoseGraphFile, PoseVertex};

#[derive(Clone, Debug, PartialEq)]
pub enum ExportError {
    /// A factor g2o cannot express (bearing-only, landmark prior, scalars).
    Unsupported { factor: usize, what: &'static str },
    /// A sighting at zero range has no Cartesian information.
    DegenerateSighting { factor: usize },
}

impl fmt::Display for ExportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExportError::Unsupported { factor, what } => {
                write!(
                    f,
                    "factor {factor} is a {what}, which g2o's 2-D format cannot express"
                )
            }
            ExportError::DegenerateSighting { factor } => write!(
                f,
                "factor {factor} is a sighting at zero range: no point information to write"
            ),
        }
    }
}

impl std::error::Error for ExportError {}

fn info3(m: nalgebra::Matrix3<f64>) -> Information<3> {
    let a = |r: usize, c: usize| 0.5 * (m[(r, c)] + m[(c, r)]);
    Information::new([
        [a(0, 0), a(0, 1), a(0, 2)],
        [a(1, 0), a(1, 1), a(1, 2)],
        [a(2, 0), a(2, 1), a(2, 2)],
    ])
    .unwrap_or_else(Information::identity)
}

fn info2(m: Matrix2<f64>) -> Information<2> {
    let off = 0.5 * (m[(0, 1)] + m[(1, 0)]);
    Information::new([[m[(0, 0)], off], [off, m[(1, 1)]]]).unwrap_or_else(Information::identity)
}

/// The graph and its values as a g2o file.
pub fn from_factor_graph(
    graph: &FactorGraph,
    values: &Values,
) -> Result<PoseGraphFile, ExportError> {
    let mut file = PoseGraphFile::new(Format::G2o);
    let landmark_id = |j: usize| (values.poses.len() + j) as u64;
    for (i, x) in values.poses.iter().enumerate() {
        file.poses.push(PoseVertex {
            id: i as u64,
            x: x.x(),
            y: x.y(),
            theta: x.theta(),
        });
    }
    for (j, m) in values.landmarks.iter().enumerate() {
        file.points.push(PointVertex {
            id: landmark_id(j),
            x: m.x,
            y: m.y,
        });
    }
    for (k, f) in graph.factors().iter().enumerate() {
        let edge = match &f.model {
            FactorModel::Between(b) => {
                let (i, j) = b.poses();
                let d = b.delta.to_vector();
                Edge::Se2 {
                    from: i as u64,
                    to: j as u64,
                    dx: d.x,
                    dy: d.y,
                    dtheta: d.z,
                    information: info3(b.noise.information()),
                }
            }
            FactorModel::PosePrior(p) => {
                let m = p.mean.to_vector();
                Edge::PriorSe2 {
                    pose: p.pose() as u64,
                    x: m.x,
                    y: m.y,
                    theta: m.z,
                    information: info3(p.noise.information()),
                }
            }
            FactorModel::PointObservation(o) => Edge::Se2Xy {
                pose: o.keys()[0].index() as u64,
                point: landmark_id(o.keys()[1].index()),
                x: o.point.x,
                y: o.point.y,
                information: info2(o.noise.information()),
            },
            FactorModel::RangeBearing(s) => {
                let (pose, lm) = s.ends();
                let (sb, cb) = sin_cos(s.bearing);
                // G = ∂(x, y)/∂(r, b) at the measurement.
                let g = Matrix2::new(cb, -s.range * sb, sb, s.range * cb);
                let g_inv = g
                    .try_inverse()
                    .ok_or(ExportError::DegenerateSighting { factor: k })?;
                let lambda = g_inv.transpose() * s.noise.information() * g_inv;
                Edge::Se2Xy {
                    pose: pose as u64,
                    point: landmark_id(lm),
                    x: s.range * cb,
                    y: s.range * sb,
                    information: info2(lambda),
                }
            }
            FactorModel::Bearing(_) => {
                return Err(ExportError::Unsupported {
                    factor: k,
                    what: "bearing-only sighting",
                })
            }
            FactorModel::LandmarkPrior(_) => {
                return Err(ExportError::Unsupported {
                    factor: k,
                    what: "landmark prior",
                })
            }
            FactorModel::Linear(_) => {
                return Err(ExportError::Unsupported {
                    factor: k,
                    what: "linear scalar factor",
                })
            }
        };
        file.edges.push(edge);
        file.edge_lines.push(0);
    }
    Ok(file)
}
