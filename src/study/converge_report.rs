//! What a convergence study draws and writes for a reader: converge.png (each answer against
//! the spacing, and its error against the wall time) and report.html.

use super::converge::{Level, Study};
use crate::error::Result;
use crate::output::plot::{Plot, Series, PALETTE};
use std::path::Path;

impl Study {
    /// `out`/report.html: the levels, the extrapolation with its error, the picture.
    pub(super) fn page(&self, out: &Path) -> Result<()> {
        let mut r = crate::output::report::Report::new(&format!("ebweld converge: {}", self.case));
        r.paragraph(&format!(
            "{} levels, spacing ratio {:.4}; errors are those of the finest level (grid \
             convergence index).",
            self.levels.len(),
            self.ratio
        ));
        let mut rows = vec![vec![
            "answer".to_owned(),
            "extrapolated".to_owned(),
            "error of the finest level".to_owned(),
            "relative".to_owned(),
            "observed order".to_owned(),
        ]];
        for (k, e) in &self.extrapolated {
            rows.push(vec![
                k.clone(),
                format!("{:.6e}", e.value),
                format!("{:.3e}", e.error),
                format!("{:.1}%", e.relative_error * 100.0),
                e.order.map_or("-".into(), |o| format!("{o:.2}")),
            ]);
        }
        r.heading("Answers and their errors");
        r.table(&rows);
        r.heading("Levels");
        r.text_block(&self.table());
        r.picture(
            &out.join("converge.png"),
            "answers against dx and error against wall time",
        )?;
        r.write(&out.join("report.html"))
    }

    /// Two panels: every answer over its extrapolated value against dx, and every answer's
    /// relative difference from its extrapolation against the wall time of the level.
    pub(super) fn plot(&self, path: &Path) -> Result<()> {
        let mut by_dx = Vec::new();
        let mut by_cost = Vec::new();
        for (k, (key, e)) in self.extrapolated.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            let pts = |f: &dyn Fn(&Level, f64) -> (f64, f64)| -> Vec<(f64, f64)> {
                self.levels
                    .iter()
                    .filter_map(|l| l.answers.get(key).map(|&v| f(l, v)))
                    .collect()
            };
            let scale = if e.value != 0.0 { e.value } else { 1.0 };
            by_dx.push(Series {
                label: key.clone(),
                points: pts(&|l, v| (l.dx_m * 1e3, v / scale)),
                color,
                markers: true,
            });
            by_cost.push(Series {
                label: key.clone(),
                points: pts(&|l, v| (l.wall_time_s, ((v - e.value) / scale).abs())),
                color,
                markers: true,
            });
        }
        let left = Plot {
            title: "answers against spacing".into(),
            x_label: "dx (mm)".into(),
            y_label: "answer / extrapolated".into(),
            log_x: true,
            log_y: false,
            series: by_dx,
            width: 640,
            height: 480,
        }
        .draw()?;
        let right = Plot {
            title: "error against cost".into(),
            x_label: "wall time (s)".into(),
            y_label: "|answer - extrapolated| / extrapolated".into(),
            log_x: true,
            log_y: true,
            series: by_cost,
            width: 640,
            height: 480,
        }
        .draw()?;
        crate::output::canvas::Canvas::side_by_side(&left, &right).save(path)
    }
}
