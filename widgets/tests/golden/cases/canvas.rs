//! Canvas primitives: text with the chapter's symbols, the palette, glyphs
//! and ellipses.

use springs_widgets::canvas::{
    circle_path, cross, diamond, draw_arrow, draw_outlined, draw_text, ellipse_path, line_path,
    okabe_ito, pose_glyph, residual_width, Align, Area, Baseline, Bounds, Canvas, Covariance2, Dpr,
    Pen, TextStyle, Theme, ViewTransform, PALETTE,
};

use tiny_skia::Pixmap;

use super::Case;

pub const CASES: &[Case] = &[
    Case::new("canvas/text_dpr1", || specimen(1.0)),
    Case::new("canvas/text_dpr2", || specimen(2.0)),
    Case::new("canvas/palette_glyphs_ellipses", || {
        palette_glyphs_and_ellipses(Theme::Light)
    }),
    Case::new("canvas/palette_glyphs_ellipses_dark", || {
        palette_glyphs_and_ellipses(Theme::Dark)
    }),
];

fn specimen(dpr: f32) -> Pixmap {
    let d = Dpr::new(dpr).expect("valid dpr");
    let mut c = Canvas::new((420.0 * dpr) as u32, (230.0 * dpr) as u32, d);
    c.clear(PALETTE.background);
    let lines = [
        (16.0, "$e$ = 35$σ$   ‖$r$‖² = $r$ᵀΣ⁻¹$r$   $x̂$ $ŷ$ $r̄$ᵢ"),
        (
            13.0,
            "$ρ$($e$), $ρ$′($e$), $w$ = $ρ$′($e$)/$e$   $λ$ → 10$λ$",
        ),
        (
            13.0,
            "Ω = $A$ᵀ$A$,  $b$ = $A$ᵀ$r$̄,  Ω$Δ$ = −$b$,  $y$ ⊞ $Δ$",
        ),
        (
            12.0,
            "$x$₀ $x$₁ $x$₂ $x$₃ $x$₄ $x$₅ $x$₆ $x$₇ $x$₈ $x$₉   10⁻³ 10⁴",
        ),
        (12.0, "αβγδεζηθικλμνξοπρστυφχψω ΑΒΓΔΕΖΗΘΙΚΛΜΝΞΟΠΡΣΤΥΦΧΨΩ"),
        (
            11.0,
            "55 × 3 + 12 × 2 = 189   nnz($L$) ≈ 2 563   ≤ ≥ ≠ ∞ ∑ √ ∂ ∇",
        ),
        (10.0, "RMSE 0.197 m → 0.765 m · Sünderhauf & Protzel · Läbe"),
    ];
    let mut y = 26.0;
    for (size, text) in lines {
        draw_text(&mut c, text, (14.0, y), &TextStyle::new(size));
        y += size * 1.6;
    }
    // Anchors: a cross at each anchor point, the label placed around it.
    let anchors = [
        (Align::Left, Baseline::Alphabetic, 60.0),
        (Align::Center, Baseline::Middle, 210.0),
        (Align::Right, Baseline::Top, 360.0),
    ];
    for (align, baseline, x) in anchors {
        let at = (x, 205.0);
        if let Some(p) = cross(at, 3.0) {
            c.stroke(&p, &Pen::new(okabe_ito::VERMILLION, 1.0));
        }
        let style = TextStyle::new(11.0).align(align).baseline(baseline);
        draw_text(&mut c, "Anchor", at, &style);
    }
    // A halo keeps a label legible over a line.
    if let Some(l) = line_path((280.0, 172.0), (410.0, 172.0)) {
        c.stroke(&l, &Pen::new(PALETTE.spring_bad, 2.5));
    }
    let halo = TextStyle::new(12.0)
        .color(PALETTE.spring_bad)
        .baseline(Baseline::Middle)
        .halo(2.5);
    draw_text(&mut c, "$e$ = 6.6$σ$", (300.0, 172.0), &halo);
    c.into_pixmap()
}

/// In `theme`: the tension ramp (colour and width) from 0 to 6σ, the role colours, pose
/// glyphs at eight headings, an arrow and three k-sigma ellipses.
fn palette_glyphs_and_ellipses(theme: Theme) -> Pixmap {
    let mut c = Canvas::themed(420, 200, Dpr::ONE, theme);
    let pal = c.palette();
    for i in 0..=12 {
        let e = f64::from(i) * 0.5;
        let x = 20.0 + 30.0 * i as f32;
        if let Some(l) = line_path((x, 20.0), (x + 22.0, 44.0)) {
            c.stroke(&l, &Pen::new(pal.residual(e), residual_width(e)));
        }
        let label = format!("{e}");
        let style = TextStyle::new(9.0)
            .color(pal.text_muted)
            .align(Align::Center)
            .baseline(Baseline::Top);
        draw_text(&mut c, &label, (x + 11.0, 50.0), &style);
    }
    let roles = [
        pal.truth,
        pal.dead_reckoning,
        pal.estimate,
        pal.landmark,
        pal.false_closure,
        pal.fill_in,
        pal.nonzero,
        pal.text,
    ];
    for (i, color) in roles.into_iter().enumerate() {
        c.fill_rect(Area::new(20.0 + 26.0 * i as f32, 72.0, 20.0, 20.0), color);
    }
    for k in 0..8 {
        let theta = f64::from(k) * std::f64::consts::FRAC_PI_4;
        let dir = (libm::cos(theta) as f32, -libm::sin(theta) as f32);
        let at = (240.0 + 22.0 * k as f32, 82.0);
        if let Some(g) = pose_glyph(at, dir, 12.0) {
            draw_outlined(&mut c, &g, pal.estimate, pal.halo, 1.0);
        }
    }
    draw_arrow(
        &mut c,
        (20.0, 150.0),
        (120.0, 120.0),
        &Pen::new(pal.text, 1.5),
        9.0,
    );
    if let Some(d) = diamond((140.0, 150.0), 6.0) {
        draw_outlined(&mut c, &d, pal.landmark, pal.halo, 1.0);
    }
    if let Some(r) = circle_path((165.0, 150.0), 6.0) {
        c.stroke(&r, &Pen::new(pal.dead_reckoning, 1.25).dashed(3.0, 2.0));
    }
    let world = Bounds::new([0.0, 0.0], [4.0, 2.0]).expect("bounds");
    let view = ViewTransform::fit(world, Area::new(190.0, 100.0, 220.0, 100.0), 8.0);
    let cov = Covariance2::new([[0.09, 0.05], [0.05, 0.05]]).expect("PSD");
    for (k, x) in [(1.0, 0.8), (2.0, 2.0), (3.0, 3.2)] {
        if let Some(p) = ellipse_path(&view, [x, 1.0], &cov, k, 1.0) {
            c.fill(
                &p,
                springs_widgets::canvas::with_opacity(pal.estimate, 0.08),
            );
            c.stroke(&p, &Pen::new(pal.estimate, 1.0));
        }
    }
    c.into_pixmap()
}
