//! Taking the graph home: w15.1's graph as a file a reader opens in GTSAM,
//! g2o or Ceres — g2o text or the JSON graph format, with the start the
//! solve began from or the estimate it reached (after the last trial
//! shown). The graph is the one drawn: the Apartment with the false closure
//! when it is injected. Neither format has a place for a robust kernel, so
//! the g2o file says which one in a comment line (`#`, skipped by readers);
//! the numbers are the scene's (springs-scenes' writers, shortest
//! round-trip floats).
//!
//! ```
//! use springs_widgets::smoother::SmootherFigure;
//! let figure = SmootherFigure::try_new("apartment", 42.0)?;
//! let text = figure.export("g2o", "estimate")?;
//! assert!(text.starts_with("# Springs w15.1") && text.contains("\nEDGE_SE2 "));
//! assert!(figure.export("json", "start")?.contains("\"version\": 1"));
//! assert!(figure.export("png", "start").is_err());
//! # Ok::<(), springs_widgets::smoother::SmootherError>(())
//! ```

use springs_scenes::{g2o, json};

use super::error::SmootherError;
use super::SmootherFigure;

impl SmootherFigure {
    /// The graph as `format` (`g2o` or `json`) with `values` (`start` or
    /// `estimate`) as its vertices.
    pub fn export(&self, format: &str, values: &str) -> Result<String, SmootherError> {
        let unknown = |what, name: &str| SmootherError::UnknownExport {
            what,
            name: name.to_string(),
        };
        let (graph, start) = self.run.scene_and_start();
        let vertices = match values {
            "start" => start,
            "estimate" => self.run.values(),
            other => return Err(unknown("values", other)),
        };
        let file = g2o::from_factor_graph(graph, vertices)?;
        match format {
            "g2o" => {
                let s = &self.settings;
                let closure = if s.inject {
                    format!("a false loop closure {} m wrong", s.lie)
                } else {
                    "no false loop closure".to_string()
                };
                Ok(format!(
                    "# Springs w15.1: the Apartment, {closure}, {values}; kernel {} ({} {}) on every factor, which g2o does not store\n{}",
                    s.kernel.name(),
                    s.kernel.range().symbol,
                    s.kernel_param,
                    g2o::write_g2o(&file)
                ))
            }
            "json" => Ok(json::write_json(&file)),
            other => Err(unknown("format", other)),
        }
    }
}
