//! `mission-runner`: flies the reference mission by coupling dist/LauncherPlant.fmu and
//! dist/AttitudeController.fmu through their FMI 2.0 C API (with `--fmi 3`
//! dist/fmi3/LauncherPlant.fmu and dist/fmi3/AttitudeController.fmu through their FMI 3.0
//! one), and writes out/mission.csv and out/summary.json.
//!
//! Exit status: 0 flown; 1 flown but a DoStep (or a Terminate) failed (the record up to the
//! failure is written, and a `FAILURE:` line says which call); 2 a usage error or nothing
//! flown (the error on stderr as `mission-runner: ...`).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, Context as _};
use clap::{ArgGroup, Parser, ValueEnum};
use microlauncher::mission::Sample;
use mission_runner::fmi3::Fmi3;
use mission_runner::fmu::{Api, Fmi2, Fmu};
use mission_runner::fmu::{Causality, Instance, Value};
use mission_runner::master::{CommandBias, Coupling, Master, RunOptions, StopReason, END_OF_MISSION_PHASE};
use mission_runner::report::{extremes_text, summary_json, RunInfo, FINAL_OUTPUTS};

/// Flies the reference mission: couples the LauncherPlant and AttitudeController FMUs
/// (FMI 2.0 or FMI 3.0 Co-Simulation, through their C API) with a fixed-step master.
#[derive(Parser, Debug)]
// allow_negative_numbers: `--step -1` is refused as a value, not as an unknown option. The
// bias options also allow hyphen values: the negative-number rule alone took Python's repr of
// a small negative bias ("-9.87e-05", as the campaign passes it) for the short option -9.
#[command(name = "mission-runner", allow_negative_numbers = true, group(ArgGroup::new("bias").multiple(true).args(["bias_u_m", "bias_u_n"])))]
struct Args {
    /// The FMI version of both FMUs: 2 (FMI 2.0 Co-Simulation) or 3 (FMI 3.0 Co-Simulation)
    #[arg(long, value_name = "VERSION", value_enum, default_value_t = FmiArg::V2)]
    fmi: FmiArg,
    /// LauncherPlant FMU (.fmu file or extracted directory) [default: dist/LauncherPlant.fmu,
    /// with --fmi 3 dist/fmi3/LauncherPlant.fmu]
    #[arg(long, value_name = "PATH")]
    plant: Option<PathBuf>,
    /// AttitudeController FMU [default: dist/AttitudeController.fmu, with --fmi 3
    /// dist/fmi3/AttitudeController.fmu]
    #[arg(long, value_name = "PATH")]
    controller: Option<PathBuf>,
    /// Communication step [s]
    #[arg(long, value_name = "H", default_value_t = RunOptions::default().step, value_parser = positive)]
    step: f64,
    /// The coupling algorithm
    #[arg(long, value_name = "ALG", value_enum, default_value_t = CouplingArg::from(RunOptions::default().coupling))]
    coupling: CouplingArg,
    /// Stop time [s]
    #[arg(long, value_name = "T", default_value_t = RunOptions::default().stop, value_parser = non_negative)]
    stop: f64,
    /// Coast after the end of mission (phase 8) [s] (the default: one orbital period)
    #[arg(long, value_name = "T", default_value_t = RunOptions::default().coast, value_parser = non_negative)]
    coast: f64,
    /// CSV sample interval [s]
    #[arg(long, value_name = "T", default_value_t = 0.1, value_parser = non_negative)]
    csv_every: f64,
    /// Output directory for mission.csv and summary.json
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// Set a parameter of either FMU before initialisation (repeatable); the value is read
    /// by the variable's type (Real, Integer, Boolean, String)
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = name_value)]
    sets: Vec<(String, String)>,
    /// Add a constant bias to the plant's command.u_m input (from the controller's output)
    /// [default: none]; with --bias-u-n: a thrust misalignment
    #[arg(long, value_name = "RAD", value_parser = finite, allow_hyphen_values = true)]
    bias_u_m: Option<f64>,
    /// The same for command.u_n [default: none]
    #[arg(long, value_name = "RAD", value_parser = finite, allow_hyphen_values = true)]
    bias_u_n: Option<f64>,
    /// Apply the bias only while the plant's stage output is in LIST, e.g. 1,2,3
    /// [default: all stages]
    #[arg(long, value_name = "LIST", value_parser = stage_list, requires = "bias")]
    bias_stages: Option<StageList>,
    /// Also report the final value of this output (repeatable; the plant's if it has it,
    /// else the controller's) in summary.json's final_outputs
    #[arg(long = "final-output", value_name = "NAME")]
    final_outputs: Vec<String>,
    /// Do not write mission.csv
    #[arg(long)]
    no_csv: bool,
    /// Communication points t = k h (k the step index; the campaign's fmpy loop) instead of
    /// t accumulated as t + h (the in-process mission's)
    #[arg(long)]
    index_time: bool,
    /// Print the connection table and echo the FMUs' event messages
    #[arg(short, long)]
    verbose: bool,
    /// No progress lines on stderr
    #[arg(short, long)]
    quiet: bool,
}

/// `--coupling`: [`Coupling`] as a command-line value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum CouplingArg {
    /// At each point the controller's command of that point drives the plant (the FMUs'
    /// dependency order)
    GaussSeidel,
    /// Every FMU's inputs from the outputs read at the point, so the plant applies the
    /// previous point's command (needs --step 0.01)
    Jacobi,
}

impl From<Coupling> for CouplingArg {
    fn from(c: Coupling) -> Self {
        match c {
            Coupling::GaussSeidel => CouplingArg::GaussSeidel,
            Coupling::Jacobi => CouplingArg::Jacobi,
        }
    }
}

impl From<CouplingArg> for Coupling {
    fn from(c: CouplingArg) -> Self {
        match c {
            CouplingArg::GaussSeidel => Coupling::GaussSeidel,
            CouplingArg::Jacobi => Coupling::Jacobi,
        }
    }
}

impl std::fmt::Display for CouplingArg {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(Coupling::from(*self).name())
    }
}

/// `--fmi`: the FMI version of the FMUs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum FmiArg {
    /// FMI 2.0 (dist/*.fmu)
    #[value(name = "2")]
    V2,
    /// FMI 3.0 (dist/fmi3/*.fmu)
    #[value(name = "3")]
    V3,
}

impl FmiArg {
    /// Where `./build-fmu` puts the FMUs of this version.
    fn dist(self) -> &'static str {
        match self {
            FmiArg::V2 => "dist",
            FmiArg::V3 => "dist/fmi3",
        }
    }
}

/// `--bias-stages`: the stage numbers of the list (one value, not a repeated option).
#[derive(Clone, Debug)]
struct StageList(Vec<i32>);

fn number(text: &str) -> Result<f64, String> {
    text.trim().parse().map_err(|_| format!("{text:?} is not a number"))
}

fn finite(text: &str) -> Result<f64, String> {
    let x = number(text)?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{text} must be finite"))
    }
}

fn non_negative(text: &str) -> Result<f64, String> {
    let x = finite(text)?;
    if x >= 0.0 {
        Ok(x)
    } else {
        Err(format!("{text} must be finite and non-negative"))
    }
}

fn positive(text: &str) -> Result<f64, String> {
    let x = finite(text)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{text} must be positive"))
    }
}

fn name_value(text: &str) -> Result<(String, String), String> {
    let (n, x) = text.split_once('=').ok_or_else(|| format!("{text:?}: expected NAME=VALUE"))?;
    Ok((n.trim().to_string(), x.to_string()))
}

fn stage_list(text: &str) -> Result<StageList, String> {
    let stages: Result<Vec<i32>, _> = text.split(',').map(|x| x.trim().parse::<i32>()).collect();
    stages.map(StageList).map_err(|_| format!("{text:?} is not a comma-separated list of stage numbers"))
}

impl Args {
    /// The plant FMU's path (`--plant` or the version's default).
    fn plant_path(&self) -> PathBuf {
        self.plant.clone().unwrap_or_else(|| Path::new(self.fmi.dist()).join("LauncherPlant.fmu"))
    }
    /// The controller FMU's path.
    fn controller_path(&self) -> PathBuf {
        self.controller.clone().unwrap_or_else(|| Path::new(self.fmi.dist()).join("AttitudeController.fmu"))
    }

    /// What the master is asked to do.
    fn run_options(&self) -> RunOptions {
        let bias = (self.bias_u_m.is_some() || self.bias_u_n.is_some()).then(|| CommandBias {
            u_m: self.bias_u_m.unwrap_or(0.0),
            u_n: self.bias_u_n.unwrap_or(0.0),
            stages: self.bias_stages.as_ref().map(|s| s.0.clone()),
        });
        RunOptions {
            step: self.step,
            coupling: self.coupling.into(),
            stop: self.stop,
            coast: self.coast,
            sets: self.sets.clone(),
            echo_events: self.verbose,
            bias,
            index_time: self.index_time,
        }
    }
}

fn main() -> ExitCode {
    // Usage errors and --help: clap prints them (exit status 2 and 0).
    let args = Args::parse();
    // The FMI version is chosen here, once: the master is compiled for each.
    let flown = match args.fmi {
        FmiArg::V2 => run::<Fmi2>(&args, &args.run_options()),
        FmiArg::V3 => run::<Fmi3>(&args, &args.run_options()),
    };
    match flown {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            // The error and its causes, "outer: cause: ...".
            eprintln!("mission-runner: {e:#}");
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
fn csv_writer(
    file: std::fs::File,
) -> (std::sync::mpsc::SyncSender<Vec<Sample>>, std::thread::JoinHandle<std::io::Result<()>>) {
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
fn output_owner<'a, A: Api>(master: &'a Master<A>, name: &str) -> Option<&'a Instance<A>> {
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

fn run<A: Api>(args: &Args, opts: &RunOptions) -> anyhow::Result<bool> {
    let h = opts.step;
    let (plant_path, controller_path) = (args.plant_path(), args.controller_path());
    // The paths given (an archive is read from a temporary directory, which the causes name).
    let open = |what: &str, path: &Path| {
        Fmu::<A>::load(path)
            .with_context(|| format!("cannot open the {what} FMU {} as FMI {}", path.display(), A::FMI_VERSION))
    };
    let plant = open("plant", &plant_path)?;
    let controller = open("controller", &controller_path)?;
    println!(
        "mission-runner: FMI {}: {} ({}) + {} ({}), {}, h = {h} s, stop {} s, coast after the end of mission {} s",
        A::FMI_VERSION,
        plant.md.model_identifier,
        plant_path.display(),
        controller.md.model_identifier,
        controller_path.display(),
        opts.coupling.name(),
        opts.stop,
        opts.coast
    );
    let mut master = Master::new(vec![plant, controller], opts)?;
    if args.verbose {
        print!("{}", master.connection_table());
    } else {
        println!("{} connections (every input connected; --verbose lists them)", master.connections.len());
    }
    for n in &args.final_outputs {
        if output_owner(&master, n).is_none() {
            return Err(anyhow!("--final-output {n}: no FMU has an output of that name"));
        }
    }
    master.initialise(opts)?;

    std::fs::create_dir_all(&args.out).with_context(|| args.out.display().to_string())?;
    let csv_path = args.out.join("mission.csv");
    let file = if args.no_csv {
        None
    } else {
        Some(std::fs::File::create(&csv_path).with_context(|| csv_path.display().to_string())?)
    };
    let stride = ((args.csv_every / h).round() as usize).max(1);
    let mut last_written = None;
    let mut progress = Progress { next_s: 0.0, coast_start: None, coast_s: opts.coast };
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
    let result = master.run(opts, |k, s| {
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
        Some(w) => w.join().map_err(|_| anyhow!("the CSV writer thread panicked"))?,
        None => Ok(()),
    };
    let mut result = result?;
    result.wall_s = wall.elapsed().as_secs_f64();
    let cpu_s = process_cpu_s() - cpu0;
    written.with_context(|| csv_path.display().to_string())?;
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
            StopReason::EndOfMissionCoast { end_of_mission_s } =>
                format!("end of mission at {end_of_mission_s:.2} s + {} s coast", opts.coast),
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
        coupling: opts.coupling.name(),
        stop_s: opts.stop,
        coast_s: opts.coast,
        sets: &opts.sets,
        plant_fmu: &plant_path.display().to_string(),
        controller_fmu: &controller_path.display().to_string(),
        final_outputs: &final_outputs,
    };
    let json_path = args.out.join("summary.json");
    let json = summary_json(&result, &info).context("summary.json")?;
    std::fs::write(&json_path, json).with_context(|| json_path.display().to_string())?;
    if args.no_csv {
        println!("Wrote {}", json_path.display());
    } else {
        println!("Wrote {} and {}", csv_path.display(), json_path.display());
    }
    Ok(ok)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::error::ErrorKind;
    use clap::CommandFactory;

    fn parse(args: &[&str]) -> Result<Args, clap::Error> {
        Args::try_parse_from(std::iter::once("mission-runner").chain(args.iter().copied()))
    }

    /// The error text of `args`, which must fail.
    fn error(args: &[&str]) -> (ErrorKind, String) {
        let e = parse(args).expect_err("must be refused");
        (e.kind(), e.to_string())
    }

    #[test]
    fn the_command_line_definition_is_consistent() {
        Args::command().debug_assert();
    }

    #[test]
    fn without_options_the_run_is_the_library_default() {
        let a = parse(&[]).unwrap();
        let (o, d) = (a.run_options(), RunOptions::default());
        assert_eq!(
            (o.step, o.coupling, o.stop, o.coast, o.echo_events, o.index_time),
            (d.step, d.coupling, d.stop, d.coast, false, false)
        );
        assert!(o.sets.is_empty() && o.bias.is_none());
        assert_eq!(a.fmi, FmiArg::V2);
        assert_eq!(
            (a.plant_path().to_str(), a.controller_path().to_str(), a.out.to_str()),
            (Some("dist/LauncherPlant.fmu"), Some("dist/AttitudeController.fmu"), Some("out"))
        );
        assert_eq!(a.csv_every, 0.1);
        assert!(!a.no_csv && !a.quiet && !a.verbose && a.final_outputs.is_empty());
    }

    #[test]
    fn fmi_3_takes_the_fmi3_fmus_unless_paths_are_given_and_other_versions_are_refused() {
        let a = parse(&["--fmi", "3"]).unwrap();
        assert_eq!(a.fmi, FmiArg::V3);
        assert_eq!(
            (a.plant_path().to_str(), a.controller_path().to_str()),
            (Some("dist/fmi3/LauncherPlant.fmu"), Some("dist/fmi3/AttitudeController.fmu"))
        );
        let a = parse(&["--fmi=3", "--plant", "p.fmu"]).unwrap();
        assert_eq!(
            (a.plant_path().to_str(), a.controller_path().to_str()),
            (Some("p.fmu"), Some("dist/fmi3/AttitudeController.fmu"))
        );
        let (kind, text) = error(&["--fmi", "1"]);
        assert_eq!(kind, ErrorKind::InvalidValue, "{text}");
        assert!(text.contains("--fmi") && text.contains("[possible values: 2, 3]"), "{text}");
    }

    #[test]
    fn options_take_their_values_separate_or_after_an_equals_sign_and_set_repeats() {
        let a = parse(&[
            "--set",
            "a=1",
            "--set=b= 2",
            "--set",
            " c =x=y",
            "--step=0.01",
            "--coupling",
            "jacobi",
            "--final-output",
            "mass",
            "--final-output=stage",
            "-v",
            "-q",
            "--index-time",
            "--no-csv",
        ])
        .unwrap();
        let o = a.run_options();
        assert_eq!(o.sets, [("a".to_string(), "1".to_string()), ("b".into(), " 2".into()), ("c".into(), "x=y".into())]);
        assert_eq!((o.step, o.coupling, o.echo_events, o.index_time), (0.01, Coupling::Jacobi, true, true));
        assert_eq!(a.final_outputs, ["mass", "stage"]);
        assert!(a.quiet && a.no_csv);
    }

    #[test]
    fn a_bias_takes_either_component_and_its_stages_need_one() {
        let o = parse(&["--bias-u-m", "1e-3", "--bias-stages", "2, 3"]).unwrap().run_options();
        assert_eq!(o.bias, Some(CommandBias { u_m: 1e-3, u_n: 0.0, stages: Some(vec![2, 3]) }));
        let o = parse(&["--bias-u-m", "-0.5", "--bias-u-n", " 2e-4 "]).unwrap().run_options();
        assert_eq!(o.bias, Some(CommandBias { u_m: -0.5, u_n: 2e-4, stages: None }));
        // Python's repr of a small negative bias, as the campaign's rust engine passes it:
        // clap's negative-number rule alone took "-9.87e-05" for the short option -9.
        let o = parse(&["--bias-u-m", "-9.87e-05", "--bias-u-n", "-1.5e-10"]).unwrap().run_options();
        assert_eq!(o.bias, Some(CommandBias { u_m: -9.87e-05, u_n: -1.5e-10, stages: None }));
        let (kind, text) = error(&["--bias-stages", "1"]);
        assert_eq!(kind, ErrorKind::MissingRequiredArgument, "{text}");
        assert!(text.contains("--bias-u-m") && text.contains("--bias-u-n"), "{text}");
    }

    #[test]
    fn a_bad_value_is_refused_with_the_option_named() {
        for (args, words) in [
            (&["--step", "0"][..], &["--step", "must be positive"][..]),
            (&["--step", "-0.02"], &["--step", "must be positive"]),
            (&["--stop", "abc"], &["--stop", "\"abc\" is not a number"]),
            (&["--coast", "-1"], &["--coast", "non-negative"]),
            (&["--csv-every", "inf"], &["--csv-every", "must be finite"]),
            (&["--bias-u-m", "NaN"], &["--bias-u-m", "must be finite"]),
            (&["--bias-u-m", "0", "--bias-stages", "1,x"], &["--bias-stages", "comma-separated list"]),
            (&["--set", "novalue"], &["--set", "expected NAME=VALUE"]),
            (&["--coupling", "newton"], &["--coupling", "gauss-seidel", "jacobi"]),
        ] {
            let (kind, text) = error(args);
            assert!(matches!(kind, ErrorKind::ValueValidation | ErrorKind::InvalidValue), "{args:?}: {kind:?} {text}");
            for w in words {
                assert!(text.contains(w), "{args:?}: {w:?} not in {text}");
            }
        }
        assert_eq!(error(&["--nope"]).0, ErrorKind::UnknownArgument);
        assert_eq!(error(&["--step"]).0, ErrorKind::InvalidValue);
        assert_eq!(error(&["--help"]).0, ErrorKind::DisplayHelp);
    }
}
