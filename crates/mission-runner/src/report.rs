//! The texts the runner prints and `summary.json`: a flat, stable shape (the key order of
//! the structs below) that tests/python/test_main_job.py and campaign/lib.py's rust engine
//! read; serde_json writes it, and a non-finite number is `null`.

use std::fmt::Write as _;

use microlauncher::guidance::Phase;
use microlauncher::mission::Sample;
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

use crate::fmu::{LogLine, Value};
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
            let _ = writeln!(
                out,
                "Altitude over the coast after cut-off (t = {:.2} .. {:.2} s, {:.1} s)",
                e.from_s,
                e.to_s,
                e.to_s - e.from_s
            );
            let _ =
                writeln!(out, "  minimum altitude  {:10.3} km at t = {:.2} s", e.min_altitude_m / 1e3, e.min_time_s);
            let _ =
                writeln!(out, "  maximum altitude  {:10.3} km at t = {:.2} s", e.max_altitude_m / 1e3, e.max_time_s);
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
        options: Options {
            step_s: info.step_s,
            coupling: info.coupling,
            stop_s: info.stop_s,
            coast_s: info.coast_s,
            set: Pairs(info.sets),
        },
        stop_reason,
        failure: r.failure.as_ref().map(ToString::to_string),
        failure_detail: r.failure.as_ref().map(|f| FailureDetail {
            call: &f.call,
            status: f.status_name,
            log: f.log.iter().map(LogEntry::from).collect(),
        }),
        end_time_s: sim,
        steps: r.steps,
        samples: s.samples,
        wall_time_s: r.wall_s,
        real_time_factor: if r.wall_s > 0.0 { sim / r.wall_s } else { f64::NAN },
        end_of_mission_s: r.at_end_of_mission.map(|x| x.time_s).or(eom),
        phase_changes: s
            .phase_changes
            .iter()
            .map(|&(time_s, phase)| PhaseChange {
                time_s,
                phase,
                name: Phase::from_index(phase).map_or("?", |x| x.name()),
            })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::CallError;
    use fmi2_export::types::fmi2Status;
    use microlauncher::mission::Summary;
    use serde_json::{json, Value as Json};

    fn sample(t: f64, phase: i32, stage: i32, thrust_n: f64, mach: f64) -> Sample {
        Sample {
            time_s: t,
            phase,
            stage,
            thrust_n,
            mach,
            altitude_m: 1000.0 * t,
            speed_m_s: 300.0 + t,
            mass_kg: 900.0 - t,
            propellant_kg: 500.0 - t,
            dynamic_pressure_pa: 2000.0 + t,
            semi_major_axis_m: 6.9e6,
            eccentricity: 0.001,
            inclination_rad: 1.4,
            perigee_altitude_m: 4.9e5,
            apogee_altitude_m: 5.0e5,
            ..Sample::default()
        }
    }

    /// A failed run with every part of the file filled: the parsed file has every key, in
    /// the file's order, with the run's values (non-finite ones as null, text escaped).
    #[test]
    fn summary_json_parses_to_the_run_values_in_the_key_order() {
        let mut summary = Summary::default();
        let samples = [sample(0.0, 1, 1, 1e4, 0.0), sample(1.5, 2, 1, 1e4, 1.2), sample(3.0, 8, 2, 0.0, 2.0)];
        for s in &samples {
            summary.push(s);
        }
        let mut at_end = samples[2];
        at_end.apogee_altitude_m = f64::INFINITY;
        let message = "quote \" backslash \\ newline \n tab \t control \u{1} é";
        let r = RunResult {
            summary: summary.clone(),
            stop_reason: StopReason::StepFailed,
            failure: Some(CallError {
                call: "LauncherPlant: fmi2DoStep(t = 3, h = 0.02)".into(),
                status: fmi2Status::fmi2Discard,
                status_name: "fmi2Discard",
                log: vec![LogLine {
                    instance: "LauncherPlant".into(),
                    status: "fmi2Discard",
                    category: "logStatusDiscard".into(),
                    message: message.into(),
                }],
            }),
            extremes: Some(Extremes {
                from_s: 3.0,
                to_s: 3.0,
                min_altitude_m: 3000.0,
                min_time_s: 3.0,
                max_altitude_m: 3000.0,
                max_time_s: 3.0,
            }),
            at_end_of_mission: Some(at_end),
            steps: 150,
            wall_s: 0.5,
        };
        let sets = vec![("guidance.k3".to_string(), "2".to_string()), ("a\"b".to_string(), "x\\y".to_string())];
        let finals = vec![
            ("mass".to_string(), Some(Value::Real(897.0))),
            ("stage".to_string(), Some(Value::Integer(2))),
            ("engine.cutoff".to_string(), Some(Value::Boolean(true))),
            ("label".to_string(), Some(Value::String("two\nlines".into()))),
            ("orbit.apogee_altitude".to_string(), Some(Value::Real(f64::NAN))),
            ("missing".to_string(), None),
        ];
        let info = RunInfo {
            step_s: 0.02,
            coupling: "gauss-seidel",
            stop_s: 7000.0,
            coast_s: 0.0,
            sets: &sets,
            plant_fmu: "dist/P.fmu",
            controller_fmu: "dir with \"quotes\"",
            final_outputs: &finals,
        };
        let text = summary_json(&r, &info).unwrap();
        assert!(text.ends_with("}\n"));
        let doc: Json = serde_json::from_str(&text).unwrap();
        let l = &samples[2];
        let orbit = |s: &Sample, apogee: Json| {
            json!({"time_s": s.time_s, "semi_major_axis_m": s.semi_major_axis_m, "eccentricity": s.eccentricity,
                   "inclination_deg": s.inclination_rad.to_degrees(), "perigee_altitude_m": s.perigee_altitude_m,
                   "apogee_altitude_m": apogee, "mean_altitude_m": if apogee.is_null() { Json::Null } else { json!(0.5 * (s.perigee_altitude_m + s.apogee_altitude_m)) },
                   "altitude_m": s.altitude_m, "speed_m_s": s.speed_m_s})
        };
        let (q, tq, hq, mq) = summary.max_dynamic_pressure;
        let want = [
            ("fmus", json!({"plant": "dist/P.fmu", "controller": "dir with \"quotes\""})),
            (
                "options",
                json!({"step_s": 0.02, "coupling": "gauss-seidel", "stop_s": 7000.0, "coast_s": 0.0, "set": {"guidance.k3": "2", "a\"b": "x\\y"}}),
            ),
            ("stop_reason", json!("step_failed")),
            ("failure", json!(r.failure.as_ref().unwrap().to_string())),
            (
                "failure_detail",
                json!({"call": "LauncherPlant: fmi2DoStep(t = 3, h = 0.02)", "status": "fmi2Discard",
                "log": [{"instance": "LauncherPlant", "status": "fmi2Discard", "category": "logStatusDiscard", "message": message}]}),
            ),
            ("end_time_s", json!(3.0)),
            ("steps", json!(150)),
            ("samples", json!(3)),
            ("wall_time_s", json!(0.5)),
            ("real_time_factor", json!(6.0)),
            ("end_of_mission_s", json!(3.0)),
            (
                "phase_changes",
                json!([{"time_s": 0.0, "phase": 1, "name": Phase::from_index(1).unwrap().name()},
                                     {"time_s": 1.5, "phase": 2, "name": Phase::from_index(2).unwrap().name()},
                                     {"time_s": 3.0, "phase": 8, "name": Phase::from_index(8).unwrap().name()}]),
            ),
            ("stage_changes", json!([{"time_s": 0.0, "stage": 1}, {"time_s": 3.0, "stage": 2}])),
            ("thrust_changes", json!([{"time_s": 0.0, "burning": true}, {"time_s": 3.0, "burning": false}])),
            ("mach_one_s", json!(1.5)),
            ("max_dynamic_pressure", json!({"pa": q, "time_s": tq, "altitude_m": hq, "mach": mq})),
            ("final_orbit", orbit(l, json!(l.apogee_altitude_m))),
            ("orbit_at_end_of_mission", orbit(&at_end, Json::Null)),
            ("propellant_left_kg", json!(l.propellant_kg)),
            ("final_stage", json!(2)),
            ("final_mass_kg", json!(l.mass_kg)),
            ("final_phase", json!(8)),
            ("max_abs_alpha", json!(summary.max_abs_alpha_rad)),
            ("max_abs_beta", json!(summary.max_abs_beta_rad)),
            (
                "final_outputs",
                json!({"mass": 897.0, "stage": 2, "engine.cutoff": true, "label": "two\nlines", "orbit.apogee_altitude": null, "missing": null}),
            ),
            (
                "altitude_extremes_after_cutoff",
                json!({"from_s": 3.0, "to_s": 3.0, "min_altitude_m": 3000.0, "min_time_s": 3.0,
                "max_altitude_m": 3000.0, "max_time_s": 3.0, "mean_altitude_m": 3000.0, "spread_m": 0.0}),
            ),
        ];
        let obj = doc.as_object().unwrap();
        assert_eq!(obj.len(), want.len(), "the keys: {:?}", obj.keys().collect::<Vec<_>>());
        for (k, v) in &want {
            assert_eq!(&doc[*k], v, "{k}");
        }
        // The order: every top-level key starts a line of its own, in `want`'s order; the
        // ordered objects inside keep theirs.
        let at = |needle: &str| text.find(needle).unwrap_or_else(|| panic!("{needle} not in {text}"));
        let top: Vec<usize> = want.iter().map(|(k, _)| at(&format!("\n  \"{k}\":"))).collect();
        assert!(top.windows(2).all(|w| w[0] < w[1]), "top-level key order");
        assert!(at("\"guidance.k3\"") < at("\"a\\\"b\""), "--set order");
        let outputs = &text[at("\n  \"final_outputs\":")..];
        let fo: Vec<usize> = ["mass", "stage", "engine.cutoff", "label", "orbit.apogee_altitude", "missing"]
            .iter()
            .map(|k| outputs.find(&format!("\"{k}\": ")).unwrap())
            .collect();
        assert!(fo.windows(2).all(|w| w[0] < w[1]), "final_outputs order");
    }
}
