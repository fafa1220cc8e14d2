//! From a mission to a [`Plan`]: prepare the constraints, run the search, assemble.

use crate::kernel::Kernel;
use crate::min_time::Prepared;
use crate::plan::{Binding, Plan, RotorExtrema, TauPoly};
use crate::{Degrees, Mission};

/// `[1/u1max, 1/u2max, 1/u3max, 1/u4max, g, 1/g]`.
pub(crate) fn weights(m: &Mission) -> [f64; 6] {
    let u = m.vehicle.u_max();
    let g = m.vehicle.gravity;
    [1.0 / u[0], 1.0 / u[1], 1.0 / u[2], 1.0 / u[3], g, 1.0 / g]
}

pub(crate) fn prepare<K: Kernel<NT>, const NT: usize>(m: &Mission) -> Prepared<NT> {
    let l = &m.limits;
    let mut upper = [f64::INFINITY; 4];
    for (i, u) in upper.iter_mut().enumerate() {
        if !l.skip_upper[i] {
            *u = l.thrust_bounds(i).1;
        }
    }
    Prepared {
        c: {
            let (start, goal) = m.relative_ends();
            K::thrust_coeffs(&start, &goal, &weights(m))
        },
        lower: l.margin,
        upper,
    }
}

/// The flat outputs' coefficients in `tau` (z, x, y, yaw) at `tf`: of the move relative to
/// the start, with the start's values added back to the constant terms.
pub(crate) fn flat_coeffs<K: Kernel<NT>, const NT: usize>(m: &Mission, tf: f64) -> [[f64; 10]; 4] {
    let (start, goal) = m.relative_ends();
    let mut f = K::flat_coeffs(&start, &goal, tf);
    for (fk, o) in f.iter_mut().zip(m.offset()) {
        fk[0] += o;
    }
    f
}

fn tau_poly(c: &[f64; 10], degrees: Degrees, xy: bool) -> TauPoly {
    let len = 2 * if xy { degrees.k_xy() } else { degrees.k_z() } + 2;
    TauPoly { c: *c, len }
}

/// Each rotor's extrema over `[0, t_f]` in seconds, from extrema over `tau` in `[0, 1]`.
pub(crate) fn rotor_extrema(ext: &[crate::generated::Extremum; 4], tf: f64) -> [RotorExtrema; 4] {
    core::array::from_fn(|i| RotorExtrema {
        min: ext[i].min,
        t_min: ext[i].at_min * tf,
        max: ext[i].max,
        t_max: ext[i].at_max * tf,
    })
}

/// A [`Plan`] from its parts: the flat outputs' coefficients in `tau` (z, x, y, yaw), the
/// thrust extrema over `tau`, the binding constraint and the energy `J`.
pub(crate) fn plan_from(
    m: &Mission,
    tf: f64,
    flat: &[[f64; 10]; 4],
    ext: &[crate::generated::Extremum; 4],
    binding: Binding,
    energy: f64,
) -> Plan {
    Plan {
        mission: *m,
        tf,
        z: tau_poly(&flat[0], m.degrees, false),
        x: tau_poly(&flat[1], m.degrees, true),
        y: tau_poly(&flat[2], m.degrees, true),
        yaw: tau_poly(&flat[3], m.degrees, false),
        extrema: rotor_extrema(ext, tf),
        binding,
        energy,
    }
}
