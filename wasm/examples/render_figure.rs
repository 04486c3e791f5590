//! Renders w15.1 through the facade to a PNG: the page's no-JS fallback.
//!
//! `cargo run -p springs-wasm --example render_figure -- OUT.png [WIDTH HEIGHT DPR] [--inject] [--kernel K]`
//!
//! WIDTH × HEIGHT are CSS pixels (default 880 × 520, DPR 1).
//! TODO(integration): scripts/build-figures.sh prefers `springs render smoother`
//! once the CLI has it; this example then only serves as a usage sample.

use springs_wasm::Smoother;

fn main() {
    if let Err(e) = run() {
        eprintln!("render_figure: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = args
        .first()
        .ok_or("usage: render_figure OUT.png [WIDTH HEIGHT DPR] [--inject] [--kernel K]")?;
    let num = |i: usize, d: f64| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (w, h, dpr) = (num(1, 880.0), num(2, 520.0), num(3, 1.0));
    let mut s = Smoother::apartment()?;
    if args.iter().any(|a| a == "--inject") {
        s.try_set_inject(true)?;
    }
    if let Some(i) = args.iter().position(|a| a == "--kernel") {
        s.try_set_kernel(args.get(i + 1).map_or("", String::as_str))?;
    }
    let pixmap = s.render_pixmap((w * dpr).round() as u32, (h * dpr).round() as u32, dpr)?;
    pixmap.save_png(out)?;
    println!("{out}: {}", s.status());
    Ok(())
}
