//! Names of factors and numbers, as the figure and its hovers print them.

use springs_scenes::scene::{FactorKind, Scene};
use springs_solver::Key;

/// A factor's name in the figure's markup: "loop closure $x$₅₄–$x$₀".
pub(crate) fn label(scene: &Scene, k: usize) -> String {
    let Some(info) = scene.info(k) else {
        return String::new();
    };
    let keys: Vec<String> = info.keys.iter().map(|key| key_markup(*key)).collect();
    match info.kind {
        FactorKind::Prior => format!("prior on {}", keys.join("")),
        FactorKind::Odometry | FactorKind::Sighting => {
            format!("{} {}", info.kind.name(), keys.join("→"))
        }
        _ => format!("{} {}", info.kind.name(), keys.join("–")),
    }
}

/// `$x$₁₂` for pose 12, `$m$₃` for landmark 3.
pub(crate) fn key_markup(key: Key) -> String {
    let letter = match key {
        Key::Pose(_) => 'x',
        Key::Landmark(_) => 'm',
        Key::Scalar(_) => 'y',
    };
    format!("${letter}${}", subscript(key.index()))
}

/// `12` as `₁₂`.
pub(crate) fn subscript(n: usize) -> String {
    n.to_string()
        .chars()
        .filter_map(|d| d.to_digit(10))
        .filter_map(|d| char::from_u32(0x2080 + d))
        .collect()
}

/// Markup without its `$` signs, for the DOM.
pub(crate) fn plain(markup: &str) -> String {
    markup.replace('$', "")
}

/// A weight in [0, 1]: three decimals, or scientific when tiny.
pub(crate) fn weight_text(w: f64) -> String {
    if w >= 0.01 {
        format!("{w:.3}")
    } else {
        format!("{w:.1e}")
    }
}
