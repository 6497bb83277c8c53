//! The texts the runner prints and `summary.json`: a flat, stable shape (the key order of
//! the structs below) that tests/python/test_main_job.py and campaign/lib.py's rust engine
//! read; serde_json writes it, and a non-finite number is `null`.

use std::fmt::Write as _;

use microlauncher::guidance::Phase;
use microlauncher::mission::Sample;
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

use crate::fmu::{status_name, LogLine, Value};
use crate::master::{Extremes, RunResult, StopReason};

/// The outputs whose final values `summary.json` always reports (`final_outputs`): the
/// orbit and masses of campaign/lib.py's ORBIT list.
pub const FINAL_OUTPUTS: [&str; 7] = [
    "orbit.perigee_altitude",
    "orbit.apogee_altitude",
    "orbit.inclination",
    "orbit.eccentricity",
    "orbit.semi_major_axis",
    "propellant_remaining",
    "mass",
];

/// The altitude extremes over the coast after the end of mission, as printed.
pub fn extremes_text(r: &RunResult) -> String {
    let mut out = String::new();
    match &r.extremes {
        Some(e) => {
            let _ = writeln!(out, "Altitude over the coast after cut-off (t = {:.2} .. {:.2} s, {:.1} s)", e.from_s, e.to_s, e.to_s - e.from_s);
            let _ = writeln!(out, "  minimum altitude  {:10.3} km at t = {:.2} s", e.min_altitude_m / 1e3, e.min_time_s);
            let _ = writeln!(out, "  maximum altitude  {:10.3} km at t = {:.2} s", e.max_altitude_m / 1e3, e.max_time_s);
            let _ = writeln!(out, "  mean (min+max)/2  {:10.3} km", e.mean_m() / 1e3);
            let _ = writeln!(out, "  spread max-min    {:10.3} km", e.spread_m() / 1e3);
        }
        None => {
            let _ = writeln!(out, "No end of mission (phase 8) reached: no altitude extremes after cut-off");
        }
    }
    out
}

/// What the run asked for, for the record.
pub struct RunInfo<'a> {
    pub step_s: f64,
    /// [`crate::master::Coupling::name`].
    pub coupling: &'a str,
    pub stop_s: f64,
    pub coast_s: f64,
    pub sets: &'a [(String, String)],
    pub plant_fmu: &'a str,
    pub controller_fmu: &'a str,
    /// The final value of each reported output (`None`: could not be read).
    pub final_outputs: &'a [(String, Option<Value>)],
}


/// `(name, value)` pairs written as one JSON object in their order (duplicates included,
/// as given: `--set` repeated writes each).
struct Pairs<'a, V>(&'a [(String, V)]);

impl<V: Serialize> Serialize for Pairs<'_, V> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

/// A final output's value as its own JSON type (a Real as a number, `null` if not finite).
impl Serialize for Value {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Value::Real(x) => s.serialize_f64(*x),
            Value::Integer(i) => s.serialize_i32(*i),
            Value::Boolean(b) => s.serialize_bool(*b),
            Value::String(t) => s.serialize_str(t),
        }
    }
}

#[derive(Serialize)]
struct Fmus<'a> {
    plant: &'a str,
    controller: &'a str,
}

#[derive(Serialize)]
struct Options<'a> {
    step_s: f64,
    coupling: &'a str,
    stop_s: f64,
    coast_s: f64,
    set: Pairs<'a, String>,
}

#[derive(Serialize)]
struct LogEntry<'a> {
    instance: &'a str,
    status: &'a str,
    category: &'a str,
    message: &'a str,
}

impl<'a> From<&'a LogLine> for LogEntry<'a> {
    fn from(l: &'a LogLine) -> Self {
        LogEntry { instance: &l.instance, status: l.status, category: &l.category, message: &l.message }
    }
}

/// The failing call, its status and its instance's log, for a program to read.
#[derive(Serialize)]
struct FailureDetail<'a> {
    call: &'a str,
    status: &'static str,
    log: Vec<LogEntry<'a>>,
}

#[derive(Serialize)]
struct PhaseChange {
    time_s: f64,
    phase: i32,
    name: &'static str,
}

#[derive(Serialize)]
struct StageChange {
    time_s: f64,
    stage: i32,
}

#[derive(Serialize)]
struct ThrustChange {
    time_s: f64,
    burning: bool,
}

#[derive(Serialize)]
struct MaxDynamicPressure {
    pa: f64,
    time_s: f64,
    altitude_m: f64,
    mach: f64,
}

#[derive(Serialize)]
struct Orbit {
    time_s: f64,
    semi_major_axis_m: f64,
    eccentricity: f64,
    inclination_deg: f64,
    perigee_altitude_m: f64,
    apogee_altitude_m: f64,
    mean_altitude_m: f64,
    altitude_m: f64,
    speed_m_s: f64,
}

impl From<&Sample> for Orbit {
    fn from(s: &Sample) -> Self {
        Orbit {
            time_s: s.time_s,
            semi_major_axis_m: s.semi_major_axis_m,
            eccentricity: s.eccentricity,
            inclination_deg: s.inclination_rad.to_degrees(),
            perigee_altitude_m: s.perigee_altitude_m,
            apogee_altitude_m: s.apogee_altitude_m,
            mean_altitude_m: 0.5 * (s.perigee_altitude_m + s.apogee_altitude_m),
            altitude_m: s.altitude_m,
            speed_m_s: s.speed_m_s,
        }
    }
}

#[derive(Serialize)]
struct AltitudeExtremes {
    from_s: f64,
    to_s: f64,
    min_altitude_m: f64,
    min_time_s: f64,
    max_altitude_m: f64,
    max_time_s: f64,
    mean_altitude_m: f64,
    spread_m: f64,
}

impl From<&Extremes> for AltitudeExtremes {
    fn from(e: &Extremes) -> Self {
        AltitudeExtremes {
            from_s: e.from_s,
            to_s: e.to_s,
            min_altitude_m: e.min_altitude_m,
            min_time_s: e.min_time_s,
            max_altitude_m: e.max_altitude_m,
            max_time_s: e.max_time_s,
            mean_altitude_m: e.mean_m(),
            spread_m: e.spread_m(),
        }
    }
}

/// `summary.json`, key by key in the file's order.
#[derive(Serialize)]
struct SummaryJson<'a> {
    fmus: Fmus<'a>,
    options: Options<'a>,
    stop_reason: &'static str,
    failure: Option<String>,
    failure_detail: Option<FailureDetail<'a>>,
    end_time_s: f64,
    steps: usize,
    samples: usize,
    wall_time_s: f64,
    real_time_factor: f64,
    end_of_mission_s: Option<f64>,
    phase_changes: Vec<PhaseChange>,
    stage_changes: Vec<StageChange>,
    thrust_changes: Vec<ThrustChange>,
    mach_one_s: Option<f64>,
    max_dynamic_pressure: MaxDynamicPressure,
    final_orbit: Orbit,
    orbit_at_end_of_mission: Option<Orbit>,
    propellant_left_kg: f64,
    final_stage: i32,
    final_mass_kg: f64,
    final_phase: i32,
    max_abs_alpha: f64,
    max_abs_beta: f64,
    final_outputs: Pairs<'a, Option<Value>>,
    altitude_extremes_after_cutoff: Option<AltitudeExtremes>,
}

/// `summary.json` (pretty-printed, with a final newline).
pub fn summary_json(r: &RunResult, info: &RunInfo) -> Result<String, serde_json::Error> {
    let s = &r.summary;
    let l = &s.last;
    let sim = l.time_s;
    let (stop_reason, eom) = match &r.stop_reason {
        StopReason::EndOfMissionCoast { end_of_mission_s } => ("end_of_mission_coast", Some(*end_of_mission_s)),
        StopReason::StopTime => ("stop_time", None),
        StopReason::StepFailed => ("step_failed", None),
    };
    let (q, tq, hq, mq) = s.max_dynamic_pressure;
    let doc = SummaryJson {
        fmus: Fmus { plant: info.plant_fmu, controller: info.controller_fmu },
        options: Options { step_s: info.step_s, coupling: info.coupling, stop_s: info.stop_s, coast_s: info.coast_s, set: Pairs(info.sets) },
        stop_reason,
        failure: r.failure.as_ref().map(ToString::to_string),
        failure_detail: r.failure.as_ref().map(|f| FailureDetail { call: &f.call, status: status_name(f.status), log: f.log.iter().map(LogEntry::from).collect() }),
        end_time_s: sim,
        steps: r.steps,
        samples: s.samples,
        wall_time_s: r.wall_s,
        real_time_factor: if r.wall_s > 0.0 { sim / r.wall_s } else { f64::NAN },
        end_of_mission_s: r.at_end_of_mission.map(|x| x.time_s).or(eom),
        phase_changes: s
            .phase_changes
            .iter()
            .map(|&(time_s, phase)| PhaseChange { time_s, phase, name: Phase::from_index(phase).map_or("?", |x| x.name()) })
            .collect(),
        stage_changes: s.stage_changes.iter().map(|&(time_s, stage)| StageChange { time_s, stage }).collect(),
        thrust_changes: s.thrust_changes.iter().map(|&(time_s, burning)| ThrustChange { time_s, burning }).collect(),
        mach_one_s: s.mach_one_s,
        max_dynamic_pressure: MaxDynamicPressure { pa: q, time_s: tq, altitude_m: hq, mach: mq },
        final_orbit: Orbit::from(l),
        orbit_at_end_of_mission: r.at_end_of_mission.as_ref().map(Orbit::from),
        propellant_left_kg: l.propellant_kg,
        final_stage: l.stage,
        final_mass_kg: l.mass_kg,
        final_phase: l.phase,
        max_abs_alpha: s.max_abs_alpha_rad,
        max_abs_beta: s.max_abs_beta_rad,
        final_outputs: Pairs(info.final_outputs),
        altitude_extremes_after_cutoff: r.extremes.as_ref().map(AltitudeExtremes::from),
    };
    let mut text = serde_json::to_string_pretty(&doc)?;
    text.push('\n');
    Ok(text)
}
