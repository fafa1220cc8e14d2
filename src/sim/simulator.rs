//! The closed loop: reference -> controller (14)-(15) -> rotors (41) -> plant (1) or (6),
//! integrated at a fixed step, with sensor noise and the replanning of §IV-C / §V-E.

use planner::{FlatSample, Limits, Mission, Plan, PlanError};

use super::flat_state::{truncate_to, vehicle_flat_state};
use super::{
    Actuators, FlatnessController, Integrator, NoiseConfig, Plant, Reference, RotorOutput,
    SensorNoise, SimVehicle, State,
};

/// Replanning (47) at `time`: from the vehicle's flat state to `mission.goal`, with
/// `mission`'s degrees, model, vehicle and limits (the upper bounds `1 - delta_i - rho`).
/// `mission.start` is ignored (replaced by the vehicle's flat state).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Replan {
    /// The replanning instant, s.
    pub time: f64,
    /// The planning problem; its start is overwritten.
    pub mission: Mission,
}

/// Everything the simulator needs besides the reference.
#[derive(Clone, Debug)]
pub struct SimConfig {
    /// The simulated vehicle (the plant's parameters; may differ from the controller's).
    pub vehicle: SimVehicle,
    /// The plant model.
    pub plant: Plant,
    /// Integration scheme.
    pub integrator: Integrator,
    /// Fixed step, s (the paper: 0.01).
    pub step: f64,
    /// Simulated time, s.
    pub duration: f64,
    /// The controller.
    pub controller: FlatnessController,
    /// Rotor faults and accommodation.
    pub actuators: Actuators,
    /// Sensor noise, if any.
    pub noise: Option<NoiseConfig>,
    /// The vehicle's state at `t = 0`.
    pub initial: State,
    /// Replanning, if any.
    pub replan: Option<Replan>,
    /// The bounds the original reference was planned with (drawn in the figures), if known.
    pub planning_limits: Option<Limits>,
}

impl SimConfig {
    /// The paper's set-up (§V): default vehicle, nonlinear plant (1), Euler at 0.01 s,
    /// healthy rotors, no noise, starting at rest at the reference's initial position.
    pub fn new(controller: FlatnessController, duration: f64, initial: State) -> Self {
        SimConfig {
            vehicle: controller.vehicle,
            plant: Plant::Nonlinear,
            integrator: Integrator::Euler,
            step: 0.01,
            duration,
            controller,
            actuators: Actuators::healthy(),
            noise: None,
            initial,
            replan: None,
            planning_limits: None,
        }
    }
}

/// One logged instant: the state at `t` and what is applied over `[t, t + step)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// Time, s.
    pub t: f64,
    /// The true state.
    pub state: State,
    /// The reference tracked.
    pub reference: FlatSample,
    /// The controller's accelerations `u` of (15).
    pub u_command: [f64; 4],
    /// The controller's normalised thrusts (23), before accommodation.
    pub thrust_desired: [f64; 4],
    /// The rotors' response.
    pub rotors: RotorOutput,
    /// Each rotor's loss `delta_i(t)` (41).
    pub loss: [f64; 4],
    /// The planning bounds `(rho, 1 - delta_i - rho)` of the reference active at `t`.
    pub plan_bounds: Option<[(f64, f64); 4]>,
}

/// The result of a replanning attempt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReplanOutcome {
    /// When it was done, s.
    pub time: f64,
    /// The mission solved (start = the vehicle's flat state then).
    pub mission: Mission,
    /// The new plan, or why there is none (the old reference is kept then).
    pub result: Result<Plan, PlanError>,
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct SimRun {
    /// One record per step, and one at the end.
    pub records: Vec<Record>,
    /// The replanning, if configured and reached.
    pub replan: Option<ReplanOutcome>,
}

/// Why a run stopped.
#[derive(Clone, Debug, PartialEq)]
pub struct SimError(pub String);

impl core::fmt::Display for SimError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SimError {}

/// The closed loop, stepped one sample at a time.
///
/// ```
/// use planner::FlatSample;
/// use quadplan::sim::{DesignModel, FlatnessController, Poles, Reference, SimConfig,
///                     SimVehicle, Simulator, State};
///
/// struct Hover;
/// impl Reference for Hover {
///     fn flat(&self, _t: f64) -> FlatSample {
///         FlatSample { z: [1.0, 0.0, 0.0, 0.0, 0.0], ..FlatSample::default() }
///     }
///     fn end_time(&self) -> f64 { 0.0 }
/// }
/// let c = FlatnessController::new(SimVehicle::default(), DesignModel::SmallAngle,
///                                 Poles::default().gains().unwrap());
/// // start 0.5 m below the reference
/// let cfg = SimConfig::new(c, 6.0, State::at_rest(0.0, 0.0, 0.5, 0.0));
/// let run = Simulator::new(cfg).unwrap().run(&Hover, |_, _| {}).unwrap();
/// let last = run.records.last().unwrap();
/// assert!((last.state.pos[2] - 1.0).abs() < 1e-3);
/// ```
#[derive(Clone, Debug)]
pub struct Simulator {
    cfg: SimConfig,
    t: f64,
    k: usize,
    state: State,
    noise: Option<SensorNoise>,
    last_applied: [f64; 4],
    last_collective: [f64; 3],
    replanned: Option<(f64, Plan)>,
    replan_outcome: Option<ReplanOutcome>,
}

impl Simulator {
    /// Checks the configuration and starts at `t = 0` in `cfg.initial`.
    pub fn new(cfg: SimConfig) -> Result<Self, SimError> {
        let bad = |field: &str, v: f64, req: &str| {
            Err(SimError(format!("invalid {field} = {v}: must be {req}")))
        };
        if !(cfg.step.is_finite() && cfg.step > 0.0 && cfg.step <= 0.1) {
            return bad("step", cfg.step, "finite and in (0, 0.1] s");
        }
        if !(cfg.duration.is_finite() && cfg.duration > 0.0 && cfg.duration <= 1.0e4) {
            return bad("duration", cfg.duration, "finite and in (0, 10000] s");
        }
        if !cfg.initial.is_finite() {
            return Err(SimError("invalid initial state: not finite".into()));
        }
        for f in &cfg.actuators.faults {
            if f.rotor >= 4 {
                return bad("fault.rotor", f.rotor as f64 + 1.0, "1, 2, 3 or 4");
            }
            if !(0.0..=1.0).contains(&f.loss) {
                return bad("fault.loss", f.loss, "in [0, 1]");
            }
            if !f.time.is_finite() {
                return bad("fault.time", f.time, "finite");
            }
        }
        if let Some(a) = cfg.actuators.accommodation {
            for d in a.loss {
                if !(0.0..1.0).contains(&d) {
                    return bad("accommodation.loss", d, "in [0, 1)");
                }
            }
        }
        if let Some(n) = cfg.noise {
            if !(n.sample_time.is_finite() && n.sample_time > 0.0) {
                return bad("noise.sample_time", n.sample_time, "finite and > 0");
            }
            for (name, v) in [
                ("noise.position", n.position),
                ("noise.velocity", n.velocity),
                ("noise.angle", n.angle),
                ("noise.rate", n.rate),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(name, v, "finite and >= 0");
                }
            }
        }
        if let Some(r) = cfg.replan {
            if !(r.time.is_finite() && r.time >= 0.0) {
                return bad("replan.time", r.time, "finite and >= 0");
            }
        }
        let g = cfg.vehicle.vehicle.gravity;
        Ok(Simulator {
            t: 0.0,
            k: 0,
            state: cfg.initial,
            noise: cfg.noise.map(SensorNoise::new),
            last_applied: [g, 0.0, 0.0, 0.0],
            last_collective: [g, 0.0, 0.0],
            replanned: None,
            replan_outcome: None,
            cfg,
        })
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Current true state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The replanning outcome, once done.
    pub fn replan_outcome(&self) -> Option<&ReplanOutcome> {
        self.replan_outcome.as_ref()
    }

    fn active_reference(&self, reference: &dyn Reference, t: f64) -> FlatSample {
        match &self.replanned {
            Some((at, p)) if t >= *at => p.flat(t - at),
            _ => reference.flat(t),
        }
    }

    fn plan_bounds(&self, t: f64) -> Option<[(f64, f64); 4]> {
        let limits = match &self.replanned {
            Some((at, p)) if t >= *at => Some(p.mission.limits),
            _ => self.cfg.planning_limits,
        }?;
        Some([0, 1, 2, 3].map(|i| limits.thrust_bounds(i)))
    }

    /// Replans now if the replanning instant has come (§IV-C): the mission of
    /// [`Replan`] from the vehicle's flat state to the goal. The new reference's `t = 0` is now.
    fn maybe_replan(&mut self) {
        let Some(r) = self.cfg.replan else { return };
        if self.replan_outcome.is_some() || self.t + 0.5 * self.cfg.step < r.time {
            return;
        }
        let rates = [self.last_collective[1], self.last_collective[2]];
        let flat = vehicle_flat_state(&self.cfg.controller, &self.state, &self.last_applied, rates);
        let mut mission = r.mission;
        mission.start = truncate_to(mission.degrees, &flat);
        let result = planner::plan_min_time(&mission);
        if let Ok(p) = &result {
            self.replanned = Some((self.t, *p));
        }
        self.replan_outcome = Some(ReplanOutcome {
            time: self.t,
            mission,
            result,
        });
    }

    /// One step: replan if due, measure, control, actuate, integrate. Returns the record of
    /// the instant the step started from.
    pub fn step(&mut self, reference: &dyn Reference) -> Result<Record, SimError> {
        self.maybe_replan();
        let rec = self.record_now(reference);
        let h = self.cfg.step;
        self.state = self.cfg.integrator.step(
            self.cfg.plant,
            &self.cfg.vehicle,
            &self.state,
            &rec.rotors.u,
            h,
        );
        if !self.state.is_finite() {
            return Err(SimError(format!(
                "the simulated state is no longer finite at t = {:.2} s",
                self.t + h
            )));
        }
        self.k += 1;
        self.t = self.k as f64 * h;
        Ok(rec)
    }

    fn record_now(&mut self, reference: &dyn Reference) -> Record {
        let t = self.t;
        let r = self.active_reference(reference, t);
        let measured = match &mut self.noise {
            Some(n) => n.measure(t, &self.state),
            None => self.state,
        };
        let out = self.cfg.controller.control(&measured, &r);
        let rotors = self.cfg.actuators.apply(&self.cfg.vehicle, t, &out.thrusts);
        self.last_applied = rotors.u;
        self.last_collective = out.collective;
        Record {
            t,
            state: self.state,
            reference: r,
            u_command: out.u,
            thrust_desired: out.thrusts,
            rotors,
            loss: self.cfg.actuators.loss_at(t),
            plan_bounds: self.plan_bounds(t),
        }
    }

    /// When the active reference ends: the replanned one's end once replanned, else
    /// `reference.end_time()`.
    pub fn reference_end(&self, reference: &dyn Reference) -> f64 {
        match &self.replanned {
            Some((at, p)) => at + p.tf,
            None => reference.end_time(),
        }
    }

    /// Ends a run stepped by hand: appends the record of the final instant (its state, and
    /// the control that would be applied next) to `records`.
    pub fn finish(mut self, reference: &dyn Reference, mut records: Vec<Record>) -> SimRun {
        self.maybe_replan();
        records.push(self.record_now(reference));
        SimRun {
            records,
            replan: self.replan_outcome,
        }
    }

    /// Runs to `duration`, calling `progress(step, total)` after each step.
    pub fn run(
        mut self,
        reference: &dyn Reference,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<SimRun, SimError> {
        let n = (self.cfg.duration / self.cfg.step).round() as usize;
        let mut records = Vec::with_capacity(n + 1);
        for k in 0..n {
            records.push(self.step(reference)?);
            progress(k + 1, n);
        }
        Ok(self.finish(reference, records))
    }
}
