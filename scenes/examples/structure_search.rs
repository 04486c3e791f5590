//! The Apartment's ordering table searched over the *incidence structure*
//! itself — which pose sees which reflector — rather than over the geometry
//! that decides it (`calibrate_search structure`).
//!
//! ```text
//! cargo run --release -p springs-scenes --example structure_search -- MODE [BUDGET [SEED]]
//!   show       the default Apartment's structure and the identities below
//!   bound      every first-sighting vector poses-first's three rows accept
//!   free       annealing over station windows anywhere on the route
//!   subsets    then over any set of sightings (one moved at a time)
//!   geometric, geometric-subsets
//!              the same, each reflector's sightings kept inside the poses
//!              that can see it at all (field of view, line of sight, the
//!              largest reflector's range — RANGE=metres to widen it:
//!              `SensorConfig` with reach 1)
//! env STRUCTURE_FROM=file   start from an incidence (one reflector's poses a
//!                           line, floor-plan order), skipping the windows stage
//!     STRUCTURE_TO=file     write the best incidence there
//!     FIRST="f0 … f11"      pin the twelve first sightings (a vector `bound`
//!                           lists), so poses-first's rows hold throughout
//! ```
//!
//! ## What it found (seed 42's structure does not depend on the seed)
//!
//! * `bound`: 221 704 sorted vectors of first sightings with Σf = 122 print
//!   poses-first's 4 821 / 480 / 130 k; in every one the last landmark is
//!   first seen at x₃₇ or later and the one before at x₂₂ or later.
//! * `subsets` (2.5 M + 2.5 M steps, seed 2): all six exact rows at once,
//!   landmarks-first's density too; flops 34.9 k / 131.5 k / 745.7 k,
//!   minimum degree's fill 84, ratio 21.4.
//! * `FIRST="0 0 0 0 0 0 0 8 16 17 30 51"` from there (1.5 M, seed 4):
//!   `structure_best.txt` (`STRUCTURE_FROM=scenes/examples/structure_best.txt
//!   … free 0` prints it) — chronological's and poses-first's rows all,
//!   landmarks-first's flops (743 492) and density, its fill 999 (1 002);
//!   minimum degree nnz(L) 2 515, fill 83, flops 35 565; ratio 20.9. Only
//!   77 of its sightings are possible on the floor plan.
//! * `geometric-subsets` (RANGE=20): stuck with landmarks-first's fill at
//!   979 and minimum degree at 100 / 38.5 k — the floor plan lets the
//!   sensor see only 191 pose–reflector pairs at the default range.
//!
//! No incidence met minimum degree's fill and flops together with the rest.
//!
//! A candidate gives each of the 12 reflectors (floor-plan order) up to two
//! windows of route stations, `[a, b]`; pose t sees reflector j when t is in
//! one of j's windows (and, `geometric`, j is visible from t). The graph is
//! then built exactly as [`ApartmentConfig::build`] builds it — prior,
//! odometry chain, the closure x₅₄–x₀, sightings by pose then reflector, the
//! landmarks numbered by first sighting — and scored with the crate's own
//! counts: [`TABLE_ORDERINGS`] through [`column_counts`], the chapter's
//! printed rows ([`ORDERING_TABLE`]) as targets. No solve: ~20 000
//! candidates a second.
//!
//! ## What the counts reduce to
//!
//! With 55 poses in a chain, the closure x₅₄–x₀ and every landmark seen,
//! the naive orderings' counts are closed forms (the `show` mode checks them
//! against [`column_counts`]). Let fⱼ be landmark j's first sighting pose,
//! cₜ = #{j : fⱼ ≤ t}, and for pose t, mₜ the lowest pose it is joined to
//! once the landmarks are gone: mₜ = min(t − 1, min{fⱼ : t sees j}), m₀ = 0,
//! m₅₄ = 0 (the closure).
//!
//! ```text
//! poses-first = chronological (the same order: landmarks are numbered by first sighting)
//!   eliminating xₜ joins x_{t+1}, x₅₄ and every landmark seen so far:
//!   nnz(L) = 5553 − 6·Σfⱼ          fill = 602 − Σfⱼ     → 4821 and 480 both need Σfⱼ = 122
//!   flops  = Σₜ 3wₜ² + 12wₜ + 14 + landmarks' clique,  wₜ = 6 + 2cₜ (t ≤ 52)
//!          = const + 12·Σₜ cₜ² + …,   Σₜ cₜ² = Σᵢⱼ (55 − max(fᵢ, fⱼ))
//! landmarks-first
//!   landmark j welds the poses that see it; then row t of L is [mₜ, t − 1]:
//!   fill = 1430 − Σmₜ,  nnz(L) = 1917 + 9·fill    → 10935 and 1002 both need Σmₜ = 428
//!   flops = Σⱼ (18·|Sⱼ|² + 18·|Sⱼ| + 5) + Σₖ 3wₖ² + 12wₖ + 14,  wₖ = 3·#{t > k : mₜ ≤ k}
//! ```
//!
//! So the exact rows are two integers (Σf = 122, Σm = 428), and poses-first's
//! flops are fixed by the first sightings alone:
//! flops = K + 12·Σₜ cₜ² + 36·#{fⱼ = 54} for a constant K, which is what
//! lets `bound` prune (`springs_scenes::ordering_identities` has the
//! algebra; `tests/chapter.rs` checks it on the Apartment).

use std::time::Instant;

use springs_scenes::apartment::{simulate, visible, ApartmentConfig, FloorPlan, DEFAULT_SEED};
use springs_scenes::chapter::{ORDERING_TABLE, TABLE_ORDERINGS};
use springs_scenes::ordering_identities::LoopIncidence;
use springs_scenes::rng::Rng;
use springs_solver::symbolic::{column_counts, GraphStructure};
use springs_solver::Key;

const POSES: usize = 55;
const REFLECTORS: usize = 12;
const SIGHTINGS: usize = 176;
/// Windows per reflector: one pass, and a revisit.
const WINDOWS: usize = 2;

/// Which poses see which reflector: for each reflector (floor-plan order),
/// the poses that see it, ascending.
type Incidence = Vec<Vec<usize>>;

/// Builds the graph structure [`ApartmentConfig::build`] would build for
/// this incidence: variables x₀…x₅₄ then the landmarks by first sighting
/// (ties in floor-plan order, as `simulate` numbers them); factors the
/// prior, the odometry chain, the closure x₅₄–x₀, then sightings by pose.
fn structure(seen: &Incidence) -> GraphStructure {
    let mut pairs: Vec<(usize, usize)> = seen
        .iter()
        .enumerate()
        .flat_map(|(j, ts)| ts.iter().map(move |&t| (t, j)))
        .collect();
    pairs.sort_unstable();
    let mut order: Vec<usize> = Vec::new();
    for &(_, j) in &pairs {
        if !order.contains(&j) {
            order.push(j);
        }
    }
    let mut rank = [usize::MAX; REFLECTORS];
    for (k, &j) in order.iter().enumerate() {
        rank[j] = k;
    }
    let mut keys: Vec<Key> = (0..POSES).map(Key::Pose).collect();
    keys.extend((0..order.len()).map(Key::Landmark));
    let mut factors = vec![vec![0]];
    factors.extend((0..POSES - 1).map(|t| vec![t, t + 1]));
    factors.push(vec![POSES - 1, 0]);
    factors.extend(pairs.iter().map(|&(t, j)| vec![t, POSES + rank[j]]));
    GraphStructure { keys, factors }
}

/// The four orderings' (nnz(L), fill, flops), counted by the crate.
fn table(s: &GraphStructure) -> Option<[(usize, usize, u64); 4]> {
    let mut out = [(0, 0, 0); 4];
    for (k, o) in TABLE_ORDERINGS.iter().enumerate() {
        let order = o.variable_order(s).ok()?;
        let c = column_counts(s, &order).ok()?.counts;
        out[k] = (c.nnz_l, c.fill_edges, c.flops);
    }
    Some(out)
}

/// How far `x` is outside `[lo, hi]`.
fn outside(x: f64, lo: f64, hi: f64) -> f64 {
    (lo - x).max(x - hi).max(0.0)
}

/// The printed interval of a number printed to `unit`.
fn printed(target: f64, unit: f64) -> (f64, f64) {
    (target - 0.5 * unit, target + 0.5 * unit - 1e-9)
}

/// The rows of the ordering table a candidate misses, each with its miss in
/// the row's own unit (an entry of L, a fill edge, a thousand flops, 1× of
/// ratio); empty when every structural row holds.
fn misses(seen: &Incidence) -> Vec<(String, f64)> {
    let n: usize = seen.iter().map(Vec::len).sum();
    let mut out = Vec::new();
    if n != SIGHTINGS {
        out.push(("sightings".to_string(), n.abs_diff(SIGHTINGS) as f64));
    }
    // A landmark needs two sightings to be more than a guess.
    let thin: usize = seen.iter().map(|s| 2usize.saturating_sub(s.len())).sum();
    if thin > 0 {
        out.push(("landmarks seen twice".to_string(), thin as f64));
    }
    let Some(t) = table(&structure(seen)) else {
        out.push(("no structure".to_string(), 1e6));
        return out;
    };
    for (k, (row, &(nnz, fill, flops))) in ORDERING_TABLE.iter().zip(&t).enumerate() {
        let (nnz, fill, flops) = (nnz as f64, fill as f64, flops as f64);
        let (nl, nh, fl, fh) = if k == 0 {
            // Minimum degree: nnz(L) within 2 %, its fill within 3 %.
            (
                0.98 * row.nnz_l,
                1.02 * row.nnz_l,
                0.97 * row.fill,
                1.03 * row.fill,
            )
        } else {
            (row.nnz_l, row.nnz_l, row.fill, row.fill)
        };
        let miss = outside(nnz, nl, nh);
        if miss > 0.0 {
            out.push((format!("{}: nnz(L) {nnz}", row.name), miss));
        }
        let miss = outside(fill, fl.ceil(), fh.floor());
        if miss > 0.0 {
            out.push((format!("{}: fill {fill}", row.name), miss));
        }
        let (lo, hi) = printed(row.flops, 1e3);
        let miss = outside(flops, lo, hi) / 1e3;
        if miss > 0.0 {
            out.push((format!("{}: flops {flops}", row.name), miss));
        }
    }
    let ratio = t[3].2 as f64 / t[0].2 as f64;
    let (lo, hi) = printed(22.0, 1.0);
    let miss = outside(ratio, lo, hi);
    if miss > 0.0 {
        out.push((format!("ratio {ratio:.2}"), miss));
    }
    out
}

/// The loss annealing lowers: sightings off weigh most, then an entry of L
/// (÷ 9: a pose–pose block), a fill edge, a thousand flops, a tenth of ×.
fn loss(seen: &Incidence) -> f64 {
    misses(seen)
        .iter()
        .map(|(name, m)| {
            let w = if name == "sightings" || name == "landmarks seen twice" {
                5.0
            } else if name.contains("nnz") {
                1.0 / 9.0
            } else if name.starts_with("ratio") {
                10.0
            } else if name.contains("flops") && !name.starts_with("min-degree") {
                3.0
            } else {
                1.0
            };
            w * m
        })
        .sum()
}

/// Up to [`WINDOWS`] windows of stations per reflector, `a > b` empty.
#[derive(Clone, Debug, PartialEq)]
struct Windows([[(i32, i32); WINDOWS]; REFLECTORS]);

impl Windows {
    /// The windows covering `seen` (the first and last run of each).
    fn around(seen: &Incidence) -> Self {
        let mut w = [[(1, 0); WINDOWS]; REFLECTORS];
        for (j, ts) in seen.iter().enumerate() {
            let mut runs: Vec<(i32, i32)> = Vec::new();
            for &t in ts {
                let t = t as i32;
                match runs.last_mut() {
                    Some(r) if r.1 + 1 == t => r.1 = t,
                    _ => runs.push((t, t)),
                }
            }
            if runs.len() > WINDOWS {
                // Merge the runs with the smallest gaps until two remain.
                while runs.len() > WINDOWS {
                    let k = (0..runs.len() - 1)
                        .min_by_key(|&k| runs[k + 1].0 - runs[k].1)
                        .unwrap_or(0);
                    runs[k].1 = runs[k + 1].1;
                    runs.remove(k + 1);
                }
            }
            for (k, r) in runs.into_iter().enumerate() {
                w[j][k] = r;
            }
        }
        Windows(w)
    }

    /// The incidence: in a window, and (when `allowed`) visible at all.
    fn incidence(&self, allowed: Option<&Incidence>) -> Incidence {
        (0..REFLECTORS)
            .map(|j| {
                (0..POSES)
                    .filter(|&t| {
                        let t32 = t as i32;
                        self.0[j].iter().any(|&(a, b)| a <= t32 && t32 <= b)
                            && allowed.is_none_or(|g| g[j].contains(&t))
                    })
                    .collect()
            })
            .collect()
    }

    /// One random change: an end of a window moved by 1–3 stations, a
    /// window shifted, or an empty one opened at a random station.
    fn propose(&self, rng: &mut Rng) -> Self {
        let mut next = self.clone();
        let pick = |rng: &mut Rng, n: usize| ((rng.uniform() * n as f64) as usize).min(n - 1);
        let j = pick(rng, REFLECTORS);
        let k = pick(rng, WINDOWS);
        let d = 1 + pick(rng, 3) as i32;
        let d = if rng.uniform() < 0.5 { -d } else { d };
        let last = POSES as i32 - 1;
        let (a, b) = &mut next.0[j][k];
        if *a > *b {
            let t = pick(rng, POSES) as i32;
            (*a, *b) = (t, t);
        } else {
            match pick(rng, 3) {
                0 => *a += d,
                1 => *b += d,
                _ => {
                    *a += d;
                    *b += d;
                }
            }
            *a = (*a).clamp(0, last + 1);
            *b = (*b).clamp(-1, last);
        }
        next
    }
}

/// The incidence of an Apartment configuration, as its simulation sees it.
fn incidence_of(config: &ApartmentConfig) -> Option<Incidence> {
    let sim = simulate(config, DEFAULT_SEED).ok()?;
    let plan = FloorPlan::new(&config.layout);
    let mut seen: Incidence = vec![Vec::new(); REFLECTORS];
    for (t, x) in sim.poses.iter().enumerate() {
        for (j, s) in seen.iter_mut().enumerate() {
            if visible(&plan, &config.sensor, x, j) {
                s.push(t);
            }
        }
    }
    Some(seen)
}

fn report(seen: &Incidence) {
    let s = structure(seen);
    if let Some(t) = table(&s) {
        for (row, (nnz, fill, flops)) in ORDERING_TABLE.iter().zip(t) {
            println!(
                "  {:<16} nnz(L) {nnz:>6} ({:>6})  fill {fill:>5} ({:>5})  flops {flops:>7} ({:>7})",
                row.name, row.nnz_l, row.fill, row.flops
            );
        }
        println!("  ratio {:.3} (22)", t[3].2 as f64 / t[0].2 as f64);
        if let Some(inc) = LoopIncidence::from_sightings(POSES, seen) {
            let p = inc.predicted();
            println!(
                "  Σ first {} (122), Σ m {} (428): closed forms nnz_PF {} fill_PF {}, fill_LF {} nnz_LF {}",
                inc.first_sum(),
                inc.lowest_sum(),
                p.poses_first_nnz_l,
                p.poses_first_fill,
                p.landmarks_first_fill,
                p.landmarks_first_nnz_l
            );
            println!("  first sightings {:?}", inc.first);
        }
    }
    let n: usize = seen.iter().map(Vec::len).sum();
    println!("  sightings {n}");
    for (j, ts) in seen.iter().enumerate() {
        println!("  reflector {j:>2}: {:>2} poses {ts:?}", ts.len());
    }
    for (name, m) in misses(seen) {
        println!("  ✗ {name} (off by {m})");
    }
}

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
fn first_sightings_bound() {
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
    let (lo, hi) = printed(row.flops, 1e3);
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

/// A searched state: it proposes a neighbour and says what it sees.
trait State: Clone {
    fn propose(&self, rng: &mut Rng, allowed: Option<&Incidence>) -> Self;
    fn incidence(&self, allowed: Option<&Incidence>) -> Incidence;
}

impl State for Windows {
    fn propose(&self, rng: &mut Rng, _: Option<&Incidence>) -> Self {
        Windows::propose(self, rng)
    }
    fn incidence(&self, allowed: Option<&Incidence>) -> Incidence {
        Windows::incidence(self, allowed)
    }
}

/// Any set of sightings: a step moves one sighting to a station next to
/// another sighting of a (maybe other) reflector, keeping the count.
#[derive(Clone, Debug, PartialEq)]
struct Pairs(Incidence);

impl State for Pairs {
    fn propose(&self, rng: &mut Rng, allowed: Option<&Incidence>) -> Self {
        let mut next = self.clone();
        let pick = |rng: &mut Rng, n: usize| ((rng.uniform() * n as f64) as usize).min(n - 1);
        let from = pick(rng, REFLECTORS);
        if next.0[from].len() > 2 {
            let k = pick(rng, next.0[from].len());
            next.0[from].remove(k);
        }
        let to = pick(rng, REFLECTORS);
        let seen = &next.0[to];
        let t = if seen.is_empty() || rng.uniform() < 0.1 {
            pick(rng, POSES)
        } else {
            let t = seen[pick(rng, seen.len())] as i64 + if rng.uniform() < 0.5 { -1 } else { 1 };
            t.clamp(0, POSES as i64 - 1) as usize
        };
        let ok = allowed.is_none_or(|g| g[to].contains(&t));
        if ok && !next.0[to].contains(&t) {
            next.0[to].push(t);
            next.0[to].sort_unstable();
        }
        next
    }
    fn incidence(&self, _: Option<&Incidence>) -> Incidence {
        self.0.clone()
    }
}

/// Any set of sightings with every landmark's first sighting pinned: a
/// step moves one later sighting to a station next to another one, so
/// poses-first's and chronological's rows (fixed by the first sightings
/// alone, see the module doc) never change.
#[derive(Clone, Debug, PartialEq)]
struct Pinned(Incidence);

impl Pinned {
    /// `seen` with reflector j's sightings before `first[j]` dropped and
    /// `first[j]` added; `first` is handed out in the order of `seen`'s own
    /// first sightings, so the reflectors keep their rank.
    fn new(seen: &Incidence, first: &[usize]) -> Self {
        let mut by_first: Vec<usize> = (0..REFLECTORS).collect();
        by_first.sort_by_key(|&j| (seen[j].first().copied().unwrap_or(POSES), j));
        let mut sorted = first.to_vec();
        sorted.sort_unstable();
        let mut out = seen.clone();
        for (&j, &f) in by_first.iter().zip(&sorted) {
            out[j].retain(|&t| t > f);
            out[j].insert(0, f);
        }
        Pinned(out)
    }
}

impl State for Pinned {
    fn propose(&self, rng: &mut Rng, _: Option<&Incidence>) -> Self {
        let mut next = self.clone();
        let pick = |rng: &mut Rng, n: usize| ((rng.uniform() * n as f64) as usize).min(n - 1);
        let from = pick(rng, REFLECTORS);
        if next.0[from].len() > 2 {
            let k = 1 + pick(rng, next.0[from].len() - 1);
            next.0[from].remove(k);
        }
        let to = pick(rng, REFLECTORS);
        let seen = &next.0[to];
        let t = if rng.uniform() < 0.1 {
            pick(rng, POSES)
        } else {
            let t = seen[pick(rng, seen.len())] as i64 + if rng.uniform() < 0.5 { -1 } else { 1 };
            t.clamp(0, POSES as i64 - 1) as usize
        };
        if t > seen[0] && !seen.contains(&t) {
            next.0[to].push(t);
            next.0[to].sort_unstable();
        }
        next
    }
    fn incidence(&self, _: Option<&Incidence>) -> Incidence {
        self.0.clone()
    }
}

/// Simulated annealing on [`loss`] from `start`: T falls from `hot` to
/// hot/200 geometrically; back to the best every 50 000 steps.
fn anneal<S: State>(
    start: S,
    budget: usize,
    hot: f64,
    rng: &mut Rng,
    allowed: Option<&Incidence>,
) -> (S, f64) {
    let started = Instant::now();
    let mut here = start;
    let mut here_loss = loss(&here.incidence(allowed));
    let (mut best, mut best_loss) = (here.clone(), here_loss);
    println!("start loss {here_loss:.3}");
    for step in 0..budget {
        if best_loss == 0.0 {
            break;
        }
        let temperature = hot * (0.005f64).powf(step as f64 / budget as f64);
        if step % 50_000 == 0 {
            (here, here_loss) = (best.clone(), best_loss);
        }
        let next = here.propose(rng, allowed);
        let l = loss(&next.incidence(allowed));
        if l <= here_loss || rng.uniform() < (-(l - here_loss) / temperature).exp() {
            (here, here_loss) = (next, l);
            if l < best_loss {
                (best, best_loss) = (here.clone(), l);
                let off: Vec<String> = misses(&best.incidence(allowed))
                    .into_iter()
                    .map(|(n, m)| format!("{n} ({m:.1})"))
                    .collect();
                println!("  {step:>8}: {l:.3}; {}", off.join(", "));
            }
        }
    }
    println!(
        "best loss {best_loss:.3} after {:.1} s",
        started.elapsed().as_secs_f64()
    );
    (best, best_loss)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map(String::as_str).unwrap_or("show");
    let budget: usize = args
        .get(2)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let seed: u64 = args.get(3).and_then(|a| a.parse().ok()).unwrap_or(1);
    let config = ApartmentConfig::default();
    let Some(now) = incidence_of(&config) else {
        eprintln!("the default Apartment does not simulate");
        std::process::exit(1);
    };
    println!("the default Apartment:");
    report(&now);
    let allowed = match mode {
        "show" => return,
        "bound" => {
            first_sightings_bound();
            return;
        }
        "free" | "subsets" => None,
        "geometric" | "geometric-subsets" => {
            let mut wide = config.clone();
            wide.sensor.reach = [1.0; REFLECTORS];
            if let Some(r) = std::env::var("RANGE").ok().and_then(|r| r.parse().ok()) {
                wide.sensor.max_range = r;
            }
            incidence_of(&wide)
        }
        _ => {
            eprintln!(
                "usage: structure_search show|bound|free|subsets|geometric|geometric-subsets [BUDGET [SEED]]"
            );
            std::process::exit(2);
        }
    };
    let allowed = allowed.as_ref();
    if let Some(g) = allowed {
        println!("visible at all (reach 1):");
        for (j, ts) in g.iter().enumerate() {
            println!("  reflector {j:>2}: {:>2} poses {ts:?}", ts.len());
        }
    }
    let mut rng = Rng::stream(seed, 7);
    // STRUCTURE_FROM: a file of one reflector's poses a line (what
    // STRUCTURE_TO writes) to continue from, skipping the windows stage.
    let from = std::env::var("STRUCTURE_FROM")
        .ok()
        .and_then(|p| std::fs::read_to_string(p).ok())
        .map(|text| read_incidence(&text));
    let mut seen = match from {
        Some(seen) => seen,
        None => {
            let (windows, _) = anneal(Windows::around(&now), budget, 2.0, &mut rng, allowed);
            println!("windows {:?}", windows.0);
            windows.incidence(allowed)
        }
    };
    // FIRST: twelve first-sighting poses to pin (a vector poses-first's
    // rows accept), then any later sightings.
    let first: Option<Vec<usize>> = std::env::var("FIRST").ok().map(|f| {
        f.split_whitespace()
            .filter_map(|t| t.parse().ok())
            .collect()
    });
    if let Some(first) = first.filter(|f| f.len() == REFLECTORS) {
        let (pinned, _) = anneal(Pinned::new(&seen, &first), budget, 0.5, &mut rng, None);
        seen = pinned.0;
    } else if mode.ends_with("subsets") && loss(&seen) > 0.0 {
        // Then any set of sightings, from the best windows.
        let (pairs, _) = anneal(Pairs(seen), budget, 0.5, &mut rng, allowed);
        seen = pairs.0;
    }
    report(&seen);
    if let Ok(path) = std::env::var("STRUCTURE_TO") {
        if let Err(e) = std::fs::write(&path, write_incidence(&seen)) {
            eprintln!("{path}: {e}");
        }
    }
}

fn write_incidence(seen: &Incidence) -> String {
    seen.iter()
        .map(|ts| {
            let t: Vec<String> = ts.iter().map(usize::to_string).collect();
            t.join(" ") + "\n"
        })
        .collect()
}

fn read_incidence(text: &str) -> Incidence {
    let mut seen: Incidence = text
        .lines()
        .map(|l| {
            l.split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect()
        })
        .collect();
    seen.resize(REFLECTORS, Vec::new());
    seen
}
