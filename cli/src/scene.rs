//! `springs scene NAME --out FILE.g2o|FILE.json`: a chapter scene as a g2o
//! (or JSON graph) file, so it can be solved by any back end (and by
//! `springs solve`).

use springs_scenes::{g2o, json};

use crate::args::{Args, Spec, UsageError};
use crate::{source, Failure};

pub const SPEC: Spec = Spec {
    options: &["seed", "out"],
    switches: &["help"],
    max_positionals: 1,
};

pub const HELP: &str = "\
springs scene NAME [--seed N] --out FILE.g2o|FILE.json

Writes a scene's graph, from its initial estimate (dead reckoning), as g2o
(or, for FILE.json, the JSON graph format; README's 'JSON graph format'):
NAME is apartment (seed 42 is the book's), hub, loop, chain, chain:N or
synthetic:N. g2o has no 2-D range-bearing edge, so each sighting is written
as EDGE_SE2_XY, the body-frame point (r cos b, r sin b) with its information
carried through the polar-to-Cartesian Jacobian at the measurement.";

pub fn run(args: &Args) -> Result<String, Failure> {
    let [name] = args.positionals.as_slice() else {
        return Err(Failure::Usage(UsageError("scene needs a NAME".into())));
    };
    let out = args
        .option("out")
        .ok_or_else(|| Failure::Usage(UsageError("scene needs --out FILE.g2o".into())))?;
    let seed = args
        .number("seed", 42u64, 0, u64::MAX)
        .map_err(Failure::Usage)?;
    let scene = source::scene(name, seed)?;
    let file = g2o::from_factor_graph(scene.graph(), &scene.initial)
        .map_err(|e| Failure::Input(format!("scene {name}: {e}")))?;
    let text = if json::is_json_path(out) {
        json::write_json(&file)
    } else {
        g2o::write_g2o(&file)
    };
    std::fs::write(out, text).map_err(|e| Failure::Input(format!("{out}: {e}")))?;
    let mut text = String::new();
    outln!(
        text,
        "wrote {out}: {} poses, {} landmarks, {} edges",
        file.poses.len(),
        file.points.len(),
        file.edges.len()
    );
    Ok(text)
}
