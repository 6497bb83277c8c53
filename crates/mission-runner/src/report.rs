//! The texts the runner prints and `summary.json` (written by hand: a flat, stable shape
//! for the tests and the README; non-finite numbers are written as `null`).

use std::fmt::Write as _;

use microlauncher::guidance::Phase;
use microlauncher::mission::Sample;

use crate::fmu::{status_name, Value};
use crate::master::{RunResult, StopReason};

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

fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        "null".into()
    }
}

fn opt(x: Option<f64>) -> String {
    x.map_or("null".into(), num)
}

fn string(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            c if (c as u32) < 0x20 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

fn orbit(s: &Sample) -> String {
    format!(
        "{{\"time_s\": {}, \"semi_major_axis_m\": {}, \"eccentricity\": {}, \"inclination_deg\": {}, \"perigee_altitude_m\": {}, \"apogee_altitude_m\": {}, \"mean_altitude_m\": {}, \"altitude_m\": {}, \"speed_m_s\": {}}}",
        num(s.time_s),
        num(s.semi_major_axis_m),
        num(s.eccentricity),
        num(s.inclination_rad.to_degrees()),
        num(s.perigee_altitude_m),
        num(s.apogee_altitude_m),
        num(0.5 * (s.perigee_altitude_m + s.apogee_altitude_m)),
        num(s.altitude_m),
        num(s.speed_m_s),
    )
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

fn value(v: &Option<Value>) -> String {
    match v {
        Some(Value::Real(x)) => num(*x),
        Some(Value::Integer(i)) => i.to_string(),
        Some(Value::Boolean(b)) => b.to_string(),
        Some(Value::String(s)) => string(s),
        None => "null".into(),
    }
}

/// `summary.json`.
pub fn summary_json(r: &RunResult, info: &RunInfo) -> String {
    let s = &r.summary;
    let l = &s.last;
    let mut o = String::from("{\n");
    let sim = l.time_s;
    let _ = writeln!(o, "  \"fmus\": {{\"plant\": {}, \"controller\": {}}},", string(info.plant_fmu), string(info.controller_fmu));
    let sets: Vec<String> = info.sets.iter().map(|(n, v)| format!("{}: {}", string(n), string(v))).collect();
    let _ = writeln!(
        o,
        "  \"options\": {{\"step_s\": {}, \"coupling\": {}, \"stop_s\": {}, \"coast_s\": {}, \"set\": {{{}}}}},",
        num(info.step_s),
        string(info.coupling),
        num(info.stop_s),
        num(info.coast_s),
        sets.join(", ")
    );
    let (reason, eom) = match &r.stop_reason {
        StopReason::EndOfMissionCoast { end_of_mission_s } => ("end_of_mission_coast", Some(*end_of_mission_s)),
        StopReason::StopTime => ("stop_time", None),
        StopReason::StepFailed => ("step_failed", None),
    };
    let _ = writeln!(o, "  \"stop_reason\": {},", string(reason));
    let _ = writeln!(o, "  \"failure\": {},", r.failure.as_ref().map_or("null".into(), |f| string(&f.to_string())));
    // The failing call, its status and its instance's log, for a program to read.
    let _ = writeln!(
        o,
        "  \"failure_detail\": {},",
        r.failure.as_ref().map_or("null".into(), |f| {
            let log: Vec<String> = f
                .log
                .iter()
                .map(|l| format!("{{\"instance\": {}, \"status\": {}, \"category\": {}, \"message\": {}}}", string(&l.instance), string(l.status), string(&l.category), string(&l.message)))
                .collect();
            format!("{{\"call\": {}, \"status\": {}, \"log\": [{}]}}", string(&f.call), string(status_name(f.status)), log.join(", "))
        })
    );
    let _ = writeln!(o, "  \"end_time_s\": {},", num(sim));
    let _ = writeln!(o, "  \"steps\": {},", r.steps);
    let _ = writeln!(o, "  \"samples\": {},", s.samples);
    let _ = writeln!(o, "  \"wall_time_s\": {},", num(r.wall_s));
    let _ = writeln!(o, "  \"real_time_factor\": {},", num(if r.wall_s > 0.0 { sim / r.wall_s } else { f64::NAN }));
    let _ = writeln!(o, "  \"end_of_mission_s\": {},", opt(r.at_end_of_mission.map(|x| x.time_s).or(eom)));
    let phases: Vec<String> = s
        .phase_changes
        .iter()
        .map(|(t, p)| format!("{{\"time_s\": {}, \"phase\": {p}, \"name\": {}}}", num(*t), string(Phase::from_index(*p).map_or("?", |x| x.name()))))
        .collect();
    let _ = writeln!(o, "  \"phase_changes\": [{}],", phases.join(", "));
    let stages: Vec<String> = s.stage_changes.iter().map(|(t, k)| format!("{{\"time_s\": {}, \"stage\": {k}}}", num(*t))).collect();
    let _ = writeln!(o, "  \"stage_changes\": [{}],", stages.join(", "));
    let thrust: Vec<String> = s.thrust_changes.iter().map(|(t, on)| format!("{{\"time_s\": {}, \"burning\": {on}}}", num(*t))).collect();
    let _ = writeln!(o, "  \"thrust_changes\": [{}],", thrust.join(", "));
    let _ = writeln!(o, "  \"mach_one_s\": {},", opt(s.mach_one_s));
    let (q, tq, hq, mq) = s.max_dynamic_pressure;
    let _ = writeln!(o, "  \"max_dynamic_pressure\": {{\"pa\": {}, \"time_s\": {}, \"altitude_m\": {}, \"mach\": {}}},", num(q), num(tq), num(hq), num(mq));
    let _ = writeln!(o, "  \"final_orbit\": {},", orbit(l));
    let _ = writeln!(o, "  \"orbit_at_end_of_mission\": {},", r.at_end_of_mission.as_ref().map_or("null".into(), orbit));
    let _ = writeln!(o, "  \"propellant_left_kg\": {},", num(l.propellant_kg));
    let _ = writeln!(o, "  \"final_stage\": {},", l.stage);
    let _ = writeln!(o, "  \"final_mass_kg\": {},", num(l.mass_kg));
    let _ = writeln!(o, "  \"final_phase\": {},", l.phase);
    let _ = writeln!(o, "  \"max_abs_alpha\": {},", num(r.summary.max_abs_alpha_rad));
    let _ = writeln!(o, "  \"max_abs_beta\": {},", num(r.summary.max_abs_beta_rad));
    let fo: Vec<String> = info.final_outputs.iter().map(|(n, v)| format!("{}: {}", string(n), value(v))).collect();
    let _ = writeln!(o, "  \"final_outputs\": {{{}}},", fo.join(", "));
    let ext = r.extremes.map_or("null".into(), |e| {
        format!(
            "{{\"from_s\": {}, \"to_s\": {}, \"min_altitude_m\": {}, \"min_time_s\": {}, \"max_altitude_m\": {}, \"max_time_s\": {}, \"mean_altitude_m\": {}, \"spread_m\": {}}}",
            num(e.from_s),
            num(e.to_s),
            num(e.min_altitude_m),
            num(e.min_time_s),
            num(e.max_altitude_m),
            num(e.max_time_s),
            num(e.mean_m()),
            num(e.spread_m())
        )
    });
    let _ = writeln!(o, "  \"altitude_extremes_after_cutoff\": {ext}");
    o.push_str("}\n");
    o
}
