//! The rotors: loss of effectiveness (41), saturation, and the fault accommodation of §V-E.
//!
//! A rotor commanded to the normalised thrust `c_i` delivers `T_i^f = (1 - delta_i) sat(c_i)`
//! (41), `sat` clipping to `[0, 1]`: the delivered thrust lies in `[0, (1 - delta_i) T_max]`
//! (42). The accommodation (§V-E, "multiplying the applied thrust by 1/delta_4", i.e. by
//! `1 / (1 - delta_4)` in the notation of (41)) scales the faulty rotor's command by
//! `1 / (1 - delta_hat_i)` with the identified loss `delta_hat_i`.

use super::SimVehicle;

/// A loss of effectiveness (41): rotor `rotor` (0-based) keeps `1 - loss` of its thrust
/// from `time` on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fault {
    /// 0-based rotor index (0 is rotor 1).
    pub rotor: usize,
    /// `delta_i` in `[0, 1]`.
    pub loss: f64,
    /// Onset, s.
    pub time: f64,
}

/// The fault accommodation of §V-E: from `time` on, rotor `i`'s command is scaled by
/// `1 / (1 - loss[i])` (an FDD module is assumed to have identified `loss`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accommodation {
    /// When the accommodation starts, s.
    pub time: f64,
    /// The identified losses `delta_hat_i`, each in `[0, 1)`.
    pub loss: [f64; 4],
}

/// The rotors' faults and the accommodation.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Actuators {
    /// Faults, in any order; several on one rotor compound.
    pub faults: Vec<Fault>,
    /// Accommodation, if any.
    pub accommodation: Option<Accommodation>,
}

/// What the rotors do in one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorOutput {
    /// The normalised thrusts sent to the rotors after the accommodation, before saturation.
    pub command: [f64; 4],
    /// The delivered normalised thrusts `T_i^f / T_max = (1 - delta_i) sat(command_i)` (41).
    pub thrust: [f64; 4],
    /// Whether rotor `i`'s command was clipped to `[0, 1]`.
    pub saturated: [bool; 4],
    /// The accelerations `(u1, .., u4)` of (2) the delivered thrusts produce.
    pub u: [f64; 4],
}

impl Actuators {
    /// No fault, no accommodation.
    pub fn healthy() -> Self {
        Self::default()
    }

    /// Rotor `i`'s loss of effectiveness `delta_i(t)` at time `t` (41).
    pub fn loss_at(&self, t: f64) -> [f64; 4] {
        let mut keep = [1.0; 4];
        for f in &self.faults {
            if t >= f.time && f.rotor < 4 {
                keep[f.rotor] *= 1.0 - f.loss;
            }
        }
        keep.map(|k| 1.0 - k)
    }

    /// The accommodation's command scaling `1 / (1 - delta_hat_i)` at `t` (1 when off).
    pub fn accommodation_at(&self, t: f64) -> [f64; 4] {
        match self.accommodation {
            Some(a) if t >= a.time => a.loss.map(|d| 1.0 / (1.0 - d)),
            _ => [1.0; 4],
        }
    }

    /// The rotors' response at time `t` to the controller's normalised thrusts `desired` (23).
    pub fn apply(&self, v: &SimVehicle, t: f64, desired: &[f64; 4]) -> RotorOutput {
        let loss = self.loss_at(t);
        let scale = self.accommodation_at(t);
        let mut command = [0.0; 4];
        let mut thrust = [0.0; 4];
        let mut saturated = [false; 4];
        for i in 0..4 {
            command[i] = desired[i] * scale[i];
            let sat = command[i].clamp(0.0, 1.0);
            saturated[i] = sat != command[i];
            thrust[i] = (1.0 - loss[i]) * sat;
        }
        let tmax = v.vehicle.thrust_max;
        let newtons = thrust.map(|x| x * tmax);
        RotorOutput {
            command,
            thrust,
            saturated,
            u: v.inputs_from_thrusts(&newtons),
        }
    }
}
