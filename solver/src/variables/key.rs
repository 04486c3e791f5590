//! Keys name variables; a [`VarKind`] says what lives behind one.

use std::fmt;

/// The three kinds of unknown in the chapter: SE(2) poses, ℝ² landmarks and
/// the scalars of the 1-D worked example.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum VarKind {
    Pose,
    Landmark,
    Scalar,
}

impl VarKind {
    /// Tangent-space dimension: poses retract through SE(2), points and
    /// scalars just add.
    pub const fn dim(self) -> usize {
        match self {
            VarKind::Pose => 3,
            VarKind::Landmark => 2,
            VarKind::Scalar => 1,
        }
    }
}

/// A variable's name: its kind and its index among variables of that kind.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Key {
    Pose(usize),
    Landmark(usize),
    Scalar(usize),
}

impl Key {
    pub const fn kind(self) -> VarKind {
        match self {
            Key::Pose(_) => VarKind::Pose,
            Key::Landmark(_) => VarKind::Landmark,
            Key::Scalar(_) => VarKind::Scalar,
        }
    }

    pub const fn index(self) -> usize {
        match self {
            Key::Pose(i) | Key::Landmark(i) | Key::Scalar(i) => i,
        }
    }

    pub const fn dim(self) -> usize {
        self.kind().dim()
    }
}

impl fmt::Display for Key {
    /// The chapter's names: x₇ is pose 7, m₃ is landmark 3, y₂ is scalar 2.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Key::Pose(i) => write!(f, "x{i}"),
            Key::Landmark(i) => write!(f, "m{i}"),
            Key::Scalar(i) => write!(f, "y{i}"),
        }
    }
}
