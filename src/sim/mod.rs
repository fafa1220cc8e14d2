//! Closed-loop flight: the nonlinear model (1) (or the linear model (6)) flown by the
//! flatness-based tracking controller (14)-(15), with rotor faults (41), the fault
//! accommodation and the fault-tolerant replanning (47) of §IV-C / §V-E.
//!
//! The pieces are usable on their own: a [`Reference`] (any flat-output trajectory; a
//! [`planner::Plan`], a [`PlanSequence`] of waypoints, or the user's own), a
//! [`FlatnessController`] with gains by pole placement ([`Poles`]), the rotors
//! ([`Actuators`]), the [`Plant`] and an [`Integrator`], tied together by the [`Simulator`].
//! [`Scenario`] reads the TOML files under `scenarios/`; [`crate::cli::simulate`] is
//! `quadplan simulate`.
//!
//! ```
//! use quadplan::sim::{DesignModel, FlatnessController, Poles, SimConfig, SimVehicle,
//!                     Simulator, State, Reference};
//! use planner::FlatSample;
//!
//! // A user's own reference: climb along z(t) = t^2 / 2 for 1 s, then hold.
//! struct Climb;
//! impl Reference for Climb {
//!     fn flat(&self, t: f64) -> FlatSample {
//!         let t = t.min(1.0);
//!         let z = if t < 1.0 { [0.5 * t * t, t, 1.0, 0.0, 0.0] } else { [0.5, 0.0, 0.0, 0.0, 0.0] };
//!         FlatSample { z, ..FlatSample::default() }
//!     }
//!     fn end_time(&self) -> f64 { 1.0 }
//! }
//! let ctrl = FlatnessController::new(SimVehicle::default(), DesignModel::SmallAngle,
//!                                    Poles::default().gains().unwrap());
//! let run = Simulator::new(SimConfig::new(ctrl, 5.0, State::default()))
//!     .unwrap()
//!     .run(&Climb, |_, _| {})
//!     .unwrap();
//! assert!((run.records.last().unwrap().state.pos[2] - 0.5).abs() < 0.01);
//! ```

mod actuators;
mod controller;
mod figures;
mod flat_state;
mod gains;
mod integrator;
mod log;
mod noise;
mod plant;
mod reference;
mod scenario;
mod simulator;
mod state;
mod summary;
mod vehicle;

pub use actuators::{Accommodation, Actuators, Fault, RotorOutput};
pub use controller::{ControlOutput, DesignModel, FlatnessController, MIN_COLLECTIVE};

pub use figures::{write_figures, Event};
pub use flat_state::{truncate_to, vehicle_flat_state};
pub use gains::{gains_from_poles, Gains, Pole, PoleError, Poles};
pub use integrator::Integrator;
pub use log::{write_csv, write_csv_row, CSV_HEADER};

pub use noise::{NoiseConfig, SensorNoise};
pub use plant::Plant;
pub use reference::{PlanSequence, Reference, Switch};

pub use scenario::{PaperFile, Scenario, ScenarioError, ScenarioOutcome, MAX_STEPS};
pub use simulator::{Record, Replan, ReplanOutcome, SimConfig, SimError, SimRun, Simulator};
pub use state::State;
pub use summary::{ReplanSummary, RotorSummary, Stats, Summary};

pub use vehicle::{SimVehicle, DEFAULT_DRAG};
