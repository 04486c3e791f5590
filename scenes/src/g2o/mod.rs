//! # g2o and TORO 2-D pose-graph files
//!
//! A data layer — text in, a [`PoseGraphFile`] out, and back — and, on top
//! of it, the converter: [`to_factor_graph`] makes a solver graph of a file
//! (ids, conventions and the gauge are documented there) and
//! [`write_back`] puts an estimate back under the file's ids.
//!
//! | line | meaning |
//! |---|---|
//! | `VERTEX_SE2 id x y θ` · TORO `VERTEX2 id x y θ` | a pose and its initial estimate |
//! | `VERTEX_XY id x y` (also `VERTEX_POINT_XY`) | a point |
//! | `EDGE_SE2 i j dx dy dθ I11 I12 I13 I22 I23 I33` | `z ≈ xᵢ⁻¹ xⱼ`, information's upper triangle row-major |
//! | TORO `EDGE2 i j dx dy dθ I11 I12 I22 I33 I13 I23` | the same edge, entries in TORO's order |
//! | `EDGE_SE2_XY i p x y I11 I12 I22` (also `EDGE_SE2_POINT_XY`) | point `p` in pose `i`'s body frame |
//! | `EDGE_PRIOR_SE2 i x y θ I11 I12 I13 I22 I23 I33` | an absolute prior on pose `i` |
//! | `FIX id [id …]` (both dialects) | vertices held fixed |
//!
//! The lower triangle of an information matrix is mirrored from the stored
//! upper one, so an [`Information`] is symmetric by construction; every
//! number is checked finite. Positive-definiteness is left to the solver's
//! noise model ([`Information::is_positive_definite`] can ask early).
//!
//! ## What the reader accepts
//!
//! * **Dialect** — detected from the first dialect-specific tag (`FIX` is
//!   shared). A file that then uses the other dialect's tags is refused
//!   ([`G2oErrorKind::MixedFormats`]): the two order information entries
//!   differently, so a mixed file is most likely a botched conversion.
//! * **Layout** — fields split on any run of ASCII whitespace (spaces, tabs,
//!   the `\r` of CRLF). Blank lines are skipped; `#` starts a comment
//!   anywhere on a line, and a comment may hold any bytes.
//! * **Field counts are exact.** Extra fields are refused
//!   ([`G2oErrorKind::TrailingFields`]) rather than ignored, since they
//!   usually mean a different layout that would otherwise be misread.
//! * **Ids** are any `u64`, in any order, shared by poses and points; each is
//!   defined once. Edges may name vertices defined further down; an id never
//!   defined is an error on the edge's line.
//! * **Unknown tags** (`VERTEX_SE3:QUAT`, `PARAMS_…`) are skipped and counted
//!   in [`PoseGraphFile::unknown_tags`].
//! * **A byte-order mark** (`EF BB BF`) at the start is skipped, so the
//!   first tag is read as written (a browser's `Blob.text()` drops it too).
//! * **Limits** — a line over [`MAX_LINE_BYTES`] is refused as soon as it
//!   passes the limit (a stream without newlines cannot hang the reader);
//!   [`read_file`] and [`read_from`] never buffer more than that of one line,
//!   and no input is read past [`MAX_FILE_BYTES`].
//! * **Quoted text** — whatever a message echoes from the file (a token, an
//!   unknown tag) has its control characters escaped ([`printable`]).
//!
//! Nothing panics on any input: every fault is a [`G2oError`] naming the
//! line, e.g. `line 12: EDGE_SE2 field 'I22': expected a number, found 'abc'`.
//!
//! ## Round trips
//!
//! [`write_g2o`] and [`write_toro`] print numbers in Rust's shortest
//! round-trip form, so `read(&write_g2o(&f))` gives back `f` bit for bit
//! (`-0.0` and `1e-300` included) — except `format`, which follows the
//! writer, `unknown_tags`, which are not written, and `edge_lines`, which
//! record where each edge sat in the file that was read.
//!
//! ```
//! use springs_scenes::g2o::{self, Edge, Format};
//!
//! let text = "\
//! # a two-pose toy
//! VERTEX_SE2 0 0 0 0
//! VERTEX_SE2 1 1.0 0.0 0.1
//! EDGE_SE2 0 1 1.0 0.0 0.1  100 0 0 100 0 1000
//! ";
//! let file = g2o::read(text)?;
//! assert_eq!(file.format, Format::G2o);
//! assert_eq!(file.poses.len(), 2);
//! assert!(!file.has_gauge()); // the converter will anchor pose 0
//! let Edge::Se2 { information, .. } = file.edges[0] else { unreachable!() };
//! assert_eq!(information.matrix()[2][2], 1000.0);
//!
//! let toro = g2o::write_toro(&file).expect("only poses and SE(2) edges");
//! assert!(toro.contains("EDGE2 0 1 1.0 0.0 0.1 100.0 0.0 100.0 1000.0 0.0 0.0"));
//! let back = g2o::read(&toro)?;
//! assert_eq!(back.format, Format::Toro);
//! assert_eq!(back.edges, file.edges);
//!
//! let err = g2o::read("VERTEX_SE2 0 0 0 0\nEDGE_SE2 0 7 1 0 0 1 0 0 1 0 1\n").unwrap_err();
//! assert_eq!(err.to_string(), "line 2: EDGE_SE2 names vertex 7, which the file never defines");
//! # Ok::<(), g2o::G2oError>(())
//! ```

mod convert;
mod convert_error;
mod error;
mod export;
mod information;
mod layout;
mod model;
mod parse;
mod printable;
mod read;
mod rewrite;
mod toro;
mod write;
mod write_back;

pub use convert::{
    to_factor_graph, Conversion, Converted, FactorSource, VertexIds, ANCHOR_SIGMA, FIX_SIGMA,
};
pub use convert_error::{ConvertError, ConvertErrorKind, WriteBackError};
pub use error::{G2oError, G2oErrorKind, ToroWriteError, MAX_QUOTED_BYTES};
pub use export::{from_factor_graph, ExportError};
pub use information::{Information, Information2, Information3};
pub use model::{Edge, Format, PointVertex, PoseGraphFile, PoseVertex, VertexKind};
pub use printable::{needs_escape, printable};
pub use read::{read, read_file, read_from, MAX_FILE_BYTES, MAX_LINE_BYTES};
pub use rewrite::{rewrite_vertices, RewriteError};
pub use toro::write_toro;
pub use write::write_g2o;
pub use write_back::write_back;
