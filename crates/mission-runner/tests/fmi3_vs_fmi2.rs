//! The runner over the FMI 3.0 FMUs (`--fmi 3`) against the runner over the FMI 2.0 FMUs:
//! the same models behind both interfaces (the FMI 3.0 layer drives an FMI 2.0 instance of
//! the model call for call, docs/fmi3.md), so the flights must be bit-identical: every
//! recorded value and the summary (the orbit at cut-off).
//!
//! The FMUs are the cdylibs of the current source (dev-dependencies, as in
//! `fmu_vs_in_process.rs`), laid out as extracted FMUs: FMI 2.0 with the committed
//! `modelDescription/<Id>.xml` under `binaries/linux64/`, FMI 3.0 with the description
//! fmu-pack's writer generates (`write_model_description3`, what `./build-fmu` packs into
//! dist/fmi3) under `binaries/x86_64-linux/`.

use std::path::{Path, PathBuf};

use launcher_models::attitude_controller::AttitudeControllerFmu;
use launcher_models::launcher_plant::LauncherPlantFmu;
use microlauncher::mission::Sample;
use mission_runner::fmi3::Fmi3;
use mission_runner::fmu::{Api, Fmi2, Fmu, FmuError, Instance, ModelDescriptionError, TempDir};
use mission_runner::master::{Coupling, Master, RunOptions, RunResult};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

fn cdylib(lib: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let so = exe.parent().unwrap().join(format!("lib{lib}.so"));
    assert!(so.exists(), "{} not built (it is a dev-dependency of mission-runner)", so.display());
    so
}

/// An extracted FMU directory `root/<version>/<id>` with `xml` and the library `so`.
fn fmu_dir(root: &Path, version: &str, id: &str, xml: &str, platform: &str, so: &Path) -> PathBuf {
    let d = root.join(version).join(id);
    std::fs::create_dir_all(d.join("binaries").join(platform)).unwrap();
    std::fs::write(d.join("modelDescription.xml"), xml).unwrap();
    std::fs::copy(so, d.join("binaries").join(platform).join(format!("{id}.so"))).unwrap();
    if id == "LauncherPlant" {
        std::fs::create_dir_all(d.join("resources")).unwrap();
        std::fs::copy(repo().join("resources/reference_vehicle.json"), d.join("resources/reference_vehicle.json"))
            .unwrap();
    }
    d
}

/// The FMI 2.0 and FMI 3.0 (plant, controller) directories under `root`.
struct Pairs {
    fmi2: (PathBuf, PathBuf),
    fmi3: (PathBuf, PathBuf),
}

fn pairs(root: &Path) -> Pairs {
    let (plant_so, ctrl_so) = (cdylib("launcher_plant"), cdylib("attitude_controller"));
    let committed = |id: &str| std::fs::read_to_string(repo().join(format!("modelDescription/{id}.xml"))).unwrap();
    let plant3 = fmu_pack::model_description3::write_model_description3::<LauncherPlantFmu>();
    let ctrl3 = fmu_pack::model_description3::write_model_description3::<AttitudeControllerFmu>();
    Pairs {
        fmi2: (
            fmu_dir(root, "fmi2", "LauncherPlant", &committed("LauncherPlant"), "linux64", &plant_so),
            fmu_dir(root, "fmi2", "AttitudeController", &committed("AttitudeController"), "linux64", &ctrl_so),
        ),
        fmi3: (
            fmu_dir(root, "fmi3", "LauncherPlant", &plant3, "x86_64-linux", &plant_so),
            fmu_dir(root, "fmi3", "AttitudeController", &ctrl3, "x86_64-linux", &ctrl_so),
        ),
    }
}

fn fly<A: Api>(plant: &Path, controller: &Path, opts: &RunOptions) -> (Vec<Sample>, RunResult) {
    let mut master =
        Master::<A>::new(vec![Fmu::<A>::load(plant).unwrap(), Fmu::<A>::load(controller).unwrap()], opts).unwrap();
    master.initialise(opts).unwrap();
    let mut samples = Vec::new();
    let r = master.run(opts, |_, s| samples.push(*s)).unwrap();
    assert!(r.failure.is_none(), "{:?}", r.failure.map(|f| f.to_string()));
    assert!(master.terminate().is_empty());
    (samples, r)
}

/// Every sample's every field, as bits (Sample's CSV row is its complete text, but bits
/// are stricter: -0.0 and 0.0 differ).
fn bits(v: &[Sample]) -> Vec<u64> {
    v.iter()
        .flat_map(|s| {
            let mut row = vec![s.time_s, s.phase as f64, s.stage as f64, s.angle_set as f64];
            row.extend([s.altitude_m, s.speed_m_s, s.mach, s.dynamic_pressure_pa, s.mass_kg, s.thrust_n]);
            row.extend([s.propellant_kg, s.climb_angle_rad, s.pitch_rad, s.pitch_desired_rad, s.alpha_rad]);
            row.extend([s.yaw_rad, s.yaw_desired_rad, s.beta_rad, s.track_angle_rad, s.roll_rate_rad_s]);
            row.extend([s.roll_rad, s.delta_l, s.delta_m_rad, s.delta_n_rad, s.geographic_pitch_rad]);
            row.extend([s.geographic_yaw_rad, s.geographic_roll_rad, s.semi_major_axis_m, s.eccentricity]);
            row.extend([s.inclination_rad, s.perigee_altitude_m, s.apogee_altitude_m]);
            row.extend(s.position_eci_m);
            row.extend(s.velocity_eci_m_s);
            row.into_iter().map(f64::to_bits).collect::<Vec<_>>()
        })
        .collect()
}

/// The powered flight to a little past the cut-off (650.90 s on this base): the FMI 3.0
/// pair reaches the FMI 2.0 pair's orbit bit for bit, every sample identical.
#[test]
fn the_fmi3_pair_flies_the_fmi2_pairs_mission_bit_for_bit_to_the_cut_off() {
    let tmp = TempDir::new("mission-runner-fmi3").unwrap();
    let p = pairs(tmp.path());
    let opts = RunOptions { stop: 660.0, ..RunOptions::default() };
    let (s2, r2) = fly::<Fmi2>(&p.fmi2.0, &p.fmi2.1, &opts);
    let (s3, r3) = fly::<Fmi3>(&p.fmi3.0, &p.fmi3.1, &opts);
    assert_eq!(s3.len(), s2.len());
    assert_eq!(s3.len(), 33001);
    assert!(bits(&s3) == bits(&s2), "an FMI 3.0 sample differs from the FMI 2.0 one");
    assert_eq!(r3.summary, r2.summary, "the summaries differ");
    assert_eq!(r3.at_end_of_mission.map(|s| s.time_s), r2.at_end_of_mission.map(|s| s.time_s));
    let c = r3.summary.at_cut_off.expect("a cut-off");
    // The base's orbit at cut-off: 498.746 x 502.278 km, i 79.9994 deg (the FMI 2.0 run's).
    assert!((c.perigee_altitude_m / 1e3 - 498.746).abs() < 5e-4, "{c:?}");
    assert!((c.apogee_altitude_m / 1e3 - 502.278).abs() < 5e-4, "{c:?}");
    assert!((c.inclination_rad.to_degrees() - 79.9994).abs() < 5e-5, "{c:?}");
}

/// The Jacobi coupling at 10 ms over FMI 3.0 is the FMI 2.0 one too (the other loop order).
#[test]
fn the_jacobi_coupling_over_fmi3_equals_the_fmi2_one() {
    let tmp = TempDir::new("mission-runner-fmi3-jacobi").unwrap();
    let p = pairs(tmp.path());
    let opts = RunOptions { stop: 30.0, step: 0.01, coupling: Coupling::Jacobi, ..RunOptions::default() };
    let (s2, r2) = fly::<Fmi2>(&p.fmi2.0, &p.fmi2.1, &opts);
    let (s3, r3) = fly::<Fmi3>(&p.fmi3.0, &p.fmi3.1, &opts);
    assert_eq!(s3.len(), 3001);
    assert!(bits(&s3) == bits(&s2));
    assert_eq!(r3.summary, r2.summary);
}

#[test]
#[ignore = "two whole default missions (about 3 s in release): cargo test --release -p mission-runner -- --ignored"]
fn the_whole_default_mission_through_fmi3_equals_the_fmi2_one() {
    let tmp = TempDir::new("mission-runner-fmi3-full").unwrap();
    let p = pairs(tmp.path());
    let opts = RunOptions::default();
    let (s2, r2) = fly::<Fmi2>(&p.fmi2.0, &p.fmi2.1, &opts);
    let (s3, r3) = fly::<Fmi3>(&p.fmi3.0, &p.fmi3.1, &opts);
    assert!(bits(&s3) == bits(&s2));
    assert_eq!(
        (r3.summary, r3.extremes, r3.stop_reason, r3.steps),
        (r2.summary, r2.extremes, r2.stop_reason, r2.steps)
    );
}

/// The FMI 3.0 FMU's own calls and messages: a refused value is an `fmi3SetFloat64` error
/// with `fmi3Error` and the FMU's log line (through the non-variadic FMI 3.0 callback);
/// an array or a structural UInt64 is refused by name before any call.
#[test]
fn fmi3_calls_report_fmi3_names_and_the_fmus_message() {
    let tmp = TempDir::new("mission-runner-fmi3-log").unwrap();
    let p = pairs(tmp.path());
    let inst = Instance::instantiate(Fmu::<Fmi3>::load(&p.fmi3.0).unwrap(), "LauncherPlant", false, false).unwrap();
    let e = inst.set_from_text("initial.latitude", "500").unwrap_err();
    let FmuError::Call(c) = &e else { panic!("not a call error: {e:?}") };
    assert_eq!((c.call.as_str(), c.status_name), ("LauncherPlant: fmi3SetFloat64", "fmi3Error"));
    assert_eq!(c.log.len(), 1, "{:?}", c.log);
    let l = &c.log[0];
    assert_eq!((l.instance.as_str(), l.status), ("LauncherPlant", "fmi3Error"));
    assert!(l.message.contains("initial.latitude") && l.message.contains("500"), "{}", l.message);
    assert!(e
        .to_string()
        .starts_with("LauncherPlant: fmi3SetFloat64 returned fmi3Error\n    [LauncherPlant] fmi3Error "));
    let e = inst.set_from_text("vehicle.mass_table", "1").unwrap_err();
    assert_eq!(e.to_string(), "vehicle.mass_table is an array: the runner cannot set it");
    let e = inst.get("vehicle.mass_table_rows").unwrap_err();
    assert!(e.to_string().starts_with("vehicle.mass_table_rows is a UInt64"), "{e}");
}

/// The error chain of `Fmu::load`, as the binary prints it (`outer: cause`).
fn chain(e: &FmuError) -> String {
    let mut text = e.to_string();
    let mut cause = std::error::Error::source(e);
    while let Some(c) = cause {
        text += &format!(": {c}");
        cause = c.source();
    }
    text
}

/// A bad FMI 3.0 FMU: an FMI 2.0 description (or the other way round) and a library
/// without the fmi3 functions are refused with what is wrong named.
#[test]
fn a_wrong_version_or_a_missing_fmi3_function_is_a_clear_error() {
    let tmp = TempDir::new("mission-runner-fmi3-bad").unwrap();
    let p = pairs(tmp.path());
    let e = Fmu::<Fmi3>::load(&p.fmi2.0).err().expect("an FMI 2.0 FMU is not FMI 3.0");
    assert!(matches!(
        &e,
        FmuError::ModelDescription { source: ModelDescriptionError::FmiVersion { expected: "3.0", .. }, .. }
    ));
    let text = chain(&e);
    assert!(
        text.ends_with(r#"modelDescription.xml: fmiVersion "2.0", this master was asked to read FMI 3.0"#),
        "{text}"
    );
    let e = Fmu::<Fmi2>::load(&p.fmi3.0).err().expect("an FMI 3.0 FMU is not FMI 2.0");
    assert!(chain(&e).ends_with(r#"fmiVersion "3.0", this master was asked to read FMI 2.0"#), "{}", chain(&e));
    // The FMI 3.0 description over a library without fmi3 functions (libm).
    let libm = ["/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6", "/lib64/libm.so.6"]
        .into_iter()
        .map(PathBuf::from)
        .find(|p| p.exists())
        .expect("libm.so.6");
    let xml = fmu_pack::model_description3::write_model_description3::<LauncherPlantFmu>();
    let bad = fmu_dir(tmp.path(), "bad", "LauncherPlant", &xml, "x86_64-linux", &libm);
    let e = Fmu::<Fmi3>::load(&bad).err().expect("libm is no FMU");
    assert!(matches!(e, FmuError::MissingSymbol { symbol: "fmi3GetVersion", .. }), "{e:?}");
    assert!(e.to_string().ends_with("binaries/x86_64-linux/LauncherPlant.so: symbol fmi3GetVersion not found"), "{e}");
    // No library under the FMI 3.0 platform directory: dlopen names the path it tried.
    std::fs::remove_file(bad.join("binaries/x86_64-linux/LauncherPlant.so")).unwrap();
    let e = Fmu::<Fmi3>::load(&bad).err().unwrap();
    assert!(e.to_string().starts_with("dlopen ") && e.to_string().ends_with("x86_64-linux/LauncherPlant.so"), "{e}");
}

/// `--verbose`'s event categories through `fmi3SetDebugLogging`: the plant's lift-off and
/// stage events arrive through the FMI 3.0 log callback with `fmi3OK`, under the instance's
/// name, and nothing is logged with the categories off.
#[test]
fn fmi3_debug_logging_switches_the_event_messages_on() {
    let tmp = TempDir::new("mission-runner-fmi3-events").unwrap();
    let p = pairs(tmp.path());
    let events = |on: bool| {
        let inst = Instance::instantiate(Fmu::<Fmi3>::load(&p.fmi3.0).unwrap(), "plant3", false, false).unwrap();
        if on {
            inst.set_debug_logging(true, &["logEvents"]).unwrap();
        }
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let mut t = 0.0;
        while t < 1.0 - 1e-9 {
            inst.do_step(t, 0.02).unwrap();
            t += 0.02;
        }
        inst.terminate().unwrap();
        inst.take_log()
    };
    let lines = events(true);
    assert!(!lines.is_empty());
    assert!(
        lines.iter().all(|l| (l.instance.as_str(), l.status, l.category.as_str()) == ("plant3", "fmi3OK", "logEvents")),
        "{lines:?}"
    );
    assert!(lines.iter().any(|l| l.message.starts_with("lift-off")), "{lines:?}");
    assert!(events(false).is_empty());
}
