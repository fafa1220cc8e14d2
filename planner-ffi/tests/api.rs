//! The C interface called from Rust (every call `unsafe`: the pointers are the test's own): what it returns matches the library, every status is
//! reachable, and bad pointers or enumerations are refused, never dereferenced.

use std::ffi::CStr;
use std::ptr;

use planner::{plan, Degrees, Mission, PlanError};
use planner_ffi::*;

fn table_i(degrees: i32) -> qp_mission {
    let mut m = std::mem::MaybeUninit::<qp_mission>::uninit();
    assert_eq!(
        unsafe { qp_mission_table_i(m.as_mut_ptr(), degrees) },
        QP_OK
    );
    // SAFETY: qp_mission_table_i returned QP_OK, so it wrote the whole struct.
    unsafe { m.assume_init() }
}

fn run(m: &qp_mission) -> (i32, Box<qp_plan>) {
    let mut out = Box::new(std::mem::MaybeUninit::<qp_plan>::uninit());
    let status = unsafe { qp_plan(m, out.as_mut_ptr()) };
    // SAFETY: qp_plan writes the whole struct whenever both pointers are non-null.
    (status, unsafe { Box::from_raw(Box::into_raw(out).cast()) })
}

fn text(buf: &[std::ffi::c_char]) -> String {
    // SAFETY: the interface always NUL-terminates its buffers.
    unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

#[test]
fn plan_equals_the_library_and_samples_agree() {
    for (d, degrees) in [
        (QP_DEGREES_5_9, Degrees::D5_9),
        (QP_DEGREES_3_7, Degrees::D3_7),
    ] {
        let (status, p) = run(&table_i(d));
        assert_eq!(status, QP_OK);
        let lib = plan(&Mission::table_i(degrees)).unwrap();
        assert_eq!(p.tf, lib.tf);
        assert_eq!(p.energy, lib.energy);
        assert_eq!(p.extrema[1].max, lib.extrema[1].max);
        assert_eq!(p.error.status, QP_OK);
        for k in 0..=100 {
            let t = lib.tf * k as f64 / 100.0;
            let mut s = std::mem::MaybeUninit::<qp_sample>::uninit();
            assert_eq!(unsafe { qp_plan_sample(&*p, t, s.as_mut_ptr()) }, QP_OK);
            // SAFETY: QP_OK means the sample was written.
            let s = unsafe { s.assume_init() };
            let r = lib.sample(t);
            assert_eq!(
                (s.thrust, s.x, s.y, s.z, s.yaw),
                (r.thrust, r.x, r.y, r.z, r.yaw)
            );
            assert_eq!((s.t, s.pitch, s.roll), (r.t, r.pitch, r.roll));
            // The segment's coefficients in t reproduce the positions.
            let x: f64 = (0..p.segment.len_xy as usize)
                .map(|j| p.segment.x[j] * t.powi(j as i32))
                .sum();
            assert!(
                (x - r.x[0]).abs() <= 1e-12 * (1.0 + r.x[0].abs()),
                "x at {t}"
            );
        }
    }
}

#[test]
fn errors_name_the_field_and_the_value() {
    let mut m = table_i(QP_DEGREES_5_9);
    m.vehicle.mass = f64::NAN;
    let (status, p) = run(&m);
    assert_eq!(status, QP_ERR_INVALID_INPUT);
    assert_eq!(p.error.status, status);
    assert_eq!(text(&p.error.field), "vehicle.mass");
    assert!(p.error.value.is_nan());
    let lib = planner::plan(&Mission {
        vehicle: planner::Vehicle {
            mass: f64::NAN,
            ..Default::default()
        },
        ..Mission::table_i(Degrees::D5_9)
    })
    .unwrap_err();
    assert!(matches!(lib, PlanError::InvalidInput { .. }));
    assert_eq!(text(&p.error.message), lib.to_string());

    let mut m = table_i(QP_DEGREES_5_9);
    m.limits.loss[2] = 0.5;
    let (status, p) = run(&m);
    assert_eq!(status, QP_ERR_HOVER_IMPOSSIBLE);
    assert_eq!(p.error.index, 2);
    assert_eq!(p.error.value, 0.5);

    let mut m = table_i(QP_DEGREES_5_9);
    m.goal = m.start;
    assert_eq!(run(&m).0, QP_ERR_NO_MOTION);

    let mut m = table_i(QP_DEGREES_3_7);
    m.goal.x[4] = 1.0;
    let (status, p) = run(&m);
    assert_eq!(status, QP_ERR_TOO_MANY_DERIVATIVES);
    assert_eq!(text(&p.error.field), "goal.x");
}

#[test]
fn bad_pointers_and_enumerations_are_refused() {
    let m = table_i(QP_DEGREES_5_9);
    assert_eq!(
        unsafe { qp_mission_table_i(ptr::null_mut(), QP_DEGREES_5_9) },
        QP_ERR_NULL
    );
    let mut m2 = m;
    assert_eq!(unsafe { qp_mission_table_i(&mut m2, 58) }, QP_ERR_BAD_ENUM);
    assert_eq!(
        unsafe { qp_plan(ptr::null(), ptr::null_mut()) },
        QP_ERR_NULL
    );
    let mut out = std::mem::MaybeUninit::<qp_plan>::uninit();
    assert_eq!(unsafe { qp_plan(&m, ptr::null_mut()) }, QP_ERR_NULL);
    assert_eq!(
        unsafe { qp_plan(ptr::null(), out.as_mut_ptr()) },
        QP_ERR_NULL
    );
    for bad in [
        qp_mission { degrees: 5, ..m },
        qp_mission { model: 7, ..m },
        qp_mission { objective: -1, ..m },
    ] {
        let (status, p) = run(&bad);
        assert_eq!(status, QP_ERR_BAD_ENUM);
        assert!(text(&p.error.message).contains("degrees must be 37 or 59"));
    }
    let (_, p) = run(&m);
    assert_eq!(
        unsafe { qp_plan_sample(&*p, 1.0, ptr::null_mut()) },
        QP_ERR_NULL
    );
}

#[test]
fn evaluate_reports_without_enforcing() {
    let m = table_i(QP_DEGREES_5_9);
    let mut out = Box::new(std::mem::MaybeUninit::<qp_plan>::uninit());
    assert_eq!(unsafe { qp_evaluate(&m, 3.0, out.as_mut_ptr()) }, QP_OK);
    // SAFETY: QP_OK means the plan was written.
    let p = unsafe { out.assume_init_ref() };
    assert_eq!(p.tf, 3.0);
    assert!(
        p.extrema.iter().any(|e| e.max > 0.9),
        "3 s is too fast for Table I"
    );
    let mut bad = std::mem::MaybeUninit::<qp_plan>::uninit();
    assert_eq!(
        unsafe { qp_evaluate(&m, -1.0, bad.as_mut_ptr()) },
        QP_ERR_INVALID_INPUT
    );
}

#[test]
fn every_status_has_a_message() {
    for s in -3..=11 {
        // SAFETY: qp_status_message returns a static NUL-terminated string.
        let msg = unsafe { CStr::from_ptr(qp_status_message(s)) }
            .to_str()
            .unwrap();
        assert!(!msg.is_empty() && msg != "unknown status", "status {s}");
    }
    // SAFETY: as above.
    let unknown = unsafe { CStr::from_ptr(qp_status_message(99)) };
    assert_eq!(unknown.to_str().unwrap(), "unknown status");
}

#[test]
fn a_feature_left_out_of_the_build_is_its_own_status() {
    let mut m = table_i(QP_DEGREES_5_9);
    m.objective = QP_OBJECTIVE_ENERGY;
    let (status, p) = run(&m);
    if cfg!(feature = "energy") {
        assert_eq!(status, QP_OK);
    } else {
        assert_eq!(status, QP_ERR_FEATURE_DISABLED);
        assert_eq!(text(&p.error.field), "objective");
        assert!(text(&p.error.message).contains("Cargo feature `energy`"));
    }
}
