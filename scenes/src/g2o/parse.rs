//! The line parser both readers share: one line in, the file's data grows;
//! cross-line checks (ids that must exist, one dialect) run at the end.

use std::collections::hash_map::Entry;
use std::collections::{HashMap, HashSet};
use std::str::SplitAsciiWhitespace;

use super::error::{quote, G2oError, G2oErrorKind};
use super::information::Information;
use super::layout::{self as lay, Slot};
use super::model::{Edge, Format, PointVertex, PoseGraphFile, PoseVertex, VertexKind};

type Fields<'a> = SplitAsciiWhitespace<'a>;

/// An id an edge or `FIX` relies on, checked once the whole file is read
/// (vertices may come after the edges that use them).
struct Reference {
    line: usize,
    tag: &'static str,
    id: u64,
    /// `None` for `FIX`, which may name either kind.
    kind: Option<VertexKind>,
}

/// The first dialect-specific tag seen, which fixes the file's dialect.
#[derive(Clone, Copy)]
struct Dialect {
    format: Format,
    line: usize,
    tag: &'static str,
}

/// Accumulates a [`PoseGraphFile`] line by line.
#[derive(Default)]
pub(crate) struct Parser {
    file: PoseGraphFile,
    /// Kind and defining line of every vertex id.
    vertices: HashMap<u64, (VertexKind, usize)>,
    references: Vec<Reference>,
    fixed: HashSet<u64>,
    /// Index into `file.unknown_tags`.
    unknown: HashMap<String, usize>,
    dialect: Option<Dialect>,
}

impl Parser {
    pub(crate) fn new() -> Self {
        Self::default()
    }

    /// Parses line `number` (1-based). Everything from a `#` on is a comment;
    /// fields are separated by any ASCII whitespace, so tabs and a trailing
    /// `\r` are fine.
    pub(crate) fn line(&mut self, number: usize, line: &str) -> Result<(), G2oError> {
        let content = match line.find('#') {
            Some(hash) => &line[..hash],
            None => line,
        };
        let mut fields = content.split_ascii_whitespace();
        let Some(tag) = fields.next() else {
            return Ok(());
        };
        self.tagged(number, tag, fields)
            .map_err(|kind| G2oError::new(number, kind))
    }

    fn tagged(&mut self, n: usize, tag: &str, f: Fields<'_>) -> Result<(), G2oErrorKind> {
        use Format::{G2o, Toro};
        match tag {
            lay::VERTEX_SE2 => self.pose(n, lay::VERTEX_SE2, G2o, f),
            lay::VERTEX2 => self.pose(n, lay::VERTEX2, Toro, f),
            lay::VERTEX_XY => self.point(n, lay::VERTEX_XY, f),
            lay::VERTEX_POINT_XY => self.point(n, lay::VERTEX_POINT_XY, f),
            lay::EDGE_SE2 => self.se2(n, lay::EDGE_SE2, G2o, &lay::G2O_INFO3, f),
            lay::EDGE2 => self.se2(n, lay::EDGE2, Toro, &lay::TORO_INFO3, f),
            lay::EDGE_SE2_XY => self.se2_xy(n, lay::EDGE_SE2_XY, f),
            lay::EDGE_SE2_POINT_XY => self.se2_xy(n, lay::EDGE_SE2_POINT_XY, f),
            lay::EDGE_PRIOR_SE2 => self.prior(n, lay::EDGE_PRIOR_SE2, f),
            lay::FIX => self.fix(n, f),
            other => {
                self.unknown_tag(other);
                Ok(())
            }
        }
    }

    fn pose(
        &mut self,
        n: usize,
        tag: &'static str,
        format: Format,
        mut f: Fields<'_>,
    ) -> Result<(), G2oErrorKind> {
        self.dialect(n, tag, format)?;
        let [id, x, y, theta] = take(tag, &mut f)?;
        let names = lay::POSE_FIELDS;
        let pose = PoseVertex {
            id: parse_id(tag, names[0], id)?,
            x: number(tag, names[1], x)?,
            y: number(tag, names[2], y)?,
            theta: number(tag, names[3], theta)?,
        };
        self.define(n, pose.id, VertexKind::Pose)?;
        self.file.poses.push(pose);
        Ok(())
    }

    fn point(
        &mut self,
        n: usize,
        tag: &'static str,
        mut f: Fields<'_>,
    ) -> Result<(), G2oErrorKind> {
        self.dialect(n, tag, Format::G2o)?;
        let [id, x, y] = take(tag, &mut f)?;
        let names = lay::POINT_FIELDS;
        let point = PointVertex {
            id: parse_id(tag, names[0], id)?,
            x: number(tag, names[1], x)?,
            y: number(tag, names[2], y)?,
        };
        self.define(n, point.id, VertexKind::Point)?;
        self.file.points.push(point);
        Ok(())
    }

    fn se2(
        &mut self,
        n: usize,
        tag: &'static str,
        format: Format,
        slots: &[Slot; 6],
        mut f: Fields<'_>,
    ) -> Result<(), G2oErrorKind> {
        self.dialect(n, tag, format)?;
        let [from, to, dx, dy, dtheta, i0, i1, i2, i3, i4, i5] = take(tag, &mut f)?;
        let names = lay::SE2_HEAD;
        let edge = Edge::Se2 {
            from: parse_id(tag, names[0], from)?,
            to: parse_id(tag, names[1], to)?,
            dx: number(tag, names[2], dx)?,
            dy: number(tag, names[3], dy)?,
            dtheta: number(tag, names[4], dtheta)?,
            information: information(tag, slots, &[i0, i1, i2, i3, i4, i5])?,
        };
        self.push_edge(n, tag, edge);
        Ok(())
    }

    fn se2_xy(
        &mut self,
        n: usize,
        tag: &'static str,
        mut f: Fields<'_>,
    ) -> Result<(), G2oErrorKind> {
        self.dialect(n, tag, Format::G2o)?;
        let [pose, point, x, y, i0, i1, i2] = take(tag, &mut f)?;
        let names = lay::SE2_XY_HEAD;
        let edge = Edge::Se2Xy {
            pose: parse_id(tag, names[0], pose)?,
            point: parse_id(tag, names[1], point)?,
            x: number(tag, names[2], x)?,
            y: number(tag, names[3], y)?,
            information: information(tag, &lay::G2O_INFO2, &[i0, i1, i2])?,
        };
        self.push_edge(n, tag, edge);
        Ok(())
    }

    fn prior(
        &mut self,
        n: usize,
        tag: &'static str,
        mut f: Fields<'_>,
    ) -> Result<(), G2oErrorKind> {
        self.dialect(n, tag, Format::G2o)?;
        let [pose, x, y, theta, i0, i1, i2, i3, i4, i5] = take(tag, &mut f)?;
        let names = lay::PRIOR_HEAD;
        let edge = Edge::PriorSe2 {
            pose: parse_id(tag, names[0], pose)?,
            x: number(tag, names[1], x)?,
            y: number(tag, names[2], y)?,
            theta: number(tag, names[3], theta)?,
            information: information(tag, &lay::G2O_INFO3, &[i0, i1, i2, i3, i4, i5])?,
        };
        self.push_edge(n, tag, edge);
        Ok(())
    }

    fn fix(&mut self, n: usize, f: Fields<'_>) -> Result<(), G2oErrorKind> {
        let tag = lay::FIX;
        let mut any = false;
        for text in f {
            any = true;
            let id = parse_id(tag, "id", text)?;
            self.references.push(Reference {
                line: n,
                tag,
                id,
                kind: None,
            });
            if self.fixed.insert(id) {
                self.file.fixed.push(id);
            }
        }
        if !any {
            return Err(G2oErrorKind::MissingFields {
                tag,
                expected: 1,
                found: 0,
            });
        }
        Ok(())
    }

    fn unknown_tag(&mut self, tag: &str) {
        if let Some(&i) = self.unknown.get(tag) {
            if let Some(entry) = self.file.unknown_tags.get_mut(i) {
                entry.1 += 1;
            }
        } else {
            self.unknown
                .insert(tag.to_owned(), self.file.unknown_tags.len());
            self.file.unknown_tags.push((tag.to_owned(), 1));
        }
    }

    fn dialect(&mut self, n: usize, tag: &'static str, format: Format) -> Result<(), G2oErrorKind> {
        match self.dialect {
            None => {
                self.dialect = Some(Dialect {
                    format,
                    line: n,
                    tag,
                });
                Ok(())
            }
            Some(d) if d.format == format => Ok(()),
            Some(d) => Err(G2oErrorKind::MixedFormats {
                tag,
                format: d.format,
                first_tag: d.tag,
                first_line: d.line,
            }),
        }
    }

    fn define(&mut self, n: usize, id: u64, kind: VertexKind) -> Result<(), G2oErrorKind> {
        match self.vertices.entry(id) {
            Entry::Occupied(e) => Err(G2oErrorKind::DuplicateVertex {
                id,
                first_line: e.get().1,
            }),
            Entry::Vacant(e) => {
                e.insert((kind, n));
                Ok(())
            }
        }
    }

    fn push_edge(&mut self, n: usize, tag: &'static str, edge: Edge) {
        for (id, kind) in edge.vertices() {
            self.references.push(Reference {
                line: n,
                tag,
                id,
                kind: Some(kind),
            });
        }
        self.file.edges.push(edge);
        self.file.edge_lines.push(n);
    }

    /// Runs the whole-file checks: at least one vertex, and every id an edge
    /// or `FIX` names is defined, with the right kind. The first offending
    /// line is reported.
    pub(crate) fn finish(self) -> Result<PoseGraphFile, G2oError> {
        if self.vertices.is_empty() {
            return Err(G2oError::new(0, G2oErrorKind::Empty));
        }
        for r in &self.references {
            let kind = match self.vertices.get(&r.id) {
                None => Some(G2oErrorKind::MissingVertex {
                    tag: r.tag,
                    id: r.id,
                }),
                Some(&(found, defined_on)) => match r.kind {
                    Some(expected) if expected != found => Some(G2oErrorKind::WrongVertexKind {
                        tag: r.tag,
                        id: r.id,
                        expected,
                        found,
                        defined_on,
                    }),
                    _ => None,
                },
            };
            if let Some(kind) = kind {
                return Err(G2oError::new(r.line, kind));
            }
        }
        let mut file = self.file;
        file.format = self.dialect.map(|d| d.format).unwrap_or_default();
        Ok(file)
    }
}

/// Exactly `N` fields — the whole line after the tag. Short lines and extra
/// fields are both refused.
fn take<'a, const N: usize>(
    tag: &'static str,
    f: &mut Fields<'a>,
) -> Result<[&'a str; N], G2oErrorKind> {
    let mut out = [""; N];
    for (found, slot) in out.iter_mut().enumerate() {
        *slot = f.next().ok_or(G2oErrorKind::MissingFields {
            tag,
            expected: N,
            found,
        })?;
    }
    let extra = f.count();
    if extra > 0 {
        return Err(G2oErrorKind::TrailingFields {
            tag,
            expected: N,
            found: N + extra,
        });
    }
    Ok(out)
}

fn number(tag: &'static str, field: &'static str, text: &str) -> Result<f64, G2oErrorKind> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(G2oErrorKind::NonFinite {
            tag,
            field,
            text: quote(text),
        }),
        Err(_) => Err(G2oErrorKind::BadNumber {
            tag,
            field,
            text: quote(text),
        }),
    }
}

fn parse_id(tag: &'static str, field: &'static str, text: &str) -> Result<u64, G2oErrorKind> {
    text.parse::<u64>().map_err(|_| G2oErrorKind::BadId {
        tag,
        field,
        text: quote(text),
    })
}

/// Reads the stored upper-triangle entries into their slots and mirrors them.
fn information<const N: usize, const K: usize>(
    tag: &'static str,
    slots: &[Slot; K],
    texts: &[&str; K],
) -> Result<Information<N>, G2oErrorKind> {
    let mut m = [[0.0; N]; N];
    for (&(name, r, c), text) in slots.iter().zip(texts) {
        let v = number(tag, name, text)?;
        if let Some(cell) = m.get_mut(r).and_then(|row| row.get_mut(c)) {
            *cell = v;
        }
    }
    Ok(Information::from_checked_upper(m))
}
