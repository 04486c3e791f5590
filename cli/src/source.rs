//! Where a command's graph comes from: a g2o/TORO file or a named scene.

use springs_scenes::scene::Scene;
use springs_scenes::{apartment, g2o, presets, synthetic};
use springs_solver::{FactorGraph, Values};

use crate::args::UsageError;
use crate::Failure;

pub const SCENES: &str = "apartment, hub, loop, chain, synthetic:N";

/// A graph and the values it starts from.
pub struct Problem {
    pub name: String,
    pub graph: FactorGraph,
    pub values: Values,
    pub notes: Vec<String>,
}

/// A named scene: `apartment` (seed applies), `hub`, `loop`, `chain`,
/// `chain:N`, `synthetic:N`.
pub fn scene(name: &str, seed: u64) -> Result<Scene, Failure> {
    let (base, n) = match name.split_once(':') {
        Some((b, n)) => {
            let n: usize = n
                .parse()
                .map_err(|_| usage(format!("scene '{name}': '{n}' is not a size")))?;
            if !(2..=20_000).contains(&n) {
                return Err(usage(format!(
                    "scene '{name}': size must be 2..20000, got {n}"
                )));
            }
            (b, Some(n))
        }
        None => (name, None),
    };
    match (base, n) {
        ("apartment", None) => Ok(apartment::apartment(seed)),
        ("synthetic", Some(n)) => Ok(synthetic::synthetic_loop(n, seed)),
        ("chain", Some(n)) => Ok(presets::chain(n)),
        (p, None) => presets::by_name(p)
            .ok_or_else(|| usage(format!("unknown scene '{name}': expected {SCENES}"))),
        _ => Err(usage(format!("unknown scene '{name}': expected {SCENES}"))),
    }
}

pub fn from_scene(s: Scene) -> Problem {
    Problem {
        name: s.name.clone(),
        graph: s.graph().clone(),
        values: s.initial.clone(),
        notes: Vec::new(),
    }
}

pub fn from_file(path: &str) -> Result<Problem, Failure> {
    let file = g2o::read_file(path).map_err(|e| Failure::Input(format!("{path}: {e}")))?;
    let c = g2o::to_factor_graph(&file).map_err(|e| Failure::Input(format!("{path}: {e}")))?;
    Ok(Problem {
        name: path.to_string(),
        graph: c.graph,
        values: c.values,
        notes: c.conversion.notes,
    })
}

fn usage(message: String) -> Failure {
    Failure::Usage(UsageError(message))
}
