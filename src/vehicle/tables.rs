//! Piecewise-linear time tables with jumps (the stand-in for the paper's Figs. 2 and 3).
//!
//! A table is a list of rows sorted by time. Between two rows the value is linear in time.
//! Two consecutive rows with the **same** time form a jump: the first row is the value
//! just before that time (the left limit), the second the value from that time on. At
//! most two rows may share a time (validated in [`super::VehicleParams::validate`]).
//!
//! ## Segment lookups
//!
//! The integrator always knows the start time `t_seg` of its current sub-step, and its
//! sub-steps never cross a breakpoint. Lookups therefore take the segment start:
//!
//! - the row index used is the **last** row `i` with `t_i <= t_seg` (right-continuous at
//!   `t_seg`, i.e. after any jump at `t_seg`);
//! - the linear formula of the table segment `[t_i, t_{i+1}]` is then applied at any `t` in
//!   `[t_seg, t_{i+1}]`. At the end of a sub-step that lands on a jump time, this gives the
//!   **left** value (the value before the jump), which is what an integrator stage
//!   evaluated at the end of the sub-step needs.
//!
//! Before the first row and after the last row a [`Outside::Hold`] table holds its
//! first / last value (mass properties); an [`Outside::Zero`] table is zero there (a stage's
//! thrust: zero before ignition and after its last row, see [`super::propulsion`]).

use serde::{Deserialize, Serialize};

/// One row of the mass-properties table (the paper's Fig. 2: m, x_cm, A, B against time).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassPoint {
    /// Time since lift-off \[s\].
    pub t_s: f64,
    /// Total vehicle mass \[kg\].
    pub mass_kg: f64,
    /// Centre of mass, distance from the nose (increasing aft) \[m\].
    pub x_cg_from_nose_m: f64,
    /// Roll moment of inertia A about body x [kg m^2].
    pub roll_inertia_kg_m2: f64,
    /// Transverse moment of inertia B = C about body y and z [kg m^2].
    pub transverse_inertia_kg_m2: f64,
}

/// One row of a stage's vacuum thrust table (the paper's Fig. 3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustPoint {
    /// Time since lift-off \[s\].
    pub t_s: f64,
    /// Vacuum thrust \[N\].
    pub thrust_vac_n: f64,
}

/// What a table returns outside its time span.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outside {
    /// Before the first row: the first value; after the last row: the last value.
    Hold,
    /// Zero before the first row and from the last row's time on.
    Zero,
}

/// Where a segment start time falls in a table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// Before the first row (`t_seg < t_0`), or the table is empty.
    Before,
    /// In the table segment `[t_i, t_{i+1}]` with `t_i <= t_seg < t_{i+1}` (so `t_i < t_{i+1}`).
    Inside(usize),
    /// At or after the last row's time (`t_seg >= t_{n-1}`).
    After,
}

/// Locate the segment start `t_seg` in the sorted row times (see the module docs).
pub fn locate(times: &[f64], t_seg: f64) -> Location {
    let n = times.len();
    if n == 0 || t_seg < times[0] {
        return Location::Before;
    }
    // Number of rows with t_i <= t_seg (at least 1 here); the last such row is i = k - 1.
    let k = times.partition_point(|&t| t <= t_seg);
    if k >= n {
        Location::After
    } else {
        Location::Inside(k - 1)
    }
}

/// A linear piece `value + slope (t - t_start_s)`, valid on `[t_start_s, t_end_s]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearPiece {
    /// Segment start time (the lookup time) \[s\].
    pub t_start_s: f64,
    /// Value at `t_start_s`.
    pub value: f64,
    /// Slope per second.
    pub slope: f64,
    /// The next table breakpoint after `t_start_s` (`f64::INFINITY` if none).
    pub t_end_s: f64,
}

impl LinearPiece {
    /// A constant piece starting at `t_start_s`.
    pub fn constant(t_start_s: f64, value: f64, t_end_s: f64) -> Self {
        Self { t_start_s, value, slope: 0.0, t_end_s }
    }

    /// The piece's linear formula at `t` (meant for `t` in `[t_start_s, t_end_s]`).
    pub fn at(&self, t_s: f64) -> f64 {
        self.value + self.slope * (t_s - self.t_start_s)
    }
}

/// The linear piece of the table `(times, values)` valid from the segment start `t_seg`.
///
/// `times` must be sorted (non-decreasing) and as long as `values`.
pub fn piece(times: &[f64], values: &[f64], t_seg: f64, outside: Outside) -> LinearPiece {
    debug_assert_eq!(times.len(), values.len());
    match locate(times, t_seg) {
        Location::Before => {
            let t_end = times.first().copied().unwrap_or(f64::INFINITY);
            let v = match (outside, values.first()) {
                (Outside::Hold, Some(&v)) => v,
                _ => 0.0,
            };
            LinearPiece::constant(t_seg, v, t_end)
        }
        Location::After => {
            let v = match (outside, values.last()) {
                (Outside::Hold, Some(&v)) => v,
                _ => 0.0,
            };
            LinearPiece::constant(t_seg, v, f64::INFINITY)
        }
        Location::Inside(i) => {
            let (t0, t1) = (times[i], times[i + 1]);
            let slope = (values[i + 1] - values[i]) / (t1 - t0);
            LinearPiece { t_start_s: t_seg, value: values[i] + slope * (t_seg - t0), slope, t_end_s: t1 }
        }
    }
}

/// Right-continuous value of the table at `t` (the value after any jump at `t`).
pub fn value_at(times: &[f64], values: &[f64], t_s: f64, outside: Outside) -> f64 {
    piece(times, values, t_s, outside).value
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: [f64; 6] = [0.0, 10.0, 10.0, 20.0, 30.0, 30.0];
    const V: [f64; 6] = [5.0, 7.0, 1.0, 3.0, 3.0, 0.5];

    #[test]
    fn locate_is_right_continuous_at_jumps() {
        assert_eq!(locate(&T, -1.0), Location::Before);
        assert_eq!(locate(&T, 0.0), Location::Inside(0));
        assert_eq!(locate(&T, 9.999), Location::Inside(0));
        assert_eq!(locate(&T, 10.0), Location::Inside(2));
        assert_eq!(locate(&T, 25.0), Location::Inside(3));
        assert_eq!(locate(&T, 30.0), Location::After);
        assert_eq!(locate(&[], 0.0), Location::Before);
    }

    #[test]
    fn piece_gives_left_value_at_end_and_right_value_at_start() {
        // Segment starting at 4 s: linear 5 -> 7 over [0, 10]; at its end (10 s) the LEFT value 7.
        let p = piece(&T, &V, 4.0, Outside::Hold);
        assert!((p.value - 5.8).abs() < 1e-12);
        assert!((p.slope - 0.2).abs() < 1e-12);
        assert_eq!(p.t_end_s, 10.0);
        assert!((p.at(10.0) - 7.0).abs() < 1e-12);
        // Segment starting at the jump: the value after the jump.
        let q = piece(&T, &V, 10.0, Outside::Hold);
        assert_eq!(q.value, 1.0);
        assert!((q.slope - 0.2).abs() < 1e-12);
        assert_eq!(q.t_end_s, 20.0);
        assert!((q.at(20.0) - 3.0).abs() < 1e-12);
        // Left value at the final jump, then the held last value.
        assert_eq!(piece(&T, &V, 25.0, Outside::Hold).at(30.0), 3.0);
        assert_eq!(value_at(&T, &V, 30.0, Outside::Hold), 0.5);
        assert_eq!(value_at(&T, &V, 99.0, Outside::Hold), 0.5);
        assert_eq!(value_at(&T, &V, -5.0, Outside::Hold), 5.0);
        let before = piece(&T, &V, -5.0, Outside::Hold);
        assert_eq!((before.slope, before.t_end_s), (0.0, 0.0));
    }

    #[test]
    fn zero_outside() {
        assert_eq!(value_at(&T, &V, -5.0, Outside::Zero), 0.0);
        assert_eq!(value_at(&T, &V, 30.0, Outside::Zero), 0.0);
        assert_eq!(value_at(&T, &V, 0.0, Outside::Zero), 5.0);
        // Approaching the end of the span from inside gives the last row's left value.
        assert_eq!(piece(&T, &V, 25.0, Outside::Zero).at(30.0), 3.0);
        assert_eq!(value_at(&[], &[], 1.0, Outside::Hold), 0.0);
    }
}
