//! Law tests generated from one list of types, so no group can be skipped:
//! Exp∘Log, Log∘Exp, inverse, associativity, the adjoint identity, and both
//! right Jacobians against central differences — at generic angles and at
//! θ near 0 (both signs, either side of the series threshold) and near ±π.

use std::f64::consts::PI;

use nalgebra::{SMatrix, SVector};

use super::{LieGroup, Se2, So2, SMALL_ANGLE};

/// xorshift64*: deterministic, dependency-free.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// Angles that exercise every branch: the series, its edge, the closed form,
/// and the neighbourhood of the cut at ±π.
const ANGLES: [f64; 14] = [
    0.0,
    1e-12,
    -1e-12,
    1e-7,
    -1e-7,
    0.5 * SMALL_ANGLE,
    -0.999 * SMALL_ANGLE,
    1.001 * SMALL_ANGLE,
    -1.001 * SMALL_ANGLE,
    0.7,
    -2.1,
    PI - 1e-4,
    -PI + 1e-4,
    PI,
];

fn tangents<const N: usize>(rng: &mut Rng) -> Vec<SVector<f64, N>> {
    let mut out = Vec::new();
    for &theta in &ANGLES {
        for _ in 0..3 {
            let mut t = SVector::<f64, N>::zeros();
            for i in 0..N - 1 {
                t[i] = rng.uniform(-3.0, 3.0);
            }
            t[N - 1] = theta;
            out.push(t);
        }
    }
    out
}

fn close<const N: usize>(a: &SVector<f64, N>, b: &SVector<f64, N>, tol: f64) -> bool {
    (a - b).norm() <= tol * (1.0 + a.norm().max(b.norm()))
}

fn same<G: LieGroup<N>, const N: usize>(a: &G, b: &G) -> bool {
    a.local(b).norm() < 1e-12
}

fn central_difference<const N: usize>(
    f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    let h = 1e-6;
    let mut m = SMatrix::<f64, N, N>::zeros();
    for i in 0..N {
        let mut d = SVector::<f64, N>::zeros();
        d[i] = h;
        m.set_column(i, &((f(&d) - f(&-d)) / (2.0 * h)));
    }
    m
}

fn matrix_close<const N: usize>(a: &SMatrix<f64, N, N>, b: &SMatrix<f64, N, N>) -> bool {
    (a - b).norm() <= 1e-6 * (1.0 + b.norm())
}

macro_rules! lie_group_laws {
    ($($name:ident: $group:ty, $n:literal;)*) => {$(
        mod $name {
            use super::*;

            fn cases() -> Vec<SVector<f64, $n>> {
                tangents::<$n>(&mut Rng(0x9E37_79B9_7F4A_7C15))
            }

            #[test]
            fn exp_of_log_is_identity() {
                for t in cases() {
                    let x = <$group>::exp(&t);
                    assert!(same(&<$group>::exp(&x.log()), &x), "{t:?}");
                }
            }

            #[test]
            fn log_of_exp_is_identity() {
                for t in cases() {
                    let back = <$group>::exp(&t).log();
                    assert!(close(&back, &t, 1e-12), "{t:?} -> {back:?}");
                }
            }

            #[test]
            fn inverse_cancels() {
                for t in cases() {
                    let x = <$group>::exp(&t);
                    assert!(same(&x.compose(&x.inverse()), &<$group>::identity()));
                    assert!(same(&x.inverse().compose(&x), &<$group>::identity()));
                }
            }

            #[test]
            fn composition_is_associative() {
                let c = cases();
                for w in c.windows(3) {
                    let (a, b, d) = (<$group>::exp(&w[0]), <$group>::exp(&w[1]), <$group>::exp(&w[2]));
                    assert!(same(&a.compose(&b).compose(&d), &a.compose(&b.compose(&d))));
                }
            }

            #[test]
            fn adjoint_moves_a_perturbation_across() {
                let c = cases();
                for w in c.windows(2) {
                    let x = <$group>::exp(&w[0]);
                    let tau = w[1] * 0.3;
                    let lhs = x.compose(&<$group>::exp(&tau)).compose(&x.inverse());
                    assert!(same(&lhs, &<$group>::exp(&(x.adjoint() * tau))));
                }
            }

            #[test]
            fn right_jacobian_matches_central_differences() {
                for t in cases() {
                    let base = <$group>::exp(&t);
                    let numeric = central_difference::<$n>(|d| {
                        base.inverse().compose(&<$group>::exp(&(t + d))).log()
                    });
                    let analytic = <$group>::right_jacobian(&t);
                    assert!(matrix_close(&analytic, &numeric), "{t:?}\n{analytic}\n{numeric}");
                }
            }

            #[test]
            fn right_jacobian_inverse_matches_central_differences() {
                for t in cases() {
                    if t[$n - 1].abs() > PI - 1e-5 {
                        continue; // Log is discontinuous on the cut itself
                    }
                    let base = <$group>::exp(&t);
                    let numeric = central_difference::<$n>(|d| base.compose(&<$group>::exp(d)).log());
                    let analytic = <$group>::right_jacobian_inv(&t);
                    assert!(matrix_close(&analytic, &numeric), "{t:?}\n{analytic}\n{numeric}");
                    let product = <$group>::right_jacobian(&t) * analytic;
                    assert!(matrix_close(&product, &SMatrix::<f64, $n, $n>::identity()));
                }
            }

            #[test]
            fn retract_and_local_are_inverse() {
                let c = cases();
                for w in c.windows(2) {
                    let x = <$group>::exp(&w[0]);
                    let y = <$group>::exp(&w[1]);
                    assert!(same(&x.retract(&y.local(&x)), &y));
                }
            }
        }
    )*};
}

lie_group_laws! {
    so2: So2, 1;
    se2: Se2, 3;
}

/// The fused `Log` + `J_r⁻¹` the between factor and the prior use is the
/// two separate calls bit for bit, on every branch (series, its edge, the
/// closed form, the cut at ±π).
#[test]
fn fused_log_and_right_jacobian_inverse_are_the_separate_calls_bit_for_bit() {
    for t in tangents::<3>(&mut Rng(0x2545_F491_4F6C_DD1D)) {
        let x = Se2::exp(&t);
        let (tau, j) = x.log_and_right_jacobian_inv();
        let (tau_ref, j_ref) = (x.log(), Se2::right_jacobian_inv(&x.log()));
        let bits = |v: &[f64]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(tau.as_slice()), bits(tau_ref.as_slice()), "{t:?}");
        assert_eq!(bits(j.as_slice()), bits(j_ref.as_slice()), "{t:?}");
    }
}
