//! Placeholder: the orderings figure's facade lands here.
