//! Placeholder: the sparsity figure's facade lands here.
