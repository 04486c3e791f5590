//! Helpers shared by the g2o tests.
#![allow(dead_code)]

use springs_scenes::g2o::PoseGraphFile;

/// Bit-exact equality of the graph data (poses, points, edges, fixed ids).
/// `{:?}` prints every `f64` in shortest round-trip form, so equal strings
/// mean equal bits — including the sign of zero, which `==` ignores.
pub fn assert_same_graph(a: &PoseGraphFile, b: &PoseGraphFile) {
    assert_eq!(format!("{:?}", a.poses), format!("{:?}", b.poses));
    assert_eq!(format!("{:?}", a.points), format!("{:?}", b.points));
    assert_eq!(format!("{:?}", a.edges), format!("{:?}", b.edges));
    assert_eq!(a.fixed, b.fixed);
}

/// A tiny deterministic xorshift64* generator (no dependency).
pub struct XorShift(pub u64);

impl XorShift {
    pub fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform-ish in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    /// Any f64 bit pattern.
    pub fn any_f64(&mut self) -> f64 {
        f64::from_bits(self.next())
    }
}

/// A benchmark graph the repository carries in `tests/datasets/` (with its
/// provenance in the README there). A missing file fails the test.
pub fn dataset(name: &str) -> std::path::PathBuf {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/datasets")
        .join(name);
    assert!(
        path.is_file(),
        "{} is missing: the repository carries it (tests/datasets/README.md)",
        path.display()
    );
    path
}
