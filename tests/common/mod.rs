//! Helpers shared by the integration tests.
#![allow(dead_code)]

use ebweld::gpu::Gpu;

/// The test adapter. No adapter is a failure, never a skip: CI must run every GPU test.
pub fn gpu() -> Gpu {
    match Gpu::open(None) {
        Ok(g) => {
            eprintln!("adapter: {}", g.describe());
            g
        }
        Err(e) => panic!("GPU tests need an adapter and found none: {e}"),
    }
}

/// A small deterministic random generator (SplitMix64), so tests need no extra crates.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}
