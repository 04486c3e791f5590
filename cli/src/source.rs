//! Where a command's graph comes from: a g2o/TORO or JSON graph file (by
//! extension: `.json` is the JSON graph format) or a named scene.

use springs_scenes::g2o::{ConvertError, Converted, PoseGraphFile};
use springs_scenes::scene::Scene;
use springs_scenes::{apartment, g2o, json, presets, synthetic};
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
    let (_, c) = read_graph(path)?;
    Ok(Problem {
        name: path.to_string(),
        graph: c.graph,
        values: c.values,
        notes: c.conversion.notes,
    })
}

/// Reads a graph file — JSON when `path` ends in `.json`, else g2o or
/// TORO — and converts it; a refusal names the file and where in it.
pub fn read_graph(path: &str) -> Result<(PoseGraphFile, Converted), Failure> {
    let input = |e: &dyn std::fmt::Display| Failure::Input(format!("{path}: {e}"));
    if json::is_json_path(path) {
        let file = json::read_file(path).map_err(|e| input(&e))?;
        let c = g2o::to_factor_graph(&file).map_err(|e| input(&json_place(&e)))?;
        Ok((file, c))
    } else {
        let file = g2o::read_file(path).map_err(|e| input(&e))?;
        let c = g2o::to_factor_graph(&file).map_err(|e| input(&e))?;
        Ok((file, c))
    }
}

/// A converter refusal in a JSON graph's terms: the edge is `factors[k]`
/// (there are no lines to name).
fn json_place(e: &ConvertError) -> String {
    match e.edge {
        Some(k) => format!("factors[{k}]: {}", e.kind),
        None => e.kind.to_string(),
    }
}

fn usage(message: String) -> Failure {
    Failure::Usage(UsageError(message))
}
