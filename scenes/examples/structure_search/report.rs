//! An incidence: from a configuration, printed, written and read back.

use springs_scenes::apartment::{simulate, visible, ApartmentConfig, FloorPlan, DEFAULT_SEED};
use springs_scenes::chapter::ORDERING_TABLE;
use springs_scenes::ordering_identities::LoopIncidence;

use crate::score::{misses, structure, table};
use crate::{Incidence, POSES, REFLECTORS};

/// The incidence of an Apartment configuration, as its simulation sees it.
pub fn incidence_of(config: &ApartmentConfig) -> Option<Incidence> {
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

pub fn report(seen: &Incidence) {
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

pub fn write_incidence(seen: &Incidence) -> String {
    seen.iter()
        .map(|ts| {
            let t: Vec<String> = ts.iter().map(usize::to_string).collect();
            t.join(" ") + "\n"
        })
        .collect()
}

pub fn read_incidence(text: &str) -> Incidence {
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
