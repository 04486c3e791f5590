//! What is under the pointer, and the sentence that names it.
//!
//! A cell of Ω names its two variables and the factors that made it; a cell
//! of L the same, or "fill, from eliminating x₇"; a variable its kind, its
//! factors and when it is eliminated.

use springs_solver::symbolic::BlockOrigin;
use springs_solver::VarKind;

use super::SparsityView;
use crate::format::count;

/// Which matrix a cell belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Matrix {
    /// Ω, rows and columns in natural (id) order.
    Omega,
    /// L, rows and columns in elimination order.
    L,
}

/// Something the pointer can be over. Ids are variable ids (not positions).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Hover {
    /// The block of `matrix` in variable `row`'s block row and `col`'s block
    /// column.
    Cell {
        matrix: Matrix,
        row: usize,
        col: usize,
    },
    /// A variable, on the graph or on a matrix axis.
    Variable { id: usize },
}

/// Why a block is what it is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CellContent {
    /// Structurally zero.
    Zero,
    /// Nonzero because these factors (indices into the model) touch both
    /// variables (or, on the diagonal, the variable).
    Factors(Vec<usize>),
    /// Fill-in in L, created when `created_by` was eliminated.
    Fill { created_by: usize },
}

impl SparsityView {
    /// What makes the block `(row, col)` of `matrix` nonzero; `None` if an
    /// id is out of range or the cell is in L's (empty) upper triangle.
    pub fn cell_content(&self, matrix: Matrix, row: usize, col: usize) -> Option<CellContent> {
        let m = self.model();
        let n = m.num_variables();
        if row >= n || col >= n {
            return None;
        }
        let factors = m.factors_of_block(row, col);
        match matrix {
            Matrix::Omega => Some(if factors.is_empty() {
                CellContent::Zero
            } else {
                CellContent::Factors(factors.to_vec())
            }),
            Matrix::L => {
                let e = self.elimination();
                if e.position(row) < e.position(col) {
                    return None;
                }
                Some(match e.block_origin(row, col) {
                    None => CellContent::Zero,
                    Some(BlockOrigin::Original) => CellContent::Factors(factors.to_vec()),
                    Some(BlockOrigin::Fill { created_by }) => CellContent::Fill { created_by },
                })
            }
        }
    }

    /// One line naming what `hover` points at, or `None` for ids out of
    /// range. Variable names are the chapter's (`x₇`, `m₃`).
    pub fn describe(&self, hover: &Hover) -> Option<String> {
        let m = self.model();
        match *hover {
            Hover::Variable { id } => self.describe_variable(id),
            Hover::Cell { matrix, row, col } => {
                let content = self.cell_content(matrix, row, col)?;
                let (a, b) = (&m.variables[row], &m.variables[col]);
                let name = match matrix {
                    Matrix::Omega => "Ω",
                    Matrix::L => "L",
                };
                let cell = format!("{name}[{}, {}]", a.name, b.name);
                Some(match content {
                    CellContent::Zero => {
                        let both_landmarks =
                            a.kind() == VarKind::Landmark && b.kind() == VarKind::Landmark;
                        match matrix {
                            Matrix::Omega if both_landmarks => {
                                format!("{cell} = 0: no measurement ever joins two landmarks")
                            }
                            Matrix::Omega => format!("{cell} = 0: no factor touches both"),
                            Matrix::L => format!("{cell} = 0: no factor and no fill joins them"),
                        }
                    }
                    CellContent::Factors(fs) => {
                        let labels: Vec<&str> =
                            fs.iter().map(|&k| m.factors[k].label.as_str()).collect();
                        if row == col && matrix == Matrix::L {
                            format!("{cell}: the pivot block of {}", a.name)
                        } else if labels.len() == 1 {
                            format!("{cell}: {}", labels[0])
                        } else {
                            format!("{cell}: {} factors — {}", labels.len(), labels.join(", "))
                        }
                    }
                    CellContent::Fill { created_by } => {
                        let by = &m.variables[created_by].name;
                        let at = self.elimination().position(created_by) + 1;
                        if at > self.step() {
                            format!("{cell}: fill, from eliminating {by} (step {at}, to come)")
                        } else {
                            format!("{cell}: fill, from eliminating {by}")
                        }
                    }
                })
            }
        }
    }

    fn describe_variable(&self, id: usize) -> Option<String> {
        let m = self.model();
        let v = m.variable(id)?;
        let kind = match v.kind() {
            VarKind::Pose => "pose",
            VarKind::Landmark => "landmark",
            VarKind::Scalar => "scalar",
        };
        let factors = m.factors_of_block(id, id).len();
        let at = self.elimination().position(id);
        let step = &self.elimination().steps()[at];
        let clique: Vec<&str> = step
            .clique
            .iter()
            .map(|&u| m.variables[u].name.as_str())
            .collect();
        let when = if at < self.step() {
            "eliminated at step"
        } else {
            "to be eliminated at step"
        };
        let mut s = format!(
            "{} ({kind}, {factors} factor{}): {when} {} of {}",
            v.name,
            if factors == 1 { "" } else { "s" },
            at + 1,
            self.steps()
        );
        if clique.is_empty() {
            s.push_str(", with no live neighbours");
        } else {
            s.push_str(&format!(", clique {{{}}}", clique.join(", ")));
        }
        Some(s)
    }

    /// The status line: what the current step did, or where the game is.
    pub fn status(&self) -> String {
        let m = self.model();
        let r = self.readouts();
        let name = |v: usize| m.variables[v].name.as_str();
        match self.current() {
            None => match self.order().first() {
                Some(&first) => format!(
                    "Nothing eliminated yet: L's picture is Ω reordered. Step to eliminate {} first.",
                    name(first)
                ),
                None => "An empty graph.".to_string(),
            },
            Some(_) if self.step() >= r.steps => format!(
                "All {} variables eliminated: L's pattern is the graph plus its {} fill edge{} — nnz(L) = {}.",
                r.steps,
                count(r.fill_edges as u64),
                if r.fill_edges == 1 { "" } else { "s" },
                count(r.nnz_l as u64)
            ),
            Some(step) => {
                let k = self.step();
                let clique: Vec<&str> = step.clique.iter().map(|&u| name(u)).collect();
                let mut s = format!("Step {k} of {}: eliminated {}", r.steps, name(step.variable));
                match clique.len() {
                    0 => s.push_str(", the last variable"),
                    1 => s.push_str(&format!(", its one neighbour {}", clique[0])),
                    _ => s.push_str(&format!(
                        ", joining {} into a clique",
                        shorten(&clique, 8)
                    )),
                }
                match step.fill.len() {
                    0 => s.push_str(" — no fill."),
                    1 => {
                        let f = step.fill[0];
                        s.push_str(&format!(" — one fill edge, {}–{}.", name(f.a), name(f.b)));
                    }
                    c => s.push_str(&format!(" — {} fill edges.", count(c as u64))),
                }
                s
            }
        }
    }
}

/// `a, b, c` — at most `max` names, then `… (n in all)`.
fn shorten(names: &[&str], max: usize) -> String {
    if names.len() <= max {
        names.join(", ")
    } else {
        format!(
            "{}, … ({} in all)",
            names[..max - 1].join(", "),
            names.len()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparsity::Preset;

    #[test]
    fn hub_cells_name_their_factors_and_fill() {
        let mut s = SparsityView::new(Preset::Hub).unwrap();
        s.set_ordering("landmarks-first").unwrap();
        let omega = |r, c| Hover::Cell {
            matrix: Matrix::Omega,
            row: r,
            col: c,
        };
        let l = |r, c| Hover::Cell {
            matrix: Matrix::L,
            row: r,
            col: c,
        };
        assert_eq!(
            s.describe(&omega(8, 3)).unwrap(),
            "Ω[m₀, x₃]: sighting x₃–m₀"
        );
        assert_eq!(
            s.describe(&omega(4, 2)).unwrap(),
            "Ω[x₄, x₂] = 0: no factor touches both"
        );
        assert_eq!(
            s.describe(&l(4, 2)).unwrap(),
            "L[x₄, x₂]: fill, from eliminating m₀"
        );
        assert_eq!(s.cell_content(Matrix::L, 8, 2), None, "upper triangle");
        assert!(s
            .describe(&Hover::Variable { id: 8 })
            .unwrap()
            .starts_with("m₀ (landmark, 8 factors): eliminated at step 1 of 9"));
        assert_eq!(s.describe(&omega(0, 42)), None);
        s.set_step(1);
        assert!(s.status().contains("20 fill edges"), "{}", s.status());
    }
}
