//! An estimate back into its file: the optimized vertices under their
//! original ids, every edge and `FIX` as read.

use springs_solver::Values;

use super::convert::Conversion;
use super::convert_error::WriteBackError;
use super::model::PoseGraphFile;

/// `file` with every vertex estimate replaced by `values` (keys as in
/// `conversion`), everything else — edges, `FIX`, order — unchanged.
/// Headings are written wrapped to (−π, π].
pub fn write_back(
    file: &PoseGraphFile,
    conversion: &Conversion,
    values: &Values,
) -> Result<PoseGraphFile, WriteBackError> {
    let ids = &conversion.ids;
    if values.poses.len() != ids.poses.len() || values.landmarks.len() != ids.points.len() {
        return Err(WriteBackError::Shape {
            poses: values.poses.len(),
            points: values.landmarks.len(),
            expected_poses: ids.poses.len(),
            expected_points: ids.points.len(),
        });
    }
    let same_ids = file
        .poses
        .iter()
        .map(|p| p.id)
        .eq(ids.poses.iter().copied())
        && file
            .points
            .iter()
            .map(|p| p.id)
            .eq(ids.points.iter().copied());
    if !same_ids {
        return Err(WriteBackError::OtherFile);
    }
    let mut out = file.clone();
    for (v, x) in out.poses.iter_mut().zip(&values.poses) {
        let (px, py, t) = (x.x(), x.y(), x.theta());
        if !(px.is_finite() && py.is_finite() && t.is_finite()) {
            return Err(WriteBackError::NonFinite { id: v.id });
        }
        (v.x, v.y, v.theta) = (px, py, t);
    }
    for (v, m) in out.points.iter_mut().zip(&values.landmarks) {
        if !(m.x.is_finite() && m.y.is_finite()) {
            return Err(WriteBackError::NonFinite { id: v.id });
        }
        (v.x, v.y) = (m.x, m.y);
    }
    Ok(out)
}
