//! The one stable sort of index lists.
//!
//! Each `sort_by` / `sort_by_key` with its own closure is its own copy of
//! the standard library's stable sort (driftsort: ≈ 8 KB of code per
//! comparator in the figures' wasm). Every list of indices the solver and
//! the figures sort in order of something goes through [`sort_indices_by`],
//! whose comparator is a `dyn` call, so the wasm holds one copy. The order is
//! the standard library's: stable, ties keep their places.
//!
//! ```
//! use springs_solver::sort::sort_indices_by;
//!
//! let cost = [3.0_f64, 1.0, 2.0, 1.0];
//! let mut ids = vec![0, 1, 2, 3];
//! sort_indices_by(&mut ids, &mut |a, b| cost[a].total_cmp(&cost[b]));
//! assert_eq!(ids, [1, 3, 2, 0]); // 1 before 3: a tie keeps its order
//! ```

use std::cmp::Ordering;

/// Sorts `ids` stably by `compare`.
pub fn sort_indices_by(ids: &mut [usize], compare: &mut dyn FnMut(usize, usize) -> Ordering) {
    ids.sort_by(|&a, &b| compare(a, b));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_order_is_the_standard_librarys_stable_one() {
        // A key with many ties: any instability would show.
        let key = |v: usize| (v * 7919) % 13;
        let mut ours: Vec<usize> = (0..500).collect();
        sort_indices_by(&mut ours, &mut |a, b| key(a).cmp(&key(b)));
        let mut std: Vec<usize> = (0..500).collect();
        std.sort_by_key(|&v| key(v));
        assert_eq!(ours, std);
    }
}
