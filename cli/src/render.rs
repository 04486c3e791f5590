//! `springs render FIGURE`: the page's figures as PNG files, drawn by the
//! same Rust renderer that draws into the page's canvases.

use springs_widgets::canvas::{Theme, ThemeError};
use springs_widgets::incremental::IncrementalFigure;
use springs_widgets::kernels::{render_kernels, KernelsView};
use springs_widgets::orderings::{render_orderings, OrderingsView, Problem};
use springs_widgets::smoother::SmootherFigure;
use springs_widgets::sparsity::{render_sparsity, Preset, SparsityView};

use crate::args::{Args, Spec, UsageError};
use crate::Failure;

pub const SPEC: Spec = Spec {
    options: &[
        "scene", "seed", "width", "height", "dpr", "ordering", "theme", "out",
    ],
    switches: &["help"],
    max_positionals: 1,
};

pub const HELP: &str = "\
springs render smoother|sparsity|orderings|kernels|incremental --out FILE.png [options]

Options:
  --scene S        smoother: apartment (default)
                   sparsity, orderings: hub (default), loop, apartment, chain;
                   orderings also synthetic:N (50..5000 poses)
  --seed N         the Apartment's seed (default 42, the book's)
  --ordering O     sparsity: min-degree (default), chronological, poses-first,
                   landmarks-first, amd
  --width W        CSS pixels (default 760)
  --height H       CSS pixels (default 480)
  --dpr D          device pixels per CSS pixel (default 2); the PNG is W·D × H·D
  --theme T        light (default) or dark: the page's palettes";

pub fn run(args: &Args) -> Result<String, Failure> {
    let usage = |m: String| Failure::Usage(UsageError(m));
    let [figure] = args.positionals.as_slice() else {
        return Err(usage(
            "render needs a FIGURE: smoother, sparsity, orderings, kernels or incremental".into(),
        ));
    };
    let out = args
        .option("out")
        .ok_or_else(|| usage("render needs --out FILE.png".into()))?;
    let width = args
        .number("width", 760u32, 100, 2048)
        .map_err(Failure::Usage)?;
    let height = args
        .number("height", 480u32, 100, 2048)
        .map_err(Failure::Usage)?;
    let dpr = args
        .number("dpr", 2.0f32, 0.5, 4.0)
        .map_err(Failure::Usage)?;
    let seed = args
        .number("seed", 42u64, 0, u64::MAX)
        .map_err(Failure::Usage)?;
    let (w, h) = (
        (width as f32 * dpr).round() as u32,
        (height as f32 * dpr).round() as u32,
    );
    let theme: Theme = args
        .option("theme")
        .unwrap_or("light")
        .parse()
        .map_err(|e: ThemeError| usage(e.to_string()))?;
    let input = |e: &dyn std::fmt::Display| Failure::Input(format!("render {figure}: {e}"));
    let pixmap = match figure.as_str() {
        "smoother" => {
            let scene = args.option("scene").unwrap_or("apartment");
            let mut smoother =
                SmootherFigure::try_new(scene, seed as f64).map_err(|e| usage(e.to_string()))?;
            smoother.set_theme(theme);
            smoother
                .render_pixmap(w, h, f64::from(dpr))
                .map_err(|e| input(&e))?
        }
        "sparsity" => {
            let preset: Preset =
                args.option("scene").unwrap_or("hub").parse().map_err(
                    |e: springs_widgets::sparsity::ParsePresetError| usage(e.to_string()),
                )?;
            let mut state = SparsityView::new(preset).map_err(|e| input(&e))?;
            state.theme = theme;
            if let Some(o) = args.option("ordering") {
                state.set_ordering(o).map_err(|e| usage(e.to_string()))?;
            }
            render_sparsity(&state, w, h, dpr)
        }
        "orderings" => {
            let mut state =
                OrderingsView::new(Problem::Preset(Preset::Hub)).map_err(|e| input(&e))?;
            state.set_theme(theme);
            state
                .set_problem(args.option("scene").unwrap_or("hub"))
                .map_err(|e| usage(e.to_string()))?;
            state.compute_agreement().map_err(|e| input(&e))?;
            // Time one numeric factorization per ordering, as the page does
            // with performance.now(): median of 5, natively here.
            let mut times = [f64::NAN; 4];
            for (k, t) in times.iter_mut().enumerate() {
                if state.rows().get(k).is_some_and(|r| r.timeable()) {
                    let mut f = state.factorization(k).map_err(|e| input(&e))?;
                    let mut runs = Vec::new();
                    for _ in 0..5 {
                        let started = std::time::Instant::now();
                        f.factorize_once().map_err(|e| input(&e))?;
                        runs.push(started.elapsed().as_secs_f64() * 1e3);
                    }
                    runs.sort_by(f64::total_cmp);
                    *t = runs[2];
                }
            }
            state.set_times(&times);
            state.complete_series().map_err(|e| input(&e))?;
            render_orderings(&state, w, h, dpr)
        }
        "kernels" => {
            let mut state = KernelsView::new();
            state.set_theme(theme);
            render_kernels(&state, w, h, dpr)
        }
        "incremental" => {
            // The whole drive, each update and its batch re-solve timed here.
            let mut fig = IncrementalFigure::apartment().map_err(|e| input(&e))?;
            fig.set_theme(theme);
            loop {
                let started = std::time::Instant::now();
                if !fig.step().map_err(|e| input(&e))? {
                    break;
                }
                let stepped = started.elapsed().as_secs_f64() * 1e3;
                let started = std::time::Instant::now();
                fig.solve_batch().map_err(|e| input(&e))?;
                let batch = started.elapsed().as_secs_f64() * 1e3;
                fig.record_times(stepped, batch).map_err(|e| input(&e))?;
            }
            fig.render(w, h, f64::from(dpr)).map_err(|e| input(&e))?
        }
        other => {
            return Err(usage(format!(
                "unknown figure '{other}': expected smoother, sparsity, orderings, kernels or incremental"
            )))
        }
    };
    pixmap
        .save_png(out)
        .map_err(|e| Failure::Input(format!("{out}: could not write the PNG: {e}")))?;
    let mut text = String::new();
    outln!(text, "wrote {out} ({w} × {h} px)");
    Ok(text)
}
