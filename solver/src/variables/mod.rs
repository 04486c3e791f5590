//! Variables: keys, the values they take, and the block index that lays
//! them out in the stacked tangent vector.

mod key;

pub use key::{Key, VarKind};
