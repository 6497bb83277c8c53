//! `null-fmu-dir DIR`: writes the extracted NullFmu (DIR/modelDescription.xml and
//! DIR/binaries/linux64/NullFmu.so, copied from the cdylib next to this executable).
use anyhow::{bail, Context, Result};

fn main() -> Result<()> {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).context("usage: null-fmu-dir DIR")?);
    let exe = std::env::current_exe().context("the path of null-fmu-dir")?;
    let so = exe.parent().context("the directory of null-fmu-dir")?.join("libnull_fmu.so");
    if !so.exists() {
        bail!("{} not built (cargo build --release -p null-fmu)", so.display());
    }
    let bin = dir.join("binaries/linux64");
    std::fs::create_dir_all(&bin).with_context(|| bin.display().to_string())?;
    let xml = fmu_pack::model_description::try_write_model_description::<null_fmu::NullFmu>()?;
    std::fs::write(dir.join("modelDescription.xml"), xml).with_context(|| dir.display().to_string())?;
    std::fs::copy(&so, bin.join("NullFmu.so")).with_context(|| so.display().to_string())?;
    println!("{}", dir.display());
    Ok(())
}
