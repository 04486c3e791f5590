//! Renders the Sparsity Scope to a PNG, for looking at the figure.
//!
//! `cargo run -p springs-widgets --example render_sparsity -- OUT.png [PRESET [ORDERING [STEP [WIDTH HEIGHT DPR]]]] [--hover-omega R C | --hover-l R C | --hover-var V] [--select V]`
//!
//! WIDTH and HEIGHT are CSS pixels; the PNG is WIDTH·DPR × HEIGHT·DPR.
//! STEP is the number of variables eliminated (`end` for all).

use springs_widgets::sparsity::{render_sparsity, Hover, Matrix, Preset, SparsityView};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(out) = args.first() else {
        eprintln!("usage: render_sparsity OUT.png [PRESET [ORDERING [STEP [W H DPR]]]]");
        std::process::exit(2);
    };
    let positional: Vec<&String> = args
        .iter()
        .skip(1)
        .take_while(|a| !a.starts_with("--"))
        .collect();
    let preset: Preset = positional
        .first()
        .map_or(Ok(Preset::Hub), |p| p.parse())
        .unwrap_or_else(|e| fail(&e.to_string()));
    let mut state = SparsityView::new(preset).unwrap_or_else(|e| fail(&e.to_string()));
    if let Some(o) = positional.get(1) {
        state
            .set_ordering(o)
            .unwrap_or_else(|e| fail(&e.to_string()));
    }
    if let Some(k) = positional.get(2).and_then(|k| k.parse().ok()) {
        state.set_step(k);
    }
    let num = |i: usize, d: f32| {
        positional
            .get(i)
            .and_then(|s| s.parse::<f32>().ok())
            .unwrap_or(d)
    };
    let (w, h, dpr) = (num(3, 960.0), num(4, 420.0), num(5, 1.0));
    let flag = |name: &str, k: usize| -> Option<Vec<usize>> {
        let i = args.iter().position(|a| a == name)?;
        (1..=k)
            .map(|j| args.get(i + j).and_then(|s| s.parse().ok()))
            .collect()
    };
    if let Some(rc) = flag("--hover-omega", 2) {
        state.hover = Some(Hover::Cell {
            matrix: Matrix::Omega,
            row: rc[0],
            col: rc[1],
        });
    }
    if let Some(rc) = flag("--hover-l", 2) {
        state.hover = Some(Hover::Cell {
            matrix: Matrix::L,
            row: rc[0],
            col: rc[1],
        });
    }
    if let Some(v) = flag("--hover-var", 1) {
        state.hover = Some(Hover::Variable { id: v[0] });
    }
    if let Some(v) = flag("--select", 1) {
        state.selected = Some(v[0]);
    }
    let pixmap = render_sparsity(&state, (w * dpr) as u32, (h * dpr) as u32, dpr);
    if let Err(e) = pixmap.save_png(out) {
        fail(&format!("{out}: {e}"));
    }
}

fn fail(msg: &str) -> ! {
    eprintln!("{msg}");
    std::process::exit(2);
}
