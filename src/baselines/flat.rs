//! The reference trajectories (17)/(18) of the four flat outputs, as polynomials in `tau`.

use planner::{Degrees, Mission};

use super::hermite::HermiteBasis;
use planner::TauPoly;

/// What a mission fixes of its reference trajectories: the boundary-value bases of its
/// degrees and the boundary derivatives. Built once per mission.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlatReference {
    /// Degrees of the mission.
    pub degrees: Degrees,
    basis_z: HermiteBasis,
    basis_xy: HermiteBasis,
    start: [[f64; 5]; 4],
    goal: [[f64; 5]; 4],
}

/// The reference polynomials of z, x, y, yaw in `tau` for one `t_f`; derivatives with
/// respect to time are `TauPoly::time_derivative`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlatPolys {
    /// `F1 = z`, degree 3 or 5.
    pub z: TauPoly,
    /// `F2 = x`, degree 7 or 9.
    pub x: TauPoly,
    /// `F3 = y`, degree 7 or 9.
    pub y: TauPoly,
    /// `F4 = yaw`, degree 3 or 5.
    pub yaw: TauPoly,
}

impl FlatReference {
    /// The bases for the mission's degrees and its boundary derivatives (entries beyond
    /// the degree's `k` are ignored here; [`super::validate`] refuses them when nonzero).
    pub fn new(mission: &Mission) -> Self {
        let pad = |a: &[f64]| {
            let mut o = [0.0; 5];
            o[..a.len()].copy_from_slice(a);
            o
        };
        let s = &mission.start;
        let g = &mission.goal;
        FlatReference {
            degrees: mission.degrees,
            basis_z: HermiteBasis::new(mission.degrees.k_z()),
            basis_xy: HermiteBasis::new(mission.degrees.k_xy()),
            start: [pad(&s.z), s.x, s.y, pad(&s.yaw)],
            goal: [pad(&g.z), g.x, g.y, pad(&g.yaw)],
        }
    }

    /// The reference polynomials for duration `tf`: the boundary time derivatives scaled by
    /// `tf^j` on the prepared basis.
    #[inline]
    pub fn at(&self, tf: f64) -> FlatPolys {
        let (s, g) = (&self.start, &self.goal);
        FlatPolys {
            z: self.basis_z.reference(&s[0], &g[0], tf),
            x: self.basis_xy.reference(&s[1], &g[1], tf),
            y: self.basis_xy.reference(&s[2], &g[2], tf),
            yaw: self.basis_z.reference(&s[3], &g[3], tf),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner::FlatState;

    #[test]
    fn meets_boundary_derivatives_in_time() {
        let mut m = Mission::rest_to_rest(FlatState::at_rest(20.0, 30.0, 4.0, 0.5));
        m.start.x = [1.0, 0.5, -0.2, 0.1, 0.05];
        m.goal.z = [4.0, -0.3, 0.2];
        let tf = 6.5;
        let p = FlatReference::new(&m).at(tf);
        for r in 0..=4 {
            let x = p.x.time_derivative(r, tf);
            assert!((x.eval(0.0) - m.start.x[r]).abs() < 1e-9, "x^({r})(0)");
            assert!((x.eval(1.0) - m.goal.x[r]).abs() < 1e-8, "x^({r})(tf)");
        }
        for r in 0..=2 {
            let z = p.z.time_derivative(r, tf);
            assert!((z.eval(0.0) - m.start.z[r]).abs() < 1e-9);
            assert!((z.eval(1.0) - m.goal.z[r]).abs() < 1e-9);
        }
        assert!((p.yaw.eval(1.0) - 0.5).abs() < 1e-12);
    }
}
