//! `mission-runner`: flies the reference mission by coupling dist/LauncherPlant.fmu and
//! dist/AttitudeController.fmu through their FMI 2.0 C API, and writes out/mission.csv
//! and out/summary.json.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use microlauncher::mission::Sample;
use mission_runner::fmu::Fmu;
use mission_runner::master::{Master, RunOptions, StopReason, END_OF_MISSION_PHASE};
use mission_runner::report::{extremes_text, summary_json, RunInfo};

const USAGE: &str = "\
Usage: mission-runner [OPTIONS]

Flies the reference mission: couples the LauncherPlant and AttitudeController FMUs
(FMI 2.0 Co-Simulation, through their C API) with a fixed-step Jacobi master.

Options:
  --plant PATH        LauncherPlant FMU (.fmu file or extracted directory) [dist/LauncherPlant.fmu]
  --controller PATH   AttitudeController FMU [dist/AttitudeController.fmu]
  --step H            communication step [s] [0.01]
  --stop T            stop time [s] [7000]
  --coast T           coast after the end of mission (phase 8) [s] [5700, one orbital period]
  --csv-every T       CSV sample interval [s] [0.1]
  --out DIR           output directory for mission.csv and summary.json [out]
  --set NAME=VALUE    set a parameter of either FMU before initialisation (repeatable);
                      the value is read by the variable's type (Real, Integer, Boolean, String)
  --verbose           print the connection table and echo the FMUs' event messages
  --quiet             no progress lines on stderr
  -h, --help          this text
";

struct Args {
    plant: PathBuf,
    controller: PathBuf,
    opts: RunOptions,
    csv_every: f64,
    out: PathBuf,
    verbose: bool,
    quiet: bool,
}

fn parse_args() -> Result<Option<Args>, String> {
    let mut a = Args {
        plant: PathBuf::from("dist/LauncherPlant.fmu"),
        controller: PathBuf::from("dist/AttitudeController.fmu"),
        opts: RunOptions::default(),
        csv_every: 0.1,
        out: PathBuf::from("out"),
        verbose: false,
        quiet: false,
    };
    let mut it = std::env::args().skip(1);
    let number = |flag: &str, v: Option<String>| -> Result<f64, String> {
        let v = v.ok_or_else(|| format!("{flag} needs a value"))?;
        let x: f64 = v.parse().map_err(|_| format!("{flag}: {v:?} is not a number"))?;
        if !x.is_finite() || x < 0.0 {
            return Err(format!("{flag}: {v} must be finite and non-negative"));
        }
        Ok(x)
    };
    while let Some(arg) = it.next() {
        // --flag=value is accepted as well as --flag value.
        let (flag, inline) = match arg.split_once('=') {
            Some((f, v)) if f.starts_with("--") => (f.to_string(), Some(v.to_string())),
            _ => (arg.clone(), None),
        };
        let mut value = || inline.clone().or_else(|| it.next());
        match flag.as_str() {
            "-h" | "--help" => {
                print!("{USAGE}");
                return Ok(None);
            }
            "--plant" => a.plant = value().ok_or("--plant needs a path")?.into(),
            "--controller" => a.controller = value().ok_or("--controller needs a path")?.into(),
            "--out" => a.out = value().ok_or("--out needs a directory")?.into(),
            "--step" => a.opts.step = number("--step", value())?,
            "--stop" => a.opts.stop = number("--stop", value())?,
            "--coast" => a.opts.coast = number("--coast", value())?,
            "--csv-every" => a.csv_every = number("--csv-every", value())?,
            "--set" => {
                let v = value().ok_or("--set needs NAME=VALUE")?;
                let (n, x) = v.split_once('=').ok_or_else(|| format!("--set {v:?}: expected NAME=VALUE"))?;
                a.opts.sets.push((n.trim().to_string(), x.to_string()));
            }
            "--verbose" | "-v" => a.verbose = true,
            "--quiet" | "-q" => a.quiet = true,
            other => return Err(format!("unknown argument {other:?} (see --help)")),
        }
    }
    if a.opts.step <= 0.0 {
        return Err("--step must be positive".into());
    }
    a.opts.echo_events = a.verbose;
    Ok(Some(a))
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(Some(a)) => a,
        Ok(None) => return ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("mission-runner: {e}");
            return ExitCode::from(2);
        }
    };
    match run(&args) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("mission-runner: {e}");
            ExitCode::from(2)
        }
    }
}

/// Progress on stderr: every 50 s of simulated time up to the end of mission, then every
/// 10 % of the coast.
struct Progress {
    next_s: f64,
    coast_start: Option<f64>,
    coast_s: f64,
}

impl Progress {
    fn line(s: &Sample) {
        eprintln!(
            "  t = {:8.2} s  phase {}  stage {}  altitude {:9.3} km  speed {:8.2} m/s",
            s.time_s,
            s.phase,
            s.stage,
            s.altitude_m / 1e3,
            s.speed_m_s
        );
    }
    fn observe(&mut self, s: &Sample, h: f64) {
        if s.phase == END_OF_MISSION_PHASE && self.coast_start.is_none() {
            self.coast_start = Some(s.time_s);
            eprintln!("  end of mission at t = {:.2} s; coasting {:.0} s", s.time_s, self.coast_s);
            Self::line(s);
            self.next_s = s.time_s + (0.1 * self.coast_s).max(h);
            return;
        }
        if s.time_s + 0.5 * h >= self.next_s {
            Self::line(s);
            let every = if self.coast_start.is_some() { (0.1 * self.coast_s).max(h) } else { 50.0 };
            while self.next_s <= s.time_s + 0.5 * h {
                self.next_s += every;
            }
        }
    }
}

fn run(args: &Args) -> Result<bool, String> {
    let h = args.opts.step;
    let plant = Fmu::open(&args.plant).map_err(|e| format!("cannot open the plant FMU: {e}"))?;
    let controller = Fmu::open(&args.controller).map_err(|e| format!("cannot open the controller FMU: {e}"))?;
    println!(
        "mission-runner: {} ({}) + {} ({}), Jacobi, h = {h} s, stop {} s, coast after the end of mission {} s",
        plant.md.model_identifier,
        args.plant.display(),
        controller.md.model_identifier,
        args.controller.display(),
        args.opts.stop,
        args.opts.coast
    );
    let mut master = Master::new(vec![plant, controller], &args.opts)?;
    if args.verbose {
        print!("{}", master.connection_table());
    } else {
        println!("{} connections (every input connected; --verbose lists them)", master.connections.len());
    }
    master.initialise(&args.opts)?;

    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let csv_path = args.out.join("mission.csv");
    let file = std::fs::File::create(&csv_path).map_err(|e| format!("{}: {e}", csv_path.display()))?;
    let mut csv = std::io::BufWriter::new(file);
    writeln!(csv, "{}", Sample::CSV_HEADER).map_err(|e| e.to_string())?;
    let stride = ((args.csv_every / h).round() as usize).max(1);
    let mut last_written = None;
    let mut io_error = None;
    let mut progress = Progress { next_s: 0.0, coast_start: None, coast_s: args.opts.coast };
    if !args.quiet {
        eprintln!("flying (progress every 50 s, then every 10 % of the coast):");
    }
    let result = master.run(&args.opts, |k, s| {
        if k % stride == 0 {
            if let Err(e) = writeln!(csv, "{}", s.csv_row()) {
                io_error.get_or_insert(e);
            }
            last_written = Some(k);
        }
        if !args.quiet {
            progress.observe(s, h);
        }
    })?;
    if last_written != Some(result.steps) {
        writeln!(csv, "{}", result.summary.last.csv_row()).map_err(|e| e.to_string())?;
    }
    if let Some(e) = io_error {
        return Err(format!("{}: {e}", csv_path.display()));
    }
    csv.flush().map_err(|e| format!("{}: {e}", csv_path.display()))?;
    if !args.quiet {
        Progress::line(&result.summary.last);
    }
    let terminate_errors = if result.failure.is_none() { master.terminate() } else { Vec::new() };

    println!();
    print!("{}", result.summary.report());
    print!("{}", extremes_text(&result));
    let sim = result.summary.last.time_s;
    println!(
        "Stopped at t = {sim:.2} s ({}), {} communication steps",
        match &result.stop_reason {
            StopReason::EndOfMissionCoast { end_of_mission_s } => format!("end of mission at {end_of_mission_s:.2} s + {} s coast", args.opts.coast),
            StopReason::StopTime => "stop time".into(),
            StopReason::StepFailed => "a DoStep failed".into(),
        },
        result.steps
    );
    println!("Wall time {:.3} s, real-time factor {:.1} (simulated s per wall s)", result.wall_s, sim / result.wall_s.max(1e-12));
    let ok = result.failure.is_none() && terminate_errors.is_empty();
    if let Some(f) = &result.failure {
        println!("FAILURE: {f}");
    }
    for e in &terminate_errors {
        println!("FAILURE: {e}");
    }

    let info = RunInfo {
        step_s: h,
        stop_s: args.opts.stop,
        coast_s: args.opts.coast,
        sets: &args.opts.sets,
        plant_fmu: &args.plant.display().to_string(),
        controller_fmu: &args.controller.display().to_string(),
    };
    let json_path = args.out.join("summary.json");
    std::fs::write(&json_path, summary_json(&result, &info)).map_err(|e| format!("{}: {e}", json_path.display()))?;
    println!("Wrote {} and {}", csv_path.display(), json_path.display());
    Ok(ok)
}
