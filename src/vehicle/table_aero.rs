//! Table aerodynamics (issue 17 item 4): the alternative to relation (10) that a vehicle
//! file chooses with `"aero_model": {"kind": "tables", ...}` (see [`AeroModelChoice`]).
//!
//! ## What a table model is
//!
//! Six coefficients, each a [`Coefficient`]: a constant, a 1-D table or a 2-D table on a
//! grid of breakpoints in one or two of the [`AeroInput`]s: angle of attack alpha, angle of
//! sideslip beta, the total angle of attack `alphaT = sqrt(alpha^2 + beta^2)` (all three in
//! **degrees**, as the NESC two-stage model `twostage_aero.dml` defines them) and Mach.
//! Between breakpoints the interpolation is DAVE-ML's linear one (multilinear on a 2-D
//! grid); beyond the first or last breakpoint the value is held (DAVE-ML's
//! `extrapolate="neither"`, the only kind the NESC models use).
//!
//! The three force coefficients are either
//! - **wind axes** ([`ForceCoefficients::Wind`]): drag `cd` along minus the air-relative
//!   velocity, side force `cy` along the wind y axis, lift `cl` along minus the wind z axis
//!   (the wind z axis lies in the body's x-z plane, perpendicular to the velocity); or
//! - **body axes** ([`ForceCoefficients::Body`]): `cx`, `cy`, `cz`.
//!
//! The moments `cl`, `cm`, `cn` (roll, pitch, yaw) are about a moment reference centre on
//! the body axis, one per stage configuration ([`MomentReference`]), transferred to the
//! centre of mass like relation (10)'s (`M_cg = M_ref + r x F`, `r` the reference centre
//! relative to the centre of mass). Scales: forces `q S`, roll and yaw moments `q S b`,
//! pitch moment `q S c` (DAVE-ML's `bspan` and `cbar`).
//!
//! ## Axes
//!
//! The coefficients are in the aeronautical (DAVE-ML, NESC) body axes: x towards the nose,
//! y to the right, z down, with `alpha = atan2(w, u)` and `beta = asin(v / V)` for the
//! air-relative velocity `(u, v, w)` in those axes. These are the plant's body axes (the
//! attitude relative to north-east-down, [`crate::plant::GeneralInitialState`]: (0, 0, 0) is
//! x north, z down), so forces and moments need no change of axes; but the plant's angles
//! of relation (21), velocity `V [c_a c_b, -s_a c_b, s_b]`, are another pair: the plant's
//! alpha is an angle in the body x-y plane, its beta the angle out of it (towards z). The
//! tables are evaluated at the aeronautical angles ([`aeronautical_angles`]):
//!
//! ```text
//! alpha_A = atan2(s_b, c_a c_b),   beta_A = asin(-s_a c_b)
//! ```
//!
//! (found by NESC Atmos_09: yaw 90 deg, velocity 45 deg above the horizon eastwards, is the
//! plant's beta = -45 deg, alpha = 0, and the aeronautical alpha = -45 deg, beta = 0).
//!
//! Wind to aeronautical body axes (the body-from-wind matrix, alpha then beta):
//!
//! ```text
//! X = -CD c_a c_b - CY c_a s_b + CL s_a
//! Y = -CD s_b     + CY c_b
//! Z = -CD s_a c_b - CY s_a s_b - CL c_a
//! ```
//!
//! Evaluation allocates nothing (the breakpoint search is a binary search on the stored
//! slices), so the right-hand side stays allocation-free.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::VehicleError;

/// Which aerodynamic model the vehicle flies.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum AeroModelChoice {
    /// Relation (10) with the coefficients of [`super::VehicleParams::aero`] (the default).
    #[default]
    Relation10,
    /// The table model; `VehicleParams::aero` is then not used by the loads.
    Tables(Box<TableAeroModel>),
}

impl AeroModelChoice {
    /// True for the default (serde leaves the key out of a vehicle file then).
    pub fn is_relation_10(&self) -> bool {
        matches!(self, AeroModelChoice::Relation10)
    }

    /// Checks the table model (nothing to check for relation (10), validated with `aero`).
    /// `stage_count` is the vehicle's number of stages. Paths start with `aero_model`.
    pub fn validate(&self, stage_count: usize) -> Result<(), VehicleError> {
        match self {
            AeroModelChoice::Relation10 => Ok(()),
            AeroModelChoice::Tables(t) => t.validate(stage_count),
        }
    }
}

/// The quantities a table is indexed by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AeroInput {
    /// Angle of attack alpha \[deg\].
    AlphaDeg,
    /// Angle of sideslip beta \[deg\].
    BetaDeg,
    /// Total angle of attack alphaT = sqrt(alpha^2 + beta^2) \[deg\].
    AlphaTotalDeg,
    /// Mach number \[-\].
    Mach,
}

/// The values of the [`AeroInput`]s at one evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroInputs {
    pub alpha_deg: f64,
    pub beta_deg: f64,
    pub mach: f64,
}

impl AeroInputs {
    /// From the aeronautical angle of attack and sideslip \[rad\] ([`aeronautical_angles`]) and Mach.
    pub fn new(alpha_rad: f64, beta_rad: f64, mach: f64) -> Self {
        AeroInputs { alpha_deg: alpha_rad.to_degrees(), beta_deg: beta_rad.to_degrees(), mach }
    }

    pub fn get(&self, input: AeroInput) -> f64 {
        match input {
            AeroInput::AlphaDeg => self.alpha_deg,
            AeroInput::BetaDeg => self.beta_deg,
            AeroInput::AlphaTotalDeg => self.alpha_deg.hypot(self.beta_deg),
            AeroInput::Mach => self.mach,
        }
    }
}

/// A 1-D table: `values[i]` at `breakpoints[i]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table1 {
    pub input: AeroInput,
    /// Strictly increasing, at least one.
    pub breakpoints: Vec<f64>,
    pub values: Vec<f64>,
}

/// A 2-D table: `values[i][j]` at `(breakpoints[0][i], breakpoints[1][j])` (DAVE-ML's
/// order: the first input varies slowest).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table2 {
    pub inputs: [AeroInput; 2],
    pub breakpoints: [Vec<f64>; 2],
    pub values: Vec<Vec<f64>>,
}

/// One coefficient: `{"constant": 0.1}`, `{"table1": {...}}` or `{"table2": {...}}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Coefficient {
    Constant(f64),
    Table1(Table1),
    Table2(Table2),
}

impl Default for Coefficient {
    fn default() -> Self {
        Coefficient::Constant(0.0)
    }
}

/// The interval `[i, i + 1]` of `bp` holding `x` and the weight of `i + 1`, clamped at
/// the ends (weight 0 at or below the first breakpoint, 1 at or above the last); a single
/// breakpoint gives `(0, 0, 0.0)`. NaN gives a NaN weight (so a NaN result).
#[inline]
pub fn bracket(bp: &[f64], x: f64) -> (usize, usize, f64) {
    let n = bp.len();
    if n < 2 || x <= bp[0] {
        return (0, 0, if x.is_nan() { f64::NAN } else { 0.0 });
    }
    if x >= bp[n - 1] {
        return (n - 1, n - 1, 0.0);
    }
    if x.is_nan() {
        return (0, 0, f64::NAN);
    }
    // First breakpoint above x: in 1..n-1 here.
    let hi = bp.partition_point(|&b| b <= x);
    let lo = hi - 1;
    (lo, hi, (x - bp[lo]) / (bp[hi] - bp[lo]))
}

impl Coefficient {
    /// The coefficient at `inputs` (linear interpolation, held beyond the ends).
    #[inline]
    pub fn evaluate(&self, inputs: &AeroInputs) -> f64 {
        match self {
            Coefficient::Constant(c) => *c,
            Coefficient::Table1(t) => {
                let (i, j, w) = bracket(&t.breakpoints, inputs.get(t.input));
                t.values[i] + w * (t.values[j] - t.values[i])
            }
            Coefficient::Table2(t) => {
                let (i0, i1, u) = bracket(&t.breakpoints[0], inputs.get(t.inputs[0]));
                let (j0, j1, w) = bracket(&t.breakpoints[1], inputs.get(t.inputs[1]));
                let v = &t.values;
                let a = v[i0][j0] + w * (v[i0][j1] - v[i0][j0]);
                let b = v[i1][j0] + w * (v[i1][j1] - v[i1][j0]);
                a + u * (b - a)
            }
        }
    }

    fn validate(&self, path: &str) -> Result<(), VehicleError> {
        match self {
            Coefficient::Constant(c) => finite_at(&format!("{path}.constant"), *c),
            Coefficient::Table1(t) => {
                let p = format!("{path}.table1");
                check_breakpoints(&format!("{p}.breakpoints"), &t.breakpoints)?;
                if t.values.len() != t.breakpoints.len() {
                    return Err(VehicleError::new(
                        format!("{p}.values"),
                        format!(
                            "length {} differs from the breakpoints' length {}",
                            t.values.len(),
                            t.breakpoints.len()
                        ),
                    ));
                }
                for (i, &v) in t.values.iter().enumerate() {
                    finite_at(&format!("{p}.values[{i}]"), v)?;
                }
                Ok(())
            }
            Coefficient::Table2(t) => {
                let p = format!("{path}.table2");
                if t.inputs[0] == t.inputs[1] {
                    return Err(VehicleError::new(format!("{p}.inputs"), "the two inputs must differ"));
                }
                for k in 0..2 {
                    check_breakpoints(&format!("{p}.breakpoints[{k}]"), &t.breakpoints[k])?;
                }
                if t.values.len() != t.breakpoints[0].len() {
                    return Err(VehicleError::new(
                        format!("{p}.values"),
                        format!(
                            "{} rows differ from the first breakpoints' length {}",
                            t.values.len(),
                            t.breakpoints[0].len()
                        ),
                    ));
                }
                for (i, row) in t.values.iter().enumerate() {
                    if row.len() != t.breakpoints[1].len() {
                        return Err(VehicleError::new(
                            format!("{p}.values[{i}]"),
                            format!(
                                "length {} differs from the second breakpoints' length {}",
                                row.len(),
                                t.breakpoints[1].len()
                            ),
                        ));
                    }
                    for (j, &v) in row.iter().enumerate() {
                        finite_at(&format!("{p}.values[{i}][{j}]"), v)?;
                    }
                }
                Ok(())
            }
        }
    }
}

fn finite_at(path: &str, v: f64) -> Result<(), VehicleError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(VehicleError::new(path, format!("must be finite (got {v:?})")))
    }
}

fn check_breakpoints(path: &str, bp: &[f64]) -> Result<(), VehicleError> {
    if bp.is_empty() {
        return Err(VehicleError::new(path, "must not be empty"));
    }
    for (i, &b) in bp.iter().enumerate() {
        finite_at(&format!("{path}[{i}]"), b)?;
        if i > 0 && b <= bp[i - 1] {
            return Err(VehicleError::new(
                format!("{path}[{i}]"),
                format!("breakpoints must increase strictly ({b:?} after {:?})", bp[i - 1]),
            ));
        }
    }
    Ok(())
}

/// The force coefficients and the axes they are in.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ForceCoefficients {
    /// Drag and lift in wind axes, the side force in the axes `cy_axes` says (wind axes by
    /// default; AIAA S-119's `aeroBodyForceCoefficient_Y`, which the NESC models give beside
    /// `totalCoefficientOfLift` and `totalCoefficientOfDrag`, is a body-axis one). A missing
    /// coefficient is zero.
    Wind {
        #[serde(default)]
        cd: Coefficient,
        #[serde(default)]
        cy: Coefficient,
        #[serde(default)]
        cl: Coefficient,
        #[serde(default)]
        cy_axes: SideForceAxes,
    },
    /// Aeronautical body axes (x nose, y right, z down; a missing one is zero).
    Body {
        #[serde(default)]
        cx: Coefficient,
        #[serde(default)]
        cy: Coefficient,
        #[serde(default)]
        cz: Coefficient,
    },
}

/// The axes of a [`ForceCoefficients::Wind`] side force.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SideForceAxes {
    /// Along the wind y axis.
    #[default]
    Wind,
    /// Along the body y axis (to the right).
    Body,
}

/// Rolling, pitching and yawing moment coefficients about the moment reference centre,
/// aeronautical body axes (a missing one is zero).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MomentCoefficients {
    #[serde(default)]
    pub cl: Coefficient,
    #[serde(default)]
    pub cm: Coefficient,
    #[serde(default)]
    pub cn: Coefficient,
}

/// The moment reference centre from a stage on: valid while the vehicle is on stage
/// `from_stage` (1-based, [`super::VehicleParams::stage_number`]) or a later one, until the
/// next entry's.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MomentReference {
    pub from_stage: u32,
    /// Distance from the nose along the body axis \[m\] (increasing aft).
    pub x_from_nose_m: f64,
}

/// The table model (see the module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableAeroModel {
    /// Reference area S \[m^2\].
    pub reference_area_m2: f64,
    /// Longitudinal reference length c (pitch moment) \[m\].
    pub reference_length_m: f64,
    /// Lateral reference length b (roll and yaw moments) \[m\].
    pub reference_span_m: f64,
    /// Moment reference centres, `from_stage` strictly increasing from 1.
    pub moment_reference: Vec<MomentReference>,
    pub forces: ForceCoefficients,
    #[serde(default)]
    pub moments: MomentCoefficients,
}

/// The aeronautical angle of attack and sideslip \[rad\] of the plant's alpha and beta
/// (relation (21)): `(atan2(s_b, c_a c_b), asin(-s_a c_b))`.
#[inline]
pub fn aeronautical_angles(alpha_rad: f64, beta_rad: f64) -> (f64, f64) {
    let (s_a, c_a) = alpha_rad.sin_cos();
    let (s_b, c_b) = beta_rad.sin_cos();
    (s_b.atan2(c_a * c_b), (-s_a * c_b).clamp(-1.0, 1.0).asin())
}

/// Wind-axis coefficients (CD, CY, CL) as aeronautical body-axis ones (CX, CY, CZ).
#[inline]
pub fn wind_to_body_coefficients(cd: f64, cy: f64, cl: f64, alpha_rad: f64, beta_rad: f64) -> Vector3<f64> {
    let (s_a, c_a) = alpha_rad.sin_cos();
    let (s_b, c_b) = beta_rad.sin_cos();
    Vector3::new(
        -cd * c_a * c_b - cy * c_a * s_b + cl * s_a,
        -cd * s_b + cy * c_b,
        -cd * s_a * c_b - cy * s_a * s_b - cl * c_a,
    )
}

impl TableAeroModel {
    /// The moment reference centre on stage `stage` (1-based) [m from the nose].
    pub fn moment_reference_from_nose_m(&self, stage: u32) -> f64 {
        let mut x = self.moment_reference[0].x_from_nose_m;
        for r in &self.moment_reference {
            if r.from_stage <= stage {
                x = r.x_from_nose_m;
            }
        }
        x
    }

    /// Force and moment coefficients in body axes at the aeronautical angle of attack and
    /// sideslip \[rad\] ([`aeronautical_angles`]) and Mach.
    pub fn body_coefficients(&self, alpha_rad: f64, beta_rad: f64, mach: f64) -> (Vector3<f64>, Vector3<f64>) {
        let inputs = AeroInputs::new(alpha_rad, beta_rad, mach);
        let force = match &self.forces {
            ForceCoefficients::Wind { cd, cy, cl, cy_axes: SideForceAxes::Wind } => wind_to_body_coefficients(
                cd.evaluate(&inputs),
                cy.evaluate(&inputs),
                cl.evaluate(&inputs),
                alpha_rad,
                beta_rad,
            ),
            ForceCoefficients::Wind { cd, cy, cl, cy_axes: SideForceAxes::Body } => {
                wind_to_body_coefficients(cd.evaluate(&inputs), 0.0, cl.evaluate(&inputs), alpha_rad, beta_rad)
                    + Vector3::new(0.0, cy.evaluate(&inputs), 0.0)
            }
            ForceCoefficients::Body { cx, cy, cz } => {
                Vector3::new(cx.evaluate(&inputs), cy.evaluate(&inputs), cz.evaluate(&inputs))
            }
        };
        let m = &self.moments;
        (force, Vector3::new(m.cl.evaluate(&inputs), m.cm.evaluate(&inputs), m.cn.evaluate(&inputs)))
    }

    /// Aerodynamic force \[N\] and moment about the centre of mass \[N m\] in body axes, at the
    /// plant's alpha and beta of relation (21) \[rad\], Mach, dynamic pressure `q_pa`, on stage
    /// `stage` with the centre of mass `x_cg_from_nose_m` from the nose.
    pub fn loads_about_cg(
        &self,
        alpha_rad: f64,
        beta_rad: f64,
        mach: f64,
        q_pa: f64,
        stage: u32,
        x_cg_from_nose_m: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let (alpha_a, beta_a) = aeronautical_angles(alpha_rad, beta_rad);
        let (cf, cm) = self.body_coefficients(alpha_a, beta_a, mach);
        let qs = q_pa * self.reference_area_m2;
        let force = cf * qs;
        let (b, c) = (self.reference_span_m, self.reference_length_m);
        let moment_ref = Vector3::new(cm.x * qs * b, cm.y * qs * c, cm.z * qs * b);
        // r: the reference centre relative to the centre of mass, body x (towards the nose).
        let r = Vector3::new(x_cg_from_nose_m - self.moment_reference_from_nose_m(stage), 0.0, 0.0);
        (force, moment_ref + r.cross(&force))
    }

    /// Checks every field; the error's path starts with `aero_model`.
    pub fn validate(&self, stage_count: usize) -> Result<(), VehicleError> {
        let p = "aero_model";
        for (name, v) in [
            ("reference_area_m2", self.reference_area_m2),
            ("reference_length_m", self.reference_length_m),
            ("reference_span_m", self.reference_span_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(VehicleError::new(
                    format!("{p}.{name}"),
                    format!("must be finite and positive (got {v:?})"),
                ));
            }
        }
        if self.moment_reference.is_empty() {
            return Err(VehicleError::new(format!("{p}.moment_reference"), "must not be empty"));
        }
        for (i, r) in self.moment_reference.iter().enumerate() {
            let q = format!("{p}.moment_reference[{i}]");
            if i == 0 && r.from_stage != 1 {
                return Err(VehicleError::new(
                    format!("{q}.from_stage"),
                    format!("the first entry must be from stage 1 (got {})", r.from_stage),
                ));
            }
            if i > 0 && r.from_stage <= self.moment_reference[i - 1].from_stage {
                return Err(VehicleError::new(format!("{q}.from_stage"), "must increase strictly"));
            }
            if r.from_stage as usize > stage_count.max(1) {
                return Err(VehicleError::new(
                    format!("{q}.from_stage"),
                    format!("stage {} does not exist (the vehicle has {stage_count})", r.from_stage),
                ));
            }
            finite_at(&format!("{q}.x_from_nose_m"), r.x_from_nose_m)?;
        }
        match &self.forces {
            ForceCoefficients::Wind { cd, cy, cl, .. } => {
                cd.validate(&format!("{p}.forces.wind.cd"))?;
                cy.validate(&format!("{p}.forces.wind.cy"))?;
                cl.validate(&format!("{p}.forces.wind.cl"))?;
            }
            ForceCoefficients::Body { cx, cy, cz } => {
                cx.validate(&format!("{p}.forces.body.cx"))?;
                cy.validate(&format!("{p}.forces.body.cy"))?;
                cz.validate(&format!("{p}.forces.body.cz"))?;
            }
        }
        let m = &self.moments;
        m.cl.validate(&format!("{p}.moments.cl"))?;
        m.cm.validate(&format!("{p}.moments.cm"))?;
        m.cn.validate(&format!("{p}.moments.cn"))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    /// values[i][j] = 10 i + j on Mach (0.5, 1, 2) x alpha (-10, 0, 10) deg.
    fn grid() -> Coefficient {
        Coefficient::Table2(Table2 {
            inputs: [AeroInput::Mach, AeroInput::AlphaDeg],
            breakpoints: [vec![0.5, 1.0, 2.0], vec![-10.0, 0.0, 10.0]],
            values: vec![vec![0.0, 1.0, 2.0], vec![10.0, 11.0, 12.0], vec![20.0, 21.0, 22.0]],
        })
    }

    fn at(mach: f64, alpha_deg: f64) -> AeroInputs {
        AeroInputs { alpha_deg, beta_deg: 0.0, mach }
    }

    #[test]
    fn a_2d_table_is_bilinear_and_holds_its_ends() {
        let c = grid();
        // Corners and breakpoints: the table's values.
        assert_eq!(c.evaluate(&at(0.5, -10.0)), 0.0);
        assert_eq!(c.evaluate(&at(2.0, 10.0)), 22.0);
        assert_eq!(c.evaluate(&at(1.0, 0.0)), 11.0);
        // On an edge (Mach 0.5) between alpha breakpoints: linear, 0 + 0.25.
        assert!(close(c.evaluate(&at(0.5, -7.5)), 0.25, 1e-15));
        // Middle of a cell: the mean of its corners ((10 + 11 + 20 + 21) / 4 = 15.5).
        assert!(close(c.evaluate(&at(1.5, -5.0)), 15.5, 1e-14));
        // Off-centre in a cell: Mach 0.75 (u = 0.5), alpha 2.5 (w = 0.25): 5 + 1.25.
        assert!(close(c.evaluate(&at(0.75, 2.5)), 6.25, 1e-14));
        // Beyond the ends: held (DAVE-ML extrapolate="neither").
        assert_eq!(c.evaluate(&at(0.1, -30.0)), 0.0);
        assert_eq!(c.evaluate(&at(5.0, 45.0)), 22.0);
        assert!(close(c.evaluate(&at(5.0, 5.0)), 21.5, 1e-14));
        assert!(close(c.evaluate(&at(0.0, 5.0)), 1.5, 1e-14));
        assert!(c.evaluate(&at(f64::NAN, 0.0)).is_nan());
    }

    #[test]
    fn a_1d_table_in_the_total_angle_of_attack() {
        let c = Coefficient::Table1(Table1 {
            input: AeroInput::AlphaTotalDeg,
            breakpoints: vec![0.0, 10.0],
            values: vec![0.2, 0.4],
        });
        // alphaT = hypot(3, 4) = 5 deg: halfway.
        let x = AeroInputs { alpha_deg: 3.0, beta_deg: -4.0, mach: 1.0 };
        assert!(close(c.evaluate(&x), 0.3, 1e-15));
        assert_eq!(c.evaluate(&AeroInputs { alpha_deg: 30.0, beta_deg: 0.0, mach: 1.0 }), 0.4);
        let single = Coefficient::Table1(Table1 { input: AeroInput::Mach, breakpoints: vec![1.0], values: vec![0.7] });
        assert_eq!(single.evaluate(&x), 0.7);
        assert_eq!(single.evaluate(&AeroInputs { mach: 3.0, ..x }), 0.7);
    }

    #[test]
    fn wind_to_body_axes_at_known_angles() {
        let d = 90f64.to_radians();
        // alpha = beta = 0: X = -CD, Y = CY, Z = -CL.
        let f = wind_to_body_coefficients(0.3, 0.2, 0.5, 0.0, 0.0);
        assert_eq!(f, Vector3::new(-0.3, 0.2, -0.5));
        // alpha = 90 deg (the air comes from below, w > 0): drag along -z, lift along +x.
        let f = wind_to_body_coefficients(0.3, 0.0, 0.5, d, 0.0);
        assert!((f - Vector3::new(0.5, 0.0, -0.3)).norm() < 1e-15);
        // beta = 90 deg (the air comes from the right): drag along -y, side force along -x.
        let f = wind_to_body_coefficients(0.3, 0.2, 0.0, 0.0, d);
        assert!((f - Vector3::new(-0.2, -0.3, 0.0)).norm() < 1e-15);
        // At any angles the drag alone is along minus the velocity (c_a c_b, s_b, s_a c_b)
        // and the three wind axes stay orthonormal (the force's norm is the coefficients').
        for &(a, b) in &[(0.3, -0.2), (-1.2, 0.7), (2.5, 1.1)] {
            let (sa, ca) = f64::sin_cos(a);
            let (sb, cb) = f64::sin_cos(b);
            let v_hat = Vector3::new(ca * cb, sb, sa * cb);
            assert!((wind_to_body_coefficients(1.0, 0.0, 0.0, a, b) + v_hat).norm() < 1e-15);
            let f = wind_to_body_coefficients(0.3, 0.2, 0.5, a, b);
            assert!(close(f.norm(), (0.09f64 + 0.04 + 0.25).sqrt(), 1e-15));
            // Lift is perpendicular to the velocity and to body y.
            let lift = wind_to_body_coefficients(0.0, 0.0, 1.0, a, b);
            assert!(lift.dot(&v_hat).abs() < 1e-15 && lift.y == 0.0);
        }
    }

    #[test]
    fn a_body_axis_side_force_beside_wind_axis_lift_and_drag() {
        let mut m = sphere(0.3);
        let ForceCoefficients::Wind { cy, cl, cy_axes, .. } = &mut m.forces else { unreachable!() };
        *cy = Coefficient::Constant(0.2);
        *cl = Coefficient::Constant(0.5);
        *cy_axes = SideForceAxes::Body;
        for &(a, b) in &[(0.0, 0.0), (0.3, -0.2), (-1.2, 0.7)] {
            let (f, _) = m.body_coefficients(a, b, 1.0);
            let expected = wind_to_body_coefficients(0.3, 0.0, 0.5, a, b) + Vector3::new(0.0, 0.2, 0.0);
            assert!((f - expected).norm() < 1e-15);
        }
        // At beta = 90 deg a body side force is along body y (a wind one would be along -x),
        // beside the drag along -y and the lift along -z.
        let (f, _) = m.body_coefficients(0.0, 90f64.to_radians(), 1.0);
        assert!((f - Vector3::new(0.0, -0.3 + 0.2, -0.5)).norm() < 1e-15, "{f}");
    }

    fn sphere(cd: f64) -> TableAeroModel {
        TableAeroModel {
            reference_area_m2: 0.018_241_47,
            reference_length_m: 0.1524,
            reference_span_m: 0.1524,
            moment_reference: vec![MomentReference { from_stage: 1, x_from_nose_m: 0.0 }],
            forces: ForceCoefficients::Wind {
                cd: Coefficient::Constant(cd),
                cy: Coefficient::default(),
                cl: Coefficient::default(),
                cy_axes: SideForceAxes::Wind,
            },
            moments: MomentCoefficients::default(),
        }
    }

    /// A vehicle with a table model: its JSON keeps the model (the default relation (10)
    /// is left out of the file, a table model not), and the vehicle's validation checks it.
    #[test]
    fn a_vehicle_keeps_and_validates_its_table_model() {
        use crate::vehicle::VehicleParams;
        let v =
            VehicleParams { aero_model: AeroModelChoice::Tables(Box::new(sphere(0.1))), ..VehicleParams::reference() };
        assert!(!v.aero_model.is_relation_10() && AeroModelChoice::Relation10.is_relation_10());
        assert_eq!(v.validate(), Ok(()));
        let text = v.to_json_pretty();
        assert!(text.contains("\"aero_model\""), "{text}");
        assert_eq!(VehicleParams::from_json_str(&text).unwrap(), v);
        let mut broken = sphere(0.1);
        broken.reference_area_m2 = -1.0;
        let bad = VehicleParams { aero_model: AeroModelChoice::Tables(Box::new(broken)), ..v };
        let e = bad.validate().unwrap_err();
        assert!(e.path.starts_with("aero_model"), "{e}");
    }

    /// The moment reference centres' stages must increase strictly, entry by entry.
    #[test]
    fn the_moment_reference_stages_must_increase_strictly() {
        let with_stages = |stages: &[u32]| {
            let mut m = sphere(0.1);
            m.moment_reference =
                stages.iter().map(|&from_stage| MomentReference { from_stage, x_from_nose_m: 1.0 }).collect();
            m.validate(3)
        };
        assert_eq!(with_stages(&[1, 2, 3]), Ok(()));
        for (stages, bad) in [(&[1, 1][..], 1), (&[1, 3, 2][..], 2)] {
            let e = with_stages(stages).unwrap_err();
            assert!(e.path.ends_with(&format!("moment_reference[{bad}].from_stage")), "{e}");
            assert_eq!(e.reason, "must increase strictly");
        }
    }

    #[test]
    fn the_force_on_a_sphere_is_its_drag_against_the_air_relative_velocity() {
        let m = sphere(0.1);
        let (rho, speed) = (1.2, 400.0);
        let q = 0.5 * rho * speed * speed;
        for &(a, b) in &[(0.0, 0.0), (0.4, 0.0), (0.0, -0.3), (1.0, 0.5), (3.0, -1.2)] {
            let (f, moment) = m.loads_about_cg(a, b, 1.2, q, 1, 0.0);
            // The plant's velocity direction (relation (21)).
            let (sa, ca) = f64::sin_cos(a);
            let (sb, cb) = f64::sin_cos(b);
            let v_hat = Vector3::new(ca * cb, -sa * cb, sb);
            let expected = -v_hat * (0.5 * rho * speed * speed * m.reference_area_m2 * 0.1);
            assert!((f - expected).norm() <= 1e-12 * expected.norm(), "{f} against {expected}");
            assert_eq!(moment, Vector3::zeros());
        }
    }

    #[test]
    fn moments_about_the_reference_centre_and_their_transfer_to_the_centre_of_mass() {
        // Body-axis normal force CZ = -1 (along -z, "up") at a reference centre 1 m ahead of
        // the centre of mass, plus Cl = 0.1, Cm = 0.5 and Cn = 0.25.
        let mut m = sphere(0.0);
        m.forces = ForceCoefficients::Body {
            cx: Coefficient::default(),
            cy: Coefficient::default(),
            cz: Coefficient::Constant(-1.0),
        };
        m.moments = MomentCoefficients {
            cl: Coefficient::Constant(0.1),
            cm: Coefficient::Constant(0.5),
            cn: Coefficient::Constant(0.25),
        };
        m.reference_length_m = 2.0;
        m.reference_span_m = 4.0;
        m.moment_reference = vec![
            MomentReference { from_stage: 1, x_from_nose_m: 3.0 },
            MomentReference { from_stage: 2, x_from_nose_m: 1.0 },
        ];
        let (q, s) = (100.0, m.reference_area_m2);
        let (f, moment) = m.loads_about_cg(0.0, 0.0, 0.5, q, 1, 4.0);
        assert!((f - Vector3::new(0.0, 0.0, -q * s)).norm() < 1e-12);
        // (L, M, N) = q S (b 0.1, c 0.5, b 0.25) = q S (0.4, 1, 1); the force -z at
        // r = +1 m along x adds r x F = (0, q S, 0): a nose-up pitch moment.
        let expected = Vector3::new(0.4, 1.0 + 1.0, 1.0) * (q * s);
        assert!((moment - expected).norm() < 1e-12, "{moment} against {expected}");
        // On stage 2 (and after) the reference centre is 1 m from the nose: r = 3 m.
        assert_eq!(m.moment_reference_from_nose_m(2), 1.0);
        assert_eq!(m.moment_reference_from_nose_m(3), 1.0);
        let (_, moment2) = m.loads_about_cg(0.0, 0.0, 0.5, q, 2, 4.0);
        assert!((moment2 - Vector3::new(0.4, 1.0 + 3.0, 1.0) * (q * s)).norm() < 1e-12);
    }

    #[test]
    fn the_plants_angles_as_aeronautical_ones() {
        // The velocity direction of relation (21) and of the aeronautical angles agree.
        for &(a, b) in &[(0.0, 0.0), (0.3, 0.0), (0.0, -0.785), (0.7, 0.4), (-2.8, 1.1), (3.0, -0.2)] {
            let (aa, ba) = aeronautical_angles(a, b);
            let plant = Vector3::new(f64::cos(a) * f64::cos(b), -f64::sin(a) * f64::cos(b), f64::sin(b));
            let aero = Vector3::new(aa.cos() * ba.cos(), ba.sin(), aa.sin() * ba.cos());
            assert!((plant - aero).norm() < 1e-15, "{a} {b}: {plant} {aero}");
        }
        // Atmos_09's start: the plant's beta = -45 deg (w < 0, climbing) is alpha_A = -45 deg.
        let (aa, ba) = aeronautical_angles(0.0, -45f64.to_radians());
        assert!((aa.to_degrees() + 45.0).abs() < 1e-13 && ba.abs() < 1e-16);
        // A plant alpha of 30 deg (v < 0: the air from the left) is beta_A = -30 deg.
        let (aa, ba) = aeronautical_angles(30f64.to_radians(), 0.0);
        assert!(aa == 0.0 && (ba.to_degrees() + 30.0).abs() < 1e-13);
    }

    #[test]
    fn validation_names_the_bad_field() {
        let err = |m: &TableAeroModel| m.validate(2).unwrap_err().path;
        let mut m = sphere(0.1);
        assert!(m.validate(1).is_ok());
        m.forces = ForceCoefficients::Wind {
            cd: grid(),
            cy: Coefficient::Constant(f64::NAN),
            cl: Coefficient::default(),
            cy_axes: SideForceAxes::Body,
        };
        assert_eq!(err(&m), "aero_model.forces.wind.cy.constant");
        let mut t = match grid() {
            Coefficient::Table2(t) => t,
            _ => unreachable!(),
        };
        t.breakpoints[1][2] = 0.0;
        m.forces = ForceCoefficients::Body {
            cx: Coefficient::Table2(t.clone()),
            cy: Coefficient::default(),
            cz: Coefficient::default(),
        };
        assert_eq!(err(&m), "aero_model.forces.body.cx.table2.breakpoints[1][2]");
        t.breakpoints[1][2] = 10.0;
        t.values[1].pop();
        m.forces = ForceCoefficients::Body {
            cx: Coefficient::Table2(t.clone()),
            cy: Coefficient::default(),
            cz: Coefficient::default(),
        };
        assert_eq!(err(&m), "aero_model.forces.body.cx.table2.values[1]");
        t.values.pop();
        m.forces = ForceCoefficients::Body {
            cx: Coefficient::Table2(t),
            cy: Coefficient::default(),
            cz: Coefficient::default(),
        };
        assert_eq!(err(&m), "aero_model.forces.body.cx.table2.values");
        let mut m = sphere(0.1);
        m.moments.cm =
            Coefficient::Table1(Table1 { input: AeroInput::AlphaDeg, breakpoints: vec![0.0, 1.0], values: vec![0.0] });
        assert_eq!(err(&m), "aero_model.moments.cm.table1.values");
        m.moments.cm = Coefficient::Table1(Table1 { input: AeroInput::AlphaDeg, breakpoints: vec![], values: vec![] });
        assert_eq!(err(&m), "aero_model.moments.cm.table1.breakpoints");
        let mut m = sphere(0.1);
        m.reference_span_m = 0.0;
        assert_eq!(err(&m), "aero_model.reference_span_m");
        let mut m = sphere(0.1);
        m.moment_reference[0].from_stage = 2;
        assert_eq!(err(&m), "aero_model.moment_reference[0].from_stage");
        m.moment_reference = vec![
            MomentReference { from_stage: 1, x_from_nose_m: 0.0 },
            MomentReference { from_stage: 3, x_from_nose_m: 0.0 },
        ];
        assert_eq!(err(&m), "aero_model.moment_reference[1].from_stage");
        m.moment_reference.clear();
        assert_eq!(err(&m), "aero_model.moment_reference");
    }

    #[test]
    fn the_json_form() {
        let json = r#"{"kind": "tables", "reference_area_m2": 7.0, "reference_length_m": 3.0, "reference_span_m": 3.0,
            "moment_reference": [{"from_stage": 1, "x_from_nose_m": 20.0}],
            "forces": {"wind": {"cd": {"table1": {"input": "alpha_total_deg", "breakpoints": [0, 10], "values": [0.2, 0.4]}},
                                "cl": {"constant": 0.0}}},
            "moments": {"cm": {"table2": {"inputs": ["mach", "alpha_deg"], "breakpoints": [[0.5, 2], [-10, 10]], "values": [[1, 2], [3, 4]]}}}}"#;
        let m: AeroModelChoice = serde_json::from_str(json).unwrap();
        m.validate(1).unwrap();
        let back: AeroModelChoice = serde_json::from_str(&serde_json::to_string(&m).unwrap()).unwrap();
        assert_eq!(back, m);
        let AeroModelChoice::Tables(t) = &m else { panic!("tables") };
        assert!(
            matches!(t.forces, ForceCoefficients::Wind { cy: Coefficient::Constant(c), cy_axes: SideForceAxes::Wind, .. } if c == 0.0)
        );
        let r: AeroModelChoice = serde_json::from_str(r#"{"kind": "relation10"}"#).unwrap();
        assert!(r.is_relation_10());
        let unknown = serde_json::from_str::<AeroModelChoice>(&json.replace("\"cl\"", "\"lift\"")).unwrap_err();
        assert!(unknown.to_string().contains("lift"), "{unknown}");
    }
}
