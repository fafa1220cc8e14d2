//! The public entry points, one way through: mission -> input checks (`validate`) -> the
//! degree pair (`kernel::with_pair`, the generated code) -> the family of constraints
//! (`feasible_set`, `small_angle`) -> the certified search (`search`) -> the objective
//! (`energy`) -> one assembly of the [`Plan`] (`build`).

use crate::kernel::{with_pair, ByPair, DegreePair, PairFn, PairMake, PairVisit, PerPair};
#[cfg(feature = "small-angle")]
use crate::small_angle;
use crate::validate as checks;
use crate::{
    build, energy, feasible_set, features, poly, thrust_bounds, Mission, Model, Objective, Plan,
    PlanError, RotorExtrema,
};

/// Plan `mission` for its objective: the global minimum over the feasible `t_f` of the
/// time (29)/(32), the energy index (39), or `alpha t_f + (1 - alpha) J` (40) (see the
/// module `energy` for the method). `energy` in the result is the exact `J` at its `t_f`.
pub fn plan(mission: &Mission) -> Result<Plan, PlanError> {
    match mission.objective {
        Objective::Time => plan_min_time(mission),
        Objective::Energy => plan_weighted(mission, 0.0),
        Objective::Weighted(alpha) => plan_weighted(mission, alpha),
    }
}

fn plan_weighted(mission: &Mission, alpha: f64) -> Result<Plan, PlanError> {
    checks::mission(mission)?;
    features::check(mission)?;
    // A constant: without the feature `energy` the objectives are left out of the image.
    if !features::ENERGY {
        return Err(features::energy_disabled());
    }
    checks::hover_model_only(
        mission,
        "the energy objectives (39)-(40) under the small-angle model (5)",
    )?;
    struct Weighted<'a>(&'a Mission, f64);
    impl PairFn for Weighted<'_> {
        type Output = Result<Plan, PlanError>;
        fn call<K: DegreePair>(self) -> Self::Output {
            energy::plan::<K>(self.0, self.1)
        }
    }
    with_pair(mission.degrees, Weighted(mission, alpha))
}

/// The smallest `t_f` in `(0, horizon]` for which every rotor's thrust stays within its
/// bounds for all `t` in `[0, t_f]` ((29) with the fault bounds of (47)), and, when
/// `limits.pitch_max` / `limits.roll_max` are set, `|theta*| <= pitch_max` and
/// `|phi*| <= roll_max` (30)-(32) as well (`binding` then may be an angle).
///
/// The minimum is global over `(0, horizon]`: see the module `search` for the certified
/// sweep that finds it, and its residual risk. `t_f` is found to about 1e-12 relative.
pub fn plan_min_time(mission: &Mission) -> Result<Plan, PlanError> {
    checks::mission(mission)?;
    features::check(mission)?;
    let angles = mission.limits.pitch_max.is_some() || mission.limits.roll_max.is_some();
    if mission.model == Model::SmallAngle && angles {
        return Err(PlanError::Unsupported {
            feature: "the pitch and roll bounds (32) under the small-angle model (5)",
        });
    }
    struct MinTime<'a>(&'a Mission);
    impl PairFn for MinTime<'_> {
        type Output = Result<Plan, PlanError>;
        fn call<K: DegreePair>(self) -> Self::Output {
            #[cfg(feature = "small-angle")]
            if self.0.model == Model::SmallAngle {
                return apart(small_angle::min_time::<K>, self.0);
            }
            apart(feasible_set::min_time::<K>, self.0)
        }
    }
    with_pair(mission.degrees, MinTime(mission))
}

/// `plan(mission)` in a frame of its own (never inlined): each model and degree pair's search
/// keeps its state on the stack only while it runs, so a plan's stack is the deepest of them
/// rather than their sum (measured by `firmware/run.sh`).
#[inline(never)]
fn apart(
    plan: fn(&Mission) -> Result<Plan, PlanError>,
    mission: &Mission,
) -> Result<Plan, PlanError> {
    plan(mission)
}

/// The input checks of [`plan`], [`plan_min_time`] and [`evaluate_at`], on their own: every
/// number finite and in its documented range, no boundary derivative the degrees cannot
/// carry, hover possible with each rotor's loss (46)/(47), and (under 5/9 and the hover model)
/// the boundary thrusts inside their bounds. The error names the field, the value and the
/// bound.
///
/// ```
/// use planner::{validate, Degrees, Mission};
/// let mut m = Mission::table_i(Degrees::D3_7);
/// assert!(validate(&m).is_ok());
/// m.vehicle.mass = -1.0;
/// assert_eq!(
///     validate(&m).unwrap_err().to_string(),
///     "invalid vehicle.mass = -1: must be finite and > 0"
/// );
/// ```
pub fn validate(mission: &Mission) -> Result<(), PlanError> {
    checks::mission(mission)
}

/// The plan for `mission` at the given duration `tf`, without optimising: its thrust
/// extrema, binding (closest) constraint among thrusts and bounded angles, and energy. Input checks as for [`plan`]; the
/// bounds themselves are not enforced (a plan that violates them is returned as it is).
pub fn evaluate_at(mission: &Mission, tf: f64) -> Result<Plan, PlanError> {
    checks::mission(mission)?;
    if !(tf.is_finite() && tf > 0.0) {
        return Err(PlanError::InvalidInput {
            field: "tf",
            index: None,
            value: tf,
            requirement: "finite and > 0",
        });
    }
    features::check(mission)?;
    struct At<'a>(&'a Mission, f64);
    impl PairFn for At<'_> {
        type Output = Result<Plan, PlanError>;
        fn call<K: DegreePair>(self) -> Self::Output {
            #[cfg(feature = "small-angle")]
            if self.0.model == Model::SmallAngle {
                return small_angle::at::<K>(self.0, self.1);
            }
            Ok(feasible_set::at::<K>(self.0, self.1))
        }
    }
    with_pair(mission.degrees, At(mission, 1.0 / tf))
}

/// A mission's prepared thrust constraints (the part that depends on the mission alone),
/// for evaluating the exact thrust extrema at many candidate durations.
///
/// ```
/// use planner::{Degrees, Mission, ThrustConstraints};
/// let c = ThrustConstraints::new(&Mission::table_i(Degrees::D5_9)).unwrap();
/// let e = c.extrema_at(6.9622);
/// assert!((e[1].max - 0.9).abs() < 1e-4); // rotor 2 binds at its upper bound
/// ```
pub struct ThrustConstraints {
    inner: ByPair<Prepared>,
}

/// The prepared thrust constraints of one degree pair, under either model.
struct Prepared;
impl PerPair for Prepared {
    type Of<K: DegreePair> = Thrusts<K>;
}

#[allow(clippy::large_enum_variant)]
enum Thrusts<K: DegreePair> {
    Hover(thrust_bounds::Prepared<K>),
    #[cfg(feature = "small-angle")]
    SmallAngle(small_angle::Prepared<K>),
}

impl ThrustConstraints {
    /// Validate `mission` and prepare its constraints.
    pub fn new(mission: &Mission) -> Result<Self, PlanError> {
        checks::mission(mission)?;
        features::check(mission)?;
        #[cfg(feature = "small-angle")]
        if mission.model == Model::SmallAngle {
            // The precondition of (5) first (an error, not data).
            small_angle::check_ends(mission)?;
        }
        struct Prepare<'a>(&'a Mission);
        impl PairMake<Prepared> for Prepare<'_> {
            fn make<K: DegreePair>(self) -> Thrusts<K> {
                #[cfg(feature = "small-angle")]
                if self.0.model == Model::SmallAngle {
                    return Thrusts::SmallAngle(small_angle::prepare_checked::<K>(self.0));
                }
                Thrusts::Hover(thrust_bounds::prepare::<K>(self.0))
            }
        }
        let inner = ByPair::new(mission.degrees, Prepare(mission));
        Ok(ThrustConstraints { inner })
    }

    /// Every rotor's exact thrust extrema over `[0, tf]` (times in s). Under the small-angle
    /// model (5), all NaN where the collective thrust `F1'' + g` is not positive.
    pub fn extrema_at(&self, tf: f64) -> [RotorExtrema; 4] {
        struct ExtremaAt(f64);
        impl PairVisit<Prepared> for ExtremaAt {
            type Output = [poly::extrema::Extremum; 4];
            fn visit<K: DegreePair>(self, p: &Thrusts<K>) -> Self::Output {
                match p {
                    Thrusts::Hover(p) => thrust_bounds::all_extrema::<K>(p, self.0),
                    #[cfg(feature = "small-angle")]
                    Thrusts::SmallAngle(p) => small_angle::extrema_at::<K>(p, self.0),
                }
            }
        }
        build::rotor_extrema(&self.inner.visit(ExtremaAt(1.0 / tf)), tf)
    }
}
