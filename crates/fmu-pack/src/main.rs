//! `fmu-pack`: packs `<out>/<Id>.fmu` for the two FMUs and `<out>/LauncherSystem.ssp`, and
//! writes every generated text file under `<out>` only (checklist 1-2):
//! `<out>/modelDescription/<Id>.xml` and `<out>/docs/interface/*.md`. The committed copies
//! (`modelDescription/`, `docs/interface/` of the repository) are checked against the
//! generator by `crates/fmu-pack/tests/committed_files.rs`; `fmu-pack --refresh-committed`
//! rewrites them (or `UPDATE_GOLDEN=1` on that test).
//!
//! Archive layout of each FMU:
//! - `modelDescription.xml` ([`fmu_pack::model_description::write_model_description`]),
//! - `binaries/linux64/<Id>.so` (cargo's `lib<crate>.so` from `--lib-dir`, renamed, as
//!   built: the release profile strips its debug information (`strip = "debuginfo"`: the
//!   code and the symbol table stay, 1.1 MB instead of 8.6 MB, which a master that extracts
//!   the archive at every load (fmpy) pays for); `./build-fmu --keep-debug-info` packs the
//!   `profiling` profile's libraries, line tables included, for profiling with source lines),
//! - `resources/...` (the plant: `reference_vehicle.json`; the controller: `README.txt`),
//! - `documentation/index.html` (generated from the variable table).
//!
//! Then `<out>/LauncherSystem.ssp` (SSP 1.0, [`fmu_pack::ssp`]): `SystemStructure.ssd`,
//! `resources/<Id>.ssv` (the reference mission's parameter sets) and `resources/<Id>.fmu`
//! (the two archives just packed), with the same entry rules.
//!
//! Entries use `/`, none starts with `/` or `.`, every entry is deflated, no ZIP64, no
//! links, no directory entries; timestamps are fixed (1980-01-01) so that the same inputs
//! give the same bytes.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Parser;
use fmi2_export::{FmiModel, Start, Variable};
use fmu_pack::model_description::write_model_description;
use launcher_models::attitude_controller::AttitudeControllerFmu;
use launcher_models::launcher_plant::LauncherPlantFmu;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// What goes into one FMU besides the XML and the library.
struct Spec {
    /// Cargo's library name (`lib<crate>.so`).
    cargo_lib: &'static str,
    /// Files under `resources/`: (archive name below `resources/`, contents).
    resources: Vec<(String, Vec<u8>)>,
    /// One paragraph for the documentation page.
    summary: &'static str,
}

/// Packs the LauncherPlant and AttitudeController FMUs and the LauncherSystem SSP.
#[derive(Parser, Debug)]
#[command(name = "fmu-pack", version, about)]
struct Options {
    /// The repository root (where `resources/reference_vehicle.json` is).
    #[arg(long, default_value = ".")]
    root: PathBuf,
    /// Output directory of the FMUs, the SSP and the generated text files [default: <root>/dist].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Where cargo put `liblauncher_plant.so` and `libattitude_controller.so`
    /// [default: <root>/target/release].
    #[arg(long)]
    lib_dir: Option<PathBuf>,
    /// Also rewrite the committed generated files under <root> (`modelDescription/<Id>.xml`,
    /// `docs/interface/*.md`) where they differ from the generator, then pack as usual.
    #[arg(long)]
    refresh_committed: bool,
}

/// Minimal HTML escaping for text and attribute values.
fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

fn start_text(v: &Variable) -> String {
    match &v.start {
        Start::None => String::new(),
        Start::Real(x) => format!("{x}"),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => b.to_string(),
        Start::String(s) => format!("\"{s}\""),
    }
}

/// `documentation/index.html`: what the FMU is, then one table per causality group.
fn documentation<M: FmiModel>(summary: &str) -> String {
    let vars = M::variables();
    let exp = M::default_experiment();
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    h.push_str(&format!("<title>{} (FMI 2.0 Co-Simulation)</title>\n", esc(M::MODEL_NAME)));
    h.push_str("<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}th{background:#eee}</style>\n");
    h.push_str("</head>\n<body>\n");
    h.push_str(&format!("<h1>{}</h1>\n", esc(M::MODEL_NAME)));
    h.push_str(&format!("<p>{}</p>\n", esc(M::DESCRIPTION)));
    h.push_str(&format!("<p>{}</p>\n", esc(summary)));
    h.push_str("<ul>\n");
    h.push_str("<li>Standard: FMI 2.0, Co-Simulation only; platform <code>linux64</code></li>\n");
    h.push_str(&format!("<li>modelIdentifier: <code>{}</code></li>\n", esc(M::MODEL_IDENTIFIER)));
    h.push_str(&format!("<li>GUID: <code>{}</code></li>\n", esc(M::GUID)));
    h.push_str(&format!("<li>Generation tool: {}</li>\n", esc(M::GENERATION_TOOL)));
    h.push_str(&format!(
        "<li>Default experiment: start {} s, stop {} s, step {} s</li>\n",
        exp.start_time, exp.stop_time, exp.step_size
    ));
    h.push_str("<li>Capabilities: variable communication step size, get/set and serialize FMU state</li>\n");
    h.push_str(&format!("<li>Variables: {}</li>\n", vars.len()));
    h.push_str("</ul>\n");
    for (title, causalities) in fmu_pack::VARIABLE_GROUPS {
        let rows: Vec<&Variable> = vars.iter().filter(|v| causalities.contains(&v.causality)).collect();
        if rows.is_empty() {
            continue;
        }
        h.push_str(&format!("<h2>{title} ({})</h2>\n<table>\n", rows.len()));
        h.push_str("<tr><th>name</th><th>valueReference</th><th>type</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>\n");
        for v in rows {
            let bound = |b: Option<f64>| b.map(|x| format!("{x}")).unwrap_or_default();
            h.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                esc(&v.name),
                v.value_reference,
                v.kind,
                format!("{:?}", v.causality).to_lowercase(),
                format!("{:?}", v.variability).to_lowercase(),
                esc(v.unit.unwrap_or("")),
                esc(&start_text(v)),
                bound(v.min),
                bound(v.max),
                esc(&v.description),
            ));
        }
        h.push_str("</table>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

/// Checks an archive entry name against checklist 2.
fn check_entry_name(name: &str) -> Result<()> {
    if name.is_empty()
        || name.starts_with('/')
        || name.starts_with('.')
        || name.contains('\\')
        || name.split('/').any(|p| p.is_empty() || p == "." || p == "..")
    {
        bail!("illegal archive entry name {name:?}");
    }
    Ok(())
}

fn pack<M: FmiModel>(out: &Path, lib_dir: &Path, spec: &Spec) -> Result<PathBuf> {
    let id = M::MODEL_IDENTIFIER;
    let xml = write_model_description::<M>();
    let lib_path = lib_dir.join(format!("lib{}.so", spec.cargo_lib));
    if !lib_path.is_file() {
        bail!(
            "{}: not found (build it first: cargo build --release -p {})",
            lib_path.display(),
            spec.cargo_lib.replace('_', "-")
        );
    }
    let lib = fs::read(&lib_path).with_context(|| lib_path.display().to_string())?;
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes(), 0o644),
        (format!("binaries/linux64/{id}.so"), lib, 0o755),
        ("documentation/index.html".into(), documentation::<M>(spec.summary).into_bytes(), 0o644),
    ];
    for (name, data) in &spec.resources {
        entries.push((format!("resources/{name}"), data.clone(), 0o644));
    }
    let fmu_path = out.join(format!("{id}.fmu"));
    write_zip(&fmu_path, &entries)?;
    Ok(fmu_path)
}

/// `<out>/fmi3/<Id>.fmu`: the FMI 3.0 Co-Simulation FMU of the same library (its `fmi3*`
/// symbols, `export_fmi3!`), under the FMI 3.0 platform tuple `binaries/x86_64-linux/`, with
/// the FMI 3.0 model description and documentation and the same resources but the FMI 2.0
/// README.
fn pack3<M: fmi3_export::Fmi3Model>(out: &Path, lib_dir: &Path, spec: &Spec) -> Result<PathBuf> {
    use fmu_pack::model_description3::{documentation3, write_model_description3};
    let id = M::MODEL_IDENTIFIER;
    let lib_path = lib_dir.join(format!("lib{}.so", spec.cargo_lib));
    let lib = fs::read(&lib_path).with_context(|| lib_path.display().to_string())?;
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![
        ("modelDescription.xml".into(), write_model_description3::<M>().into_bytes(), 0o644),
        (format!("binaries/x86_64-linux/{id}.so"), lib, 0o755),
        ("documentation/index.html".into(), documentation3::<M>(spec.summary).into_bytes(), 0o644),
    ];
    for (name, data) in spec.resources.iter().filter(|(n, _)| n != "README.txt") {
        entries.push((format!("resources/{name}"), data.clone(), 0o644));
    }
    let fmu_path = out.join("fmi3").join(format!("{id}.fmu"));
    write_zip(&fmu_path, &entries)?;
    Ok(fmu_path)
}

/// Writes a deterministic archive (fixed timestamps, deflated, no directory entries) through
/// `<path>.part`, renamed when complete.
fn write_zip(path: &Path, entries: &[(String, Vec<u8>, u32)]) -> Result<()> {
    let dir = path.parent().unwrap_or(Path::new("."));
    fs::create_dir_all(dir).with_context(|| dir.display().to_string())?;
    let mut tmp_path = path.as_os_str().to_owned();
    tmp_path.push(".part");
    let tmp_path = PathBuf::from(tmp_path);
    let file = fs::File::create(&tmp_path).with_context(|| tmp_path.display().to_string())?;
    let mut zip = ZipWriter::new(file);
    for (name, data, mode) in entries {
        check_entry_name(name)?;
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(*mode)
            .large_file(false);
        zip.start_file(name.as_str(), options).with_context(|| name.clone())?;
        zip.write_all(data).with_context(|| name.clone())?;
    }
    zip.finish().with_context(|| tmp_path.display().to_string())?;
    fs::rename(&tmp_path, path).with_context(|| path.display().to_string())?;
    Ok(())
}

/// `<out>/LauncherSystem.ssp` around the two packed FMUs.
fn pack_ssp(out: &Path, fmus: &[PathBuf]) -> Result<PathBuf> {
    let mut entries: Vec<(String, Vec<u8>, u32)> =
        vec![("SystemStructure.ssd".into(), fmu_pack::ssp::system_structure()?.into_bytes(), 0o644)];
    for (name, xml) in fmu_pack::ssp::parameter_sets()? {
        entries.push((name, xml.into_bytes(), 0o644));
    }
    for p in fmus {
        let name = p.file_name().and_then(|n| n.to_str()).with_context(|| format!("{}: no file name", p.display()))?;
        let data = fs::read(p).with_context(|| p.display().to_string())?;
        entries.push((format!("resources/{name}"), data, 0o644));
    }
    let path = out.join(format!("{}.ssp", fmu_pack::ssp::SYSTEM_NAME));
    write_zip(&path, &entries)?;
    Ok(path)
}

/// Writes the generated text files ([`fmu_pack::generated_files`]) below `dir`, only those
/// whose contents differ; says which it changed when `announce`.
fn write_generated(dir: &Path, announce: bool) -> Result<()> {
    for (rel, text) in fmu_pack::generated_files() {
        let path = dir.join(&rel);
        if fs::read_to_string(&path).ok().as_deref() == Some(text.as_str()) {
            continue;
        }
        if let Some(parent) = path.parent() {
            fs::create_dir_all(parent).with_context(|| parent.display().to_string())?;
        }
        fs::write(&path, &text).with_context(|| path.display().to_string())?;
        if announce {
            eprintln!("fmu-pack: updated {}", path.display());
        }
    }
    Ok(())
}

fn main() -> Result<()> {
    let opts = Options::parse();
    let out = opts.out.clone().unwrap_or_else(|| opts.root.join("dist"));
    let lib_dir = opts.lib_dir.clone().unwrap_or_else(|| opts.root.join("target").join("release"));
    write_generated(&out, false)?;
    if opts.refresh_committed {
        write_generated(&opts.root, true)?;
    }
    let vehicle_path = opts.root.join("resources").join("reference_vehicle.json");
    let vehicle = fs::read(&vehicle_path).with_context(|| vehicle_path.display().to_string())?;
    let plant = Spec {
        cargo_lib: "launcher_plant",
        resources: vec![("reference_vehicle.json".into(), vehicle)],
        summary: "The plant: a 6DOF model of a three-stage micro-launcher (translational dynamics over a rotating J2 Earth, rigid-body rotation, aerodynamics, thrust vector control and roll RCS with first-order actuators). Its inputs are the actuator commands of the AttitudeController FMU; every output depends on the state only (dependencies=\"\"). The vehicle data are parameters (tables with row counts); resources/reference_vehicle.json holds the built-in reference vehicle in the format the parameter vehicle.file reads.",
    };
    let controller = Spec {
        cargo_lib: "attitude_controller",
        resources: vec![(
            "README.txt".into(),
            b"AttitudeController FMU (FMI 2.0 Co-Simulation)\n\n\
This FMU needs no resource files. It is the guidance and attitude controller of the\n\
micro-launcher: connect its inputs to the LauncherPlant outputs of the same names and its\n\
command.u_l/u_m/u_n and engine.cutoff outputs to the plant's inputs of the same names.\n\
Its outputs are held from the last sample (dependencies=\"\"), so the loop is not algebraic.\n\
See documentation/index.html for the variable list.\n"
                .to_vec(),
        )],
        summary: "The controller: guidance phases (vertical flight, pitch-over, constant pitch, gravity turn, coast, semi-major-axis raise, circularisation) and the command laws of the paper, sampled once per communication step. Its inputs are the LauncherPlant outputs of the same names; its outputs (commands, cut-off, phase) are held from the last sample and declare dependencies=\"\".",
    };
    let a = pack::<LauncherPlantFmu>(&out, &lib_dir, &plant)?;
    let b = pack::<AttitudeControllerFmu>(&out, &lib_dir, &controller)?;
    let ssp = pack_ssp(&out, &[a.clone(), b.clone()])?;
    let a3 = pack3::<LauncherPlantFmu>(&out, &lib_dir, &plant)?;
    let b3 = pack3::<AttitudeControllerFmu>(&out, &lib_dir, &controller)?;
    for p in [a, b, ssp, a3, b3] {
        let size = fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
        println!("{} ({} bytes)", display_path(&p), size);
    }
    Ok(())
}

fn display_path(p: &Path) -> String {
    fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf()).display().to_string()
}
