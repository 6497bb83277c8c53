//! The generated modelDescription.xml of both FMUs: it builds (the variable tables pass the
//! layer's legality checks) and the committed copies under modelDescription/ are current.

use microlauncher::fmi::write_model_description;
use microlauncher::models::attitude_controller::AttitudeControllerFmu;
use microlauncher::models::launcher_plant::LauncherPlantFmu;

fn check_current(file: &str, xml: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription").join(file);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, xml).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == xml,
        "{} is stale: regenerate with `UPDATE_GOLDEN=1 cargo test --test model_descriptions` (or ./build-fmu)",
        path.display()
    );
}

#[test]
fn launcher_plant_model_description_is_current() {
    let xml = write_model_description::<LauncherPlantFmu>();
    for name in ["altitude", "speed", "mach", "dynamic_pressure", "mass", "thrust", "orbit.semi_major_axis", "orbit.eccentricity", "orbit.inclination", "orbit.perigee_altitude", "orbit.apogee_altitude", "command.u_l", "command.u_m", "command.u_n"] {
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name} missing");
    }
    check_current("LauncherPlant.xml", &xml);
}

#[test]
fn attitude_controller_model_description_is_current() {
    let xml = write_model_description::<AttitudeControllerFmu>();
    assert!(xml.contains("name=\"guidance.phase\""));
    check_current("AttitudeController.xml", &xml);
}
