//! Helpers shared by the root-finder tests (closed forms and ladder).
#![allow(dead_code)]
use std::vec;
use std::vec::Vec;

pub fn eval(a: &[f64], x: f64) -> f64 {
    a.iter().rev().fold(0.0, |acc, c| acc * x + c)
}

/// Roots of a by dense sign changes + bisection (reference for simple roots).
pub fn ref_roots(a: &[f64]) -> Vec<f64> {
    let n = 20000;
    let mut out = vec![];
    for i in 0..n {
        let (mut lo, mut hi) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
        let (flo, fhi) = (eval(a, lo), eval(a, hi));
        if flo == 0.0 {
            out.push(lo);
            continue;
        }
        if flo * fhi < 0.0 {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if eval(a, mid) * eval(a, lo) <= 0.0 {
                    hi = mid
                } else {
                    lo = mid
                }
            }
            out.push(0.5 * (lo + hi));
        }
    }
    out
}

pub struct Lcg(pub u64);
impl Lcg {
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
}

/// Expand `scale * prod (x - r)` into coefficients, lowest first.
pub fn from_roots(scale: f64, roots: &[f64]) -> Vec<f64> {
    let mut c = vec![scale];
    for &x in roots {
        let mut n = vec![0.0; c.len() + 1];
        for (i, &ci) in c.iter().enumerate() {
            n[i + 1] += ci;
            n[i] -= ci * x;
        }
        c = n;
    }
    c
}
