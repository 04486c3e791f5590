//! `--memory-limit`: how much memory a solve may take, and the default the
//! machine suggests.
//!
//! The solve is checked against it before it starts
//! ([`springs_solver::linear::check_budget`]): over the budget, it is
//! refused with its estimate and an ordering that would fit.

use springs_solver::linear::{check_budget, SolveEstimate};
use springs_solver::{FactorGraph, Ordering, SolverError, Values};

use crate::args::{Args, UsageError};
use crate::Failure;

/// The default when the machine says nothing (no `/proc/meminfo`).
const FALLBACK: u64 = 8 << 30;

/// `--memory-limit` in bytes: `4G`, `512M`, `1.5G`, `800000000` (K, M, G,
/// T are powers of 1024; a trailing `B` or `iB` is allowed), or the
/// machine's default.
pub fn memory_limit(args: &Args) -> Result<u64, UsageError> {
    match args.option("memory-limit") {
        None => Ok(machine_default()),
        Some(text) => parse_size(text).map_err(|why| UsageError(format!("--memory-limit {why}"))),
    }
}

fn parse_size(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let t = t
        .strip_suffix("iB")
        .or_else(|| t.strip_suffix('B'))
        .unwrap_or(t);
    let (number, scale) = match t.char_indices().last() {
        // "nan", "inf" parse whole, and are refused below by name.
        _ if t.parse::<f64>().is_ok() => (t, 1.0),
        Some((i, c)) if c.is_ascii_alphabetic() => {
            let shift = match c.to_ascii_uppercase() {
                'K' => 10,
                'M' => 20,
                'G' => 30,
                'T' => 40,
                _ => return Err(format!("'{text}': unknown unit '{c}' (use K, M, G or T)")),
            };
            (&t[..i], (1u64 << shift) as f64)
        }
        _ => (t, 1.0),
    };
    let v: f64 = number
        .parse()
        .map_err(|_| format!("'{text}' is not a size (write e.g. 4G or 512M)"))?;
    if !v.is_finite() {
        return Err(format!("must be a finite size, got {text}"));
    }
    let bytes = v * scale;
    if !(bytes >= 1.0 && bytes < u64::MAX as f64) {
        return Err(format!("must be at least 1 byte, got {text}"));
    }
    Ok(bytes as u64)
}

/// What this machine can give one solve: the least of `MemAvailable` (what
/// is free now), half of `MemTotal` (a shared machine keeps the rest), and
/// what a cgroup limit leaves.
pub fn machine_default() -> u64 {
    let meminfo = std::fs::read_to_string("/proc/meminfo").unwrap_or_default();
    [
        meminfo_field(&meminfo, "MemAvailable:"),
        meminfo_field(&meminfo, "MemTotal:").map(|t| t / 2),
        cgroup_headroom(),
    ]
    .into_iter()
    .flatten()
    .min()
    .unwrap_or(FALLBACK)
}

/// A `/proc/meminfo` field (`kB`) in bytes.
fn meminfo_field(text: &str, name: &str) -> Option<u64> {
    let line = text.lines().find(|l| l.starts_with(name))?;
    let kb: u64 = line[name.len()..].split_whitespace().next()?.parse().ok()?;
    kb.checked_mul(1024)
}

/// cgroup v2: `memory.max − memory.current`, when a limit is set.
fn cgroup_headroom() -> Option<u64> {
    let read = |f: &str| std::fs::read_to_string(format!("/sys/fs/cgroup/{f}")).ok();
    let max: u64 = read("memory.max")?.trim().parse().ok()?;
    let current: u64 = read("memory.current")?.trim().parse().ok()?;
    Some(max.saturating_sub(current))
}

/// The check before a solve of `path`'s graph: the estimate when it fits
/// in `limit` bytes ([`memory_limit`]), else the refusal with
/// the estimate and the flag that picks an ordering that fits. A graph the
/// solver would refuse anyway (no prior, a missing variable) passes with
/// `None`, for the solve to report in its own words.
pub fn guard(
    limit: u64,
    path: &str,
    graph: &FactorGraph,
    values: &Values,
    ordering: &Ordering,
) -> Result<Option<SolveEstimate>, Failure> {
    match check_budget(graph, values, ordering, limit) {
        Ok(estimate) => Ok(Some(estimate)),
        Err(e @ SolverError::OverBudget { .. }) => {
            let hint = advice(&e);
            Err(Failure::Input(format!("{path}: {e}{hint}")))
        }
        Err(_) => Ok(None),
    }
}

/// The advice after a refusal: the flag that picks the ordering that fits.
fn advice(e: &SolverError) -> String {
    match e {
        SolverError::OverBudget { fits: Some(f), .. } => {
            format!("\nhint: run with --ordering {}", f.ordering.name())
        }
        SolverError::OverBudget { fits: None, .. } => {
            "\nhint: no ordering fits; raise --memory-limit if the machine has the memory".into()
        }
        _ => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_with_and_without_units() {
        assert_eq!(parse_size("4G"), Ok(4 << 30));
        assert_eq!(parse_size("512M"), Ok(512 << 20));
        assert_eq!(parse_size("512MiB"), Ok(512 << 20));
        assert_eq!(parse_size("1.5k"), Ok(1536));
        assert_eq!(parse_size("800000000"), Ok(800_000_000));
        assert!(parse_size("nan").unwrap_err().contains("finite"));
        assert!(parse_size("-inf").unwrap_err().contains("finite"));
        for bad in ["nan", "inf", "-1G", "0", "4X", "G", "", "1e999"] {
            assert!(parse_size(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn reads_meminfo() {
        let text = "MemTotal:       24000000 kB\nMemAvailable:   20000000 kB\n";
        assert_eq!(
            meminfo_field(text, "MemAvailable:"),
            Some(20_000_000 * 1024)
        );
        assert_eq!(meminfo_field(text, "Nope:"), None);
        assert!(machine_default() > 0);
    }
}
