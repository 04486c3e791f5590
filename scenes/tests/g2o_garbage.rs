//! Random garbage never panics, and whatever reads back survives a round
//! trip. A tiny deterministic xorshift, no dependency.

mod common;

use common::{assert_same_graph, XorShift};
use springs_scenes::g2o;

const TOKENS: &[&str] = &[
    "VERTEX_SE2",
    "VERTEX2",
    "VERTEX_XY",
    "VERTEX_POINT_XY",
    "EDGE_SE2",
    "EDGE2",
    "EDGE_SE2_XY",
    "EDGE_SE2_POINT_XY",
    "EDGE_PRIOR_SE2",
    "FIX",
    "UNKNOWN",
    "0",
    "1",
    "2",
    "3",
    "18446744073709551615",
    "18446744073709551616",
    "-1",
    "0.5",
    "-0.0",
    "1e-300",
    "1e999",
    "inf",
    "NaN",
    "abc",
    "",
    " ",
    "\t",
    "#",
    "\r",
    "é",
    "\u{a0}",
    "+",
    "-",
    ".",
    "1e",
    "0x10",
];

fn random_line(rng: &mut XorShift) -> String {
    let mut line = String::new();
    for _ in 0..rng.below(16) {
        line.push_str(rng.pick::<&str>(TOKENS));
        if rng.below(4) != 0 {
            line.push(' ');
        }
    }
    line
}

fn check_no_panic_and_round_trip(text: &str) {
    let result = g2o::read(text);
    assert_eq!(g2o::read_from(text.as_bytes()), result);
    if let Ok(f) = result {
        assert_same_graph(&f, &g2o::read(&g2o::write_g2o(&f)).unwrap());
        if let Ok(toro) = g2o::write_toro(&f) {
            assert_same_graph(&f, &g2o::read(&toro).unwrap());
        }
    }
}

#[test]
fn token_soup_never_panics() {
    let mut rng = XorShift(0x1234_5678_9ABC_DEF1);
    let mut ok = 0;
    for _ in 0..20_000 {
        let lines = rng.below(8);
        let text: Vec<String> = (0..lines).map(|_| random_line(&mut rng)).collect();
        let text = text.join("\n");
        if g2o::read(&text).is_ok() {
            ok += 1;
        }
        check_no_panic_and_round_trip(&text);
    }
    // The soup is rich enough that some files are valid.
    assert!(ok > 0, "no random file parsed");
}

#[test]
fn random_bytes_never_panic() {
    let mut rng = XorShift(0xDEAD_BEEF_CAFE_F00D);
    for _ in 0..5_000 {
        let bytes: Vec<u8> = (0..rng.below(200)).map(|_| rng.next() as u8).collect();
        let from_stream = g2o::read_from(&bytes[..]);
        if let Ok(text) = std::str::from_utf8(&bytes) {
            check_no_panic_and_round_trip(text);
            // A stream only differs from a string on bytes after '#'.
            assert_eq!(from_stream, g2o::read(text));
        }
    }
}

#[test]
fn mutated_valid_files_never_panic() {
    let valid = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1.5 -2 0.25\nVERTEX_XY 7 3 4\n\
                 EDGE_SE2 0 1 1 0 0 100 0 0 100 0 1000\nEDGE_SE2_XY 1 7 1 1 10 0 10\n\
                 EDGE_PRIOR_SE2 0 0 0 0 1 0 0 1 0 1\nFIX 0\n";
    let alphabet = b" \t\n#.-+e0123456789XY_ESV";
    let mut rng = XorShift(42);
    for _ in 0..20_000 {
        let mut bytes = valid.as_bytes().to_vec();
        for _ in 0..=rng.below(4) {
            let at = rng.below(bytes.len());
            match rng.below(3) {
                0 => {
                    bytes.remove(at);
                }
                1 => bytes.insert(at, *rng.pick(alphabet)),
                _ => bytes[at] = *rng.pick(alphabet),
            }
        }
        let text = String::from_utf8(bytes).unwrap();
        check_no_panic_and_round_trip(&text);
    }
}
