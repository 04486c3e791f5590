//! Linear scalar factor, the 1-D worked example's building block:
//! `r = Σᵢ aᵢ yᵢ − z`, over one or two scalar variables.

use nalgebra::{Matrix1, Vector1};

use super::{finite, FactorError, Linearization};
use crate::noise::Noise;
use crate::variables::{Key, Values};

#[derive(Clone, Debug, PartialEq)]
pub struct LinearFactor {
    keys: Vec<Key>,
    coefficients: Vec<f64>,
    pub z: f64,
    pub noise: Noise<1>,
}

impl LinearFactor {
    /// `LinearFactor::new(&[0, 1], &[-1.0, 1.0], 1.0, 1.0)` is `y₁ − y₀ = 1`
    /// with unit information.
    pub fn new(
        scalars: &[usize],
        coefficients: &[f64],
        z: f64,
        information: f64,
    ) -> Result<Self, FactorError> {
        if scalars.is_empty() || scalars.len() > 2 || scalars.len() != coefficients.len() {
            return Err(FactorError::LinearShape {
                keys: scalars.len(),
                coefficients: coefficients.len(),
            });
        }
        if scalars.len() == 2 && scalars[0] == scalars[1] {
            return Err(FactorError::SelfLoop {
                key: Key::Scalar(scalars[0]),
            });
        }
        for &a in coefficients {
            finite("coefficient", a)?;
        }
        let noise = Noise::from_information(Matrix1::new(information))?;
        Ok(LinearFactor {
            keys: scalars.iter().map(|&s| Key::Scalar(s)).collect(),
            coefficients: coefficients.to_vec(),
            z: finite("z", z)?,
            noise,
        })
    }

    pub fn keys(&self) -> &[Key] {
        &self.keys
    }

    pub fn coefficients(&self) -> &[f64] {
        &self.coefficients
    }

    /// Anchors the line when it does not only constrain differences.
    pub fn is_anchor(&self) -> bool {
        self.coefficients.iter().sum::<f64>() != 0.0
    }

    pub fn linearize(&self, v: &Values, jacobians: bool) -> Linearization {
        let r: f64 = self
            .keys
            .iter()
            .zip(&self.coefficients)
            .map(|(k, a)| a * v.scalars[k.index()])
            .sum::<f64>()
            - self.z;
        let mut lin = Linearization::new(self.noise.whiten(&Vector1::new(r)));
        if jacobians {
            for (slot, &a) in self.coefficients.iter().enumerate() {
                lin.set_jacobian(slot, &self.noise.whiten_jacobian(&Matrix1::new(a)));
            }
        }
        lin
    }
}
