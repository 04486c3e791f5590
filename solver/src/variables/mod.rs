//! Variables: keys, the values they take, and the block index that lays
//! them out in the stacked tangent vector.

mod digest;
mod index;
mod key;
mod values;

pub use index::BlockIndex;
pub use key::{Key, VarKind};
pub use values::Values;
