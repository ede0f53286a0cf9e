//! What `ebweld bench` measured: a row per stage and size, the tables it prints, and how each
//! stage's cost per particle and per pair grows from its smallest size to its largest.

use serde::Serialize;

/// One measured row.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    pub what: String,
    pub particles: u64,
    /// neighbour pairs (directed) the stage visits
    pub pairs: u64,
    pub seconds: f64,
    pub particles_per_second: f64,
    pub pairs_per_second: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub adapter: String,
    pub rows: Vec<Row>,
    pub heat_accuracy: Vec<super::AccuracyRow>,
}

impl Report {
    pub fn push(&mut self, what: &str, particles: u64, pairs: u64, seconds: f64) {
        self.rows.push(Row {
            what: what.to_owned(),
            particles,
            pairs,
            seconds,
            particles_per_second: particles as f64 / seconds,
            pairs_per_second: pairs as f64 / seconds,
            note: None,
        });
    }

    pub fn table(&self) -> String {
        let mut s = format!("adapter: {}\n", self.adapter);
        s += &format!(
            "{:<34} {:>10} {:>12} {:>10} {:>12} {:>12}\n",
            "stage", "particles", "pairs", "ms", "particles/s", "pairs/s"
        );
        for r in &self.rows {
            s += &format!(
                "{:<34} {:>10} {:>12} {:>10.2} {:>12.3e} {:>12.3e}\n",
                r.what,
                r.particles,
                r.pairs,
                r.seconds * 1e3,
                r.particles_per_second,
                r.pairs_per_second
            );
            if let Some(n) = &r.note {
                s += &format!("    {n}\n");
            }
        }
        s
    }

    /// Per stage measured at more than one size: the cost per particle at the largest size
    /// against the smallest (1.0: the stage scales linearly; above: it slows per particle).
    pub fn scaling(&self) -> Vec<Scaling> {
        let mut out: Vec<Scaling> = Vec::new();
        for r in &self.rows {
            let per = r.seconds / r.particles as f64;
            let per_pair = (r.pairs > 0).then(|| r.seconds / r.pairs as f64);
            match out.iter_mut().find(|s| s.what == r.what) {
                Some(s) => {
                    if r.particles < s.smallest {
                        (s.smallest, s.smallest_seconds_per_particle) = (r.particles, per);
                        s.smallest_seconds_per_pair = per_pair;
                    }
                    if r.particles > s.largest {
                        (s.largest, s.largest_seconds_per_particle) = (r.particles, per);
                        s.largest_seconds_per_pair = per_pair;
                    }
                }
                None => out.push(Scaling {
                    what: r.what.clone(),
                    smallest: r.particles,
                    largest: r.particles,
                    smallest_seconds_per_particle: per,
                    largest_seconds_per_particle: per,
                    smallest_seconds_per_pair: per_pair,
                    largest_seconds_per_pair: per_pair,
                }),
            }
        }
        out.retain(|s| s.largest > s.smallest);
        out
    }

    /// [`Report::scaling`] as a table; empty when no stage ran at two sizes.
    pub fn scaling_table(&self) -> String {
        let rows = self.scaling();
        if rows.is_empty() {
            return String::new();
        }
        let mut s = format!(
            "cost at the largest size against the smallest (ratio 1: linear in the size):\n\
             {:<34} {:>10} {:>10} {:>12} {:>12} {:>12}\n",
            "stage", "smallest", "largest", "s/particle", "per particle", "per pair"
        );
        for r in rows {
            let per_pair = r
                .pair_ratio()
                .map_or("-".to_owned(), |x| format!("{x:.2}x"));
            s += &format!(
                "{:<34} {:>10} {:>10} {:>12.3e} {:>11.2}x {:>12}\n",
                r.what,
                r.smallest,
                r.largest,
                r.largest_seconds_per_particle,
                r.ratio(),
                per_pair
            );
        }
        s
    }
}

/// One stage's cost per particle at its smallest and largest measured size.
#[derive(Debug, Clone, Serialize)]
pub struct Scaling {
    pub what: String,
    pub smallest: u64,
    pub largest: u64,
    pub smallest_seconds_per_particle: f64,
    pub largest_seconds_per_particle: f64,
    /// per neighbour pair the stage visits (None for a stage without pairs)
    pub smallest_seconds_per_pair: Option<f64>,
    pub largest_seconds_per_pair: Option<f64>,
}

impl Scaling {
    /// Cost per particle at the largest size over that at the smallest.
    pub fn ratio(&self) -> f64 {
        self.largest_seconds_per_particle / self.smallest_seconds_per_particle
    }
    /// Cost per pair at the largest size over that at the smallest: the fair measure where the
    /// pairs per particle differ between the sizes (the dam break's walls and moving share).
    pub fn pair_ratio(&self) -> Option<f64> {
        Some(self.largest_seconds_per_pair? / self.smallest_seconds_per_pair?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaling_compares_the_largest_size_with_the_smallest_per_particle() {
        let mut r = Report {
            adapter: "test".into(),
            rows: Vec::new(),
            heat_accuracy: Vec::new(),
        };
        r.push("density", 1_000_000, 50_000_000, 0.5);
        r.push("density", 100_000, 4_000_000, 0.04);
        r.push("density", 10_000_000, 800_000_000, 6.0);
        r.push("only once", 100_000, 0, 1.0);
        let s = r.scaling();
        assert_eq!(s.len(), 1, "a stage measured once has no scaling");
        assert_eq!((s[0].smallest, s[0].largest), (100_000, 10_000_000));
        // 6.0 s / 1e7 against 0.04 s / 1e5.
        assert!((s[0].ratio() - 1.5).abs() < 1e-12, "{}", s[0].ratio());
        // 6.0 s / 8e8 pairs against 0.04 s / 4e6.
        assert!((s[0].pair_ratio().unwrap() - 0.75).abs() < 1e-12);
        let t = r.scaling_table();
        assert!(t.contains("1.50x") && t.contains("0.75x"), "{t}");
    }
}
