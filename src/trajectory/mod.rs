//! The planned trajectory leaves the planner: a mission file's route planned leg by leg,
//! its segments (coefficients in t - t0, for `--json`), samples (`--samples` CSV), the
//! Crazyflie's piecewise-polynomial CSV (`--export crazyflie`) and SVG figures (`--svg`).
//!
//! ```
//! use quadplan::mission_file::parse_route_toml;
//! use quadplan::trajectory::Trajectory;
//!
//! let route = parse_route_toml(
//!     "[[waypoints]]\nx = [5.0]\ny = [5.0]\nz = [5.0]\n[goal]\nx = [10.0]\nz = [5.0]\n",
//! )
//! .unwrap();
//! let t = Trajectory::plan(route).unwrap();
//! assert_eq!(t.segments().len(), 2);
//! let mut csv = Vec::new();
//! quadplan::trajectory::write_samples(&t, 0.5, &mut csv).unwrap();
//! assert!(csv.starts_with(b"t,x,x1,x2,x3,x4,y,"));
//! ```

mod csv;
mod segment;
pub mod svg;

pub use csv::{
    check_step, write_crazyflie, write_samples, ExportError, CRAZYFLIE_HEADER, MAX_SAMPLE_ROWS,
    SAMPLE_HEADER,
};
pub use segment::{BindingSummary, Segment};

use planner::{plan_route, route_duration, FixedLegs, Leg, RouteError};

use crate::mission_file::MissionRoute;

/// A route and its planned legs (every leg within its bounds).
#[derive(Clone, Debug)]
pub struct Trajectory {
    /// What was planned.
    pub route: MissionRoute,
    /// One leg per segment, in order; `legs[i].t0` is the segment's start time.
    pub legs: Vec<Leg>,
}

impl Trajectory {
    /// Plan every leg of `route`; a fixed leg that leaves its bounds is refused.
    pub fn plan(route: MissionRoute) -> Result<Self, RouteError> {
        let mut legs = vec![Leg::EMPTY; route.legs()];
        plan_route(&route.route(), FixedLegs::Enforce, &mut legs)?;
        Ok(Trajectory { route, legs })
    }

    /// Total duration, s.
    pub fn duration(&self) -> f64 {
        route_duration(&self.legs)
    }

    /// The segments as `--json` prints them.
    pub fn segments(&self) -> Vec<Segment> {
        self.legs.iter().map(Segment::new).collect()
    }
}
