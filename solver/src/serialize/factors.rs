//! A factor's measurement model, tagged by `"type"`, with variables named by
//! their index among poses, landmarks or scalars; read back through the
//! model's constructor, so what it refuses a file cannot smuggle in.

use serde::{Deserialize, Serialize};

use crate::factors::{
    Bearing, Between, FactorError, FactorModel, LandmarkPrior, LinearFactor, PointObservation,
    PosePrior, RangeBearing,
};
use crate::geometry::Se2;
use crate::noise::Noise;

#[derive(Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ModelData {
    PosePrior {
        pose: usize,
        mean: Se2,
        noise: Noise<3>,
    },
    Between {
        from: usize,
        to: usize,
        delta: Se2,
        noise: Noise<3>,
    },
    RangeBearing {
        pose: usize,
        landmark: usize,
        range: f64,
        bearing: f64,
        noise: Noise<2>,
    },
    Bearing {
        pose: usize,
        landmark: usize,
        bearing: f64,
        noise: Noise<1>,
    },
    PointObservation {
        pose: usize,
        landmark: usize,
        point: [f64; 2],
        noise: Noise<2>,
    },
    LandmarkPrior {
        landmark: usize,
        mean: [f64; 2],
        noise: Noise<2>,
    },
    Linear {
        scalars: Vec<usize>,
        coefficients: Vec<f64>,
        z: f64,
        information: f64,
    },
}

fn pose(p: Se2) -> [f64; 3] {
    [p.x(), p.y(), p.theta()]
}

impl From<FactorModel> for ModelData {
    fn from(m: FactorModel) -> Self {
        match m {
            FactorModel::PosePrior(f) => ModelData::PosePrior {
                pose: f.keys()[0].index(),
                mean: f.mean,
                noise: f.noise,
            },
            FactorModel::Between(f) => ModelData::Between {
                from: f.keys()[0].index(),
                to: f.keys()[1].index(),
                delta: f.delta,
                noise: f.noise,
            },
            FactorModel::RangeBearing(f) => ModelData::RangeBearing {
                pose: f.keys()[0].index(),
                landmark: f.keys()[1].index(),
                range: f.range,
                bearing: f.bearing,
                noise: f.noise,
            },
            FactorModel::Bearing(f) => ModelData::Bearing {
                pose: f.keys()[0].index(),
                landmark: f.keys()[1].index(),
                bearing: f.bearing,
                noise: f.noise,
            },
            FactorModel::PointObservation(f) => ModelData::PointObservation {
                pose: f.keys()[0].index(),
                landmark: f.keys()[1].index(),
                point: [f.point.x, f.point.y],
                noise: f.noise,
            },
            FactorModel::LandmarkPrior(f) => ModelData::LandmarkPrior {
                landmark: f.keys()[0].index(),
                mean: [f.mean.x, f.mean.y],
                noise: f.noise,
            },
            FactorModel::Linear(f) => ModelData::Linear {
                scalars: f.keys().iter().map(|k| k.index()).collect(),
                coefficients: f.coefficients().to_vec(),
                z: f.z,
                information: f.noise.information()[(0, 0)],
            },
        }
    }
}

impl TryFrom<ModelData> for FactorModel {
    type Error = FactorError;
    fn try_from(m: ModelData) -> Result<Self, FactorError> {
        Ok(match m {
            ModelData::PosePrior {
                pose: i,
                mean,
                noise,
            } => FactorModel::PosePrior(PosePrior::new(i, pose(mean), noise)?),
            ModelData::Between {
                from,
                to,
                delta,
                noise,
            } => FactorModel::Between(Between::new(from, to, pose(delta), noise)?),
            ModelData::RangeBearing {
                pose,
                landmark,
                range,
                bearing,
                noise,
            } => {
                FactorModel::RangeBearing(RangeBearing::new(pose, landmark, range, bearing, noise)?)
            }
            ModelData::Bearing {
                pose,
                landmark,
                bearing,
                noise,
            } => FactorModel::Bearing(Bearing::new(pose, landmark, bearing, noise)?),
            ModelData::PointObservation {
                pose,
                landmark,
                point,
                noise,
            } => {
                FactorModel::PointObservation(PointObservation::new(pose, landmark, point, noise)?)
            }
            ModelData::LandmarkPrior {
                landmark,
                mean,
                noise,
            } => FactorModel::LandmarkPrior(LandmarkPrior::new(landmark, mean, noise)?),
            ModelData::Linear {
                scalars,
                coefficients,
                z,
                information,
            } => FactorModel::Linear(LinearFactor::new(&scalars, &coefficients, z, information)?),
        })
    }
}
