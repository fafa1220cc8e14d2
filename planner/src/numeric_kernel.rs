//! Temporary numeric kernel (Hermite basis solved in f64) until the generated one lands.
#![allow(missing_docs, dead_code, clippy::needless_range_loop)]
use crate::extremum::{extrema_cubic, extrema_quintic, Extremum};
use crate::kernel::{Kernel, ThrustCoeffs};
use crate::thrust::SIGNS;
use crate::FlatState;

/// Hermite basis of degree 2k+1: basis[r][m] coefficient of tau^m of the polynomial whose
/// derivative r (r <= k at 0, r > k: derivative r-k-1 at 1) is 1 and the others 0.
fn hermite(k: usize) -> [[f64; 10]; 10] {
    let n = 2 * k + 2;
    let mut out = [[0.0; 10]; 10];
    for col in 0..n {
        // Solve M c = e_col where rows are conditions.
        let mut m = [[0.0f64; 11]; 10];
        for row in 0..n {
            let (order, at1) = if row <= k {
                (row, false)
            } else {
                (row - k - 1, true)
            };
            for j in 0..n {
                if j < order {
                    continue;
                }
                let mut f = 1.0;
                for q in 0..order {
                    f *= (j - q) as f64;
                }
                m[row][j] = if at1 {
                    f
                } else if j == order {
                    f
                } else {
                    0.0
                };
            }
            m[row][n] = if row == col { 1.0 } else { 0.0 };
        }
        for i in 0..n {
            let mut piv = i;
            for r in i..n {
                if m[r][i].abs() > m[piv][i].abs() {
                    piv = r;
                }
            }
            m.swap(i, piv);
            for r in 0..n {
                if r != i {
                    let f = m[r][i] / m[i][i];
                    for c in i..=n {
                        m[r][c] -= f * m[i][c];
                    }
                }
            }
        }
        for j in 0..n {
            out[col][j] = m[j][n] / m[j][j];
        }
    }
    out
}

fn deriv_coeffs(p: &[f64; 10], r: usize) -> [f64; 10] {
    let mut c = *p;
    for _ in 0..r {
        for j in 1..10 {
            c[j - 1] = c[j] * j as f64;
        }
        c[9] = 0.0;
    }
    c
}

/// Contribution: into out[m][p] += w * coefficient of tau^m s^p of F^{(r)}(t).
fn add_axis<const NT: usize>(
    out: &mut [[f64; 5]; NT],
    k: usize,
    a: &[f64],
    b: &[f64],
    r: usize,
    w: f64,
) {
    let h = hermite(k);
    for j in 0..=k {
        let da = deriv_coeffs(&h[j], r);
        let db = deriv_coeffs(&h[k + 1 + j], r);
        let p = r - j;
        for m in 0..NT {
            out[m][p] += w * (a[j] * da[m] + b[j] * db[m]);
        }
    }
}

fn coeffs<const NT: usize>(
    kz: usize,
    kx: usize,
    st: &FlatState,
    gl: &FlatState,
    w: &[f64; 6],
) -> ThrustCoeffs<NT> {
    let mut c = [[[0.0; 5]; NT]; 4];
    for i in 0..4 {
        let s = SIGNS[i];
        let mut t = [[0.0; 5]; NT];
        add_axis(&mut t, kz, &st.z, &gl.z, 2, w[0]);
        t[0][0] += w[4] * w[0];
        add_axis(&mut t, kx, &st.x, &gl.x, 4, 0.5 * s[0] * w[1] * w[5]);
        add_axis(&mut t, kx, &st.y, &gl.y, 4, -0.5 * s[1] * w[2] * w[5]);
        add_axis(&mut t, kz, &st.yaw, &gl.yaw, 2, 0.5 * s[2] * w[3]);
        c[i] = t;
    }
    c
}

fn flat(kz: usize, kx: usize, st: &FlatState, gl: &FlatState, tf: f64) -> [[f64; 10]; 4] {
    let mut out = [[0.0; 10]; 4];
    let axes: [(&[f64], &[f64], usize); 4] = [
        (&st.z, &gl.z, kz),
        (&st.x, &gl.x, kx),
        (&st.y, &gl.y, kx),
        (&st.yaw, &gl.yaw, kz),
    ];
    for (o, (a, b, k)) in out.iter_mut().zip(axes) {
        let h = hermite(k);
        for j in 0..=k {
            let mut f = 1.0;
            for _ in 0..j {
                f *= tf;
            }
            for m in 0..10 {
                o[m] += f * (a[j] * h[j][m] + b[j] * h[k + 1 + j][m]);
            }
        }
    }
    out
}

fn at<const NT: usize>(c: &ThrustCoeffs<NT>, s: f64) -> [[f64; NT]; 4] {
    let mut o = [[0.0; NT]; 4];
    for i in 0..4 {
        for j in 0..NT {
            let q = &c[i][j];
            o[i][j] = (((q[4] * s + q[3]) * s + q[2]) * s + q[1]) * s + q[0];
        }
    }
    o
}

pub struct D59;
pub struct D37;

impl Kernel<6> for D59 {
    fn thrust_coeffs(st: &FlatState, gl: &FlatState, w: &[f64; 6]) -> ThrustCoeffs<6> {
        coeffs(2, 4, st, gl, w)
    }
    fn thrust_at(c: &ThrustCoeffs<6>, s: f64) -> [[f64; 6]; 4] {
        at(c, s)
    }
    fn extrema(p: &[f64; 6]) -> Extremum {
        extrema_quintic(p)
    }
    fn flat_coeffs(st: &FlatState, gl: &FlatState, tf: f64) -> [[f64; 10]; 4] {
        flat(2, 4, st, gl, tf)
    }
}

impl Kernel<4> for D37 {
    fn thrust_coeffs(st: &FlatState, gl: &FlatState, w: &[f64; 6]) -> ThrustCoeffs<4> {
        coeffs(1, 3, st, gl, w)
    }
    fn thrust_at(c: &ThrustCoeffs<4>, s: f64) -> [[f64; 4]; 4] {
        at(c, s)
    }
    fn extrema(p: &[f64; 4]) -> Extremum {
        extrema_cubic(p)
    }
    fn flat_coeffs(st: &FlatState, gl: &FlatState, tf: f64) -> [[f64; 10]; 4] {
        flat(1, 3, st, gl, tf)
    }
}
