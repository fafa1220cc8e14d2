//! The planner's answer: the reference trajectory (17)/(18) at the chosen `t_f`.

use crate::error::Constraint;
use crate::{FlatSample, Mission, Model};

/// Highest number of coefficients of a reference polynomial (degree 9).
pub const MAX_COEFFS: usize = 10;

/// A flat output's reference polynomial in normalised time `tau = t / t_f`:
/// `F(t) = sum_j c[j] tau^j`, degree `2k+1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TauPoly {
    /// Coefficients, lowest power first; unused entries are 0.
    pub c: [f64; MAX_COEFFS],
    /// Number of coefficients in use (degree + 1).
    pub len: usize,
}

impl TauPoly {
    /// The zero polynomial with `len` coefficients in use (at most [`MAX_COEFFS`]).
    pub const fn zero(len: usize) -> Self {
        let len = if len < MAX_COEFFS { len } else { MAX_COEFFS };
        TauPoly {
            c: [0.0; MAX_COEFFS],
            len,
        }
    }

    /// Value at `tau`, by Horner's rule.
    #[inline]
    pub fn eval(&self, tau: f64) -> f64 {
        let mut acc = 0.0;
        for &cj in self.c.iter().take(self.len).rev() {
            acc = acc * tau + cj;
        }
        acc
    }

    /// The derivative with respect to `tau`.
    pub fn derivative(&self) -> TauPoly {
        let mut d = TauPoly::zero(self.len.saturating_sub(1));
        let n = d.len;
        for (j, (dj, &cj)) in
            d.c.iter_mut()
                .zip(self.c.iter().skip(1))
                .enumerate()
                .take(n)
        {
            *dj = cj * (j + 1) as f64;
        }
        d
    }

    /// The `r`-th derivative with respect to **time** `t = tau t_f`, still as a polynomial
    /// in `tau`: `d^r F / dt^r = t_f^-r d^r F / dtau^r`.
    pub fn time_derivative(&self, r: usize, tf: f64) -> TauPoly {
        let mut p = *self;
        let inv = 1.0 / tf;
        for _ in 0..r {
            p = p.derivative();
            let n = p.len;
            for c in p.c.iter_mut().take(n) {
                *c *= inv;
            }
        }
        p
    }

    /// `self + a * other`.
    pub fn add_scaled(&mut self, a: f64, other: &TauPoly) {
        if other.len > self.len {
            self.len = other.len;
        }
        for (s, o) in self.c.iter_mut().zip(other.c.iter().take(other.len)) {
            *s += a * o;
        }
    }

    /// The product `self * other`; `None` when it does not fit in [`MAX_COEFFS`].
    pub fn mul(&self, other: &TauPoly) -> Option<TauPoly> {
        if self.len == 0 || other.len == 0 {
            return Some(TauPoly::zero(0));
        }
        let len = self.len + other.len - 1;
        if len > MAX_COEFFS {
            return None;
        }
        let mut p = TauPoly::zero(len);
        for (i, &a) in self.c.iter().take(self.len).enumerate() {
            for (j, &b) in other.c.iter().take(other.len).enumerate() {
                if let Some(x) = p.c.get_mut(i + j) {
                    *x += a * b;
                }
            }
        }
        Some(p)
    }

    /// Value and derivatives `0..=4` with respect to **t** at `tau`, for duration `tf`.
    pub fn derivatives(&self, tau: f64, tf: f64) -> [f64; 5] {
        let mut out = [0.0; 5];
        let mut c = self.c;
        let mut len = self.len;
        let inv = 1.0 / tf;
        let mut scale = 1.0;
        for o in out.iter_mut() {
            // Horner on the current derivative's coefficients.
            let mut acc = 0.0;
            for j in (0..len).rev() {
                acc = acc * tau + c[j];
            }
            *o = acc * scale;
            // Differentiate in tau.
            if len == 0 {
                break;
            }
            for j in 1..len {
                c[j - 1] = c[j] * j as f64;
            }
            len -= 1;
            c[len] = 0.0;
            scale *= inv;
        }
        out
    }
}

/// One rotor's normalised thrust extrema over `[0, t_f]`, exact (not sampled).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorExtrema {
    /// Smallest thrust.
    pub min: f64,
    /// When it occurs, s.
    pub t_min: f64,
    /// Largest thrust.
    pub max: f64,
    /// When it occurs, s.
    pub t_max: f64,
}

/// The constraint that decides `t_f`, and where it is tight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Binding {
    /// The constraint.
    pub constraint: Constraint,
    /// When it is tight, s.
    pub time: f64,
    /// Its value there (thrust, or angle in rad).
    pub value: f64,
    /// The bound it meets.
    pub bound: f64,
}

/// A planned reference trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plan {
    /// The mission it answers.
    pub mission: Mission,
    /// Duration `t_f - t0`, s.
    pub tf: f64,
    /// Reference polynomials of z, x, y, yaw in `tau`.
    pub z: TauPoly,
    /// x reference.
    pub x: TauPoly,
    /// y reference.
    pub y: TauPoly,
    /// yaw reference.
    pub yaw: TauPoly,
    /// Each rotor's thrust extrema over `[0, t_f]`.
    pub extrema: [RotorExtrema; 4],
    /// The binding constraint (for the energy objective: the constraint closest to binding).
    pub binding: Binding,
    /// The energy index `J` of (34) at `t_f`.
    pub energy: f64,
}

impl Plan {
    /// Duration of the plan, s.
    pub fn tf(&self) -> f64 {
        self.tf
    }

    /// The flat outputs and their derivatives at time `t` (clamped to `[0, t_f]`).
    pub fn flat(&self, t: f64) -> FlatSample {
        let tau = clamp01(t / self.tf);
        FlatSample {
            x: self.x.derivatives(tau, self.tf),
            y: self.y.derivatives(tau, self.tf),
            z: self.z.derivatives(tau, self.tf),
            yaw: self.yaw.derivatives(tau, self.tf),
        }
    }

    /// The four nominal normalised thrusts (23) at time `t`, under the mission's model.
    pub fn thrust(&self, t: f64) -> [f64; 4] {
        let f = self.flat(t);
        crate::thrust::nominal_thrusts(&self.mission.vehicle, self.mission.model, &f)
    }

    /// The nominal pitch and roll `(theta*, phi*)` of (30) at `t` (hover model).
    pub fn angles(&self, t: f64) -> (f64, f64) {
        self.angles_of(&self.flat(t))
    }

    /// The nominal pitch and roll (30) of flat outputs `f` already evaluated.
    pub(crate) fn angles_of(&self, f: &FlatSample) -> (f64, f64) {
        let g = self.mission.vehicle.gravity;
        match self.mission.model {
            Model::Hover => (f.x[2] / g, -f.y[2] / g),
            Model::SmallAngle => (f.x[2] / (f.z[2] + g), -f.y[2] / (f.z[2] + g)),
        }
    }
}

fn clamp01(v: f64) -> f64 {
    if v.is_nan() || v < 0.0 {
        0.0
    } else if v > 1.0 {
        1.0
    } else {
        v
    }
}
