//! The committed generated files (`modelDescription/<Id>.xml`, `docs/interface/*.md`) are
//! what the generator writes now. `UPDATE_GOLDEN=1` rewrites them (as does
//! `./build-fmu --refresh-committed`).

use std::path::PathBuf;

#[test]
fn committed_generated_files_are_current() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let update = std::env::var_os("UPDATE_GOLDEN").is_some();
    let mut stale = Vec::new();
    for (rel, text) in fmu_pack::generated_files() {
        let path = root.join(&rel);
        if update {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &text).unwrap();
        }
        if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
            stale.push(rel.display().to_string());
        }
    }
    assert!(stale.is_empty(), "stale committed files {stale:?}: refresh them with {}", fmu_pack::REFRESH_HINT);
}
