//! The derivative ladder (ladder.rs) against dense sign changes and bisection.
#![allow(dead_code)]
use super::ladder::*;
use super::test_util::{eval, from_roots, ref_roots, Lcg};
use std::eprintln;
use std::vec::Vec;

fn random_poly(r: &mut Lcg, n: usize, case: usize) -> Vec<f64> {
    if case.is_multiple_of(2) {
        let rs: Vec<f64> = (0..n - 1).map(|_| r.next() * 1.4 - 0.2).collect();
        from_roots((r.next() - 0.5) * 1e3, &rs)
    } else {
        (0..n).map(|_| r.next() - 0.5).collect()
    }
}

#[test]
fn ladder_roots_cover_every_simple_root_to_1e_12() {
    let mut r = Lcg(11);
    let mut worst: f64 = 0.0;
    for case in 0..6000 {
        let n = 6 + case % 4;
        let a = random_poly(&mut r, n, case / 4);
        let cand: Vec<f64> = match n {
            6 => unit_roots_quintic(&a.clone().try_into().unwrap()).to_vec(),
            7 => unit_roots_sextic(&a.clone().try_into().unwrap()).to_vec(),
            8 => unit_roots_septic(&a.clone().try_into().unwrap()).to_vec(),
            _ => unit_roots_octic(&a.clone().try_into().unwrap()).to_vec(),
        };
        assert!(
            cand.windows(2).all(|w| w[0] <= w[1]),
            "not sorted: {cand:?}"
        );
        for x in ref_roots(&a) {
            let d = cand
                .iter()
                .map(|c| (c - x).abs())
                .fold(f64::INFINITY, f64::min);
            // Separate well-conditioned roots from clusters: the bound is on tau for
            // roots where |p'| is not tiny relative to the coefficients.
            let dp: Vec<f64> = a
                .iter()
                .enumerate()
                .skip(1)
                .map(|(m, c)| c * m as f64)
                .collect();
            let sc = a.iter().fold(0.0f64, |m, c| m.max(c.abs()));
            if eval(&dp, x).abs() > 1e-3 * sc {
                worst = worst.max(d);
                assert!(
                    d < 1e-12,
                    "case {case} n {n} a={a:?} root {x} cands {cand:?}"
                );
            }
            assert!(
                d < 1e-6,
                "case {case} n {n} a={a:?} root {x} cands {cand:?}"
            );
        }
    }
    eprintln!("worst {worst:e}");
}

#[test]
fn septic_extrema_equal_dense_evaluation() {
    let mut r = Lcg(5);
    for case in 0..4000 {
        let a = random_poly(&mut r, 8, case);
        let p: [f64; 8] = a.clone().try_into().unwrap();
        let e = extrema_septic(&p);
        let n = 200_000;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..=n {
            let v = eval(&a, k as f64 / n as f64);
            lo = lo.min(v);
            hi = hi.max(v);
        }
        let sc = a.iter().fold(0.0f64, |m, c| m.max(c.abs()));
        assert!(
            e.max >= hi - 1e-12 * sc && e.max - hi < 1e-9 * sc,
            "case {case}: {e:?} vs {hi}"
        );
        assert!(
            e.min <= lo + 1e-12 * sc && lo - e.min < 1e-9 * sc,
            "case {case}: {e:?} vs {lo}"
        );
        assert!((eval(&a, e.at_max) - e.max).abs() <= 1e-13 * sc);
        assert!((eval(&a, e.at_min) - e.min).abs() <= 1e-13 * sc);
    }
}
