//! `bound`: every first-sighting vector poses-first's rows accept.

use std::time::Instant;

use springs_scenes::chapter::{FLOPS_PRINTED, ORDERING_TABLE};

use crate::score::{structure, table};
use crate::{Incidence, POSES, REFLECTORS};

/// Poses-first's three rows (nnz(L), fill, flops) hold for an incidence
/// exactly when they hold for its first sightings alone (the module doc):
/// every sorted vector f of 12 first sightings with Σf = 122 (what the nnz
/// and fill rows need) is enumerated, and its nnz(L) and flops counted by
/// the crate on the incidence where landmark j is seen at fⱼ and by x₅₄
/// (x₅₄'s column is the landmarks' clique anyway; only the fill, which
/// subtracts Ω's edges, differs from the 176-sighting graph's). The walk is
/// pruned by S₂ = Σᵢ (55 − f₍ᵢ₎)(2i + 1) = Σₜ cₜ²: flops = K + 12·S₂ +
/// 36·#{fⱼ = 54}, so a partial vector whose cheapest completion already has
/// S₂ more than `SLACK` above the most spread vector's (129 033 flops, two
/// fⱼ = 54) prints at least 129 033 − 72 + 12·201 > 130 500: never 130 k.
pub fn first_sightings_bound() {
    const SUM: usize = 122;
    // 12·SLACK flops above the most spread vector's (129 033): ample.
    const SLACK: usize = 200;
    let s2 = |f: &[usize]| -> usize {
        f.iter()
            .enumerate()
            .map(|(i, &x)| (POSES - x) * (2 * i + 1))
            .sum()
    };
    // The most spread: as much as possible as late as possible.
    let spread = [0, 0, 0, 0, 0, 0, 0, 0, 0, 14, 54, 54];
    let limit = s2(&spread) + SLACK;
    let pf = |f: &[usize]| -> Option<(usize, usize, u64)> {
        let seen: Incidence = f
            .iter()
            .map(|&x| {
                if x == POSES - 1 {
                    vec![x]
                } else {
                    vec![x, POSES - 1]
                }
            })
            .collect();
        table(&structure(&seen)).map(|t| t[2])
    };
    let (mut visited, mut ok): (usize, Vec<[usize; REFLECTORS]>) = (0, Vec::new());
    let row = &ORDERING_TABLE[2];
    let (lo, hi) = FLOPS_PRINTED.interval(row.flops);
    let mut f = [0usize; REFLECTORS];
    // Depth-first over nondecreasing vectors.
    fn walk(
        i: usize,
        lo_x: usize,
        rem: usize,
        f: &mut [usize; REFLECTORS],
        s2_so_far: usize,
        limit: usize,
        leaf: &mut dyn FnMut(&[usize; REFLECTORS]),
    ) {
        if i == REFLECTORS {
            if rem == 0 {
                leaf(f);
            }
            return;
        }
        let n = REFLECTORS - i;
        for x in lo_x..POSES {
            if x * n > rem {
                break;
            }
            if rem - x > (POSES - 1) * (n - 1) {
                continue;
            }
            // Cheapest completion: the rest as late as possible, ≥ x.
            let mut vals = vec![x; n - 1];
            let mut r = rem - x - x * (n - 1);
            for v in vals.iter_mut().rev() {
                let add = (POSES - 1 - x).min(r);
                *v += add;
                r -= add;
            }
            let here = (POSES - x) * (2 * i + 1);
            let rest: usize = vals
                .iter()
                .enumerate()
                .map(|(k, &v)| (POSES - v) * (2 * (i + 1 + k) + 1))
                .sum();
            if s2_so_far + here + rest > limit {
                continue;
            }
            f[i] = x;
            walk(i + 1, x, rem - x, f, s2_so_far + here, limit, leaf);
        }
    }
    let started = Instant::now();
    walk(0, 0, SUM, &mut f, 0, limit, &mut |f| {
        visited += 1;
        // Its fill differs (24 sightings, not 176); nnz(L) and flops do not.
        if let Some((nnz, _, flops)) = pf(f) {
            let flops = flops as f64;
            if nnz as f64 == row.nnz_l && flops >= lo && flops <= hi {
                ok.push(*f);
            }
        }
    });
    println!(
        "Σf = {SUM}: {visited} vectors counted ({:.1} s), {} print poses-first's row (4821, 480, 130 k)",
        started.elapsed().as_secs_f64(),
        ok.len()
    );
    let min_of = |k: usize| ok.iter().map(|f| f[k]).min();
    println!(
        "  every one has its last first sighting ≥ {:?}, the one before ≥ {:?}, and ≤ {:?} zeros",
        min_of(REFLECTORS - 1),
        min_of(REFLECTORS - 2),
        ok.iter()
            .map(|f| f.iter().filter(|&&x| x == 0).count())
            .max()
    );
    for f in ok.iter().take(3) {
        println!("  e.g. {f:?}");
    }
}
