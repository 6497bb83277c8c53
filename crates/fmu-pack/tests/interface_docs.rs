//! The generated interface tables docs/interface/<Id>.md have the expected shape (that
//! the committed copies are current is `tests/committed_files.rs`).

fn doc(file: &str) -> String {
    fmu_pack::interface_docs()
        .into_iter()
        .find(|(f, _)| f == file)
        .unwrap_or_else(|| panic!("{file} is not generated"))
        .1
}

#[test]
fn launcher_plant_interface_is_current() {
    let md = doc("LauncherPlant.md");
    for heading in ["## Inputs (", "## Outputs (", "## Parameters ("] {
        assert!(md.contains(heading), "{heading} missing");
    }
    assert!(md.contains("| name | type | unit | start | range | description |"));
    for row in [
        "| `command.u_m` | Real | rad | 0 |",
        "| `vehicle.mass_table[i].mass` (i = 1..16) | Real | kg | varies |",
        "| `vehicle.stage[i].thrust_table[j].time` (i = 1..3, j = 1..8) | Real | s |",
        "| `vehicle.aero.b1[i]` (i = 1..12) | Real |",
        "| `vehicle.stage[i].isp` (i = 1..3) | Real | s | varies |",
    ] {
        assert!(md.contains(row), "row {row:?} missing");
    }
    assert!(md.contains("Mass table row i: mass"), "description template");
    assert!(md.contains("Stage i thrust table row j: time since lift-off"), "description template");
    // No table cell is listed one by one.
    assert!(!md.contains("mass_table[3]") && !md.contains("aero.b1[7]") && !md.contains("stage[2]"));
}

#[test]
fn attitude_controller_interface_is_current() {
    let md = doc("AttitudeController.md");
    for heading in ["## Inputs (", "## Outputs (", "## Parameters ("] {
        assert!(md.contains(heading), "{heading} missing");
    }
    assert!(md.contains("| `guidance.phase` | Integer |"));
    assert!(md.contains("| `command.u_l` | Real |"));
}
