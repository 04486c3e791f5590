//! w15.2: the Sparsity Scope on the hub and the loop, at the moments the
//! chapter talks about.

use springs_widgets::canvas::Theme;
use springs_widgets::sparsity::{render_sparsity, Hover, Matrix, Preset, SparsityView};
use tiny_skia::Pixmap;

use super::Case;

pub const CASES: &[Case] = &[
    Case::new(
        "sparsity/hub_landmarks_first_step1",
        hub_landmark_first_step_one,
    ),
    Case::new("sparsity/hub_poses_first_dpr2", hub_landmark_last_dpr2),
    Case::new(
        "sparsity/loop_chronological_step12_hover",
        loop_chronological_mid_game_hover,
    ),
    Case::new("sparsity/loop_landmarks_first", loop_landmarks_first),
    Case::new("sparsity/loop_narrow_step7", loop_narrow_selected),
    Case::new("sparsity/loop_chronological_step12_dark", || {
        let mut s = state(Preset::Loop, "chronological", Some(12));
        s.theme = Theme::Dark;
        s.selected = Some(25);
        render_sparsity(&s, 960, 420, 1.0)
    }),
];

fn state(preset: Preset, ordering: &str, step: Option<usize>) -> SparsityView {
    let mut s = SparsityView::new(preset).unwrap();
    s.set_ordering(ordering).unwrap();
    if let Some(k) = step {
        s.set_step(k);
    }
    s
}

/// "Eliminating that hub first": step 1 welds the eight poses into a
/// clique — twenty fill edges at once.
fn hub_landmark_first_step_one() -> Pixmap {
    let s = state(Preset::Hub, "landmarks-first", Some(1));
    render_sparsity(&s, 960, 420, 1.0)
}

/// "Eliminating it last leaves 216 and five": the finished factor, at dpr 2.
fn hub_landmark_last_dpr2() -> Pixmap {
    let s = state(Preset::Hub, "poses-first", None);
    render_sparsity(&s, 1920, 840, 2.0)
}

/// Chronological on the loop, mid-game, a fill block of L hovered: every
/// landmark is being dragged along to the end.
fn loop_chronological_mid_game_hover() -> Pixmap {
    let mut s = state(Preset::Loop, "chronological", Some(12));
    let e = s.elimination();
    let fill = e
        .fills()
        .find(|f| e.position(f.created_by) < 12 && e.position(f.a).min(e.position(f.b)) >= 12)
        .copied()
        .unwrap();
    let (row, col) = if e.position(fill.a) > e.position(fill.b) {
        (fill.a, fill.b)
    } else {
        (fill.b, fill.a)
    };
    s.hover = Some(Hover::Cell {
        matrix: Matrix::L,
        row,
        col,
    });
    render_sparsity(&s, 960, 420, 1.0)
}

/// Exercise 4's answer: landmarks first on the loop, finished.
fn loop_landmarks_first() -> Pixmap {
    let s = state(Preset::Loop, "landmarks-first", None);
    render_sparsity(&s, 960, 420, 1.0)
}

/// Phone width: the graph above, the two matrices below, a variable
/// selected for a custom move.
fn loop_narrow_selected() -> Pixmap {
    let mut s = state(Preset::Loop, "landmarks-first", Some(7));
    s.selected = Some(25);
    render_sparsity(&s, 420, 640, 1.0)
}
