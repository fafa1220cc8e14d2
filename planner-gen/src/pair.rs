//! The implementation of the runtime's `planner::kernel::DegreePair` for one degree pair: its
//! array sizes as associated types, its functions those of the pair's generated modules.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::lit;
use crate::model::Pair;
use crate::small_angle::{tau_sizes, Shape};

/// The smallest `D` over tau in `[0, 1]` and where: the closed-form extrema of a cubic
/// (5/9), the lower end of a line (3/7).
fn d_min(nd: usize) -> TokenStream {
    match nd {
        4 => quote! {
            let e = crate::poly::extrema::extrema_cubic(d);
            (e.min, e.at_min)
        },
        2 => quote! {
            let v1 = d[0] + d[1];
            if v1 < d[0] { (v1, 1.0) } else { (d[0], 0.0) }
        },
        _ => unreachable!("D of degree {} has no emitted minimum", nd - 1),
    }
}

/// `impl crate::kernel::DegreePair for crate::kernel::D59 { .. }` (resp. `D37`).
pub fn emit_impl(pair: Pair) -> TokenStream {
    let ty = format_ident!("{}", pair.module().to_uppercase());
    let m = format_ident!("{}", pair.module());
    let sa = format_ident!("sa{}", &pair.module()[1..]);
    let shape = Shape::of(pair);
    let (np, nn) = tau_sizes(shape);
    let (nt, na) = (lit(pair.nt()), lit(crate::angles::na(pair)));
    let (np, nn, nd, nx) = (lit(np), lit(nn), lit(shape.nd), lit(shape.nx));
    let dmin = d_min(shape.nd);
    // The four rotors' extrema in lanes (planner::poly::lanes).
    let ext4 = match pair {
        Pair::D59 => format_ident!("extrema_quintic4"),
        Pair::D37 => format_ident!("extrema_cubic4"),
    };
    let doc = format!(
        " Degrees {}: the generated modules behind the runtime's interface.",
        pair.name()
    );
    quote! {
        #[doc = #doc]
        impl crate::kernel::DegreePair for crate::kernel::#ty {
            type Thrust = [f64; #nt];
            type ThrustS = [[f64; 5]; #nt];
            type ThrustLanes = [[f64; 4]; #nt];
            type Angle = [f64; #na];
            type AngleS = [[f64; 5]; #na];
            type SaCoeffs = #sa::SaCoeffs;
            type SaD = [f64; #nd];
            type SaX = [f64; #nx];
            type SaP = [f64; #np];
            type SaN = [f64; #nn];
            #[inline]
            fn thrust_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> [[[f64; 5]; #nt]; 4] {
                #m::thrust_coeffs(start, goal, w)
            }
            #[inline]
            fn thrust_at(c: &[[[f64; 5]; #nt]; 4], s: f64) -> [[f64; #nt]; 4] {
                #m::thrust_at(c, s)
            }
            #[inline]
            fn thrust_at_rotor(c: &[[f64; 5]; #nt], i: usize, s: f64) -> [f64; #nt] {
                #m::thrust_at_rotor(c, i, s)
            }
            #[inline]
            fn thrust_extrema(p: &[f64; #nt]) -> Extremum {
                #m::extrema(p)
            }
            #[inline]
            fn thrust_extrema4(t: &[[f64; #nt]; 4]) -> [Extremum; 4] {
                crate::poly::lanes::#ext4(t)
            }
            #[inline]
            fn flat_coeffs(start: &FlatState, goal: &FlatState, tf: f64) -> [[f64; 10]; 4] {
                #m::flat_coeffs(start, goal, tf)
            }
            #[inline]
            fn angle_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> [[[f64; 5]; #na]; 2] {
                angles::#m::angle_coeffs(start, goal, w)
            }
            #[inline]
            fn angle_at(a: &[[[f64; 5]; #na]; 2], s: f64) -> [[f64; #na]; 2] {
                angles::#m::angle_at(a, s)
            }
            #[inline]
            fn angle_extrema(p: &[f64; #na]) -> Extremum {
                angles::#m::angle_extrema(p)
            }
            #[inline]
            fn energy_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> [f64; 9] {
                energy::#m::energy_coeffs(start, goal, w)
            }
            #[inline]
            fn energy_at(e: &[f64; 9], tf: f64) -> f64 {
                energy::#m::energy_at(e, tf)
            }
            #[inline]
            fn sa_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> #sa::SaCoeffs {
                #sa::sa_coeffs(start, goal, w)
            }
            #[inline]
            fn sa_pieces(c: &#sa::SaCoeffs, s: f64) -> crate::kernel::SaPieces<Self> {
                #sa::sa_pieces(c, s)
            }
            fn sa_pieces_magnitude(c: &#sa::SaCoeffs, s: f64) -> crate::kernel::SaPieces<Self> {
                let a = |row: [f64; 5]| row.map(libm::fabs);
                let m = #sa::SaCoeffs { d: c.d.map(a), x: c.x.map(a), y: c.y.map(a), psi: c.psi.map(a) };
                #sa::sa_pieces(&m, libm::fabs(s))
            }
            #[inline]
            fn sa_at(
                c: &#sa::SaCoeffs,
                s: f64,
                w: &[f64; 6],
                pc: &mut crate::kernel::SaPieces<Self>,
                p: &mut [[f64; #np]; 4],
            ) {
                *pc = #sa::sa_pieces(c, s);
                #sa::sa_at(pc, s, w, p);
            }
            #[inline]
            fn sa_n(pc: &crate::kernel::SaPieces<Self>, p: &[f64; #np]) -> [f64; #nn] {
                #sa::sa_n(pc, p)
            }
            #[inline]
            fn sa_witness(c: &#sa::SaCoeffs, tau: f64, w: &[f64; 6]) -> ([[f64; 9]; 4], [f64; 7], [f64; 3]) {
                #sa::sa_witness(&#sa::sa_atoms(c, tau), w)
            }
            #[inline]
            fn sa_witness4(
                c: &#sa::SaCoeffs,
                tau: crate::poly::lanes::L,
                w: &[f64; 6],
            ) -> crate::kernel::WitnessPolys4 {
                #sa::sa_witness4(&#sa::sa_atoms4(c, tau), w)
            }
            #[inline]
            fn sa_thrust(p: &[f64; #np], d: &[f64; #nd], x: f64) -> f64 {
                #sa::t_at(p, d, x)
            }
            #[inline]
            fn sa_extrema(p: &[f64; #np], d: &[f64; #nd], n: &[f64; #nn]) -> Extremum {
                #sa::sa_extrema(p, d, n)
            }
            #[inline]
            fn sa_d_min(d: &[f64; #nd]) -> (f64, f64) {
                #dmin
            }
        }
    }
}

/// Both pairs' implementations, with the runtime items they name.
pub fn emit() -> TokenStream {
    let impls: Vec<TokenStream> = Pair::ALL.iter().map(|&p| emit_impl(p)).collect();
    quote! {
        use crate::poly::extrema::Extremum;
        use crate::FlatState;
        #(#impls)*
    }
}
