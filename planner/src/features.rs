//! The Cargo features that select what is compiled in (see `Cargo.toml`): the minimal-time
//! planner under the hover model (6) is always there; `angles` (the pitch and roll bounds
//! (32)), `energy` (the objectives (39)-(40)) and `small-angle` (model (5)) are optional. A
//! mission that asks for a feature left out is refused with [`PlanError::FeatureDisabled`].
//!
//! The flags are constants, so the code behind a feature that is off is unreachable and the
//! optimiser leaves it out of the image.

use crate::{Mission, Model, PlanError};

/// The pitch and roll bounds (32).
pub(crate) const ANGLES: bool = cfg!(feature = "angles");
/// The energy objectives (39)-(40).
pub(crate) const ENERGY: bool = cfg!(feature = "energy");

const fn disabled(feature: &'static str, field: &'static str, what: &'static str) -> PlanError {
    PlanError::FeatureDisabled {
        feature,
        field,
        what,
    }
}

/// The refusal of a mission whose model or angle bounds need a feature left out (the
/// objective is checked where it is planned, [`energy_disabled`]).
pub(crate) fn check(m: &Mission) -> Result<(), PlanError> {
    if !cfg!(feature = "small-angle") && m.model == Model::SmallAngle {
        return Err(disabled(
            "small-angle",
            "model",
            "the small-angle model (5)",
        ));
    }
    if !ANGLES {
        if m.limits.pitch_max.is_some() {
            return Err(angles_disabled());
        }
        if m.limits.roll_max.is_some() {
            return Err(disabled("angles", "limits.roll_max", ANGLES_WHAT));
        }
    }
    Ok(())
}

const ANGLES_WHAT: &str = "the pitch and roll bounds (32)";

/// The refusal of the pitch and roll bounds (32) when `angles` is off.
pub(crate) const fn angles_disabled() -> PlanError {
    disabled("angles", "limits.pitch_max", ANGLES_WHAT)
}

/// The refusal of the energy objectives (39)-(40) when `energy` is off.
pub(crate) const fn energy_disabled() -> PlanError {
    disabled("energy", "objective", "the energy objectives (39)-(40)")
}
