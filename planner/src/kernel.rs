//! The degree pairs (5/9 and 3/7): the interface between the runtime and the generated code
//! of one pair, and the one dispatch from the run-time [`Degrees`] to a type.
//!
//! [`DegreePair`] is implemented by the generated code (`planner-gen`'s `pair` emitter) for
//! [`D59`] and [`D37`]. Its array sizes are associated types, in the style of nalgebra's
//! type-level dimensions (`type Thrust = [f64; 6]` under 5/9), so that the runtime is written
//! once, generic over the pair, on stable Rust (no `generic_const_exprs`). [`ByPair::new`] is
//! the only place that turns a [`Degrees`] into one of the types: [`with_pair`] calls a generic
//! function through it, and [`ByPair`] holds prepared data of either pair for the public
//! types that keep it ([`crate::ThrustConstraints`], [`crate::AngleConstraints`]).

// The model-(5) items are used by `small_angle` only (feature `small-angle`).
#![cfg_attr(not(feature = "small-angle"), allow(dead_code))]

use crate::poly::extrema::Extremum;
use crate::{Degrees, FlatState, Mission};

/// Powers of `s = 1/t_f` in the thrust and angle coefficients: `0..=4` for both degree pairs.
pub const NS: usize = 5;
/// Number of Laurent coefficients of the energy index `J` (34): `J(t_f) = sum_p e_p t_f^(1-p)`.
pub const NE: usize = 9;
/// Coefficients of the witness polynomials in `s` under (5) (degree 8, both pairs).
pub const NW: usize = 9;
/// Coefficients in `s` of `D(tau, s)^3` under (5) (degree 6).
pub const ND3: usize = 7;
/// Coefficients in `s` of `D(tau, s)` under (5) (degree 2).
pub const ND1: usize = 3;
/// `P_i`, `D^3` and `D` in `s` at four `tau` at once, one per lane
/// ([`DegreePair::sa_witness4`]).
pub(crate) type WitnessPolys4 = (
    [[crate::poly::lanes::L; NW]; 4],
    [crate::poly::lanes::L; ND3],
    [crate::poly::lanes::L; ND1],
);

/// A rotor's thrust coefficients `c[i][j][p]` of `tau^j s^p` (23) under (28).
pub type ThrustCoeffs<K> = [<K as DegreePair>::ThrustS; 4];
/// `a[k][j][p]`: coefficient of `tau^j s^p` in `s^2 theta*` (k = 0) and `s^2 phi*` (k = 1).
pub type AngleCoeffs<K> = [<K as DegreePair>::AngleS; 2];

/// A coefficient array of the size one degree pair fixes: `[T; N]` for a type-level `N`.
pub trait Coeffs<T>: Copy + AsRef<[T]> + AsMut<[T]> {
    /// All zero.
    const ZERO: Self;
    /// The number of coefficients, `N`.
    const LEN: usize;
}

impl<const N: usize> Coeffs<f64> for [f64; N] {
    const ZERO: Self = [0.0; N];
    const LEN: usize = N;
}

impl<const N: usize> Coeffs<[f64; NS]> for [[f64; NS]; N] {
    const ZERO: Self = [[0.0; NS]; N];
    const LEN: usize = N;
}

impl<const N: usize> Coeffs<[f64; 4]> for [[f64; 4]; N] {
    const ZERO: Self = [[0.0; 4]; N];
    const LEN: usize = N;
}

/// The coefficients `f(0), f(1), ..` (`core::array::from_fn` for a pair's size).
#[inline]
pub(crate) fn fill<C: Coeffs<f64>>(f: impl Fn(usize) -> f64) -> C {
    let mut c = C::ZERO;
    for (j, cj) in c.as_mut().iter_mut().enumerate() {
        *cj = f(j);
    }
    c
}

/// Degrees 5/9 (z, yaw / x, y): thrust quintics in tau.
pub struct D59;
/// Degrees 3/7: thrust cubics in tau.
pub struct D37;

/// What the generated code provides for one degree pair: the thrusts (23) under the hover
/// inputs (28), the flat outputs (17)/(18), the nominal angles (30), the energy index (34)
/// and the thrusts under the small-angle model (5) with the inputs (19)-(21).
///
/// `w = [1/u1max, 1/u2max, 1/u3max, 1/u4max, g, 1/g]` ([`weights`]) everywhere.
pub trait DegreePair {
    /// A thrust's coefficients in `tau` at one `s` (`[f64; NT]`).
    type Thrust: Coeffs<f64>;
    /// A thrust's coefficients in `tau^j s^p` (`[[f64; NS]; NT]`).
    type ThrustS: Coeffs<[f64; NS]>;
    /// The four rotors' thrust coefficients in `tau`, in lanes (`[[f64; 4]; NT]`).
    type ThrustLanes: Coeffs<[f64; 4]>;
    /// An angle's coefficients in `tau` at one `s` (`[f64; NA]`).
    type Angle: Coeffs<f64>;
    /// An angle's coefficients in `tau^j s^p` (`[[f64; NS]; NA]`).
    type AngleS: Coeffs<[f64; NS]>;
    /// The prepared pieces `D, X, Y, Psi` of (5) in `tau` and `s`.
    type SaCoeffs: Copy;
    /// `D = F1'' + g` (and `Psi = F4''`) in `tau` at one `s` (`[f64; ND]`).
    type SaD: Coeffs<f64>;
    /// `X = F2''` (and `Y = F3''`) in `tau` at one `s` (`[f64; NX]`).
    type SaX: Coeffs<f64>;
    /// A rotor's numerator `P_i` (`T_i = P_i / D^3`) in `tau` (`[f64; NP]`).
    type SaP: Coeffs<f64>;
    /// A rotor's `N_i` (`dT_i/dtau = N_i / D^4`) in `tau` (`[f64; NN]`).
    type SaN: Coeffs<f64>;

    /// The prepared thrust coefficients from the boundary values (of the move relative to
    /// the start) and `w`.
    fn thrust_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> ThrustCoeffs<Self>;
    /// The thrusts' coefficients in `tau` at `s = 1/t_f` (Horner in `s`).
    fn thrust_at(c: &ThrustCoeffs<Self>, s: f64) -> [Self::Thrust; 4];
    /// Rotor `i`'s thrust coefficients in `tau` at `s` (`c`: its prepared coefficients):
    /// bit for bit row `i` of [`DegreePair::thrust_at`].
    fn thrust_at_rotor(c: &Self::ThrustS, i: usize, s: f64) -> Self::Thrust;
    /// Exact extrema over `tau` in `[0, 1]` of a thrust.
    fn thrust_extrema(p: &Self::Thrust) -> Extremum;
    /// [`DegreePair::thrust_extrema`] of the four rotors' thrusts at once (in lanes where the
    /// degree pair has them, `poly::lanes`): bit-for-bit four calls of it.
    #[inline]
    fn thrust_extrema4(t: &[Self::Thrust; 4]) -> [Extremum; 4] {
        let [a, b, c, d] = t;
        [
            Self::thrust_extrema(a),
            Self::thrust_extrema(b),
            Self::thrust_extrema(c),
            Self::thrust_extrema(d),
        ]
    }
    /// Coefficients in `tau` of z, x, y, yaw (lowest first, 10 slots) at duration `tf`.
    fn flat_coeffs(start: &FlatState, goal: &FlatState, tf: f64) -> [[f64; 10]; 4];

    /// The prepared coefficients of `s^2 theta*`, `s^2 phi*` (30).
    fn angle_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> AngleCoeffs<Self>;
    /// `s^2 theta*` and `s^2 phi*` in `tau` at `s`.
    fn angle_at(a: &AngleCoeffs<Self>, s: f64) -> [Self::Angle; 2];
    /// Exact extrema over `tau` in `[0, 1]` of an angle.
    fn angle_extrema(p: &Self::Angle) -> Extremum;

    /// `e[p]`, the coefficient of `t_f^(1-p)` in `J` (34)/(37).
    fn energy_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> [f64; NE];
    /// `J(t_f)`.
    fn energy_at(e: &[f64; NE], tf: f64) -> f64;

    /// The prepared pieces of (5).
    fn sa_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> Self::SaCoeffs;
    /// The pieces in `tau` at `s`.
    fn sa_pieces(c: &Self::SaCoeffs, s: f64) -> SaPieces<Self>;
    /// The magnitudes the pieces' coefficients in `tau` at `s` are summed from, `sum_p
    /// |c[j][p]| |s|^(p - 2)`: their rounding scale.
    fn sa_pieces_magnitude(c: &Self::SaCoeffs, s: f64) -> SaPieces<Self>;
    /// The pieces and `P_i` in `tau` at `s`, into `pc` and `p` (in place, no temporary on
    /// the stack).
    fn sa_at(
        c: &Self::SaCoeffs,
        s: f64,
        w: &[f64; 6],
        pc: &mut SaPieces<Self>,
        p: &mut [Self::SaP; 4],
    );
    /// A rotor's `N_i` in `tau` from its `P_i` and the pieces at the same `s`.
    fn sa_n(pc: &SaPieces<Self>, p: &Self::SaP) -> Self::SaN;
    /// `P_i(tau, s)`, `D(tau, s)^3` and `D(tau, s)` in `s` at `tau`.
    fn sa_witness(
        c: &Self::SaCoeffs,
        tau: f64,
        w: &[f64; 6],
    ) -> ([[f64; NW]; 4], [f64; ND3], [f64; ND1]);
    /// [`DegreePair::sa_witness`] at four `tau` at once, one per lane: lane by lane its bits.
    fn sa_witness4(c: &Self::SaCoeffs, tau: crate::poly::lanes::L, w: &[f64; 6]) -> WitnessPolys4;
    /// `T_i = P_i(x) / D(x)^3`.
    fn sa_thrust(p: &Self::SaP, d: &Self::SaD, x: f64) -> f64;
    /// Extrema over `tau` in `[0, 1]` of `P_i / D^3` (requires `D > 0` there).
    fn sa_extrema(p: &Self::SaP, d: &Self::SaD, n: &Self::SaN) -> Extremum;
    /// The smallest `D` over `tau` in `[0, 1]` and where.
    fn sa_d_min(d: &Self::SaD) -> (f64, f64);
}

/// The pieces of (5) in `tau` at one `s`: `D = F1'' + g`, `X = F2''`, `Y = F3''`,
/// `Psi = F4''` (as functions of `t`, coefficients in `tau`).
pub struct SaPieces<K: DegreePair + ?Sized> {
    /// `D`.
    pub d: K::SaD,
    /// `X`.
    pub x: K::SaX,
    /// `Y`.
    pub y: K::SaX,
    /// `Psi`.
    pub psi: K::SaD,
}

impl<K: DegreePair> SaPieces<K> {
    /// All zero.
    pub const ZERO: Self = SaPieces {
        d: K::SaD::ZERO,
        x: K::SaX::ZERO,
        y: K::SaX::ZERO,
        psi: K::SaD::ZERO,
    };
}

/// `w = [1/u1max, 1/u2max, 1/u3max, 1/u4max, g, 1/g]` (7), the weights of the generated code.
pub(crate) fn weights(m: &Mission) -> [f64; 6] {
    let u = m.vehicle.u_max();
    let g = m.vehicle.gravity;
    [1.0 / u[0], 1.0 / u[1], 1.0 / u[2], 1.0 / u[3], g, 1.0 / g]
}

/// A computation generic over the degree pair (what [`with_pair`] calls).
pub(crate) trait PairFn {
    /// Its result.
    type Output;
    /// Run it for the degree pair `K`.
    fn call<K: DegreePair>(self) -> Self::Output;
}

/// Data of one degree pair, for either pair: `Of<K>` for every `K` ([`ByPair`]).
pub(crate) trait PerPair {
    /// The data of pair `K`.
    type Of<K: DegreePair>;
}

/// Builds a [`PerPair`]'s data for the pair `K` (what [`ByPair::new`] calls).
pub(crate) trait PairMake<F: PerPair> {
    /// The data for `K`.
    fn make<K: DegreePair>(self) -> F::Of<K>;
}

/// Uses a [`PerPair`]'s data of pair `K` (what [`ByPair::visit`] calls).
pub(crate) trait PairVisit<F: PerPair> {
    /// Its result.
    type Output;
    /// Run it on the data of pair `K`.
    fn visit<K: DegreePair>(self, x: &F::Of<K>) -> Self::Output;
}

/// Prepared data of either degree pair.
#[allow(clippy::large_enum_variant)]
pub(crate) enum ByPair<F: PerPair> {
    /// Degrees 5/9.
    D59(F::Of<D59>),
    /// Degrees 3/7.
    D37(F::Of<D37>),
}

/// Calls `f` for the type of the degree pair `d` (through [`ByPair::new`], the one place that
/// matches on [`Degrees`]).
#[inline]
pub(crate) fn with_pair<F: PairFn>(d: Degrees, f: F) -> F::Output {
    struct Tag;
    impl PerPair for Tag {
        type Of<K: DegreePair> = ();
    }
    struct Unit;
    impl PairMake<Tag> for Unit {
        fn make<K: DegreePair>(self) {}
    }
    struct Call<F>(F);
    impl<F: PairFn> PairVisit<Tag> for Call<F> {
        type Output = F::Output;
        fn visit<K: DegreePair>(self, _: &()) -> F::Output {
            self.0.call::<K>()
        }
    }
    ByPair::<Tag>::new(d, Unit).visit(Call(f))
}

impl<F: PerPair> ByPair<F> {
    /// `make`'s data for the pair of `d`: the one dispatch from the run-time [`Degrees`] to
    /// the type of its pair.
    #[inline]
    pub(crate) fn new<M: PairMake<F>>(d: Degrees, make: M) -> Self {
        match d {
            Degrees::D5_9 => ByPair::D59(make.make::<D59>()),
            Degrees::D3_7 => ByPair::D37(make.make::<D37>()),
        }
    }

    /// `v` on the data, for its pair.
    #[inline]
    pub(crate) fn visit<V: PairVisit<F>>(&self, v: V) -> V::Output {
        match self {
            ByPair::D59(x) => v.visit::<D59>(x),
            ByPair::D37(x) => v.visit::<D37>(x),
        }
    }
}
