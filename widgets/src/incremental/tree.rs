//! The Bayes tree as boxes: root on top, each clique one level below its
//! parent, leaves side by side and every parent centred over its children
//! (a tidy layered drawing), and the hit test that names the box under the
//! pointer.

use springs_solver::incremental::Clique;

use super::render::panels;
use super::IncrementalFigure;

/// One clique's box, in CSS px.
#[derive(Clone, Debug, PartialEq)]
pub struct CliqueBox {
    pub id: usize,
    pub x: f32,
    pub y: f32,
    pub w: f32,
    pub h: f32,
    /// Where the edge to the parent ends (its box's bottom centre).
    pub parent: Option<(f32, f32)>,
    /// Re-eliminated by the last step.
    pub lit: bool,
    /// Frontal variables.
    pub frontals: usize,
}

impl CliqueBox {
    pub fn contains(&self, x: f32, y: f32) -> bool {
        // At least 6 px wide and tall to point at, however small drawn.
        let (cx, cy) = (self.x + 0.5 * self.w, self.y + 0.5 * self.h);
        (x - cx).abs() <= 0.5 * self.w.max(6.0) && (y - cy).abs() <= 0.5 * self.h.max(6.0)
    }
}

/// The boxes of the tree in the tree panel of a `width_px × height_px`
/// canvas at `dpr`, root first and level by level (the keyboard's order).
pub fn layout_tree(
    fig: &IncrementalFigure,
    width_px: u32,
    height_px: u32,
    dpr: f32,
) -> Vec<CliqueBox> {
    let area = panels(width_px, height_px, dpr).tree;
    let tree = fig.drive().smoother().tree();
    let lit = fig.lit();
    let n = tree.cliques().map(|(id, _)| id + 1).max().unwrap_or(0);
    if n == 0 || area.w < 4.0 || area.h < 4.0 {
        return Vec::new();
    }
    let mut by_id: Vec<Option<&Clique>> = vec![None; n];
    for (id, c) in tree.cliques() {
        by_id[id] = Some(c);
    }
    let mut roots: Vec<usize> = tree
        .cliques()
        .filter(|(_, c)| c.is_root())
        .map(|(id, _)| id)
        .collect();
    roots.sort_unstable();
    // Pre-order from the roots; depth on the way down.
    let mut depth = vec![0usize; n];
    let mut pre = Vec::new();
    let mut stack: Vec<usize> = roots.iter().rev().copied().collect();
    while let Some(c) = stack.pop() {
        pre.push(c);
        let children = by_id[c].map_or(&[][..], |c| c.children());
        for &child in children.iter().rev() {
            depth[child] = depth[c] + 1;
            stack.push(child);
        }
    }
    // Leaves get consecutive slots in pre-order; parents the mean of their
    // children, children before parents.
    let mut slot = vec![0.0f32; n];
    let mut leaves = 0usize;
    for &c in &pre {
        if by_id[c].is_some_and(|c| c.children().is_empty()) {
            slot[c] = leaves as f32;
            leaves += 1;
        }
    }
    for &c in pre.iter().rev() {
        let children = by_id[c].map_or(&[][..], |c| c.children());
        if !children.is_empty() {
            slot[c] = children.iter().map(|&k| slot[k]).sum::<f32>() / children.len() as f32;
        }
    }
    let levels = pre.iter().map(|&c| depth[c]).max().unwrap_or(0) + 1;
    let sw = area.w / leaves.max(1) as f32;
    let lh = (area.h / levels as f32).min(30.0);
    let (w, h) = ((0.8 * sw).clamp(1.5, 44.0), (0.72 * lh).max(1.0));
    let centre = |c: usize| (area.x + (slot[c] + 0.5) * sw, area.y + depth[c] as f32 * lh);
    let mut boxes: Vec<CliqueBox> = pre
        .iter()
        .map(|&c| {
            let clique = by_id[c].expect("a live clique");
            let (cx, top) = centre(c);
            CliqueBox {
                id: c,
                x: cx - 0.5 * w,
                y: top,
                w,
                h,
                parent: clique.parent().map(|p| {
                    let (px, ptop) = centre(p);
                    (px, ptop + h)
                }),
                lit: lit.contains(&c),
                frontals: clique.sizes().0,
            }
        })
        .collect();
    boxes.sort_by(|a, b| {
        (depth[a.id], a.x)
            .partial_cmp(&(depth[b.id], b.x))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    boxes
}

/// The clique whose box is under (x, y), CSS px.
pub(crate) fn hit_clique(
    fig: &IncrementalFigure,
    width_px: u32,
    height_px: u32,
    dpr: f32,
    x: f32,
    y: f32,
) -> Option<usize> {
    if !(x.is_finite() && y.is_finite()) {
        return None;
    }
    layout_tree(fig, width_px, height_px, dpr)
        .iter()
        .filter(|b| b.contains(x, y))
        .min_by(|a, b| {
            let d = |b: &CliqueBox| (b.x + 0.5 * b.w - x).abs() + (b.y + 0.5 * b.h - y).abs();
            d(a).partial_cmp(&d(b)).unwrap_or(std::cmp::Ordering::Equal)
        })
        .map(|b| b.id)
}
