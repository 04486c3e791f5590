//! Renders the demo smoother state to a PNG, for looking at the figure.
//!
//! `cargo run -p springs-widgets --example render_smoother -- OUT.png [WIDTH HEIGHT DPR] [--hover N] [--no-ellipses]`
//!
//! WIDTH and HEIGHT are CSS pixels; the PNG is WIDTH·DPR × HEIGHT·DPR.

use springs_widgets::smoother::{demo, render_smoother};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(out) = args.first() else {
        eprintln!("usage: render_smoother OUT.png [WIDTH HEIGHT DPR] [--hover N] [--no-ellipses]");
        std::process::exit(2);
    };
    let num = |i: usize, d: f32| args.get(i).and_then(|s| s.parse::<f32>().ok()).unwrap_or(d);
    let (w, h, dpr) = (num(1, 720.0), num(2, 440.0), num(3, 1.0));
    let mut state = demo::small_loop();
    if let Some(i) = args.iter().position(|a| a == "--hover") {
        state.hovered = args.get(i + 1).and_then(|s| s.parse().ok());
    }
    if args.iter().any(|a| a == "--no-ellipses") {
        state.layers.ellipses = false;
    }
    let pixmap = render_smoother(&state, (w * dpr) as u32, (h * dpr) as u32, dpr);
    if let Err(e) = pixmap.save_png(out) {
        eprintln!("{out}: {e}");
        std::process::exit(1);
    }
}
