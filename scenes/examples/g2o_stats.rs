//! Parse time and a content summary of g2o/TORO files.
//!
//! ```text
//! cargo run --release -p springs-scenes --example g2o_stats [FILE …]
//! ```
//!
//! Without arguments it reads the shared benchmark files. Times are the
//! median of repeated runs, next to a peer measured in the same run: the
//! least any reader must do (split every line into fields and parse each
//! field as `f64`, keeping nothing).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use springs_scenes::g2o::{self, Edge, PoseGraphFile};

fn main() {
    let mut paths: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    if paths.is_empty() {
        let shared = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/datasets");
        paths = ["M3500.g2o", "city10000.g2o"]
            .iter()
            .map(|n| shared.join(n))
            .collect();
    }
    for path in paths {
        if let Err(e) = report(&path) {
            eprintln!("{}: {e}", path.display());
        }
    }
}

fn report(path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string(path)?;
    let file = g2o::read(&text)?;
    let runs = 21;

    let from_file = median(runs, || g2o::read_file(path).map(drop));
    let from_str = median(runs, || g2o::read(&text).map(drop));
    let peer = median(runs, || {
        let mut sum = 0.0;
        for line in text.lines() {
            for field in line.split_ascii_whitespace().skip(1) {
                sum += field.parse::<f64>().unwrap_or(0.0);
            }
        }
        std::hint::black_box(sum);
        Ok::<(), g2o::G2oError>(())
    });
    let write = median(runs, || {
        std::hint::black_box(g2o::write_g2o(&file));
        Ok::<(), g2o::G2oError>(())
    });

    println!(
        "== {} ({} bytes, {})",
        path.display(),
        text.len(),
        file.format
    );
    println!(
        "read_file {:.2} ms · read(&str) {:.2} ms · peer split+parse {:.2} ms \
         (read/peer = {:.2}) · write_g2o {:.2} ms",
        ms(from_file),
        ms(from_str),
        ms(peer),
        from_str.as_secs_f64() / peer.as_secs_f64(),
        ms(write)
    );
    summarize(&file);
    Ok(())
}

fn median<E: std::fmt::Debug>(runs: usize, mut f: impl FnMut() -> Result<(), E>) -> Duration {
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f().expect("the file read once already");
            t.elapsed()
        })
        .collect();
    times.sort();
    times[runs / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn summarize(f: &PoseGraphFile) {
    let priors = f
        .edges
        .iter()
        .filter(|e| matches!(e, Edge::PriorSe2 { .. }))
        .count();
    println!(
        "poses {} · points {} · edges {} · FIX ids {} · priors {} · unknown tag lines {} · \
         has_gauge {}",
        f.poses.len(),
        f.points.len(),
        f.edges.len(),
        f.fixed.len(),
        priors,
        f.unknown_line_count(),
        f.has_gauge()
    );

    let ids: Vec<u64> = f.poses.iter().map(|p| p.id).collect();
    let dense = ids.iter().enumerate().all(|(i, &id)| id == i as u64);
    let thetas = f.poses.iter().map(|p| p.theta);
    let (tmin, tmax) = min_max(thetas);
    println!("pose ids dense and sorted from 0: {dense} · vertex θ in [{tmin}, {tmax}]");

    let mut odometry = 0;
    let mut self_loops = 0;
    let mut backwards = 0;
    let mut entries: [Vec<f64>; 6] = Default::default();
    let mut not_pd = 0;
    let mut distinct = std::collections::HashSet::new();
    let mut dthetas = Vec::new();
    for e in &f.edges {
        if let Edge::Se2 {
            from,
            to,
            dtheta,
            information,
            ..
        } = e
        {
            odometry += usize::from(to.checked_sub(*from) == Some(1));
            self_loops += usize::from(from == to);
            backwards += usize::from(from > to);
            dthetas.push(*dtheta);
            for (slot, v) in entries.iter_mut().zip(information.upper()) {
                slot.push(v);
            }
            not_pd += usize::from(!information.is_positive_definite());
            distinct.insert(information.upper().map(f64::to_bits).collect::<Vec<_>>());
        }
    }
    let (dmin, dmax) = min_max(dthetas.into_iter());
    println!(
        "SE(2) edges: odometry (j = i+1) {odometry} · other {} · from > to {backwards} · \
         self-loops {self_loops} · dθ in [{dmin}, {dmax}]",
        f.edges.len() - odometry
    );
    println!(
        "information: {} distinct matrices · not positive-definite {not_pd}",
        distinct.len()
    );
    for (name, values) in ["I11", "I12", "I13", "I22", "I23", "I33"]
        .iter()
        .zip(&entries)
    {
        let (lo, hi) = min_max(values.iter().copied());
        println!("  {name}: min {lo} · max {hi}");
    }
}

fn min_max(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}
