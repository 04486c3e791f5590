//! Placeholder: the kernels figure's facade lands here.
