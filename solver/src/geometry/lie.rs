//! The Lie-group interface every geometry type implements, so that one
//! macro can run the same law tests over all of them.
//!
//! Convention, written once: the perturbation is on the right,
//! `x ⊞ τ = x · Exp(τ)` and `y ⊟ x = Log(x⁻¹ y)`.

use nalgebra::{SMatrix, SVector};

pub trait LieGroup<const N: usize>: Copy + std::fmt::Debug {
    fn identity() -> Self;
    fn compose(&self, other: &Self) -> Self;
    fn inverse(&self) -> Self;
    fn exp(tau: &SVector<f64, N>) -> Self;
    fn log(&self) -> SVector<f64, N>;
    /// `Ad_x` with `x · Exp(τ) = Exp(Ad_x τ) · x`.
    fn adjoint(&self) -> SMatrix<f64, N, N>;
    /// `J_r(τ)`: `Exp(τ + δ) ≈ Exp(τ) · Exp(J_r(τ) δ)`.
    fn right_jacobian(tau: &SVector<f64, N>) -> SMatrix<f64, N, N>;
    /// `J_r⁻¹(τ)`: `Log(Exp(τ) · Exp(δ)) ≈ τ + J_r⁻¹(τ) δ`.
    fn right_jacobian_inv(tau: &SVector<f64, N>) -> SMatrix<f64, N, N>;

    /// `x ⊞ τ = x · Exp(τ)`.
    fn retract(&self, tau: &SVector<f64, N>) -> Self {
        self.compose(&Self::exp(tau))
    }

    /// `self ⊟ x = Log(x⁻¹ · self)`, so that `x ⊞ (y ⊟ x) = y`.
    fn local(&self, x: &Self) -> SVector<f64, N> {
        x.inverse().compose(self).log()
    }
}
