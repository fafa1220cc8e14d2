//! The uniform time grid on which the sampled approaches of Table I check the constraints,
//! and the chunked Horner evaluation they use on it.

use planner::TauPoly;

/// The paper's simulation step (§V: ODE1, fixed step 0.01 s), the default grid step.
pub const PAPER_STEP: f64 = 0.01;

/// A uniform grid `t_k = k h`, `k = 0, 1, ...` over `[0, t_f]`, plus `t_f` itself when it
/// is not a grid point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// The step `h`, s.
    pub step: f64,
}

/// The grid for one `t_f`, in `tau`: `tau_k = k dtau` for `k < regular`, then `1` if `end`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridPoints {
    /// Number of regular points `k = 0..regular`.
    pub regular: usize,
    /// `h / t_f`.
    pub dtau: f64,
    /// Whether `tau = 1` is added after them.
    pub end: bool,
}

impl Default for Grid {
    fn default() -> Self {
        Grid { step: PAPER_STEP }
    }
}

impl Grid {
    /// The points for duration `tf` (`tf > 0`, `tf / step` below `usize::MAX`).
    #[inline]
    pub fn points(&self, tf: f64) -> GridPoints {
        let last = (tf / self.step).floor();
        let regular = last as usize + 1;
        GridPoints {
            regular,
            dtau: self.step / tf,
            end: last * self.step < tf,
        }
    }
}

impl GridPoints {
    /// Total number of points.
    pub fn len(&self) -> usize {
        self.regular + usize::from(self.end)
    }

    /// Whether the grid is empty (never, for `tf > 0`).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Grid points are processed this many at a time: one Horner chain per lane, which the
/// compiler vectorises across points (the last chunk repeats its final point, which
/// changes no extremum).
pub const CHUNK: usize = 8;

/// The first `L` coefficients of `p` (zeros beyond its length), for a fixed-length Horner.
#[inline(always)]
pub fn fixed<const L: usize>(p: &TauPoly) -> [f64; L] {
    let mut c = [0.0; L];
    for (m, v) in c.iter_mut().enumerate() {
        *v = if m < p.len { p.c[m] } else { 0.0 };
    }
    c
}

/// `p(tau[i])` for every lane, by Horner's rule.
#[inline(always)]
pub fn horner_chunk<const L: usize>(c: &[f64; L], tau: &[f64; CHUNK]) -> [f64; CHUNK] {
    let mut acc = [0.0; CHUNK];
    for &cm in c.iter().rev() {
        for i in 0..CHUNK {
            acc[i] = acc[i] * tau[i] + cm;
        }
    }
    acc
}

/// Calls `f` on the grid's points in chunks of [`CHUNK`] values of `tau`.
#[inline(always)]
pub fn for_each_chunk<F: FnMut(&[f64; CHUNK])>(grid: GridPoints, mut f: F) {
    let n = grid.len();
    let full = grid.regular / CHUNK;
    let chunks = n.div_ceil(CHUNK);
    let lane: [f64; CHUNK] = core::array::from_fn(|i| i as f64);
    // The point index as f64 (exact): no integer conversion in the loop.
    let mut k = 0.0;
    for c in 0..chunks {
        let mut tau = [0.0; CHUNK];
        if c < full {
            for i in 0..CHUNK {
                tau[i] = (k + lane[i]) * grid.dtau;
            }
        } else {
            // The last chunk: regular points, then tau = 1 if the grid ends before t_f,
            // then the final point repeated.
            for (i, t) in tau.iter_mut().enumerate() {
                let j = (c * CHUNK + i).min(n - 1);
                *t = if j < grid.regular {
                    j as f64 * grid.dtau
                } else {
                    1.0
                };
            }
        }
        f(&tau);
        k += CHUNK as f64;
    }
}

/// Running minimum and maximum, one per lane (reduced at the end).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinMax {
    lo: [f64; CHUNK],
    hi: [f64; CHUNK],
}

impl Default for MinMax {
    fn default() -> Self {
        MinMax {
            lo: [f64::INFINITY; CHUNK],
            hi: [f64::NEG_INFINITY; CHUNK],
        }
    }
}

impl MinMax {
    /// Takes a chunk of values into account.
    #[inline(always)]
    pub fn add(&mut self, v: &[f64; CHUNK]) {
        for i in 0..CHUNK {
            self.lo[i] = if v[i] < self.lo[i] { v[i] } else { self.lo[i] };
            self.hi[i] = if v[i] > self.hi[i] { v[i] } else { self.hi[i] };
        }
    }

    /// `(min, max)` over everything added.
    #[inline]
    pub fn get(&self) -> (f64, f64) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for i in 0..CHUNK {
            lo = lo.min(self.lo[i]);
            hi = hi.max(self.hi[i]);
        }
        (lo, hi)
    }
}

/// Smallest and largest value of each of `W` polynomials of `L` coefficients over the grid.
#[inline]
pub fn min_max<const W: usize, const L: usize>(
    polys: &[TauPoly; W],
    grid: GridPoints,
) -> ([f64; W], [f64; W]) {
    let c: [[f64; L]; W] = core::array::from_fn(|w| fixed(&polys[w]));
    let mut acc = [MinMax::default(); W];
    for_each_chunk(grid, |tau| {
        for w in 0..W {
            acc[w].add(&horner_chunk(&c[w], tau));
        }
    });
    let mut lo = [0.0; W];
    let mut hi = [0.0; W];
    for w in 0..W {
        (lo[w], hi[w]) = acc[w].get();
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_covers_the_interval() {
        let g = Grid { step: 0.01 }.points(7.5253);
        assert_eq!(g.regular, 753);
        assert!(g.end);
        assert!(((g.regular - 1) as f64 * g.dtau) <= 1.0);
        let g = Grid { step: 0.5 }.points(2.0);
        assert_eq!((g.regular, g.end), (5, false));
    }

    #[test]
    fn chunked_min_max() {
        let mut a = TauPoly::zero(3);
        a.c[..3].copy_from_slice(&[0.0, 1.0, -1.0]); // tau - tau^2, max 1/4 at 1/2
        let mut b = TauPoly::zero(2);
        b.c[..2].copy_from_slice(&[1.0, -2.0]);
        let (lo, hi) = min_max::<2, 3>(&[a, b], Grid { step: 0.5 }.points(1.0));
        assert_eq!(lo, [0.0, -1.0]);
        assert_eq!(hi, [0.25, 1.0]);
        // 21 points: two full chunks and a padded one, tau = 1 included.
        let (lo, hi) = min_max::<2, 3>(&[a, b], Grid { step: 0.05 }.points(1.0));
        assert_eq!(lo, [0.0, -1.0]);
        assert_eq!(hi, [0.25, 1.0]);
    }
}
