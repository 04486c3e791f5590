//! Elimination orderings over variables.
