//! Names of factors, as the figure and its hovers print them.

use springs_scenes::scene::{FactorKind, Scene};

use crate::format::key_markup;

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

/// Markup without its `$` signs, for the DOM.
pub(crate) fn plain(markup: &str) -> String {
    markup.replace('$', "")
}
