//! `null-fmu-dir DIR`: writes the extracted NullFmu (DIR/modelDescription.xml and
//! DIR/binaries/linux64/NullFmu.so, copied from the cdylib next to this executable).
fn main() {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).expect("usage: null-fmu-dir DIR"));
    let exe = std::env::current_exe().unwrap();
    let so = exe.parent().unwrap().join("libnull_fmu.so");
    assert!(so.exists(), "{} not built (cargo build --release -p null-fmu)", so.display());
    std::fs::create_dir_all(dir.join("binaries/linux64")).unwrap();
    std::fs::write(dir.join("modelDescription.xml"), fmu_pack::model_description::write_model_description::<null_fmu::NullFmu>()).unwrap();
    std::fs::copy(&so, dir.join("binaries/linux64/NullFmu.so")).unwrap();
    println!("{}", dir.display());
}
