//! The gains `K_ij` of (14) by pole placement.
//!
//! With (13), each tracking error obeys a linear equation: `e1'' + K11 e1' + K12 e1 = 0`
//! for z, `e2'''' + K21 e2''' + K22 e2'' + K23 e2' + K24 e2 = 0` for x (same for y), and
//! `e4'' + K41 e4' + K42 e4 = 0` for yaw. The gains are the coefficients of the monic
//! polynomial whose roots are the chosen closed-loop poles: `prod (s - p_i)`.
//!
//! Default: every pole of the z channel at `-2`, of the x and y channels at `-4`, of the yaw
//! channel at `-3`. Chosen on the shipped scenarios: faster x/y poles cut the tracking error
//! that the mismatch between model (4) and the nonlinear model (1) causes at large angles
//! (§V-D on model (1): thrust commands up to 1.9 with x/y poles at -2, about 1.06 at -4),
//! a slower z channel keeps the collective `u1` and its derivatives smooth.

/// A closed-loop pole: a real pole, or a complex-conjugate pair `re ± i im`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pole {
    /// A real pole `s = re`.
    Real(f64),
    /// The pair `s = re ± i im` (counts as two poles).
    Pair {
        /// Real part.
        re: f64,
        /// Imaginary part (its sign does not matter).
        im: f64,
    },
}

impl Pole {
    fn order(self) -> usize {
        match self {
            Pole::Real(_) => 1,
            Pole::Pair { .. } => 2,
        }
    }
    fn re(self) -> f64 {
        match self {
            Pole::Real(r) => r,
            Pole::Pair { re, .. } => re,
        }
    }
}

/// Why a set of poles gives no gains.
#[derive(Clone, Debug, PartialEq)]
pub struct PoleError(pub String);

impl core::fmt::Display for PoleError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(&self.0)
    }
}

/// The gains `[K_1, ..., K_n]` of a channel of order `n` (`K_1` on `e^(n-1)`, `K_n` on `e`)
/// placing the closed-loop poles at `poles`; `channel` names it in errors.
///
/// Every pole must be finite with a negative real part (asymptotic tracking, (14)) and the
/// poles must number `n` (a pair counts twice).
///
/// ```
/// use quadplan::sim::{gains_from_poles, Pole};
/// // (s + 2)^4 = s^4 + 8 s^3 + 24 s^2 + 32 s + 16
/// let k = gains_from_poles("xy", 4, &[Pole::Real(-2.0); 4]).unwrap();
/// assert_eq!(k, vec![8.0, 24.0, 32.0, 16.0]);
/// ```
pub fn gains_from_poles(channel: &str, n: usize, poles: &[Pole]) -> Result<Vec<f64>, PoleError> {
    let count: usize = poles.iter().map(|p| p.order()).sum();
    if count != n {
        return Err(PoleError(format!(
            "controller.poles_{channel}: {count} poles given, the channel has order {n} (a complex pair counts as 2)"
        )));
    }
    for (i, p) in poles.iter().enumerate() {
        let ok = match *p {
            Pole::Real(r) => r.is_finite() && r < 0.0,
            Pole::Pair { re, im } => re.is_finite() && im.is_finite() && re < 0.0,
        };
        if !ok {
            return Err(PoleError(format!(
                "controller.poles_{channel}[{i}] = {p:?}: must be finite with a negative real part (re {})",
                p.re()
            )));
        }
    }
    // Multiply out prod (s - p): coefficients highest power first, c[0] = 1.
    let mut c = vec![1.0];
    for p in poles {
        let factor: Vec<f64> = match *p {
            Pole::Real(r) => vec![1.0, -r],
            Pole::Pair { re, im } => vec![1.0, -2.0 * re, re * re + im * im],
        };
        let mut next = vec![0.0; c.len() + factor.len() - 1];
        for (i, a) in c.iter().enumerate() {
            for (j, b) in factor.iter().enumerate() {
                next[i + j] += a * b;
            }
        }
        c = next;
    }
    Ok(c[1..].to_vec())
}

/// The gains of (14) for the four channels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// `(K11, K12)`: z, on `(e1', e1)`.
    pub z: [f64; 2],
    /// `(K21, K22, K23, K24)`: x, on `(e2''', e2'', e2', e2)`.
    pub x: [f64; 4],
    /// `(K31, .., K34)`: y.
    pub y: [f64; 4],
    /// `(K41, K42)`: yaw.
    pub yaw: [f64; 2],
}

/// The closed-loop poles of the four channels; x and y share theirs.
#[derive(Clone, Debug, PartialEq)]
pub struct Poles {
    /// z channel, 2 poles.
    pub z: Vec<Pole>,
    /// x and y channels, 4 poles each.
    pub xy: Vec<Pole>,
    /// yaw channel, 2 poles.
    pub yaw: Vec<Pole>,
}

impl Default for Poles {
    fn default() -> Self {
        Poles {
            z: vec![Pole::Real(-2.0); 2],
            xy: vec![Pole::Real(-4.0); 4],
            yaw: vec![Pole::Real(-3.0); 2],
        }
    }
}

impl Poles {
    /// Every pole of a channel at `-p`: z and yaw `(s + p_z)^2`, x and y `(s + p_xy)^4`.
    pub fn uniform(p_z: f64, p_xy: f64, p_yaw: f64) -> Self {
        Poles {
            z: vec![Pole::Real(-p_z); 2],
            xy: vec![Pole::Real(-p_xy); 4],
            yaw: vec![Pole::Real(-p_yaw); 2],
        }
    }

    /// The gains of (14) that place these poles.
    pub fn gains(&self) -> Result<Gains, PoleError> {
        let z = gains_from_poles("z", 2, &self.z)?;
        let xy = gains_from_poles("xy", 4, &self.xy)?;
        let yaw = gains_from_poles("yaw", 2, &self.yaw)?;
        let xy4 = [xy[0], xy[1], xy[2], xy[3]];
        Ok(Gains {
            z: [z[0], z[1]],
            x: xy4,
            y: xy4,
            yaw: [yaw[0], yaw[1]],
        })
    }
}
