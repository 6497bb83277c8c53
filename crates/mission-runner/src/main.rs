//! `mission-runner`: flies the reference mission by coupling dist/LauncherPlant.fmu and
//! dist/AttitudeController.fmu through their FMI 2.0 C API, and writes out/mission.csv
//! and out/summary.json.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use microlauncher::mission::Sample;
use mission_runner::fmu::Fmu;
use mission_runner::fmu::{Causality, Instance, Value};
use mission_runner::master::{CommandBias, Coupling, Master, RunOptions, StopReason, END_OF_MISSION_PHASE};
use mission_runner::report::{extremes_text, summary_json, RunInfo, FINAL_OUTPUTS};

const USAGE: &str = "\
Usage: mission-runner [OPTIONS]

Flies the reference mission: couples the LauncherPlant and AttitudeController FMUs
(FMI 2.0 Co-Simulation, through their C API) with a fixed-step master.

Options:
  --plant PATH        LauncherPlant FMU (.fmu file or extracted directory) [dist/LauncherPlant.fmu]
  --controller PATH   AttitudeController FMU [dist/AttitudeController.fmu]
  --step H            communication step [s] [0.02]
  --coupling ALG      gauss-seidel: at each point the controller's command of that point
                      drives the plant (the FMUs' dependency order) [default];
                      jacobi: every FMU's inputs from the outputs read at the point, so the
                      plant applies the previous point's command (needs --step 0.01)
  --stop T            stop time [s] [7000]
  --coast T           coast after the end of mission (phase 8) [s] [5700, one orbital period]
  --csv-every T       CSV sample interval [s] [0.1]
  --out DIR           output directory for mission.csv and summary.json [out]
  --set NAME=VALUE    set a parameter of either FMU before initialisation (repeatable);
                      the value is read by the variable's type (Real, Integer, Boolean, String)
  --bias-u-m RAD      add a constant bias to the plant's command.u_m input (from the
                      controller's output) [none]; with --bias-u-n: a thrust misalignment
  --bias-u-n RAD      the same for command.u_n [none]
  --bias-stages LIST  apply the bias only while the plant's stage output is in LIST,
                      e.g. 1,2,3 [all stages]
  --final-output NAME also report the final value of this output (repeatable; the plant's
                      if it has it, else the controller's) in summary.json's final_outputs
  --no-csv            do not write mission.csv
  --index-time        communication points t = k h (k the step index; the campaign's fmpy
                      loop) instead of t accumulated as t + h (the in-process mission's)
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
    no_csv: bool,
    final_outputs: Vec<String>,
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
        no_csv: false,
        final_outputs: Vec::new(),
    };
    let (mut bias_m, mut bias_n, mut bias_stages): (Option<f64>, Option<f64>, Option<Vec<i32>>) = (None, None, None);
    let signed = |flag: &str, v: Option<String>| -> Result<f64, String> {
        let v = v.ok_or_else(|| format!("{flag} needs a value"))?;
        let x: f64 = v.trim().parse().map_err(|_| format!("{flag}: {v:?} is not a number"))?;
        if !x.is_finite() {
            return Err(format!("{flag}: {v} must be finite"));
        }
        Ok(x)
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
            "--coupling" => {
                let v = value().ok_or("--coupling needs gauss-seidel or jacobi")?;
                a.opts.coupling = Coupling::from_name(&v).ok_or_else(|| format!("--coupling {v:?}: expected gauss-seidel or jacobi"))?;
            }
            "--stop" => a.opts.stop = number("--stop", value())?,
            "--coast" => a.opts.coast = number("--coast", value())?,
            "--csv-every" => a.csv_every = number("--csv-every", value())?,
            "--set" => {
                let v = value().ok_or("--set needs NAME=VALUE")?;
                let (n, x) = v.split_once('=').ok_or_else(|| format!("--set {v:?}: expected NAME=VALUE"))?;
                a.opts.sets.push((n.trim().to_string(), x.to_string()));
            }
            "--bias-u-m" => bias_m = Some(signed("--bias-u-m", value())?),
            "--bias-u-n" => bias_n = Some(signed("--bias-u-n", value())?),
            "--bias-stages" => {
                let v = value().ok_or("--bias-stages needs a list of stages, e.g. 1,2,3")?;
                let stages: Result<Vec<i32>, _> = v.split(',').map(|x| x.trim().parse::<i32>()).collect();
                bias_stages = Some(stages.map_err(|_| format!("--bias-stages: {v:?} is not a comma-separated list of stage numbers"))?);
            }
            "--final-output" => a.final_outputs.push(value().ok_or("--final-output needs a variable name")?),
            "--no-csv" => a.no_csv = true,
            "--index-time" => a.opts.index_time = true,
            "--verbose" | "-v" => a.verbose = true,
            "--quiet" | "-q" => a.quiet = true,
            other => return Err(format!("unknown argument {other:?} (see --help)")),
        }
    }
    if a.opts.step <= 0.0 {
        return Err("--step must be positive".into());
    }
    a.opts.echo_events = a.verbose;
    if bias_m.is_some() || bias_n.is_some() {
        a.opts.bias = Some(CommandBias { u_m: bias_m.unwrap_or(0.0), u_n: bias_n.unwrap_or(0.0), stages: bias_stages });
    } else if bias_stages.is_some() {
        return Err("--bias-stages needs --bias-u-m and/or --bias-u-n".into());
    }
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

/// Rows handed to the CSV writer thread at a time (one wake-up of the writer per batch, not
/// per row), and batches queued at most (the loop waits when the writer is that far behind).
const CSV_BATCH_ROWS: usize = 512;
const CSV_QUEUE_BATCHES: usize = 16;

/// The CSV writer: a thread that formats the samples it receives ([`Sample::write_csv_row`], the
/// header first) into `file` and flushes it when the sender is dropped. The stepping loop
/// only copies each recorded sample into the queue; the formatting, which costs about as
/// much as a quarter of the stepping, runs beside it.
fn csv_writer(file: std::fs::File) -> (std::sync::mpsc::SyncSender<Vec<Sample>>, std::thread::JoinHandle<std::io::Result<()>>) {
    let (tx, rx) = std::sync::mpsc::sync_channel::<Vec<Sample>>(CSV_QUEUE_BATCHES);
    let handle = std::thread::spawn(move || -> std::io::Result<()> {
        let mut csv = std::io::BufWriter::new(file);
        writeln!(csv, "{}", Sample::CSV_HEADER)?;
        // One text buffer for a whole batch, reused.
        let mut text = String::with_capacity(CSV_BATCH_ROWS * 320);
        for batch in rx {
            text.clear();
            for s in &batch {
                s.write_csv_row(&mut text);
                text.push('\n');
            }
            csv.write_all(text.as_bytes())?;
        }
        csv.flush()
    });
    (tx, handle)
}

/// The first FMU (plant, then controller) with an output named `name`.
fn output_owner<'a>(master: &'a Master, name: &str) -> Option<&'a Instance> {
    master.instances.iter().find(|i| i.md().variable(name).is_some_and(|v| v.causality == Causality::Output))
}

/// CPU time of the process so far (every thread, user and system) [s].
fn process_cpu_s() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: a valid pointer to a timespec.
    if unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) } != 0 {
        return f64::NAN;
    }
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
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
        "mission-runner: {} ({}) + {} ({}), {}, h = {h} s, stop {} s, coast after the end of mission {} s",
        plant.md.model_identifier,
        args.plant.display(),
        controller.md.model_identifier,
        args.controller.display(),
        args.opts.coupling.name(),
        args.opts.stop,
        args.opts.coast
    );
    let mut master = Master::new(vec![plant, controller], &args.opts)?;
    if args.verbose {
        print!("{}", master.connection_table());
    } else {
        println!("{} connections (every input connected; --verbose lists them)", master.connections.len());
    }
    for n in &args.final_outputs {
        if output_owner(&master, n).is_none() {
            return Err(format!("--final-output {n}: no FMU has an output of that name"));
        }
    }
    master.initialise(&args.opts)?;

    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let csv_path = args.out.join("mission.csv");
    let file = if args.no_csv {
        None
    } else {
        Some(std::fs::File::create(&csv_path).map_err(|e| format!("{}: {e}", csv_path.display()))?)
    };
    let stride = ((args.csv_every / h).round() as usize).max(1);
    let mut last_written = None;
    let mut progress = Progress { next_s: 0.0, coast_start: None, coast_s: args.opts.coast };
    if !args.quiet {
        eprintln!("flying (progress every 50 s, then every 10 % of the coast):");
    }
    // The wall time reported covers the stepping loop and the CSV writer until it has
    // written and flushed every row (joined below), so it stays the whole job's figure.
    let wall = std::time::Instant::now();
    let cpu0 = process_cpu_s();
    let (rows, writer) = match file {
        Some(f) => {
            let (rows, writer) = csv_writer(f);
            (Some(rows), Some(writer))
        }
        None => (None, None),
    };
    let mut batch: Vec<Sample> = Vec::with_capacity(CSV_BATCH_ROWS);
    let mut send = |s: Option<&Sample>| {
        let Some(rows) = &rows else { return };
        if let Some(s) = s {
            batch.push(*s);
        }
        if batch.len() >= CSV_BATCH_ROWS || (s.is_none() && !batch.is_empty()) {
            // A failed send means the writer stopped on an I/O error: it reports it at the join.
            let _ = rows.send(std::mem::replace(&mut batch, Vec::with_capacity(CSV_BATCH_ROWS)));
        }
    };
    let result = master.run(&args.opts, |k, s| {
        if k % stride == 0 {
            send(Some(s));
            last_written = Some(k);
        }
        if !args.quiet {
            progress.observe(s, h);
        }
    });
    if let Ok(r) = &result {
        if last_written != Some(r.steps) {
            send(Some(&r.summary.last));
        }
    }
    send(None);
    drop(rows);
    let written = match writer {
        Some(w) => w.join().map_err(|_| "the CSV writer thread panicked".to_string())?,
        None => Ok(()),
    };
    let mut result = result?;
    result.wall_s = wall.elapsed().as_secs_f64();
    let cpu_s = process_cpu_s() - cpu0;
    written.map_err(|e| format!("{}: {e}", csv_path.display()))?;
    if !args.quiet {
        Progress::line(&result.summary.last);
    }
    // The final values of the reported outputs (after a failed DoStep: as the FMU has them
    // then), read before fmi2Terminate.
    let mut names: Vec<String> = FINAL_OUTPUTS.iter().map(|s| s.to_string()).collect();
    for n in &args.final_outputs {
        if !names.contains(n) {
            names.push(n.clone());
        }
    }
    let final_outputs: Vec<(String, Option<Value>)> = names
        .iter()
        .map(|n| {
            let inst = output_owner(&master, n);
            (n.clone(), inst.and_then(|i| i.get(n).ok()))
        })
        .collect();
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
    println!(
        "Wall time {:.3} s, real-time factor {:.1} (simulated s per wall s); CPU time {:.3} s (stepping and CSV writer threads)",
        result.wall_s,
        sim / result.wall_s.max(1e-12),
        cpu_s
    );
    let ok = result.failure.is_none() && terminate_errors.is_empty();
    if let Some(f) = &result.failure {
        println!("FAILURE: {f}");
    }
    for e in &terminate_errors {
        println!("FAILURE: {e}");
    }

    let info = RunInfo {
        step_s: h,
        coupling: args.opts.coupling.name(),
        stop_s: args.opts.stop,
        coast_s: args.opts.coast,
        sets: &args.opts.sets,
        plant_fmu: &args.plant.display().to_string(),
        controller_fmu: &args.controller.display().to_string(),
        final_outputs: &final_outputs,
    };
    let json_path = args.out.join("summary.json");
    std::fs::write(&json_path, summary_json(&result, &info)).map_err(|e| format!("{}: {e}", json_path.display()))?;
    if args.no_csv {
        println!("Wrote {}", json_path.display());
    } else {
        println!("Wrote {} and {}", csv_path.display(), json_path.display());
    }
    Ok(ok)
}
