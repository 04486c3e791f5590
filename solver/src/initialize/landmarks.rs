//! Landmarks placed from the poses: a landmark prior's mean, else the
//! landmark's first sighting that fixes a point (range–bearing or a
//! body-frame point); a landmark seen only by bearings keeps its value.

use nalgebra::Vector2;

use crate::factors::FactorModel;
use crate::geometry::sin_cos;
use crate::graph::FactorGraph;
use crate::variables::{Key, Values};

pub(crate) fn place_landmarks(graph: &FactorGraph, values: &mut Values) {
    let mut placed = vec![false; values.landmarks.len()];
    for f in graph.factors() {
        if let FactorModel::LandmarkPrior(p) = &f.model {
            if let Some(&Key::Landmark(l)) = p.keys().first() {
                if !std::mem::replace(&mut placed[l], true) {
                    values.landmarks[l] = p.mean;
                }
            }
        }
    }
    for f in graph.factors() {
        let (pose, landmark, body) = match &f.model {
            FactorModel::RangeBearing(s) => {
                let (p, l) = s.ends();
                let (sin, cos) = sin_cos(s.bearing);
                (p, l, Vector2::new(s.range * cos, s.range * sin))
            }
            FactorModel::PointObservation(s) => {
                let (p, l) = (s.keys()[0].index(), s.keys()[1].index());
                (p, l, s.point)
            }
            _ => continue,
        };
        if !std::mem::replace(&mut placed[landmark], true) {
            values.landmarks[landmark] = values.poses[pose].transform_point(&body);
        }
    }
}
