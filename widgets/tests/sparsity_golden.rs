//! w15.2 golden PNGs: the Sparsity Scope on the hub and the loop, at the
//! moments the chapter talks about. `SPRINGS_BLESS=1` rewrites them (see
//! `golden/harness.rs`).

#[path = "golden/harness.rs"]
mod harness;

use harness::check;
use springs_widgets::sparsity::{render_sparsity, Hover, Matrix, Preset, SparsityState};

fn state(preset: Preset, ordering: &str, step: Option<usize>) -> SparsityState {
    let mut s = SparsityState::new(preset).unwrap();
    s.set_ordering(ordering).unwrap();
    if let Some(k) = step {
        s.set_step(k);
    }
    s
}

/// "Eliminating that hub first": step 1 welds the eight poses into a
/// clique — twenty fill edges at once.
#[test]
fn hub_landmark_first_step_one() {
    let s = state(Preset::Hub, "landmarks-first", Some(1));
    check(
        "sparsity/hub_landmarks_first_step1",
        &render_sparsity(&s, 960, 420, 1.0),
    );
}

/// "Eliminating it last leaves 216 and five": the finished factor, at dpr 2.
#[test]
fn hub_landmark_last_dpr2() {
    let s = state(Preset::Hub, "poses-first", None);
    check(
        "sparsity/hub_poses_first_dpr2",
        &render_sparsity(&s, 1920, 840, 2.0),
    );
}

/// Chronological on the loop, mid-game, a fill block of L hovered: every
/// landmark is being dragged along to the end.
#[test]
fn loop_chronological_mid_game_hover() {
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
    check(
        "sparsity/loop_chronological_step12_hover",
        &render_sparsity(&s, 960, 420, 1.0),
    );
}

/// Exercise 4's answer: landmarks first on the loop, finished.
#[test]
fn loop_landmarks_first() {
    let s = state(Preset::Loop, "landmarks-first", None);
    check(
        "sparsity/loop_landmarks_first",
        &render_sparsity(&s, 960, 420, 1.0),
    );
}

/// Phone width: the graph above, the two matrices below, a variable
/// selected for a custom move.
#[test]
fn loop_narrow_selected() {
    let mut s = state(Preset::Loop, "landmarks-first", Some(7));
    s.selected = Some(25);
    check(
        "sparsity/loop_narrow_step7",
        &render_sparsity(&s, 420, 640, 1.0),
    );
}
