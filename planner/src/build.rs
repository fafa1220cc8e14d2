//! One assembly of a [`Plan`]: the flat outputs at `t_f`, the thrust extrema in seconds, the
//! binding constraint and the energy index `J` (34), computed one way for every family.

use crate::generated::GAUSS_LEGENDRE_HOVER;
use crate::kernel::{weights, Coeffs, DegreePair, ThrustCoeffs};
use crate::plan::{Binding, Plan, RotorExtrema, TauPoly};
use crate::poly::extrema::Extremum;
use crate::poly::lanes::l;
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

/// `J(t_f)` under the hover model at `s = 1/t_f` (`c`: the prepared thrust coefficients):
/// [`energy_of_thrusts`] of the thrusts at `s`.
pub(crate) fn energy_of<K: DegreePair>(c: &ThrustCoeffs<K>, s: f64) -> f64 {
    energy_of_thrusts::<K>(&K::thrust_at(c, s), s)
}

/// `J = t_f int_0^1 sum_i T_i^2 dtau` (34)/(35) from the thrusts `t` in `tau` at `s`, by a
/// Gauss-Legendre rule that is exact for their squares (degree <= 10 in `tau`): a plan's `J`
/// from the thrusts its search evaluated anyway, some 150 multiply-adds, where the generated
/// primitive (37) costs about 900 operations (and 12 KB of flash on a Cortex-M4F). The same
/// `J` as the primitive to rounding (tested: 1.1e-13 relative at worst).
pub(crate) fn energy_of_thrusts<K: DegreePair>(t: &[K::Thrust; 4], s: f64) -> f64 {
    // One rotor per lane (`poly::lanes`), summed over the rotors at the end.
    let mut j = [0.0; 4];
    for &(x, wq) in GAUSS_LEGENDRE_HOVER.iter() {
        let mut v = [0.0; 4];
        for k in (0..K::Thrust::LEN).rev() {
            let c = l(|i| t[i].as_ref().get(k).copied().unwrap_or(0.0));
            v = l(|i| v[i] * x + c[i]);
        }
        j = l(|i| j[i] + wq * v[i] * v[i]);
    }
    ((j[0] + j[1]) + (j[2] + j[3])) / s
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{D37, D59};
    use crate::thrust_bounds;

    /// Deterministic varied missions (splitmix64): goals over four scales, moving starts,
    /// faults; both degree pairs.
    fn missions() -> impl Iterator<Item = Mission> {
        (0..2000u64).map(|k| {
            let mut z = k.wrapping_mul(0x9E37_79B9_7F4A_7C15);
            let mut next = || {
                z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
                let mut x = z;
                x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
                x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
                ((x ^ (x >> 31)) >> 11) as f64 / (1u64 << 53) as f64
            };
            let d = if k % 2 == 0 {
                Degrees::D5_9
            } else {
                Degrees::D3_7
            };
            let mut m = Mission::table_i(d);
            let scale = [0.01, 1.0, 10.0, 100.0][(next() * 4.0) as usize];
            m.goal.x[0] = scale * (next() * 60.0 - 30.0);
            m.goal.y[0] = scale * (next() * 60.0 - 30.0);
            m.goal.z[0] = scale * (next() * 10.0 - 5.0);
            m.goal.yaw[0] = next() * 2.0 - 1.0;
            if next() < 0.5 {
                m.start.x[1] = next() * 4.0 - 2.0;
                m.start.y[1] = next() * 4.0 - 2.0;
                m.start.z[1] = next() - 0.5;
                m.start.x[2] = next() - 0.5;
            }
            if next() < 0.3 {
                m.limits.loss[(next() * 4.0) as usize] = next() * 0.3;
            }
            m
        })
    }

    fn check<K: DegreePair>(m: &Mission, worst: &mut f64) {
        let c = thrust_bounds::prepare::<K>(m).c;
        for tf in [0.5, 2.0, 6.962, 20.0, 300.0] {
            let exact = K::energy_at(&energy_coeffs::<K>(m), tf);
            let quad = energy_of::<K>(&c, 1.0 / tf);
            let rel = (quad - exact).abs() / exact;
            assert!(rel < 1e-12, "{m:?} at tf {tf}: {quad} vs {exact}");
            *worst = worst.max(rel);
        }
    }

    /// The energy of a plan without the feature `energy` (quadrature of the thrusts) is the
    /// generated primitive's (37) to rounding: 1e-12 relative over 2000 missions at five
    /// durations each.
    #[test]
    fn energy_by_quadrature_is_the_primitive() {
        let mut worst: f64 = 0.0;
        for m in missions() {
            match m.degrees {
                Degrees::D5_9 => check::<D59>(&m, &mut worst),
                Degrees::D3_7 => check::<D37>(&m, &mut worst),
            }
        }
        // 1.1e-13 at worst here (the Laurent polynomial's cancellation at small t_f).
        assert!(worst < 1e-12);
    }
}
