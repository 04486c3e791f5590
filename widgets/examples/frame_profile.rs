//! Times the figures' frames natively, as scripts/frame-bench.mjs (w15.1)
//! and scripts/figures-bench.mjs (the others) time them in Chromium: each
//! frame at the page's device size at dpr 2, after the change the bench
//! makes before it (untimed), rendered through the figure's own `render`
//! and then to straight alpha. Prints p50 / p95 / max; `--each` prints every
//! frame. The interactions:
//!
//! - `smoother` (w15.1, the default): the Apartment with the false loop
//!   closure in, the lie dragged 0 → 5 m → 0, 1916 × 914;
//! - `sparsity` (w15.2): the elimination played step by step, the preset
//!   changed (at step 0) whenever it ends, 1916 × 838;
//! - `orderings` (w15.3): the size slider swept, 1916 × 838;
//! - `kernels` (w15.4): the marker dragged over 0–12 σ, 1916 × 958;
//! - `incremental`: the drive, one pose a step, 1916 × 958.
//!
//! For a native profile:
//!
//! `cargo build --release -p springs-widgets --example frame_profile && perf record target/release/examples/frame_profile kernels 120`
//!
//! `cargo run --release -p springs-widgets --example frame_profile -- [FIGURE] [FRAMES] [--each]`

use std::time::Instant;

use springs_widgets::incremental::IncrementalFigure;
use springs_widgets::kernels::KernelsFigure;
use springs_widgets::orderings::{OrderingsFigure, MAX_POSES, MIN_POSES};
use springs_widgets::smoother::SmootherFigure;
use springs_widgets::sparsity::SparsityFigure;
use tiny_skia::Pixmap;

type Error = Box<dyn std::error::Error>;

/// A figure under the bench: the change before frame `i`, then its frame.
trait Bench {
    fn change(&mut self, i: usize, frames: usize) -> Result<(), Error>;
    fn frame(&mut self) -> Result<Pixmap, Error>;
}

struct Smoother(SmootherFigure);
impl Bench for Smoother {
    fn change(&mut self, i: usize, frames: usize) -> Result<(), Error> {
        let t = i as f64 / (frames - 1) as f64;
        let lie = 5.0 * if t < 0.5 { 2.0 * t } else { 2.0 - 2.0 * t };
        Ok(self.0.try_set_lie(lie)?)
    }
    fn frame(&mut self) -> Result<Pixmap, Error> {
        Ok(self.0.render(1916, 914, 2.0)?)
    }
}

struct Sparsity(SparsityFigure);
impl Bench for Sparsity {
    fn change(&mut self, _: usize, _: usize) -> Result<(), Error> {
        if !self.0.step_forward() {
            let presets = ["loop", "hub", "apartment", "chain"];
            let now = self.0.view().preset().map_or("", |p| p.name());
            let k = presets.iter().position(|p| *p == now).unwrap_or(0);
            // A preset opens with its game finished: back to step 0, so
            // the frames that follow are the elimination's steps.
            self.0.set_preset(presets[(k + 1) % presets.len()])?;
            self.0.reset();
        }
        Ok(())
    }
    fn frame(&mut self) -> Result<Pixmap, Error> {
        Ok(self.0.render(1916, 838, 2.0)?)
    }
}

struct Orderings(OrderingsFigure);
impl Bench for Orderings {
    fn change(&mut self, i: usize, _: usize) -> Result<(), Error> {
        let span = MAX_POSES - MIN_POSES + 1;
        Ok(self.0.set_size((MIN_POSES + (i * 37) % span) as f64)?)
    }
    fn frame(&mut self) -> Result<Pixmap, Error> {
        Ok(self.0.render(1916, 838, 2.0)?)
    }
}

struct Kernels(KernelsFigure);
impl Bench for Kernels {
    fn change(&mut self, i: usize, _: usize) -> Result<(), Error> {
        self.0.set_e(12.0 * (0.5 - 0.5 * (i as f64 / 9.0).cos()))?;
        Ok(())
    }
    fn frame(&mut self) -> Result<Pixmap, Error> {
        Ok(self.0.render(1916, 958, 2.0)?)
    }
}

struct Incremental(IncrementalFigure);
impl Bench for Incremental {
    fn change(&mut self, _: usize, _: usize) -> Result<(), Error> {
        if !self.0.step()? {
            self.0.reset();
        }
        Ok(())
    }
    fn frame(&mut self) -> Result<Pixmap, Error> {
        Ok(self.0.render(1916, 958, 2.0)?)
    }
}

fn bench(name: &str) -> Result<Box<dyn Bench>, Error> {
    Ok(match name {
        "smoother" => {
            let mut f = SmootherFigure::apartment()?;
            f.try_set_inject(true)?;
            Box::new(Smoother(f))
        }
        "sparsity" => Box::new(Sparsity(SparsityFigure::new("loop")?)),
        "orderings" => Box::new(Orderings(OrderingsFigure::new("apartment")?)),
        "kernels" => Box::new(Kernels(KernelsFigure::new())),
        "incremental" => Box::new(Incremental(IncrementalFigure::apartment()?)),
        other => {
            return Err(format!(
                "no figure {other:?}: smoother, sparsity, orderings, kernels or incremental"
            )
            .into())
        }
    })
}

fn run(name: &str, frames: usize, each: bool) -> Result<Vec<f64>, Error> {
    let mut fig = bench(name)?;
    let mut times = Vec::with_capacity(frames);
    for i in 0..frames {
        fig.change(i, frames)?;
        let t0 = Instant::now();
        let pixels = springs_widgets::into_straight_rgba(fig.frame()?);
        std::hint::black_box(&pixels);
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        if each {
            println!("frame {i}: {ms:.2} ms");
        }
        times.push(ms);
    }
    Ok(times)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let each = args.iter().any(|a| a == "--each");
    let frames = args
        .iter()
        .find_map(|a| a.parse::<usize>().ok())
        .unwrap_or(60)
        .max(2);
    let name = args
        .iter()
        .find(|a| !a.starts_with("--") && a.parse::<usize>().is_err())
        .map_or("smoother", String::as_str);
    let mut times = match run(name, frames, each) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{name}: {e}");
            std::process::exit(1);
        }
    };
    times.sort_by(f64::total_cmp);
    let p = |q: f64| times[((q * times.len() as f64).ceil() as usize).saturating_sub(1)];
    println!(
        "{name} frame natively, {frames} frames: p50 {:.2} ms, p95 {:.2} ms, max {:.2} ms",
        p(0.5),
        p(0.95),
        p(1.0)
    );
}
