//! The Sparsity Scope's colours, by block kind: the same hue marks a
//! factor on the graph and the blocks it writes into Ω and L.

use tiny_skia::ColorU8;

use crate::canvas::{mix, okabe_ito, PALETTE};

use super::BlockKind;

/// The colour of a block (and of the graph edges of that kind).
pub fn block_color(kind: BlockKind) -> ColorU8 {
    let black = okabe_ito::BLACK;
    match kind {
        BlockKind::PoseDiagonal => mix(okabe_ito::BLUE, black, 0.35),
        BlockKind::Band => okabe_ito::BLUE,
        BlockKind::LoopClosure => okabe_ito::REDDISH_PURPLE,
        BlockKind::Border => okabe_ito::BLUISH_GREEN,
        BlockKind::LandmarkDiagonal => mix(okabe_ito::BLUISH_GREEN, black, 0.35),
        BlockKind::ScalarDiagonal | BlockKind::Other => PALETTE.nonzero,
        BlockKind::Fill => PALETTE.fill_in,
    }
}

/// Hatching and tint of the landmark–landmark block that is always zero.
pub(crate) const EMPTY_TINT: ColorU8 = ColorU8::from_rgba(0xF1, 0xF4, 0xF2, 0xFF);
pub(crate) const EMPTY_HATCH: ColorU8 = ColorU8::from_rgba(0xC9, 0xD6, 0xCF, 0xFF);
/// The trailing Schur complement, not yet factored.
pub(crate) const PENDING_TINT: ColorU8 = ColorU8::from_rgba(0xF6, 0xF5, 0xF1, 0xFF);
/// Opacity of the blocks of the Schur complement still to be factored.
pub(crate) const PENDING_OPACITY: f32 = 0.42;
/// The column of L written at the current step.
pub(crate) const CURRENT: ColorU8 = ColorU8::from_rgba(0x22, 0x22, 0x22, 0xFF);
