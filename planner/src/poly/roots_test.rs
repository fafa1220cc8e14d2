#![allow(dead_code)]
use super::extrema::*;
use super::roots::*;
use super::test_util::{eval, from_roots, ref_roots, Lcg};
use std::eprintln;
use std::vec::Vec;

#[test]
fn quartic_candidates_cover_roots() {
    let mut r = Lcg(7);
    let mut worst: f64 = 0.0;
    for case in 0..20000 {
        // roots in/around [0,1], random scale, sometimes complex pairs, sometimes tiny lead
        let k = case % 4;
        let a: [f64; 5] = if k == 0 {
            let rs: Vec<f64> = (0..4).map(|_| r.next() * 1.4 - 0.2).collect();
            let s = (r.next() - 0.5) * 1e3;
            // expand product
            let c = from_roots(s, &rs);
            [c[0], c[1], c[2], c[3], c[4]]
        } else if k == 1 {
            [
                r.next() - 0.5,
                r.next() - 0.5,
                r.next() - 0.5,
                r.next() - 0.5,
                (r.next() - 0.5) * 1e-9,
            ]
        } else if k == 2 {
            // double root
            let x = r.next();
            let y = r.next();
            // (t-x)^2 (t-y)(t-0.3)
            let c2 = [x * x, -2.0 * x, 1.0];
            let c2b = [y * 0.3, -(y + 0.3), 1.0];
            let mut c = [0.0; 5];
            for i in 0..3 {
                for j in 0..3 {
                    c[i + j] += c2[i] * c2b[j];
                }
            }
            c
        } else {
            [
                r.next() - 0.5,
                r.next() - 0.5,
                r.next() - 0.5,
                r.next() - 0.5,
                r.next() - 0.5,
            ]
        };
        let cand = unit_roots_quartic(&a);
        for x in ref_roots(&a) {
            let d = cand
                .iter()
                .map(|c| (c - x).abs())
                .fold(f64::INFINITY, f64::min);
            if k != 2 {
                if d > 1e-12 {
                    let dv = (((4.0 * a[4] * x + 3.0 * a[3]) * x + 2.0 * a[2]) * x + a[1]).abs();
                    let sc = a.iter().fold(0.0f64, |m, c| m.max(c.abs()));
                    eprintln!("k={k} d={d:e} root={x} f'/scale={:e}", dv / sc);
                }
                worst = worst.max(d);
                assert!(d < 1e-9, "case {case} a={a:?} root {x} cands {cand:?}");
            }
        }
    }
    eprintln!("worst {worst:e}");
}

fn nearest(c: &[f64], x: f64) -> f64 {
    c.iter()
        .map(|c| (c - x).abs())
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn simple_roots_to_about_1e_12() {
    // Well-separated roots in [0, 1]: polished to the rounding level.
    for roots in [
        [0.1, 0.35, 0.6, 0.95],
        [0.05, 0.5, 1.5, -3.0],
        [0.25, 0.75, 2.0, 3.0],
    ] {
        for scale in [1.0, -1e-3, 250.0] {
            let c = from_roots(scale, &roots);
            let cand = unit_roots_quartic(&[c[0], c[1], c[2], c[3], c[4]]);
            for &r in roots.iter().filter(|r| (0.0..=1.0).contains(*r)) {
                assert!(nearest(&cand, r) < 1e-12, "{roots:?} {scale}: {cand:?}");
            }
        }
    }
}

#[test]
fn double_and_near_double_roots_are_not_lost() {
    for gap in [0.0, 1e-9, 1e-6, 1e-4] {
        let c = from_roots(1.0, &[0.4, 0.4 + gap, 0.8, -1.0]);
        let cand = unit_roots_quartic(&[c[0], c[1], c[2], c[3], c[4]]);
        // A double root is ill-conditioned: sqrt(eps) accuracy is what f64 allows.
        assert!(nearest(&cand, 0.4) < 1e-7, "gap {gap}: {cand:?}");
        assert!(nearest(&cand, 0.4 + gap) < 1e-7, "gap {gap}: {cand:?}");
        assert!(nearest(&cand, 0.8) < 1e-12, "gap {gap}: {cand:?}");
    }
    // A complex pair very close to the real axis still gives its real part.
    let c = from_roots(1.0, &[0.9, -2.0]);
    // (x - 0.5)^2 + 1e-12, times (x - 0.9)(x + 2)
    let q = [0.25 + 1e-12, -1.0, 1.0];
    let mut a = [0.0; 5];
    for i in 0..3 {
        for j in 0..3 {
            a[i + j] += q[i] * c[j];
        }
    }
    let cand = unit_roots_quartic(&a);
    assert!(nearest(&cand, 0.5) < 1e-5, "{cand:?}");
}

#[test]
fn vanishing_leading_coefficients_degrade_gracefully() {
    // Exactly zero and tiny leading coefficients: cubic, quadratic and linear cases.
    // A tiny leading coefficient is a fourth root far outside [0, 1].
    for lead in [0.0, 1e-13, 1e-9, 1e-6] {
        let c = if lead == 0.0 {
            let mut c = from_roots(1.0, &[0.2, 0.45, 0.9]);
            c.push(0.0);
            c
        } else {
            from_roots(lead, &[0.2, 0.45, 0.9, -1.0 / lead])
        };
        let a = [c[0], c[1], c[2], c[3], c[4]];
        let cand = unit_roots_quartic(&a);
        for r in [0.2, 0.45, 0.9] {
            assert!(nearest(&cand, r) < 1e-12, "lead {lead}: {cand:?}");
        }
    }
    let cand = unit_roots_quartic(&[0.3, -1.0, 0.0, 0.0, 0.0]);
    assert!(nearest(&cand, 0.3) < 1e-15);
    let cand = unit_roots_quadratic(&[0.3, -1.0, 0.0]);
    assert!(nearest(&cand, 0.3) < 1e-15);
    let c = from_roots(2.0, &[0.3, 0.6]);
    let cand = unit_roots_quadratic(&[c[0], c[1], c[2]]);
    assert!(nearest(&cand, 0.3) < 1e-15 && nearest(&cand, 0.6) < 1e-15);
}

#[test]
fn constant_and_zero_polynomials() {
    assert_eq!(unit_roots_quartic(&[0.0; 5]), [0.0; 4]);
    let e = extrema_quintic(&[0.6125, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!((e.min, e.max), (0.6125, 0.6125));
    let e = extrema_cubic(&[0.5, 0.0, 0.0, 0.0]);
    assert_eq!((e.min, e.max), (0.5, 0.5));
}

#[test]
fn extrema_of_a_quintic_against_a_dense_scan() {
    let mut r = Lcg(99);
    for _ in 0..2000 {
        let p: [f64; 6] = core::array::from_fn(|_| r.next() * 2.0 - 1.0);
        let e = extrema_quintic(&p);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..=20000 {
            let v = eval(&p, k as f64 / 20000.0);
            lo = lo.min(v);
            hi = hi.max(v);
        }
        // The exact extrema are at least the sampled ones and within the grid's resolution.
        assert!(e.max >= hi - 1e-15 && e.max - hi < 1e-7, "{p:?}");
        assert!(e.min <= lo + 1e-15 && lo - e.min < 1e-7, "{p:?}");
        assert!((eval(&p, e.at_max) - e.max).abs() < 1e-15);
    }
}

#[test]
fn roots_with_close_neighbours_to_the_rounding_of_their_conditioning() {
    // A root `gap` from its nearest neighbour is found to about eps / gap: the candidate's
    // distance times that gap, over 60 000 quartics with a pair 1e-6 to 0.1 apart.
    let mut r = Lcg(99);
    let mut errs: Vec<f64> = Vec::new();
    for case in 0..60_000 {
        let gap = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6][case % 6];
        let x0 = r.next();
        let rs = [
            x0,
            x0 + gap * (0.5 + r.next()),
            r.next() * 1.4 - 0.2,
            r.next() * 1.4 - 0.2,
        ];
        let c = from_roots((r.next() - 0.5) * 1e3, &rs);
        let cand = unit_roots_quartic(&[c[0], c[1], c[2], c[3], c[4]]);
        for &x in rs.iter().filter(|x| (0.0..=1.0).contains(*x)) {
            let near = rs
                .iter()
                .filter(|&&y| y != x)
                .map(|y| (y - x).abs())
                .fold(f64::INFINITY, f64::min);
            errs.push(nearest(&cand, x) * near);
        }
    }
    errs.sort_by(f64::total_cmp);
    let n = errs.len();
    let (p999, max) = (errs[n * 999 / 1000], errs[n - 1]);
    eprintln!(
        "{n} roots: median {:e}, 99.9th percentile {p999:e}, max {max:e}",
        errs[n / 2]
    );
    assert!(p999 < 2e-12 && max < 1e-9, "{p999:e} {max:e}");
}
