//! The planned trajectory handed over: polynomials in seconds, samples of the flat outputs
//! with the thrusts (23) and nominal angles (30) they need, and an allocation-free sampling
//! iterator.
//!
//! ```
//! use planner::{plan_min_time, Degrees, Mission};
//!
//! let plan = plan_min_time(&Mission::table_i(Degrees::D5_9)).unwrap();
//! let x = plan.time_polys().x; // x(t) = sum_j x.c[j] t^j, t in s from the start
//! assert!((x.eval(plan.tf) - 20.0).abs() < 1e-9);
//! let rows = plan.samples(0.1).unwrap();
//! let last = rows.last().unwrap();
//! assert_eq!(last.t, plan.tf); // the end is always sampled
//! ```

use crate::{nominal_thrusts, FlatSample, Plan, PlanError, TauPoly, MAX_COEFFS};

/// A flat output's reference polynomial in **t** (seconds from the segment's start):
/// `F(t) = sum_j c[j] t^j`, lowest power first. `c[j] = c_tau[j] / t_f^j` of the
/// [`TauPoly`] in `tau = t / t_f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimePoly {
    /// Coefficients in s^-j times the output's unit, lowest power first; unused entries 0.
    pub c: [f64; MAX_COEFFS],
    /// Number of coefficients in use (degree + 1).
    pub len: usize,
}

impl TimePoly {
    /// `p` in `tau = t / tf`, rewritten in `t`.
    pub fn from_tau(p: &TauPoly, tf: f64) -> Self {
        let mut c = [0.0; MAX_COEFFS];
        let mut scale = 1.0;
        for (j, cj) in c.iter_mut().enumerate().take(p.len) {
            *cj = p.c[j] * scale;
            scale /= tf;
        }
        TimePoly { c, len: p.len }
    }

    /// The coefficients in use, lowest power first.
    pub fn coefficients(&self) -> &[f64] {
        &self.c[..self.len.min(MAX_COEFFS)]
    }

    /// `F(t)` by Horner's rule.
    pub fn eval(&self, t: f64) -> f64 {
        self.coefficients()
            .iter()
            .rev()
            .fold(0.0, |acc, &c| acc * t + c)
    }

    /// Value and time derivatives `0..=4` at `t`: [`TauPoly::derivatives`] with `t_f = 1`.
    pub fn derivatives(&self, t: f64) -> [f64; 5] {
        TauPoly {
            c: self.c,
            len: self.len.min(MAX_COEFFS),
        }
        .derivatives(t, 1.0)
    }
}

/// The four flat outputs' polynomials in t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimePolys {
    /// F2 = x, m.
    pub x: TimePoly,
    /// F3 = y, m.
    pub y: TimePoly,
    /// F1 = z, m.
    pub z: TimePoly,
    /// F4 = yaw, rad.
    pub yaw: TimePoly,
}

/// The reference at one instant: flat outputs, nominal thrusts (23) and angles (30).
///
/// Derivatives beyond a polynomial's degree are 0 (under 3/7, `z[2..]` and `yaw[2]`).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Sample {
    /// Time, s (from the trajectory's start).
    pub t: f64,
    /// x and its derivatives 0..=4 (m, m/s, ...).
    pub x: [f64; 5],
    /// y and its derivatives 0..=4.
    pub y: [f64; 5],
    /// z and its derivatives 0..=4.
    pub z: [f64; 5],
    /// yaw and its derivatives 0..=2 (rad, rad/s, rad/s^2).
    pub yaw: [f64; 3],
    /// The four normalised thrusts (23) under the mission's model, rotor 1 first.
    pub thrust: [f64; 4],
    /// Nominal pitch `theta*` (30), rad (under model (5): `F2'' / (F1'' + g)`).
    pub pitch: f64,
    /// Nominal roll `phi*` (30), rad.
    pub roll: f64,
}

impl Sample {
    /// The sample of `plan` at its own time `local` (clamped to `[0, t_f]`), labelled `t`.
    pub fn of(plan: &Plan, local: f64, t: f64) -> Self {
        let f: FlatSample = plan.flat(local);
        let thrust = nominal_thrusts(&plan.mission.vehicle, plan.mission.model, &f);
        let (pitch, roll) = plan.angles_of(&f);
        Sample {
            t,
            x: f.x,
            y: f.y,
            z: f.z,
            yaw: [f.yaw[0], f.yaw[1], f.yaw[2]],
            thrust,
            pitch,
            roll,
        }
    }
}

/// The times `0, dt, 2 dt, ...` below `end`, then `end` itself: the sampling grid.
///
/// A grid time within `dt * 1e-6` of `end` is left out (the end comes next), so no two
/// rows are closer than that, but for `t = 0`, always the first (a step much longer than
/// `end` gives the two rows `0` and `end`). `t_i = i dt` is computed, not accumulated.
#[derive(Clone, Copy, Debug)]
pub struct SampleTimes {
    dt: f64,
    end: f64,
    i: u64,
    done: bool,
}

impl SampleTimes {
    /// The grid on `[0, end]` with step `dt`; `dt` must be finite and > 0, `end` finite
    /// and >= 0.
    pub fn new(end: f64, dt: f64) -> Result<Self, PlanError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(PlanError::InvalidInput {
                field: "dt",
                index: None,
                value: dt,
                requirement: "finite and > 0 s",
            });
        }
        if !(end.is_finite() && end >= 0.0) {
            return Err(PlanError::InvalidInput {
                field: "tf",
                index: None,
                value: end,
                requirement: "finite and >= 0 s",
            });
        }
        Ok(SampleTimes {
            dt,
            end,
            i: 0,
            done: false,
        })
    }

    /// About how many times the grid holds (`t = 0` to `end` inclusive; exact but for
    /// rounding at the end), as f64: it may be huge.
    pub fn count(end: f64, dt: f64) -> f64 {
        let below = libm::ceil(end / dt - 1e-6).max(0.0);
        // t = 0 is always a row; with end > 0 it is not the end.
        if end > 0.0 {
            below.max(1.0) + 1.0
        } else {
            1.0
        }
    }
}

impl Iterator for SampleTimes {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        if self.done {
            return None;
        }
        let t = self.i as f64 * self.dt;
        let first = self.i == 0 && self.end > 0.0;
        if first || t < self.end - self.dt * 1e-6 {
            self.i += 1;
            return Some(t);
        }
        self.done = true;
        Some(self.end)
    }
}

/// [`Sample`]s of one plan on a [`SampleTimes`] grid.
#[derive(Clone, Debug)]
pub struct Samples<'a> {
    plan: &'a Plan,
    times: SampleTimes,
}

impl Iterator for Samples<'_> {
    type Item = Sample;
    fn next(&mut self) -> Option<Sample> {
        self.times.next().map(|t| Sample::of(self.plan, t, t))
    }
}

impl Plan {
    /// The reference polynomials in t (seconds from the start), lowest power first.
    pub fn time_polys(&self) -> TimePolys {
        TimePolys {
            x: TimePoly::from_tau(&self.x, self.tf),
            y: TimePoly::from_tau(&self.y, self.tf),
            z: TimePoly::from_tau(&self.z, self.tf),
            yaw: TimePoly::from_tau(&self.yaw, self.tf),
        }
    }

    /// The reference at `t` (clamped to `[0, t_f]`).
    pub fn sample(&self, t: f64) -> Sample {
        Sample::of(self, t, t)
    }

    /// Samples at `t = 0, dt, 2 dt, ...` and always `t_f`; `dt` finite and > 0.
    pub fn samples(&self, dt: f64) -> Result<Samples<'_>, PlanError> {
        Ok(Samples {
            plan: self,
            times: SampleTimes::new(self.tf, dt)?,
        })
    }
}
