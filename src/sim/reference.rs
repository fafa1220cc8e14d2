//! What the controller tracks: flat outputs and their derivatives `0..=4` at each time.

use planner::{FlatSample, Plan};

/// A reference trajectory of the four flat outputs `F1 = z`, `F2 = x`, `F3 = y`, `F4 = yaw`:
/// value and time derivatives `0..=4` at `t` (s, simulation time).
///
/// Implemented for [`planner::Plan`] (starting at `t = 0`), for [`PlanSequence`] (waypoints)
/// and for [`Switch`] (the replanned hand-off). A user can implement it for any reference
/// of their own and hand it to [`super::Simulator`].
///
/// ```
/// use planner::FlatSample;
/// use quadplan::sim::Reference;
///
/// /// Hover at 2 m.
/// struct Hover;
/// impl Reference for Hover {
///     fn flat(&self, _t: f64) -> FlatSample {
///         FlatSample { z: [2.0, 0.0, 0.0, 0.0, 0.0], ..FlatSample::default() }
///     }
///     fn end_time(&self) -> f64 { 0.0 }
/// }
/// assert_eq!(Hover.flat(3.0).z[0], 2.0);
/// ```
pub trait Reference {
    /// Flat outputs and derivatives `0..=4` at time `t`.
    fn flat(&self, t: f64) -> FlatSample;
    /// When the reference reaches its final state (after it, it holds still), s.
    fn end_time(&self) -> f64;
}

impl Reference for Plan {
    /// [`Plan::flat`]: `t` in `[0, t_f]`, clamped outside (at rest at the goal after `t_f`).
    fn flat(&self, t: f64) -> FlatSample {
        Plan::flat(self, t)
    }
    fn end_time(&self) -> f64 {
        self.tf
    }
}

impl<R: Reference + ?Sized> Reference for &R {
    fn flat(&self, t: f64) -> FlatSample {
        (**self).flat(t)
    }
    fn end_time(&self) -> f64 {
        (**self).end_time()
    }
}

impl<R: Reference + ?Sized> Reference for Box<R> {
    fn flat(&self, t: f64) -> FlatSample {
        (**self).flat(t)
    }
    fn end_time(&self) -> f64 {
        (**self).end_time()
    }
}

/// Plans flown one after the other: plan `i` starts (its own `t = 0`) at `starts[i]`.
///
/// Before the first start the first plan's initial state holds; between the end of a plan
/// and the next start the plan's final state holds.
///
/// ```
/// # fn main() -> Result<(), String> {
/// use quadplan::sim::PlanSequence;
/// let seq = PlanSequence::new();
/// assert!(seq.is_empty());
/// # Ok(()) }
/// ```
#[derive(Clone, Debug, Default)]
pub struct PlanSequence {
    starts: Vec<f64>,
    plans: Vec<Plan>,
}

impl PlanSequence {
    /// An empty sequence.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends `plan`, starting at time `start`. `start` must be finite and not before the
    /// previous plan's start.
    pub fn push(&mut self, start: f64, plan: Plan) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("plan start time {start} is not finite"));
        }
        if let Some(&last) = self.starts.last() {
            if start < last {
                return Err(format!(
                    "plan start time {start} s is before the previous plan's start {last} s"
                ));
            }
        }
        self.starts.push(start);
        self.plans.push(plan);
        Ok(())
    }

    /// Number of plans.
    pub fn len(&self) -> usize {
        self.plans.len()
    }

    /// Whether there is no plan.
    pub fn is_empty(&self) -> bool {
        self.plans.is_empty()
    }

    /// The plans and their start times.
    pub fn segments(&self) -> impl Iterator<Item = (f64, &Plan)> {
        self.starts.iter().copied().zip(self.plans.iter())
    }

    fn active(&self, t: f64) -> Option<(f64, &Plan)> {
        let i = self.starts.partition_point(|&s| s <= t);
        let i = i.saturating_sub(1);
        self.plans.get(i).map(|p| (self.starts[i], p))
    }
}

impl Reference for PlanSequence {
    fn flat(&self, t: f64) -> FlatSample {
        match self.active(t) {
            Some((start, p)) => p.flat(t - start),
            None => FlatSample::default(),
        }
    }
    fn end_time(&self) -> f64 {
        match (self.starts.last(), self.plans.last()) {
            (Some(s), Some(p)) => s + p.tf,
            _ => 0.0,
        }
    }
}

/// The replanning hand-off: `before` until `at`, then `after`, whose `t = 0` is `at`.
///
/// When `after` starts from the vehicle's own flat state at `at` (as [`super::Simulator`]'s
/// replanning does), the tracking errors are zero at the switch and the control is continuous.
#[derive(Clone, Debug)]
pub struct Switch<R> {
    /// The reference flown first.
    pub before: R,
    /// The switch instant, s.
    pub at: f64,
    /// The reference flown from `at` on, in its own time `t - at`.
    pub after: Plan,
}

impl<R: Reference> Reference for Switch<R> {
    fn flat(&self, t: f64) -> FlatSample {
        if t < self.at {
            self.before.flat(t)
        } else {
            self.after.flat(t - self.at)
        }
    }
    fn end_time(&self) -> f64 {
        self.at + self.after.tf
    }
}
