//! `quadplan simulate SCENARIO.toml --out DIR [--json]`, and the §V-E section of the default
//! report.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::sim::{write_csv, write_figures, Event, Scenario, ScenarioOutcome};

/// Arguments of `quadplan simulate`.
#[derive(clap::Args, Debug, Clone)]
pub struct SimulateArgs {
    /// The scenario file (TOML; see scenarios/README.md).
    pub scenario: PathBuf,
    /// Folder for the CSV log and the SVG figures (created if missing).
    #[arg(long, default_value = "sim-out")]
    pub out: PathBuf,
    /// Print the summary as JSON on stdout instead of text.
    #[arg(long)]
    pub json: bool,
    /// Override the scenario's integrator.
    #[arg(long, value_enum)]
    pub integrator: Option<crate::sim::Integrator>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs `quadplan simulate`; returns the exit code (errors as one `error: ...` line on stderr).
///
/// Exit codes as for `plan`: 2 for a bad scenario (unreadable, malformed, a value refused,
/// a bad option), 1 when the flight or its outputs fail.
pub fn run(args: &SimulateArgs) -> i32 {
    match simulate(args) {
        Ok(()) => 0,
        Err((msg, code)) => {
            eprintln!("error: {msg}");
            code
        }
    }
}

fn simulate(args: &SimulateArgs) -> Result<(), (String, i32)> {
    let bad = |e: String| (e, super::EXIT_BAD_INPUT);
    let failed = |e: String| (e, super::EXIT_NO_PLAN);
    let mut scenario = Scenario::from_path(&args.scenario).map_err(|e| bad(e.to_string()))?;
    if let Some(i) = args.integrator {
        scenario.config.integrator = i;
    }
    let (outcome, files) = fly_to(&scenario, !args.quiet, &args.out).map_err(failed)?;
    if args.json {
        let json = serde_json::to_string_pretty(&outcome.summary)
            .map_err(|e| failed(format!("cannot write JSON: {e}")))?;
        println!("{json}");
    } else {
        print!("{}", outcome.summary.text());
        for f in files {
            println!("  wrote {}", f.display());
        }
    }
    if let Some(r) = &outcome.summary.replan {
        if let Some(e) = &r.error {
            eprintln!("warning: replanning at {:.2} s found no plan ({e}); the original reference was kept", r.time);
        }
    }
    Ok(())
}

/// Records kept in memory for the figures (the log gets every step).
const KEEP_FOR_FIGURES: usize = 20_000;

/// Flies `scenario` into `out`: `log.csv` written while flying (every step; only
/// [`KEEP_FOR_FIGURES`] to `2 KEEP_FOR_FIGURES` records stay in memory, for the figures), then
/// `summary.json` and the figures. A progress bar as [`fly`].
fn fly_to(
    scenario: &Scenario,
    progress: bool,
    out: &Path,
) -> Result<(ScenarioOutcome, Vec<PathBuf>), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let csv = out.join("log.csv");
    let mut f = std::io::BufWriter::new(
        std::fs::File::create(&csv).map_err(|e| format!("cannot create {}: {e}", csv.display()))?,
    );
    let cannot = |e: std::io::Error| format!("cannot write {}: {e}", csv.display());
    writeln!(f, "{}", crate::sim::CSV_HEADER).map_err(cannot)?;
    let bar = progress_bar(scenario, progress);
    let mut sink = |r: &crate::sim::Record| crate::sim::write_csv_row(&mut f, r);
    let outcome = scenario
        .run_streaming(
            |k, n| {
                if k % 50 == 0 {
                    bar.set_length(n as u64);
                    bar.set_position(k as u64);
                }
            },
            &mut sink,
            KEEP_FOR_FIGURES,
        )
        .map_err(|e| e.to_string());
    bar.finish_and_clear();
    let outcome = outcome?;
    f.flush().map_err(cannot)?;
    let json = out.join("summary.json");
    let text = serde_json::to_string_pretty(&outcome.summary)
        .map_err(|e| format!("cannot write JSON: {e}"))?;
    std::fs::write(&json, text + "\n")
        .map_err(|e| format!("cannot write {}: {e}", json.display()))?;
    let mut files = vec![csv.clone(), json];
    files.extend(write_figures(
        out,
        &scenario.name,
        &outcome.run,
        &events(scenario, &outcome),
    )?);
    Ok((outcome, files))
}

fn progress_bar(scenario: &Scenario, progress: bool) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::hidden();
    let estimate = (scenario.config.duration / scenario.config.step) as u64;
    if progress && estimate > 2000 {
        bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        bar.set_style(
            indicatif::ProgressStyle::with_template("{prefix} [{bar:40}] {pos}/{len} steps")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        bar.set_prefix(scenario.name.clone());
    }
    bar
}

/// Flies `scenario`, with a progress bar on stderr for runs of more than 2000 steps if
/// `progress` (hidden when stderr is not a terminal).
fn fly(scenario: &Scenario, progress: bool) -> Result<ScenarioOutcome, String> {
    let bar = progress_bar(scenario, progress);
    let outcome = scenario
        .run(|k, n| {
            if k % 50 == 0 {
                bar.set_length(n as u64);
                bar.set_position(k as u64);
            }
        })
        .map_err(|e| e.to_string());
    bar.finish_and_clear();
    outcome
}

/// The fault and replanning instants of a scenario, for the figures.
fn events(scenario: &Scenario, outcome: &ScenarioOutcome) -> Vec<Event> {
    let mut ev: Vec<Event> = scenario
        .config
        .actuators
        .faults
        .iter()
        .map(|f| Event {
            t: f.time,
            label: format!("fault: delta_{} = {}", f.rotor + 1, f.loss),
        })
        .collect();
    if let Some(r) = &outcome.run.replan {
        ev.push(Event {
            t: r.time,
            label: match &r.result {
                Ok(p) => format!("replanned, t_f = {:.2} s", p.tf),
                Err(_) => "replanning failed".into(),
            },
        });
    }
    ev
}

/// Writes `log.csv`, `summary.json` and the three SVG figures into `out`; returns their paths.
fn write_outputs(
    scenario: &Scenario,
    outcome: &ScenarioOutcome,
    out: &Path,
) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let csv = out.join("log.csv");
    let mut f = std::io::BufWriter::new(
        std::fs::File::create(&csv).map_err(|e| format!("cannot create {}: {e}", csv.display()))?,
    );
    write_csv(&mut f, &outcome.run.records)
        .and_then(|_| f.flush())
        .map_err(|e| format!("cannot write {}: {e}", csv.display()))?;
    let json = out.join("summary.json");
    let text = serde_json::to_string_pretty(&outcome.summary)
        .map_err(|e| format!("cannot write JSON: {e}"))?;
    std::fs::write(&json, text + "\n")
        .map_err(|e| format!("cannot write {}: {e}", json.display()))?;
    let mut files = vec![csv, json];
    files.extend(write_figures(
        out,
        &scenario.name,
        &outcome.run,
        &events(scenario, outcome),
    )?);
    Ok(files)
}

/// The §V-E scenario with accommodation and replanning, as shipped.
pub const V_E_REPLAN_TOML: &str = include_str!("../../scenarios/v-e-fault-replan.toml");

/// The folder the default report's §V-E figures go to.
pub const REPORT_FIGURES: &str = "quadplan-report/sim-v-e";

/// The §V-E section of the default report: flies the shipped fault scenario with
/// accommodation and replanning (a second or two), writes its figures into
/// [`REPORT_FIGURES`], and returns `(title, body)` with the replanned `t_f` beside the
/// paper's 10.06 s.
pub fn report_section() -> (String, String) {
    report_section_in(Path::new(REPORT_FIGURES))
}

/// [`report_section`] with the figures written into `dir`.
pub fn report_section_in(dir: &Path) -> (String, String) {
    let title =
        "Fault-tolerant replanning (paper §V-E): delta_4 = 0.25 at 2 s, replanning at 2.5 s"
            .to_string();
    let body = match report_body(dir) {
        Ok(b) => b,
        Err(e) => format!("error: {e}\n"),
    };
    (title, body)
}

fn report_body(dir: &Path) -> Result<String, String> {
    let scenario =
        Scenario::from_toml(V_E_REPLAN_TOML, "v-e-fault-replan").map_err(|e| e.to_string())?;
    let outcome = fly(&scenario, false)?;
    let s = &outcome.summary;
    let mut b = String::new();
    match &s.replan {
        Some(r) => match (r.tf, &r.error) {
            (Some(tf), _) => b += &format!(
                "replanned t_f = {tf:.4} s (paper: 10.06 s), from the simulated state at {:.2} s: \
                 x = {:.3} m, x' = {:.3} m/s, x'' = {:.3} m/s^2, y = {:.3} m, y' = {:.3} m/s, y'' = {:.3} m/s^2; \
                 (47) with rho = {} and delta_4 = {}. The replanned t_f depends on that state (the paper \
                 does not give it: its controller gains and noise are unknown), hence the difference.\n",
                r.time, r.start_x[0], r.start_x[1], r.start_x[2], r.start_y[0], r.start_y[1], r.start_y[2],
                r.margin, r.loss[3]
            ),
            (None, Some(e)) => b += &format!("replanning at {:.2} s found no plan: {e}\n", r.time),
            _ => {}
        },
        None => b += "the scenario does not replan\n",
    }
    b += &format!(
        "goal {}reached: final position error {:.4} m; delivered thrusts in [{:.4}, {:.4}], rotor 4 at most {:.4} over the run (its bound: 1 before the fault, 1 - delta_4 = {} after)\n",
        if s.goal_reached { "" } else { "NOT " },
        s.final_position_error,
        s.thrust_min,
        s.thrust_max,
        s.rotors[3].max,
        1.0 - s.rotors[3].final_loss
    );
    let files = write_outputs(&scenario, &outcome, dir)?;
    b += &format!(
        "figures and log in {}/ ({} files)\n",
        dir.display(),
        files.len()
    );
    Ok(b)
}
