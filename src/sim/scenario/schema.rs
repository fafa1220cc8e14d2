//! The serde form of a scenario file: what the TOML holds, before defaults and checks.
//!
//! `[vehicle]` is the mission file's [`VehicleFile`] (with `drag`), `[trajectory]` is a
//! whole mission file ([`MissionFile`]: start, waypoints, goal, limits ...).

use serde::Deserialize;

use crate::mission_file::{MissionFile, VehicleFile};
use crate::sim::{DesignModel, Integrator, Plant};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct File {
    pub name: Option<String>,
    pub description: Option<String>,
    pub plant: Option<Plant>,
    pub integrator: Option<Integrator>,
    pub step: Option<f64>,
    pub duration: Option<f64>,
    pub hold: Option<f64>,
    pub goal_tolerance: Option<f64>,
    pub vehicle: Option<VehicleFile>,
    pub trajectory: MissionFile,
    pub initial: Option<InitialFile>,
    pub controller: Option<ControllerFile>,
    pub fault: Option<Vec<FaultFile>>,
    pub accommodation: Option<AccommodationFile>,
    pub replan: Option<ReplanFile>,
    pub noise: Option<NoiseFile>,
    pub paper: Option<PaperFile>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct InitialFile {
    pub offset: Option<[f64; 3]>,
    pub yaw: Option<f64>,
}

#[derive(Deserialize)]
#[serde(untagged)]
pub(super) enum PoleFile {
    Real(f64),
    Pair([f64; 2]),
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct ControllerFile {
    pub model: Option<DesignModel>,
    pub pole_z: Option<f64>,
    pub pole_xy: Option<f64>,
    pub pole_yaw: Option<f64>,
    pub poles_z: Option<Vec<PoleFile>>,
    pub poles_xy: Option<Vec<PoleFile>>,
    pub poles_yaw: Option<Vec<PoleFile>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FaultFile {
    pub rotor: i64,
    pub loss: f64,
    pub time: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct AccommodationFile {
    pub time: Option<f64>,
    pub loss: Option<[f64; 4]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ReplanFile {
    pub time: f64,
    pub margin: Option<f64>,
    pub loss: Option<[f64; 4]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct NoiseFile {
    pub seed: Option<u64>,
    pub sample_time: Option<f64>,
    pub position: Option<f64>,
    pub velocity: Option<f64>,
    pub angle: Option<f64>,
    pub rate: Option<f64>,
}

/// The paper's numbers for a scenario, quoted beside the simulated ones.
#[derive(Clone, Copy, Debug, PartialEq, Default, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct PaperFile {
    /// The paper's planned `t_f`, s.
    pub tf: Option<f64>,
    /// The paper's replanned `t_f`, s (§V-E: 10.06).
    pub replanned_tf: Option<f64>,
}
