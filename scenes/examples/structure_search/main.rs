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

mod anneal;
mod bound;
mod report;
mod score;
mod states;

use anneal::anneal;
use bound::first_sightings_bound;
use report::{incidence_of, read_incidence, report, write_incidence};
use score::loss;
use states::{Pairs, Pinned, State, Windows};

use springs_scenes::apartment::ApartmentConfig;
use springs_scenes::rng::Rng;

pub const POSES: usize = 55;
pub const REFLECTORS: usize = 12;
pub const SIGHTINGS: usize = 176;
/// Windows per reflector: one pass, and a revisit.
pub const WINDOWS: usize = 2;

/// Which poses see which reflector: for each reflector (floor-plan order),
/// the poses that see it, ascending.
pub type Incidence = Vec<Vec<usize>>;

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
