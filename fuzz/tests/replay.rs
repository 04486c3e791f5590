//! The fuzz targets on stable Rust, without libFuzzer: every file of the
//! committed corpus, then a few thousand inputs from a seeded generator
//! (random bytes, and corpus files with bytes flipped, cut and spliced).
//!
//! `cargo test --manifest-path fuzz/Cargo.toml --no-default-features`
//! (`SPRINGS_FUZZ_CASES=N` changes the number of generated inputs).

use std::path::{Path, PathBuf};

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

fn run(target: &str, f: fn(&[u8]), seed: u64) {
    let seeds = corpus(target);
    for s in &seeds {
        f(s);
    }
    let mut rng = Rng::new(seed);
    for i in 0..cases() {
        let input = if i % 4 == 0 {
            let n = (rng.next_u64() % 512) as usize;
            (0..n).map(|_| (rng.next_u64() & 0xff) as u8).collect()
        } else {
            mutate(&mut rng, &seeds)
        };
        f(&input);
    }
}

#[test]
fn g2o_reader_survives_its_corpus_and_mutations() {
    run("g2o_reader", springs_fuzz::g2o_reader, 0x6720_6f31);
}

#[test]
fn solve_bytes_survives_its_corpus_and_mutations() {
    run("solve_bytes", springs_fuzz::solve_bytes, 0x736f_6c76);
}
