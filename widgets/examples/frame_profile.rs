//! Times w15.1's frames natively, as scripts/frame-bench.mjs times them in
//! Chromium: the Apartment with the false loop closure in, the lie dragged
//! 0 → 5 m → 0 over FRAMES frames, each frame at 1916 × 914 device pixels
//! (dpr 2) through the figure's cached layers, then to straight alpha.
//! Prints p50 / p95 / max; `--each` prints every frame beside its lie. For
//! a native profile:
//!
//! `cargo build --release -p springs-widgets --example frame_profile && perf record target/release/examples/frame_profile 120`
//!
//! `cargo run --release -p springs-widgets --example frame_profile -- [FRAMES] [--each]`

use springs_widgets::smoother::SmootherFigure;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let each = args.iter().any(|a| a == "--each");
    let frames = args
        .iter()
        .find_map(|a| a.parse::<usize>().ok())
        .unwrap_or(60)
        .max(2);
    let mut fig = match SmootherFigure::apartment() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("the Apartment: {e}");
            std::process::exit(1);
        }
    };
    let mut times = Vec::new();
    let mut run = || -> Result<(), springs_widgets::smoother::SmootherError> {
        fig.try_set_inject(true)?;
        for i in 0..frames {
            let t = i as f64 / (frames - 1) as f64;
            let lie = 5.0 * if t < 0.5 { 2.0 * t } else { 2.0 - 2.0 * t };
            fig.try_set_lie(lie)?;
            let t0 = Instant::now();
            let pixels = springs_widgets::into_straight_rgba(fig.render(1916, 914, 2.0)?);
            std::hint::black_box(&pixels);
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            if each {
                println!("lie {lie:.2} m: {ms:.2} ms");
            }
            times.push(ms);
        }
        Ok(())
    };
    if let Err(e) = run() {
        eprintln!("{e}");
        std::process::exit(1);
    }
    times.sort_by(f64::total_cmp);
    let p = |q: f64| times[((q * times.len() as f64).ceil() as usize).saturating_sub(1)];
    println!(
        "w15.1 frame natively, {frames} frames: p50 {:.2} ms, p95 {:.2} ms, max {:.2} ms",
        p(0.5),
        p(0.95),
        p(1.0)
    );
}
