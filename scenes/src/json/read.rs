//! JSON text → checked [`GraphDoc`] → [`PoseGraphFile`], the g2o reader's
//! data, so the converter and everything after it are shared.

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

use serde::Deserialize;

use super::error::{JsonGraphError, Problem};
use super::schema::{FactorDoc, GraphDoc, VERSION};
use crate::g2o::{
    Edge, Format, Information, PointVertex, PoseGraphFile, PoseVertex, VertexKind, MAX_FILE_BYTES,
};

/// Reads a JSON graph (see the [module docs](super)).
pub fn read(text: &str) -> Result<PoseGraphFile, JsonGraphError> {
    // A byte-order mark is skipped, as the g2o reader skips it.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let doc: GraphDoc = serde_json::from_str(text).map_err(syntax)?;
    from_doc(doc, |f| {
        FactorDoc::deserialize(f).map_err(|e| e.to_string())
    })
}

/// Reads a JSON graph file, refusing one over [`MAX_FILE_BYTES`].
pub fn read_file(path: impl AsRef<Path>) -> Result<PoseGraphFile, JsonGraphError> {
    let file = std::fs::File::open(path).map_err(|e| JsonGraphError::Io(e.to_string()))?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| JsonGraphError::Io(e.to_string()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(JsonGraphError::TooLarge {
            limit: MAX_FILE_BYTES,
        });
    }
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        // Line and column of the first bad byte, as for a syntax error.
        let before = &bytes[..e.valid_up_to()];
        let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
        let column = 1 + before.iter().rev().take_while(|&&b| b != b'\n').count();
        JsonGraphError::Syntax {
            line,
            column,
            message: "not UTF-8".into(),
        }
    })?;
    read(text)
}

/// serde_json's message without its own " at line L column C" suffix: the
/// error carries those as fields.
fn syntax(e: serde_json::Error) -> JsonGraphError {
    let (line, column) = (e.line(), e.column());
    let full = e.to_string();
    let suffix = format!(" at line {line} column {column}");
    let message = full.strip_suffix(&suffix).unwrap_or(&full).to_string();
    JsonGraphError::Syntax {
        line,
        column,
        message,
    }
}

fn field(path: String, problem: Problem) -> JsonGraphError {
    JsonGraphError::Field { path, problem }
}

/// The information matrix, checked symmetric (exactly, as a file that stores
/// both triangles must be) and positive definite.
// (row, column) loops read as the matrix they check.
#[allow(clippy::needless_range_loop)]
fn information<const N: usize>(
    m: [[f64; N]; N],
    path: impl Fn() -> String,
) -> Result<Information<N>, JsonGraphError> {
    for r in 0..N {
        for c in r + 1..N {
            if m[r][c] != m[c][r] {
                return Err(field(path(), Problem::NotSymmetric { row: r, col: c }));
            }
        }
    }
    // serde_json reads only finite numbers, so `new` (finite, symmetric)
    // cannot refuse what passed above; say so rather than unwrap.
    let info = Information::new(m).ok_or_else(|| field(path(), Problem::NotPositiveDefinite))?;
    if !info.is_positive_definite() {
        return Err(field(path(), Problem::NotPositiveDefinite));
    }
    Ok(info)
}

/// A document already in memory → the checked file, as [`read`] checks text:
/// `factor` reads one factor's shape (serde's message on a wrong one), and
/// every refusal names its field path (`factors[3].information: not
/// symmetric …`). The wasm facade's `Smoother.fromGraph` comes through here.
pub fn from_doc<F>(
    doc: GraphDoc<F>,
    factor: impl Fn(F) -> Result<FactorDoc, String>,
) -> Result<PoseGraphFile, JsonGraphError> {
    if doc.version != VERSION {
        return Err(field(
            "version".into(),
            Problem::Version { found: doc.version },
        ));
    }
    let mut kinds: HashMap<u64, VertexKind> = HashMap::new();
    for (k, p) in doc.poses.iter().enumerate() {
        if kinds.insert(p.id, VertexKind::Pose).is_some() {
            return Err(field(
                format!("poses[{k}].id"),
                Problem::DuplicateId { id: p.id },
            ));
        }
    }
    for (k, l) in doc.landmarks.iter().enumerate() {
        if kinds.insert(l.id, VertexKind::Point).is_some() {
            return Err(field(
                format!("landmarks[{k}].id"),
                Problem::DuplicateId { id: l.id },
            ));
        }
    }
    let expect = |id: u64, kind: VertexKind, path: String| {
        if kinds.get(&id) == Some(&kind) {
            Ok(())
        } else {
            let kind = match kind {
                VertexKind::Pose => "pose",
                VertexKind::Point => "landmark",
            };
            Err(field(path, Problem::Undefined { id, kind }))
        }
    };
    let mut file = PoseGraphFile::new(Format::G2o);
    for (k, f) in doc.factors.into_iter().enumerate() {
        let at = |name: &str| format!("factors[{k}].{name}");
        let f = factor(f).map_err(|e| field(format!("factors[{k}]"), Problem::Shape(e)))?;
        let edge = match f {
            FactorDoc::Between {
                from,
                to,
                measurement: [dx, dy, dtheta],
                information: m,
            } => {
                expect(from, VertexKind::Pose, at("from"))?;
                expect(to, VertexKind::Pose, at("to"))?;
                if from == to {
                    return Err(field(at("to"), Problem::SelfLoop { id: to }));
                }
                Edge::Se2 {
                    from,
                    to,
                    dx,
                    dy,
                    dtheta,
                    information: information(m, || at("information"))?,
                }
            }
            FactorDoc::Point {
                pose,
                landmark,
                measurement: [x, y],
                information: m,
            } => {
                expect(pose, VertexKind::Pose, at("pose"))?;
                expect(landmark, VertexKind::Point, at("landmark"))?;
                Edge::Se2Xy {
                    pose,
                    point: landmark,
                    x,
                    y,
                    information: information(m, || at("information"))?,
                }
            }
            FactorDoc::Prior {
                pose,
                measurement: [x, y, theta],
                information: m,
            } => {
                expect(pose, VertexKind::Pose, at("pose"))?;
                Edge::PriorSe2 {
                    pose,
                    x,
                    y,
                    theta,
                    information: information(m, || at("information"))?,
                }
            }
        };
        file.edges.push(edge);
    }
    for (k, &id) in doc.fixed.iter().enumerate() {
        if !kinds.contains_key(&id) {
            return Err(field(
                format!("fixed[{k}]"),
                Problem::Undefined {
                    id,
                    kind: "pose or landmark",
                },
            ));
        }
    }
    file.poses = doc
        .poses
        .iter()
        .map(|p| PoseVertex {
            id: p.id,
            x: p.x,
            y: p.y,
            theta: p.theta,
        })
        .collect();
    file.points = doc
        .landmarks
        .iter()
        .map(|l| PointVertex {
            id: l.id,
            x: l.x,
            y: l.y,
        })
        .collect();
    file.fixed = doc.fixed;
    Ok(file)
}
