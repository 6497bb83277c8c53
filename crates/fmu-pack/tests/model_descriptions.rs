//! The generated modelDescription.xml of both FMUs: it builds (the variable tables pass the
//! layer's legality checks) and names the coupling variables (that the committed copies
//! under modelDescription/ are current is `tests/committed_files.rs`).

use fmu_pack::model_description::write_model_description;
use launcher_models::attitude_controller::AttitudeControllerFmu;
use launcher_models::launcher_plant::LauncherPlantFmu;

#[test]
fn launcher_plant_model_description_is_current() {
    let xml = write_model_description::<LauncherPlantFmu>();
    for name in [
        "altitude",
        "speed",
        "mach",
        "dynamic_pressure",
        "mass",
        "thrust",
        "orbit.semi_major_axis",
        "orbit.eccentricity",
        "orbit.inclination",
        "orbit.perigee_altitude",
        "orbit.apogee_altitude",
        "command.u_l",
        "command.u_m",
        "command.u_n",
    ] {
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name} missing");
    }
}

#[test]
fn attitude_controller_model_description_is_current() {
    let xml = write_model_description::<AttitudeControllerFmu>();
    assert!(xml.contains("name=\"guidance.phase\""));
}
