//! `quadplan validate`: random missions across everything the planner supports, each plan
//! certified by [`planner::verify`] (bounds on all of `[0, t_f]`, minimality of `t_f` for the
//! time objective), each "no plan" answer re-checked independently.

use std::io::{self, Write};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use clap::Args;
use planner::verify::{self, Minimality, NoPlanCheck};
use planner::{Degrees, FlatState, Limits, Mission, Model, Objective, PlanError, Vehicle};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::{io_failure, EXIT_NO_PLAN};

/// Arguments of `quadplan validate`.
#[derive(Args, Debug, Clone)]
pub struct ValidateArgs {
    /// Number of random missions.
    #[arg(long, default_value_t = 10_000)]
    pub missions: u64,
    /// Seed of the mission generator (mission `i` depends on the seed and `i` only).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Worker threads (default: the available parallelism).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Certify the missions of a JSON-lines stream on stdin instead of random ones (one JSON
    /// mission per line, as `plan --jsonl`, or a failure record of `--json` with its
    /// `mission`); a mission's index is its line number.
    #[arg(long, conflicts_with_all = ["missions", "seed"])]
    pub jsonl: bool,
}

/// The counts of a validation run. Every count but `missions`, `planned` and `no_plan`
/// must be 0.
#[derive(Serialize, Debug, Default, Clone, PartialEq)]
pub struct Counts {
    /// Missions drawn.
    pub missions: u64,
    /// Missions planned.
    pub planned: u64,
    /// Missions answered "no plan" (hover impossible, boundary, no feasible t_f, ...).
    pub no_plan: u64,
    /// Plans proved to violate a bound, to miss their boundary states, or with a NaN or an
    /// infinity.
    pub violations: u64,
    /// Minimal-time plans with a shorter duration on the grid that has no witness.
    pub not_minimal: u64,
    /// Searches that ran out of their iteration budget.
    pub not_converged: u64,
    /// Plans the verifier could not decide (rounding).
    pub unverified: u64,
    /// "No plan" answers the independent re-check does not confirm.
    pub wrong_no_plan: u64,
    /// Valid missions refused as input or as unsupported.
    pub refused: u64,
    /// Plans whose reported energy `J` (34) is more than 1e-9 (relative) off the proved one.
    pub wrong_energy: u64,
    /// Wall-clock seconds.
    pub seconds: f64,
}

impl Counts {
    fn add(&mut self, o: &Counts) {
        self.missions += o.missions;
        self.planned += o.planned;
        self.no_plan += o.no_plan;
        self.violations += o.violations;
        self.not_minimal += o.not_minimal;
        self.not_converged += o.not_converged;
        self.unverified += o.unverified;
        self.wrong_no_plan += o.wrong_no_plan;
        self.refused += o.refused;
        self.wrong_energy += o.wrong_energy;
    }
    /// Whether every count that must be 0 is.
    pub fn clean(&self) -> bool {
        self.violations
            + self.not_minimal
            + self.not_converged
            + self.unverified
            + self.wrong_no_plan
            + self.refused
            + self.wrong_energy
            == 0
    }
}

/// One failure, for the report.
#[derive(Serialize, Debug, Clone)]
pub struct Failure {
    /// Index of the mission.
    pub index: u64,
    /// Which count.
    pub kind: &'static str,
    /// What is wrong.
    pub detail: String,
    /// The mission, as a JSON mission file.
    pub mission: serde_json::Value,
}

/// How many failures of each kind are kept for the report.
const KEEP: usize = 5;

fn log_uniform(r: &mut ChaCha8Rng, a: f64, b: f64) -> f64 {
    (a.ln() + r.gen::<f64>() * (b.ln() - a.ln())).exp()
}

fn sym(r: &mut ChaCha8Rng, a: f64) -> f64 {
    a * (2.0 * r.gen::<f64>() - 1.0)
}

/// Random mission `index` of `seed`: both degrees, both models, every objective, angle
/// bounds, losses on any rotor, `ignore_upper`, moving starts and goals with derivatives, tiny
/// and large moves, far from the origin, random vehicles, short horizons; all inside the
/// documented ranges (see [`planner::Mission`]).
pub fn random_mission(seed: u64, index: u64) -> Mission {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(index);
    let degrees = if r.gen_bool(0.5) {
        Degrees::D5_9
    } else {
        Degrees::D3_7
    };
    let model = if r.gen_bool(0.25) {
        Model::SmallAngle
    } else {
        Model::Hover
    };
    let hover = model == Model::Hover;
    let objective = if !hover || r.gen_bool(0.6) {
        Objective::Time
    } else if r.gen_bool(0.5) {
        Objective::Energy
    } else {
        Objective::Weighted(match r.gen_range(0..10) {
            0 => 0.0,
            1 => 1.0,
            _ => r.gen::<f64>(),
        })
    };
    let vehicle = if r.gen_bool(0.6) {
        Vehicle::default()
    } else {
        let mass = log_uniform(&mut r, 0.05, 50.0);
        let gravity = if r.gen_bool(0.7) {
            9.81
        } else {
            log_uniform(&mut r, 1.6, 25.0)
        };
        let hover_thrust = r.gen_range(0.15..0.75);
        Vehicle {
            mass,
            arm: log_uniform(&mut r, 0.03, 2.0),
            inertia: [
                log_uniform(&mut r, 1e-3, 10.0),
                log_uniform(&mut r, 1e-3, 10.0),
                log_uniform(&mut r, 2e-3, 20.0),
            ],
            yaw_moment: log_uniform(&mut r, 0.05, 5.0),
            thrust_max: mass * gravity / (4.0 * hover_thrust),
            gravity,
        }
    };
    let h = vehicle.hover_thrust();
    let margin = match r.gen_range(0..5) {
        0 => 0.0,
        _ => r.gen_range(0.0..(0.25f64).min(h * 0.9)),
    };
    let mut loss = [0.0; 4];
    for l in loss.iter_mut() {
        if r.gen_bool(0.25) {
            let max = (1.0 - h - margin).max(0.0);
            // Mostly feasible losses, sometimes beyond what hover allows (46).
            *l = (r.gen_range(0.0..1.05) * max).min(0.999);
        }
    }
    let mut skip_upper = [false; 4];
    for s in skip_upper.iter_mut() {
        *s = r.gen_bool(0.08);
    }
    let (mut pitch_max, mut roll_max) = (None, None);
    if hover && r.gen_bool(0.25) {
        if r.gen_bool(0.7) {
            pitch_max = Some(log_uniform(&mut r, 0.02, 1.2));
        }
        if r.gen_bool(0.7) {
            roll_max = Some(log_uniform(&mut r, 0.02, 1.2));
        }
    }
    // Size of the move: mostly metres, sometimes tiny or large.
    let scale = match r.gen_range(0..20) {
        0 => log_uniform(&mut r, 1e-9, 1e-3),
        1 => log_uniform(&mut r, 1e2, 1e4),
        _ => log_uniform(&mut r, 0.1, 100.0),
    };
    let origin = if r.gen_bool(0.1) {
        [sym(&mut r, 1e5), sym(&mut r, 1e5), sym(&mut r, 1e4)]
    } else {
        [0.0; 3]
    };
    let g = vehicle.gravity;
    let kxy = degrees.k_xy();
    let kz = degrees.k_z();
    let state = |r: &mut ChaCha8Rng, at_goal: bool| {
        let mut s = FlatState::default();
        let moving = r.gen_bool(if at_goal { 0.3 } else { 0.5 });
        let d = if r.gen_bool(0.1) { 4.0 } else { 1.0 };
        let dxy = [2.0 * d, 0.3 * g * d, 0.5 * d, 0.3 * d];
        let dz = [1.0 * d, 0.2 * g * d];
        let pos = if at_goal { scale } else { 0.0 };
        s.x[0] = origin[0] + sym(r, pos);
        s.y[0] = origin[1] + sym(r, pos);
        s.z[0] = origin[2] + sym(r, pos * 0.3);
        if r.gen_bool(0.3) {
            s.yaw[0] = sym(r, 3.0);
        }
        if moving {
            for j in 1..=kxy {
                s.x[j] = sym(r, dxy[j - 1]);
                s.y[j] = sym(r, dxy[j - 1]);
            }
            for j in 1..=kz {
                s.z[j] = sym(r, dz[j - 1]);
                s.yaw[j] = sym(r, 0.3);
            }
        }
        s
    };
    let start = state(&mut r, false);
    let goal = state(&mut r, true);
    let horizon = match r.gen_range(0..5) {
        0 => log_uniform(&mut r, 0.05, 30.0),
        _ => planner::DEFAULT_HORIZON,
    };
    Mission {
        degrees,
        model,
        objective,
        vehicle,
        start,
        goal,
        limits: Limits {
            margin,
            loss,
            pitch_max,
            roll_max,
            skip_upper,
        },
        horizon,
    }
}

fn plan_is_finite(p: &planner::Plan) -> bool {
    let polys = [&p.x, &p.y, &p.z, &p.yaw];
    p.tf.is_finite()
        && p.energy.is_finite()
        && polys.iter().all(|q| q.c.iter().all(|c| c.is_finite()))
        && p.extrema
            .iter()
            .all(|e| e.min.is_finite() && e.max.is_finite())
}

/// Validate mission `index` of `seed`: the count it adds, and a failure description if any.
pub fn validate_one(seed: u64, index: u64) -> (Counts, Option<(&'static str, String)>) {
    validate_mission(&random_mission(seed, index))
}

/// Validate one mission: the count it adds, and a failure description if any.
pub fn validate_mission(m: &Mission) -> (Counts, Option<(&'static str, String)>) {
    let mut c = Counts {
        missions: 1,
        ..Counts::default()
    };
    let fail = match planner::plan(m) {
        Ok(p) => {
            c.planned = 1;
            if !plan_is_finite(&p) {
                c.violations = 1;
                Some(("violations", format!("non-finite plan: t_f {}", p.tf)))
            } else {
                let cert = verify::certify(&p);
                if let Some((cond, v)) = cert.violation() {
                    c.violations = 1;
                    Some(("violations", format!("t_f {}: {cond:?} {v:?}", p.tf)))
                } else if let Some(b) = cert.boundary_mismatch {
                    c.violations = 1;
                    Some((
                        "violations",
                        format!("boundary state missed (axis z/x/y/yaw, order, at goal): {b:?}"),
                    ))
                } else if let Some(j) = cert.energy.filter(|j| {
                    let tol = 1e-9 * j.hi.abs().max(1e-300);
                    !(p.energy >= j.lo - tol && p.energy <= j.hi + tol)
                }) {
                    c.wrong_energy = 1;
                    Some((
                        "wrong_energy",
                        format!(
                            "t_f {}: energy {} reported, proved in [{}, {}]",
                            p.tf, p.energy, j.lo, j.hi
                        ),
                    ))
                } else if !cert.verified() {
                    c.unverified = 1;
                    let what: Vec<String> = cert
                        .iter()
                        .filter(|(_, v)| !matches!(v, verify::Verdict::Holds { .. }))
                        .map(|(c, v)| format!("{c:?} {v:?}"))
                        .collect();
                    Some(("unverified", format!("t_f {}: {}", p.tf, what.join("; "))))
                } else if m.objective == Objective::Time {
                    match verify::minimality(&p) {
                        Minimality::Shown => None,
                        Minimality::NoWitness { tf } => {
                            c.not_minimal = 1;
                            Some((
                                "not_minimal",
                                format!("t_f {}: no witness of infeasibility at {tf}", p.tf),
                            ))
                        }
                    }
                } else {
                    None
                }
            }
        }
        Err(e @ PlanError::NotConverged { .. }) => {
            c.not_converged = 1;
            Some(("not_converged", e.to_string()))
        }
        Err(e) => match verify::check_no_plan(m, &e) {
            NoPlanCheck::Confirmed => {
                c.no_plan = 1;
                None
            }
            NoPlanCheck::NotConfirmed => {
                c.no_plan = 1;
                c.wrong_no_plan = 1;
                Some(("wrong_no_plan", e.to_string()))
            }
            NoPlanCheck::NotApplicable => {
                c.refused = 1;
                Some(("refused", e.to_string()))
            }
        },
    };
    (c, fail)
}

/// Validate missions `0..n` of `seed` on `threads` threads; progress on `bar`.
pub fn validate(
    n: u64,
    seed: u64,
    threads: usize,
    bar: &indicatif::ProgressBar,
) -> (Counts, Vec<Failure>) {
    validate_each(n, &|i| random_mission(seed, i), threads, bar)
}

/// Validate missions `mission(0..n)` on `threads` threads; progress on `bar`.
fn validate_each(
    n: u64,
    mission: &(dyn Fn(u64) -> Mission + Sync),
    threads: usize,
    bar: &indicatif::ProgressBar,
) -> (Counts, Vec<Failure>) {
    let t0 = Instant::now();
    let next = AtomicU64::new(0);
    let total = Mutex::new(Counts::default());
    let failures = Mutex::new(Vec::<Failure>::new());
    const CHUNK: u64 = 64;
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                let mut mine = Counts::default();
                loop {
                    let a = next.fetch_add(CHUNK, Ordering::Relaxed);
                    if a >= n {
                        break;
                    }
                    let b = (a + CHUNK).min(n);
                    for i in a..b {
                        let m = mission(i);
                        let (c, fail) = validate_mission(&m);
                        mine.add(&c);
                        if let Some((kind, detail)) = fail {
                            let mut f = failures.lock().unwrap_or_else(|e| e.into_inner());
                            f.push(Failure {
                                index: i,
                                kind,
                                detail,
                                mission: serde_json::to_value(crate::mission_file::to_file(&m))
                                    .unwrap_or(serde_json::Value::Null),
                            });
                            f.sort_by_key(|f| f.index);
                            // The first KEEP failures of each kind.
                            let mut seen = std::collections::HashMap::new();
                            f.retain(|x| {
                                let n = seen.entry(x.kind).or_insert(0);
                                *n += 1;
                                *n <= KEEP
                            });
                        }
                    }
                    bar.inc(b - a);
                }
                total.lock().unwrap_or_else(|e| e.into_inner()).add(&mine);
            });
        }
    });
    let mut counts = total.into_inner().unwrap_or_else(|e| e.into_inner());
    counts.seconds = t0.elapsed().as_secs_f64();
    (
        counts,
        failures.into_inner().unwrap_or_else(|e| e.into_inner()),
    )
}

/// The missions of a JSON-lines stream: one mission per line, or a failure record of
/// `--json` (an object with a `mission`); empty lines are skipped.
fn read_missions(input: impl io::BufRead) -> Result<Vec<Mission>, String> {
    let mut out = Vec::new();
    for (k, line) in input.lines().enumerate() {
        let line = line.map_err(|e| format!("stdin: {e}"))?;
        if line.trim().is_empty() {
            continue;
        }
        let v: serde_json::Value =
            serde_json::from_str(&line).map_err(|e| format!("line {}: {e}", k + 1))?;
        let v = match v.get("mission") {
            Some(m) if v.get("kind").is_some() => m.clone(),
            _ => v,
        };
        let m = crate::mission_file::parse_json(&v.to_string())
            .map_err(|e| format!("line {}: {e}", k + 1))?;
        out.push(m);
    }
    Ok(out)
}

#[derive(Serialize)]
struct Report<'a> {
    #[serde(flatten)]
    counts: &'a Counts,
    #[serde(skip_serializing_if = "Option::is_none")]
    seed: Option<u64>,
    failures: &'a [Failure],
}

/// Run `quadplan validate`; returns the exit code (1 when a count that must be 0 is not).
pub fn run(args: &ValidateArgs) -> i32 {
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(args.missions),
        indicatif::ProgressDrawTarget::stderr(),
    );
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "validate [{bar:40}] {pos}/{len} missions, {per_sec}, eta {eta}",
    ) {
        bar.set_style(style);
    }
    let (counts, failures) = if args.jsonl {
        let missions = match read_missions(io::stdin().lock()) {
            Ok(m) => m,
            Err(e) => {
                eprintln!("error: {e}");
                return super::EXIT_BAD_INPUT;
            }
        };
        bar.set_length(missions.len() as u64);
        validate_each(
            missions.len() as u64,
            &|i| missions[i as usize],
            threads,
            &bar,
        )
    } else {
        validate(args.missions, args.seed, threads, &bar)
    };
    bar.finish_and_clear();
    let text = if args.json {
        let r = Report {
            counts: &counts,
            seed: (!args.jsonl).then_some(args.seed),
            failures: &failures,
        };
        serde_json::to_string(&r).unwrap_or_default() + "\n"
    } else {
        let c = &counts;
        let mut t = format!(
            "missions       {}\nplanned        {}\nno_plan        {}\nviolations     {}\nnot_minimal    {}\nnot_converged  {}\nunverified     {}\nwrong_no_plan  {}\nrefused        {}\nwrong_energy   {}\nseconds        {:.2}\n",
            c.missions, c.planned, c.no_plan, c.violations, c.not_minimal, c.not_converged,
            c.unverified, c.wrong_no_plan, c.refused, c.wrong_energy, c.seconds
        );
        for f in &failures {
            t += &format!(
                "\nmission {} ({}): {}\n  {}\n",
                f.index, f.kind, f.detail, f.mission
            );
        }
        t
    };
    let mut out = io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        return io_failure(&e);
    }
    if counts.clean() {
        0
    } else {
        EXIT_NO_PLAN
    }
}
