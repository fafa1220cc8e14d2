//! Mission files: the on-disk (TOML) and batch (JSON) form of a [`planner::Mission`]
//! (design.md §4).
//!
//! Every field is optional but `goal`; what is left out takes the paper's value (the
//! vehicle of its ref. \[18\], 5/9 polynomials, the hover model (6), minimal time (29),
//! margin `rho = 0.1`, no loss, horizon 1000 s).
//!
//! ```toml
//! degrees = "5/9"          # or "3/7"
//! model = "hover"          # "hover" = model (6), "small-angle" = model (5)
//! objective = "time"       # "time" (29) | "energy" (39) | { weighted = 0.5 } (40)
//! horizon = 1000.0         # largest t_f searched, s
//!
//! [vehicle]
//! mass = 2.0
//! arm = 0.2
//! inertia = [1.25, 1.25, 2.5]
//! yaw_moment = 1.0         # C of (2)
//! thrust_max = 8.0         # N, per rotor
//! gravity = 9.8
//!
//! [start]                  # value then derivatives; missing entries are 0
//! x = [0.0]
//!
//! [[waypoints]]            # optional, visited in order: full flat states
//! x = [10.0, 2.0]          # pass through x = 10 m at 2 m/s
//! duration = 8.0           # optional: the leg ending here takes 8 s (else optimised)
//!
//! [goal]                   # `duration` fixes the last leg likewise
//! x = [20.0]
//! y = [30.0]
//! z = [4.0]
//!
//! [limits]
//! margin = 0.1             # rho of (29)
//! loss = [0.0, 0.0, 0.0, 0.25]   # delta_i of (41)/(47)
//! pitch_max = 0.3          # rad, (32)
//! roll_max = 0.3
//! ignore_upper = [2]       # rotor numbers (1..4) whose upper bound is left out
//! ```
//!
//! This layer checks the shape of the file (field names, types, list lengths, rotor
//! numbers); the numbers themselves (NaN, infinities, ranges, derivatives the chosen
//! degrees cannot impose) are checked by the planner, whose [`planner::PlanError`] names
//! the field the same way. A list may be as long as a [`planner::FlatState`] holds (x, y: value and
//! 4 derivatives; z, yaw: value and 2 derivatives); under 3/7 the entries beyond what the
//! degrees carry must be 0, which the planner checks
//! ([`planner::PlanError::TooManyDerivatives`]).
//!
//! [`parse_toml`] reads a one-leg mission into a [`planner::Mission`]; [`parse_route_toml`]
//! reads any mission file, waypoints included, into a [`MissionRoute`].
//!
//! ```
//! let m = quadplan::mission_file::parse_toml("[goal]\nx = [20.0]\ny = [30.0]\nz = [4.0]\n")
//!     .unwrap();
//! assert_eq!(m, planner::Mission::table_i(planner::Degrees::D5_9));
//! ```

mod convert;
mod decode;
mod errors;
mod fast_json;
mod schema;

pub use convert::{to_file, to_route_file, MissionRoute};
pub use decode::{check_size, decode, decode_json, decode_toml, decode_toml_as, MAX_MISSION_BYTES};
pub use errors::{Format, MissionFileError};
pub use schema::{
    DegreesName, LimitsFile, MissionFile, ModelName, ObjectiveSpec, StateFile, VehicleFile,
};

use planner::Mission;

/// Parse a TOML mission file into a [`Mission`].
///
/// TOML can write `nan` and `inf`; they are passed on, and the planner refuses them with
/// [`planner::PlanError::InvalidInput`].
pub fn parse_toml(text: &str) -> Result<Mission, MissionFileError> {
    decode_toml(text)?.to_mission()
}

/// Parse one JSON mission (the same structure as the TOML file) into a [`Mission`].
pub fn parse_json(text: &str) -> Result<Mission, MissionFileError> {
    decode_json(text)?.to_mission()
}

/// Parse a TOML mission file, waypoints included, into a [`MissionRoute`].
pub fn parse_route_toml(text: &str) -> Result<MissionRoute, MissionFileError> {
    decode_toml(text)?.to_route()
}

/// Parse one JSON mission, waypoints included, into a [`MissionRoute`].
pub fn parse_route_json(text: &str) -> Result<MissionRoute, MissionFileError> {
    decode_json(text)?.to_route()
}

/// [`parse_route_json`] of the commonest missions straight from their bytes (no UTF-8 check
/// first: what it decodes is ASCII), for many missions in turn: the lists of numbers of one
/// are kept for the next, so that a batch's missions decode without allocating.
pub struct FastJson {
    spare: fast_json::Spare,
    /// Where each mission is decoded ([`fast_json::empty`] between missions).
    file: MissionFile,
}

impl Default for FastJson {
    fn default() -> Self {
        FastJson {
            spare: fast_json::Spare::default(),
            file: fast_json::empty(),
        }
    }
}

impl FastJson {
    /// The mission's route, or `None` where [`parse_route_json`] must decide (its answer is
    /// then the same as if this had not been tried).
    pub fn parse_route(&mut self, text: &[u8]) -> Option<Result<MissionRoute, MissionFileError>> {
        if text.len() > MAX_MISSION_BYTES {
            return None;
        }
        let route = fast_json::decode_into(text, &mut self.spare, &mut self.file)
            .map(|()| self.file.to_route());
        self.spare.recycle(&mut self.file);
        route
    }
}
