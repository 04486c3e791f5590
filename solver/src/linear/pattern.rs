//! The pattern of Ω, built once per graph.
//!
//! `Ω[a][c] ≠ 0` exactly when some factor touches both `a` and `c`, so the
//! pattern depends only on the graph. It is laid out once as the upper
//! triangle of a CSC matrix (natural variable order), and every factor is
//! given the list of value slots its `Jᵀ J` block lands in: assembly then
//! writes numbers straight into place, with no triplets and no sorting.

use faer::sparse::SymbolicSparseColMatRef;

use crate::symbolic::GraphStructure;
use crate::variables::BlockIndex;

#[derive(Clone, Debug)]
pub struct OmegaPattern {
    index: BlockIndex,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    diag: Vec<usize>,
    /// For factor k, `slots[slot_start[k]..slot_start[k + 1]]`, one per
    /// upper-triangle entry (l₁ ≤ l₂) of its local `JᵀJ`, in (l₂, l₁) order.
    slots: Vec<u32>,
    slot_start: Vec<usize>,
    /// Each factor's variables sorted by id, and which Jacobian block each is.
    locals: Vec<LocalLayout>,
}

/// A factor's variables in increasing id order (so its local scalars map to
/// increasing global scalars), with the Jacobian block of each.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LocalLayout {
    pub arity: usize,
    pub vars: [usize; 2],
    pub block: [usize; 2],
    pub dims: [usize; 2],
}

impl LocalLayout {
    pub fn len(&self) -> usize {
        self.dims[..self.arity].iter().sum()
    }
}

impl OmegaPattern {
    pub fn new(structure: &GraphStructure) -> Self {
        let n_vars = structure.num_variables();
        let index = BlockIndex::natural(&structure.keys);
        let mut locals = Vec::with_capacity(structure.factors.len());
        for ids in &structure.factors {
            let mut layout = LocalLayout {
                arity: ids.len().min(2),
                vars: [0; 2],
                block: [0, 1],
                dims: [0; 2],
            };
            assert!(
                (1..=2).contains(&ids.len()),
                "factors touch one or two variables"
            );
            if ids.len() == 2 && ids[1] < ids[0] {
                layout.vars = [ids[1], ids[0]];
                layout.block = [1, 0];
            } else {
                layout.vars[..ids.len()].copy_from_slice(ids);
            }
            for s in 0..layout.arity {
                layout.dims[s] = index.dim(layout.vars[s]);
            }
            locals.push(layout);
        }
        let upper = UpperNeighbours::new(n_vars, &locals);

        // Column pointers, and where each upper neighbour's rows start
        // within its column (the same for every column of a variable).
        let n = index.total();
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(upper.scalar_entries(&index));
        let mut diag = vec![0; n];
        col_ptr.push(0);
        for c in 0..n_vars {
            let list = upper.of(c);
            let oc = index.offset(c);
            for q in 0..index.dim(c) {
                for &a in list {
                    let oa = index.offset(a);
                    let rows = if a < c { index.dim(a) } else { q + 1 };
                    row_idx.extend(oa..oa + rows);
                }
                diag[oc + q] = row_idx.len() - 1;
                col_ptr.push(row_idx.len());
            }
        }

        // Rows above variable a's within column c's list (a ≤ c).
        let rows_before = |a: usize, c: usize| -> usize {
            let list = upper.of(c);
            let k = list
                .binary_search(&a)
                .expect("pattern holds every factor pair");
            list[..k].iter().map(|&v| index.dim(v)).sum()
        };

        let mut slots =
            Vec::with_capacity(locals.iter().map(|l| l.len() * (l.len() + 1) / 2).sum());
        let mut slot_start = Vec::with_capacity(locals.len() + 1);
        slot_start.push(0);
        for layout in &locals {
            // One search per block pair (b₁ ≤ b₂), not per scalar entry.
            let (v0, v1) = (layout.vars[0], layout.vars[layout.arity - 1]);
            let before = [
                [rows_before(v0, v0), rows_before(v0, v1)],
                [0, rows_before(v1, v1)],
            ];
            let block_of = |l: usize| -> (usize, usize) {
                if l < layout.dims[0] {
                    (0, l)
                } else {
                    (1, l - layout.dims[0])
                }
            };
            let len = layout.len();
            for l2 in 0..len {
                let (b2, q) = block_of(l2);
                let column = col_ptr[index.offset(layout.vars[b2]) + q];
                for l1 in 0..=l2 {
                    let (b1, p) = block_of(l1);
                    slots.push((column + before[b1][b2] + p) as u32);
                }
            }
            slot_start.push(slots.len());
        }

        OmegaPattern {
            index,
            col_ptr,
            row_idx,
            diag,
            slots,
            slot_start,
            locals,
        }
    }

    /// Scalar dimension of Δ.
    pub fn dim(&self) -> usize {
        self.index.total()
    }

    pub fn index(&self) -> &BlockIndex {
        &self.index
    }

    /// Stored entries: the upper triangle, diagonal included — nnz(Ω) in the
    /// chapter's lower-triangle convention (1917 for the Apartment).
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    pub fn row_idx(&self) -> &[usize] {
        &self.row_idx
    }

    /// Value slot of each diagonal entry `Ω[j][j]`.
    pub fn diagonal_slots(&self) -> &[usize] {
        &self.diag
    }

    pub fn symbolic(&self) -> SymbolicSparseColMatRef<'_, usize> {
        let n = self.dim();
        SymbolicSparseColMatRef::new_checked(n, n, &self.col_ptr, None, &self.row_idx)
    }

    pub(crate) fn factor_slots(&self, k: usize) -> &[u32] {
        &self.slots[self.slot_start[k]..self.slot_start[k + 1]]
    }

    pub(crate) fn layout(&self, k: usize) -> &LocalLayout {
        &self.locals[k]
    }

    pub fn num_factors(&self) -> usize {
        self.locals.len()
    }
}

/// Each variable's upper neighbours (a ≤ c, itself included), sorted, in
/// one flat list: counted, placed, then sorted and deduplicated per
/// variable in place — no vector per variable.
struct UpperNeighbours {
    ptr: Vec<usize>,
    list: Vec<usize>,
}

impl UpperNeighbours {
    fn new(n_vars: usize, locals: &[LocalLayout]) -> Self {
        let mut ptr = vec![1usize; n_vars + 1];
        ptr[0] = 0;
        for l in locals.iter().filter(|l| l.arity == 2) {
            ptr[l.vars[1] + 1] += 1;
        }
        for c in 0..n_vars {
            ptr[c + 1] += ptr[c];
        }
        let mut next = ptr[..n_vars].to_vec();
        let mut list = vec![0usize; ptr[n_vars]];
        for (c, slot) in next.iter_mut().enumerate() {
            list[*slot] = c;
            *slot += 1;
        }
        for l in locals.iter().filter(|l| l.arity == 2) {
            let slot = &mut next[l.vars[1]];
            list[*slot] = l.vars[0];
            *slot += 1;
        }
        // Sort and deduplicate each segment, compacting as we go.
        let mut out = 0;
        let mut start = 0;
        for c in 0..n_vars {
            let end = ptr[c + 1];
            list[start..end].sort_unstable();
            let first = out;
            for k in start..end {
                if out == first || list[out - 1] != list[k] {
                    list[out] = list[k];
                    out += 1;
                }
            }
            start = end;
            ptr[c + 1] = out;
        }
        list.truncate(out);
        UpperNeighbours { ptr, list }
    }

    fn of(&self, c: usize) -> &[usize] {
        &self.list[self.ptr[c]..self.ptr[c + 1]]
    }

    /// Stored scalar entries of Ω's upper triangle (blocks dense).
    fn scalar_entries(&self, index: &BlockIndex) -> usize {
        (0..self.ptr.len() - 1)
            .map(|c| {
                let dc = index.dim(c);
                self.of(c)
                    .iter()
                    .map(|&a| {
                        if a < c {
                            index.dim(a) * dc
                        } else {
                            dc * (dc + 1) / 2
                        }
                    })
                    .sum::<usize>()
            })
            .sum()
    }
}
