//! One assembly of a [`Plan`]: the flat outputs at `t_f`, the thrust extrema in seconds, the
//! binding constraint and the energy index `J` (34), computed one way for every family.

use crate::kernel::{weights, DegreePair};
use crate::plan::{Binding, Plan, RotorExtrema, TauPoly};
use crate::poly::extrema::Extremum;
use crate::{Degrees, Mission};

/// The flat outputs' coefficients in `tau` (z, x, y, yaw) at `tf`: of the move relative to
/// the start, with the start's values added back to the constant terms.
pub(crate) fn flat_coeffs<K: DegreePair>(m: &Mission, tf: f64) -> [[f64; 10]; 4] {
    let (start, goal) = m.relative_ends();
    let mut f = K::flat_coeffs(&start, &goal, tf);
    for (fk, o) in f.iter_mut().zip(m.offset()) {
        fk[0] += o;
    }
    f
}

/// The Laurent coefficients of `J` (34) under the hover model (of the move relative to the
/// start), from the generated primitive (38).
pub(crate) fn energy_coeffs<K: DegreePair>(m: &Mission) -> [f64; crate::kernel::NE] {
    let (start, goal) = m.relative_ends();
    K::energy_coeffs(&start, &goal, &weights(m))
}

fn tau_poly(c: &[f64; 10], degrees: Degrees, xy: bool) -> TauPoly {
    let len = 2 * if xy { degrees.k_xy() } else { degrees.k_z() } + 2;
    TauPoly { c: *c, len }
}

/// Each rotor's extrema over `[0, t_f]` in seconds, from extrema over `tau` in `[0, 1]`.
pub(crate) fn rotor_extrema(ext: &[Extremum; 4], tf: f64) -> [RotorExtrema; 4] {
    core::array::from_fn(|i| RotorExtrema {
        min: ext[i].min,
        t_min: ext[i].at_min * tf,
        max: ext[i].max,
        t_max: ext[i].at_max * tf,
    })
}

/// A [`Plan`] of pair `K` at `tf` from the thrust extrema over `tau`, the binding
/// constraint and the energy `J`.
pub(crate) fn plan_from<K: DegreePair>(
    m: &Mission,
    tf: f64,
    ext: &[Extremum; 4],
    binding: Binding,
    energy: f64,
) -> Plan {
    let flat = flat_coeffs::<K>(m, tf);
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
