//! A noise model as its information matrix, read back through
//! `Noise::from_information` (finite, symmetric, positive definite).

use nalgebra::SMatrix;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::noise::Noise;

#[derive(Serialize, Deserialize)]
struct NoiseData {
    information: Vec<Vec<f64>>,
}

impl<const N: usize> Serialize for Noise<N> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let info = self.information();
        let information = (0..N)
            .map(|r| (0..N).map(|c| info[(r, c)]).collect())
            .collect();
        NoiseData { information }.serialize(serializer)
    }
}

impl<'de, const N: usize> Deserialize<'de> for Noise<N> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let data = NoiseData::deserialize(deserializer)?;
        if data.information.len() != N || data.information.iter().any(|row| row.len() != N) {
            return Err(D::Error::custom(format!(
                "information must be {N}×{N}, row by row"
            )));
        }
        let info = SMatrix::<f64, N, N>::from_fn(|r, c| data.information[r][c]);
        Noise::from_information(info).map_err(|e| D::Error::custom(format!("information: {e}")))
    }
}
