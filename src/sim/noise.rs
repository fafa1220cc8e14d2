//! Band-limited white sensor noise, seeded (the paper's Simulink "band-limited white noise").
//!
//! Each measured state component gets a zero-mean Gaussian sample held for `sample_time`
//! (a zero-order-held white sequence, band-limited to about `1 / (2 sample_time)` Hz).
//! Simulink parametrises it by a noise power `P` with standard deviation
//! `sqrt(P / sample_time)`; here the standard deviation is given directly.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr_normal::standard_normal;

use super::State;

/// Standard deviations of the noise on each group of measured states, and its sampling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoiseConfig {
    /// Seed of the generator (ChaCha8): equal seeds give equal runs.
    pub seed: u64,
    /// How long each sample is held, s (> 0).
    pub sample_time: f64,
    /// On x, y, z, m.
    pub position: f64,
    /// On x', y', z', m/s.
    pub velocity: f64,
    /// On theta, phi, psi, rad.
    pub angle: f64,
    /// On theta', phi', psi', rad/s.
    pub rate: f64,
}

/// The noise source: a seeded generator and the sample currently held.
#[derive(Clone, Debug)]
pub struct SensorNoise {
    config: NoiseConfig,
    rng: ChaCha8Rng,
    held: [f64; 12],
    next: f64,
}

impl SensorNoise {
    /// A noise source starting at `t = 0`.
    pub fn new(config: NoiseConfig) -> Self {
        SensorNoise {
            config,
            rng: ChaCha8Rng::seed_from_u64(config.seed),
            held: [0.0; 12],
            next: 0.0,
        }
    }

    /// The measurement of `s` at time `t` (call with non-decreasing `t`).
    pub fn measure(&mut self, t: f64, s: &State) -> State {
        // Small tolerance so that sample instants on the step grid are not missed by rounding.
        if t + 1e-9 >= self.next {
            let c = &self.config;
            let sd = [c.position, c.velocity, c.angle, c.rate];
            for (i, h) in self.held.iter_mut().enumerate() {
                *h = sd[i / 3] * standard_normal(&mut self.rng);
            }
            while self.next <= t + 1e-9 {
                self.next += c.sample_time;
            }
        }
        let mut a = s.to_array();
        for (v, n) in a.iter_mut().zip(self.held.iter()) {
            *v += n;
        }
        State::from_array(&a)
    }
}

/// A standard normal sample by the Box-Muller transform (avoids a dependency on rand_distr).
mod rand_distr_normal {
    use rand::Rng;

    pub fn standard_normal<R: Rng>(rng: &mut R) -> f64 {
        // u1 in (0, 1] so that ln(u1) is finite.
        let u1: f64 = 1.0 - rng.gen::<f64>();
        let u2: f64 = rng.gen::<f64>();
        (-2.0 * u1.ln()).sqrt() * (2.0 * core::f64::consts::PI * u2).cos()
    }
}
