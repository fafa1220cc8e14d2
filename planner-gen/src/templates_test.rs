#![allow(dead_code)]
include!("templates/roots.rs");
include!("templates/extrema.rs");

fn eval(a: &[f64], x: f64) -> f64 {
    a.iter().rev().fold(0.0, |acc, c| acc * x + c)
}

/// Roots of a by dense sign changes + bisection (reference for simple roots).
fn ref_roots(a: &[f64]) -> Vec<f64> {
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

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
}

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
            let mut c = vec![s];
            for &x in &rs {
                let mut n = vec![0.0; c.len() + 1];
                for (i, &ci) in c.iter().enumerate() {
                    n[i + 1] += ci;
                    n[i] -= ci * x;
                }
                c = n;
            }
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
