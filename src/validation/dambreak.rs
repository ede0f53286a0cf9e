//! The dam break of Martin and Moyce (1952): a water column of width a and height 2a released
//! onto a dry floor, in the plane (`domain.dimensions = 2`). Its surge front against the
//! experiment, used by the tests and the benchmark.

/// The case: column `a` wide and `2a` high at the left wall of a tank 5a long, `per_width`
/// particles across the column, for `end` seconds. The tank is 4a tall so that the run-up on
/// the far wall stays inside the domain in long runs.
pub fn case_text(a: f64, per_width: u32, end: f64, extra: &str) -> String {
    // free fall over the column's height: sqrt(2 g 2a)
    let v = (2.0 * 9.81 * 2.0 * a).sqrt();
    super::tank::case_text(
        &format!("dam break, column {a} m wide, {per_width} particles across"),
        a / per_width as f64,
        5.0 * a,
        4.0 * a,
        (a, 2.0 * a),
        end,
        &format!("[flow]\nexpected_velocity = {v}\n{extra}"),
    )
}

/// The experiment: (T = t sqrt(2 g / a), Z = x_front / a).
pub fn experiment(csv: &str) -> Vec<(f64, f64)> {
    csv.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('T'))
        .filter_map(|l| {
            let mut it = l.split(',').map(|v| v.trim().parse::<f64>());
            Some((it.next()?.ok()?, it.next()?.ok()?))
        })
        .collect()
}

/// The front: the largest x of any water particle (m).
pub fn front(snap: &crate::state::Snapshot) -> f64 {
    (0..snap.len())
        .filter(|&i| snap.body(i) == 0 && !snap.removed(i))
        .map(|i| snap.pos[i][0])
        .fold(f64::NEG_INFINITY, f64::max)
}
