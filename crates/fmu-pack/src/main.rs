//! `fmu-pack`: writes `modelDescription/<Id>.xml` and packs `<out>/<Id>.fmu` for the two
//! FMUs of the crate (checklist 1-2).
//!
//! Archive layout of each FMU:
//! - `modelDescription.xml` (from [`write_model_description`], identical to the committed
//!   `modelDescription/<Id>.xml` that `tests/model_descriptions.rs` checks),
//! - `binaries/linux64/<Id>.so` (cargo's `lib<crate>.so`, renamed, its debug information
//!   removed by binutils' `strip --strip-debug`: the code and the symbol table stay, the
//!   library goes from about 8.6 MB to 1.1 MB and the FMU from 2.4 MB to 0.5 MB, which a
//!   master that extracts the archive at every load (fmpy) pays for; `--keep-debug-info`
//!   packs it as built, for profiling with source lines),
//! - `resources/...` (the plant: `reference_vehicle.json`; the controller: `README.txt`),
//! - `documentation/index.html` (generated from the variable table).
//!
//! Then `<out>/LauncherSystem.ssp` (SSP 1.0, [`fmu_pack::ssp`]): `SystemStructure.ssd`,
//! `resources/<Id>.ssv` (the reference mission's parameter sets) and `resources/<Id>.fmu`
//! (the two archives just packed), with the same entry rules.
//!
//! It also writes the Markdown interface tables `docs/interface/<Id>.md` for the README
//! ([`fmu_pack::interface_docs`], checked by `crates/fmu-pack/tests/interface_docs.rs`).
//!
//! Entries use `/`, none starts with `/` or `.`, every entry is deflated, no ZIP64, no
//! links, no directory entries; timestamps are fixed (1980-01-01) so that the same inputs
//! give the same bytes.
//!
//! Usage: `fmu-pack [--out DIR] [--lib-dir DIR] [--root DIR] [--model-descriptions DIR]
//! [--interface-docs DIR] [--keep-debug-info]` (defaults: `dist`, `<root>/target/release`,
//! the current directory, `<root>/modelDescription`, `<root>/docs/interface`).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use microlauncher::fmi::{write_model_description, FmiModel, Start, Variable};
use microlauncher::models::attitude_controller::AttitudeControllerFmu;
use microlauncher::models::launcher_plant::LauncherPlantFmu;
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

struct Options {
    root: PathBuf,
    out: PathBuf,
    lib_dir: PathBuf,
    md_dir: PathBuf,
    docs_dir: PathBuf,
    /// Pack the libraries as cargo built them, debug information included.
    keep_debug_info: bool,
}

fn usage() -> &'static str {
    "usage: fmu-pack [--out DIR] [--lib-dir DIR] [--root DIR] [--model-descriptions DIR] [--interface-docs DIR] [--keep-debug-info]\n\
     Writes <model-descriptions>/<Id>.xml, <interface-docs>/<Id>.md and <out>/<Id>.fmu for LauncherPlant and AttitudeController.\n\
     The libraries are packed without their debug information (strip --strip-debug) unless --keep-debug-info.\n\
     Defaults: --root . --out <root>/dist --lib-dir <root>/target/release --model-descriptions <root>/modelDescription\n\
     --interface-docs <root>/docs/interface"
}

fn parse_args() -> Result<Options, String> {
    let mut root = PathBuf::from(".");
    let (mut out, mut lib_dir, mut md_dir, mut docs_dir) = (None, None, None, None);
    let mut keep_debug_info = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |name: &str| args.next().ok_or_else(|| format!("{name} needs a value\n{}", usage()));
        match a.as_str() {
            "--out" => out = Some(PathBuf::from(value("--out")?)),
            "--lib-dir" => lib_dir = Some(PathBuf::from(value("--lib-dir")?)),
            "--root" => root = PathBuf::from(value("--root")?),
            "--model-descriptions" => md_dir = Some(PathBuf::from(value("--model-descriptions")?)),
            "--interface-docs" => docs_dir = Some(PathBuf::from(value("--interface-docs")?)),
            "--keep-debug-info" => keep_debug_info = true,
            "-h" | "--help" => {
                println!("{}", usage());
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other:?}\n{}", usage())),
        }
    }
    Ok(Options {
        out: out.unwrap_or_else(|| root.join("dist")),
        lib_dir: lib_dir.unwrap_or_else(|| root.join("target").join("release")),
        md_dir: md_dir.unwrap_or_else(|| root.join("modelDescription")),
        docs_dir: docs_dir.unwrap_or_else(|| root.join("docs").join("interface")),
        keep_debug_info,
        root,
    })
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
fn check_entry_name(name: &str) -> Result<(), String> {
    if name.is_empty() || name.starts_with('/') || name.starts_with('.') || name.contains('\\') || name.split('/').any(|p| p.is_empty() || p == "." || p == "..") {
        return Err(format!("illegal archive entry name {name:?}"));
    }
    Ok(())
}

fn pack<M: FmiModel>(opts: &Options, spec: &Spec) -> Result<PathBuf, String> {
    let id = M::MODEL_IDENTIFIER;
    let xml = write_model_description::<M>();

    fs::create_dir_all(&opts.md_dir).map_err(|e| format!("{}: {e}", opts.md_dir.display()))?;
    let md_path = opts.md_dir.join(format!("{id}.xml"));
    if fs::read_to_string(&md_path).ok().as_deref() != Some(xml.as_str()) {
        fs::write(&md_path, &xml).map_err(|e| format!("{}: {e}", md_path.display()))?;
        eprintln!("fmu-pack: updated {}", md_path.display());
    }

    let lib_path = opts.lib_dir.join(format!("lib{}.so", spec.cargo_lib));
    if !lib_path.is_file() {
        return Err(format!(
            "{}: not found (build it first: cargo build --release -p {})",
            lib_path.display(),
            spec.cargo_lib.replace('_', "-")
        ));
    }
    let lib = if opts.keep_debug_info { fs::read(&lib_path).map_err(|e| format!("{}: {e}", lib_path.display()))? } else { without_debug_info(&lib_path)? };

    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes(), 0o644),
        (format!("binaries/linux64/{id}.so"), lib, 0o755),
        ("documentation/index.html".into(), documentation::<M>(spec.summary).into_bytes(), 0o644),
    ];
    for (name, data) in &spec.resources {
        entries.push((format!("resources/{name}"), data.clone(), 0o644));
    }

    let fmu_path = opts.out.join(format!("{id}.fmu"));
    write_zip(&fmu_path, &entries)?;
    Ok(fmu_path)
}

/// The library at `path` without its debug sections, by binutils' `strip --strip-debug`
/// into a temporary file (the machine code and the symbol table are unchanged). Without a
/// runnable `strip` the library is packed as it is, with a warning.
fn without_debug_info(path: &Path) -> Result<Vec<u8>, String> {
    let tmp = std::env::temp_dir().join(format!(
        "fmu-pack-{}-{}",
        std::process::id(),
        path.file_name().map_or_else(|| "lib.so".into(), |n| n.to_string_lossy().into_owned())
    ));
    let run = std::process::Command::new("strip").arg("--strip-debug").arg("-o").arg(&tmp).arg(path).output();
    let result = match run {
        Ok(o) if o.status.success() => fs::read(&tmp).map_err(|e| format!("{}: {e}", tmp.display())),
        Ok(o) => Err(format!(
            "strip --strip-debug {} failed ({}): {}",
            path.display(),
            o.status,
            String::from_utf8_lossy(&o.stderr).trim()
        )),
        Err(e) => {
            eprintln!(
                "fmu-pack: warning: cannot run strip ({e}; it comes with binutils): packing {} with its debug information",
                path.display()
            );
            fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
        }
    };
    let _ = fs::remove_file(&tmp);
    result
}

/// Writes a deterministic archive (fixed timestamps, deflated, no directory entries) through
/// `<path>.part`, renamed when complete.
fn write_zip(path: &Path, entries: &[(String, Vec<u8>, u32)]) -> Result<(), String> {
    let dir = path.parent().unwrap_or(Path::new("."));
    fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut tmp_path = path.as_os_str().to_owned();
    tmp_path.push(".part");
    let tmp_path = PathBuf::from(tmp_path);
    let file = fs::File::create(&tmp_path).map_err(|e| format!("{}: {e}", tmp_path.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, data, mode) in entries {
        check_entry_name(name)?;
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(*mode)
            .large_file(false);
        zip.start_file(name.as_str(), options).map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(data).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("{}: {e}", tmp_path.display()))?;
    fs::rename(&tmp_path, path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}

/// `<out>/LauncherSystem.ssp` around the two packed FMUs.
fn pack_ssp(out: &Path, fmus: &[PathBuf]) -> Result<PathBuf, String> {
    let mut entries: Vec<(String, Vec<u8>, u32)> =
        vec![("SystemStructure.ssd".into(), fmu_pack::ssp::system_structure()?.into_bytes(), 0o644)];
    for (name, xml) in fmu_pack::ssp::parameter_sets()? {
        entries.push((name, xml.into_bytes(), 0o644));
    }
    for p in fmus {
        let name = p.file_name().and_then(|n| n.to_str()).ok_or_else(|| format!("{}: no file name", p.display()))?;
        let data = fs::read(p).map_err(|e| format!("{}: {e}", p.display()))?;
        entries.push((format!("resources/{name}"), data, 0o644));
    }
    let path = out.join(format!("{}.ssp", fmu_pack::ssp::SYSTEM_NAME));
    write_zip(&path, &entries)?;
    Ok(path)
}

/// Writes `<docs_dir>/<Id>.md` for both FMUs (only files whose contents change).
fn write_interface_docs(docs_dir: &Path) -> Result<(), String> {
    fs::create_dir_all(docs_dir).map_err(|e| format!("{}: {e}", docs_dir.display()))?;
    for (file, md) in fmu_pack::interface_docs() {
        let path = docs_dir.join(file);
        if fs::read_to_string(&path).ok().as_deref() != Some(md.as_str()) {
            fs::write(&path, &md).map_err(|e| format!("{}: {e}", path.display()))?;
            eprintln!("fmu-pack: updated {}", path.display());
        }
    }
    Ok(())
}

fn run() -> Result<(), String> {
    let opts = parse_args()?;
    write_interface_docs(&opts.docs_dir)?;
    let vehicle_path = opts.root.join("resources").join("reference_vehicle.json");
    let vehicle = fs::read(&vehicle_path).map_err(|e| format!("{}: {e}", vehicle_path.display()))?;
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
    let a = pack::<LauncherPlantFmu>(&opts, &plant)?;
    let b = pack::<AttitudeControllerFmu>(&opts, &controller)?;
    let ssp = pack_ssp(&opts.out, &[a.clone(), b.clone()])?;
    for p in [a, b, ssp] {
        let size = fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
        println!("{} ({} bytes)", display_path(&p), size);
    }
    Ok(())
}

fn display_path(p: &Path) -> String {
    fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf()).display().to_string()
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-pack: error: {e}");
            ExitCode::FAILURE
        }
    }
}
