//! The fuzz targets on stable Rust, without libFuzzer: every file of the
//! committed corpus, then a few thousand inputs from a seeded generator
//! (random bytes, and corpus files with bytes flipped, cut and spliced).
//!
//! `cargo test --manifest-path fuzz/Cargo.toml --no-default-features`
//! (`SPRINGS_FUZZ_CASES=N` changes the number of generated inputs).

use std::path::{Path, PathBuf};

use std::collections::HashMap;

use springs_fuzz::Outcome;
use springs_scenes::rng::Rng;

fn corpus(target: &str) -> Vec<Vec<u8>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .collect();
    files.sort();
    let inputs: Vec<Vec<u8>> = files
        .iter()
        .map(|p| std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display())))
        .collect();
    assert!(
        inputs.len() >= 3,
        "{}: the seed corpus is missing",
        dir.display()
    );
    inputs
}

fn cases() -> usize {
    std::env::var("SPRINGS_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000)
}

/// A corpus file changed the way a fuzzer would: bytes flipped, set to an
/// interesting value, cut out, repeated, or another file spliced in.
fn mutate(rng: &mut Rng, seeds: &[Vec<u8>]) -> Vec<u8> {
    let pick = |rng: &mut Rng, n: usize| (rng.next_u64() % n.max(1) as u64) as usize;
    let mut v = seeds[pick(rng, seeds.len())].clone();
    for _ in 0..1 + pick(rng, 8) {
        let at = pick(rng, v.len() + 1);
        match pick(rng, 6) {
            0 if at < v.len() => v[at] ^= 1 << pick(rng, 8),
            1 if at < v.len() => v[at] = [b'0', b'-', b'.', b'e', b'\n', b' ', 0xff][pick(rng, 7)],
            2 => {
                let end = (at + pick(rng, 16)).min(v.len());
                v.drain(at..end);
            }
            3 => {
                let end = (at + pick(rng, 32)).min(v.len());
                let chunk = v[at..end].to_vec();
                v.splice(at..at, chunk);
            }
            4 => {
                let other = &seeds[pick(rng, seeds.len())];
                let from = pick(rng, other.len());
                v.splice(at..at, other[from..].iter().copied().take(64));
            }
            _ => {
                let b = (rng.next_u64() & 0xff) as u8;
                v.insert(at.min(v.len()), b);
            }
        }
    }
    v.truncate(8192);
    v
}

/// Runs the corpus and generated inputs; returns how many reached each
/// outcome.
/// A text file changed token by token or line by line, so most mutants
/// still read and reach the converter and the solver.
fn mutate_text(rng: &mut Rng, text: &str) -> Vec<u8> {
    const TOKENS: &[&str] = &[
        "0",
        "1",
        "2",
        "3",
        "7",
        "-1",
        "0.5",
        "-0.0",
        "1e300",
        "1e-300",
        "1e12",
        "nan",
        "inf",
        "18446744073709551615",
        "EDGE_SE2",
        "EDGE2",
        "VERTEX_XY",
        "FIX",
        "#",
    ];
    let pick = |rng: &mut Rng, n: usize| (rng.next_u64() % n.max(1) as u64) as usize;
    let mut lines: Vec<Vec<String>> = text
        .lines()
        .map(|l| l.split_whitespace().map(str::to_owned).collect())
        .collect();
    for _ in 0..1 + pick(rng, 3) {
        if lines.is_empty() {
            break;
        }
        let at = pick(rng, lines.len());
        match pick(rng, 4) {
            0 | 1 if !lines[at].is_empty() => {
                let k = pick(rng, lines[at].len());
                lines[at][k] = TOKENS[pick(rng, TOKENS.len())].to_owned();
            }
            2 => {
                let line = lines[at].clone();
                lines.insert(pick(rng, lines.len() + 1), line);
            }
            _ => {
                lines.remove(at);
            }
        }
    }
    let joined: Vec<String> = lines.iter().map(|l| l.join(" ")).collect();
    joined.join("\n").into_bytes()
}

fn run(target: &str, f: fn(&[u8]) -> Outcome, seed: u64) -> HashMap<Outcome, usize> {
    let seeds = corpus(target);
    let mut seen = HashMap::new();
    for s in &seeds {
        *seen.entry(f(s)).or_insert(0) += 1;
    }
    let mut rng = Rng::new(seed);
    for i in 0..cases() {
        let text_seed = &seeds[(rng.next_u64() % seeds.len() as u64) as usize];
        let input = match (i % 4, std::str::from_utf8(text_seed)) {
            (0, _) => {
                let n = (rng.next_u64() % 512) as usize;
                (0..n).map(|_| (rng.next_u64() & 0xff) as u8).collect()
            }
            (1, _) | (_, Err(_)) => mutate(&mut rng, &seeds),
            (_, Ok(text)) => mutate_text(&mut rng, text),
        };
        *seen.entry(f(&input)).or_insert(0) += 1;
    }
    println!("{target}: {seen:?}");
    seen
}

#[test]
fn g2o_reader_survives_its_corpus_and_mutations() {
    let seen = run("g2o_reader", springs_fuzz::g2o_reader, 0x6720_6f31);
    for stage in [Outcome::Unreadable, Outcome::Unconvertible, Outcome::Solved] {
        assert!(
            seen.get(&stage).copied().unwrap_or(0) >= 20,
            "{stage:?}: {seen:?}"
        );
    }
}

#[test]
fn solve_bytes_survives_its_corpus_and_mutations() {
    let seen = run("solve_bytes", springs_fuzz::solve_bytes, 0x736f_6c76);
    for stage in [Outcome::Refused, Outcome::Solved] {
        assert!(
            seen.get(&stage).copied().unwrap_or(0) >= 20,
            "{stage:?}: {seen:?}"
        );
    }
}
