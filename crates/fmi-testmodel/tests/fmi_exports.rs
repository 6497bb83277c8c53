//! The shared library exports all 44 fmi2 functions (checklist 3): the 34 common and
//! Co-Simulation ones and the 10 of Model Exchange (the test model is both), checked with
//! `nm` on the cdylib cargo built next to this test (and on the release build if present).
#![allow(unsafe_code)] // FMI C ABI: calls the layer's extern "C" entry points

use std::path::PathBuf;
use std::process::Command;

const NAMES: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

fn libraries() -> Vec<PathBuf> {
    // .../target/<profile>/deps/fmi_exports-<hash>
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().unwrap().parent().unwrap().to_path_buf();
    let target = profile_dir.parent().unwrap().to_path_buf();
    [profile_dir.join("libfmi_testmodel.so"), target.join("release/libfmi_testmodel.so")]
        .into_iter()
        .filter(|p| p.exists())
        .collect()
}

#[test]
fn all_44_functions_are_exported() {
    if Command::new("nm").arg("--version").output().is_err() {
        eprintln!("skipped: nm is not installed");
        return;
    }
    let libs = libraries();
    if libs.is_empty() {
        eprintln!("skipped: no libfmi_testmodel.so found next to the test binary");
        return;
    }
    for lib in libs {
        let out = Command::new("nm").args(["-D", "--defined-only"]).arg(&lib).output().unwrap();
        assert!(out.status.success(), "nm failed on {}", lib.display());
        let text = String::from_utf8_lossy(&out.stdout);
        let exported: Vec<&str> = text
            .lines()
            .filter_map(|l| l.split_whitespace().collect::<Vec<_>>().get(1..3).map(|v| (v[0], v[1])))
            .filter(|(kind, name)| *kind == "T" && name.starts_with("fmi2"))
            .map(|(_, name)| name)
            .collect();
        assert_eq!(exported.len(), NAMES.len(), "{}: {exported:?}", lib.display());
        for n in NAMES {
            assert!(exported.contains(&n), "{}: {n} missing", lib.display());
        }
        eprintln!("{}: {} fmi2 functions exported", lib.display(), NAMES.len());
    }
}
