//! `fmi-testmodel-dir DIR`: writes the extracted test-model FMU (DIR/modelDescription.xml and
//! DIR/binaries/linux64/fmi_testmodel.so, copied from the cdylib next to this executable),
//! for the Python tests that drive the layer through fmpy (Co-Simulation and Model Exchange).
use anyhow::{bail, Context, Result};

fn main() -> Result<()> {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).context("usage: fmi-testmodel-dir DIR")?);
    let exe = std::env::current_exe().context("the path of fmi-testmodel-dir")?;
    let so = exe.parent().context("the directory of fmi-testmodel-dir")?.join("libfmi_testmodel.so");
    if !so.exists() {
        bail!("{} not built (cargo build --release -p fmi-testmodel)", so.display());
    }
    let bin = dir.join("binaries/linux64");
    std::fs::create_dir_all(&bin).with_context(|| bin.display().to_string())?;
    let xml = fmu_pack::model_description::try_write_model_description::<fmi_testmodel::TestModel>()?;
    std::fs::write(dir.join("modelDescription.xml"), xml).with_context(|| dir.display().to_string())?;
    std::fs::copy(&so, bin.join("fmi_testmodel.so")).with_context(|| so.display().to_string())?;
    println!("{}", dir.display());
    Ok(())
}
