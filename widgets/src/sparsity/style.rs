//! The Sparsity Scope's colours, by block kind: the same hue marks a
//! factor on the graph and the blocks it writes into Ω and L.

use tiny_skia::ColorU8;

use crate::canvas::Palette;

use super::BlockKind;

/// The colour of a block (and of the graph edges of that kind) in `pal`:
/// a diagonal block is the deeper shade of its variable's hue.
pub fn block_color(pal: &Palette, kind: BlockKind) -> ColorU8 {
    let h = pal.hue;
    match kind {
        BlockKind::PoseDiagonal => pal.deepen(h.blue),
        BlockKind::Band => h.blue,
        BlockKind::LoopClosure => h.reddish_purple,
        BlockKind::Border => h.bluish_green,
        BlockKind::LandmarkDiagonal => pal.deepen(h.bluish_green),
        BlockKind::ScalarDiagonal | BlockKind::Other => pal.nonzero,
        BlockKind::Fill => pal.fill_in,
    }
}

/// Opacity of the blocks of the Schur complement still to be factored.
pub(crate) const PENDING_OPACITY: f32 = 0.42;
