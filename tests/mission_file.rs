//! Mission files (design.md §4): defaults, every field, every error message, round trips.

use planner::{Degrees, FlatState, Limits, Mission, Model, Objective, Vehicle};
use proptest::prelude::*;
use quadplan::mission_file::{
    decode_toml, parse_json, parse_toml, to_file, Format, MissionFileError,
};

const GOAL: &str = "[goal]\nx = [20.0]\ny = [30.0]\nz = [4.0]\n";

fn toml_err(text: &str) -> String {
    match parse_toml(text) {
        Ok(m) => panic!("accepted {text:?} as {m:?}"),
        Err(e) => e.to_string(),
    }
}

fn json_err(text: &str) -> String {
    match parse_json(text) {
        Ok(m) => panic!("accepted {text:?} as {m:?}"),
        Err(e) => e.to_string(),
    }
}

// ---- defaults and fields ----

#[test]
fn goal_alone_is_table_i_with_the_papers_defaults() {
    let m = parse_toml(GOAL).unwrap();
    assert_eq!(m, Mission::table_i(Degrees::D5_9));
    assert_eq!(m.vehicle, Vehicle::default());
    assert_eq!(m.limits, Limits::default());
    assert_eq!(m.start, FlatState::default());
    assert_eq!(m.horizon, 1000.0);
    assert_eq!(m.objective, Objective::Time);
    assert_eq!(m.model, Model::Hover);
}

#[test]
fn empty_goal_table_is_the_origin() {
    let m = parse_toml("[goal]\n").unwrap();
    assert_eq!(m.goal, FlatState::default());
    let m = parse_json(r#"{"goal": {}}"#).unwrap();
    assert_eq!(m.goal, FlatState::default());
}

#[test]
fn every_field_is_read() {
    let text = r#"
degrees = "3/7"
model = "small-angle"
objective = { weighted = 0.25 }
horizon = 50

[vehicle]
mass = 1.5
arm = 0.25
inertia = [1.0, 1.1, 2.2]
yaw_moment = 1.2
thrust_max = 9
gravity = 9.81

[start]
x = [1.0, 2.0, 3.0, 4.0]
y = [-1.0]
z = [2.0, 0.5]
yaw = [0.1, 0.2]

[goal]
x = [20.0, 0.0, 0.0, 0.0]
y = [30.0, 1.0]
z = [4.0]
yaw = [1.0]

[limits]
margin = 0.05
loss = [0.0, 0.1, 0.0, 0.25]
pitch_max = 0.3
roll_max = 0.35
ignore_upper = [2, 4]
"#;
    let m = parse_toml(text).unwrap();
    let expected = Mission {
        degrees: Degrees::D3_7,
        model: Model::SmallAngle,
        objective: Objective::Weighted(0.25),
        vehicle: Vehicle {
            mass: 1.5,
            arm: 0.25,
            inertia: [1.0, 1.1, 2.2],
            yaw_moment: 1.2,
            thrust_max: 9.0,
            gravity: 9.81,
        },
        start: FlatState {
            x: [1.0, 2.0, 3.0, 4.0, 0.0],
            y: [-1.0, 0.0, 0.0, 0.0, 0.0],
            z: [2.0, 0.5, 0.0],
            yaw: [0.1, 0.2, 0.0],
        },
        goal: FlatState {
            x: [20.0, 0.0, 0.0, 0.0, 0.0],
            y: [30.0, 1.0, 0.0, 0.0, 0.0],
            z: [4.0, 0.0, 0.0],
            yaw: [1.0, 0.0, 0.0],
        },
        limits: Limits {
            margin: 0.05,
            loss: [0.0, 0.1, 0.0, 0.25],
            pitch_max: Some(0.3),
            roll_max: Some(0.35),
            skip_upper: [false, true, false, true],
        },
        horizon: 50.0,
    };
    assert_eq!(m, expected);
}

#[test]
fn objectives_in_toml_and_json() {
    for (t, o) in [
        ("\"time\"", Objective::Time),
        ("\"energy\"", Objective::Energy),
        ("{ weighted = 0.5 }", Objective::Weighted(0.5)),
    ] {
        let m = parse_toml(&format!("objective = {t}\n{GOAL}")).unwrap();
        assert_eq!(m.objective, o, "{t}");
    }
    for (t, o) in [
        (r#""time""#, Objective::Time),
        (r#""energy""#, Objective::Energy),
        (r#"{"weighted": 0.5}"#, Objective::Weighted(0.5)),
    ] {
        let m = parse_json(&format!(r#"{{"objective": {t}, "goal": {{"x": [1]}}}}"#)).unwrap();
        assert_eq!(m.objective, o, "{t}");
    }
}

#[test]
fn degrees_and_models_by_name() {
    let m = parse_toml(&format!("degrees = \"3/7\"\nmodel = \"hover\"\n{GOAL}")).unwrap();
    assert_eq!((m.degrees, m.model), (Degrees::D3_7, Model::Hover));
    let m = parse_toml(&format!(
        "degrees = \"5/9\"\nmodel = \"small-angle\"\n{GOAL}"
    ))
    .unwrap();
    assert_eq!((m.degrees, m.model), (Degrees::D5_9, Model::SmallAngle));
}

#[test]
fn nan_and_inf_are_passed_on_to_the_planner() {
    let m = parse_toml("[vehicle]\nmass = nan\nthrust_max = inf\n[goal]\nx = [-inf]\n").unwrap();
    assert!(m.vehicle.mass.is_nan());
    assert_eq!(m.vehicle.thrust_max, f64::INFINITY);
    assert_eq!(m.goal.x[0], f64::NEG_INFINITY);
    // And the planner refuses them as input (checked through the CLI in tests/cli.rs).
}

#[test]
fn null_in_json_is_left_out() {
    let m =
        parse_json(r#"{"degrees": null, "vehicle": {"mass": null}, "goal": {"x": [1]}}"#).unwrap();
    assert_eq!(m.degrees, Degrees::D5_9);
    assert_eq!(m.vehicle.mass, 2.0);
}

#[test]
fn full_lists_are_accepted_up_to_what_the_degrees_carry() {
    let m = parse_toml(
        "[goal]\nx = [1, 2, 3, 4, 5]\ny = [1, 2, 3, 4, 5]\nz = [1, 2, 3]\nyaw = [1, 2, 3]\n",
    )
    .unwrap();
    assert_eq!(m.goal.x, [1.0, 2.0, 3.0, 4.0, 5.0]);
    assert_eq!(m.goal.yaw, [1.0, 2.0, 3.0]);
}

#[test]
fn under_3_7_an_extra_derivative_is_left_to_the_planner() {
    // The state holds it; the planner refuses a nonzero one (TooManyDerivatives), see
    // tests/cli.rs.
    let m = parse_toml("degrees = \"3/7\"\n[goal]\nx = [20, 0, 0, 0, 1]\nz = [4, 0, 2]\n").unwrap();
    assert_eq!(m.goal.x[4], 1.0);
    assert_eq!(m.goal.z[2], 2.0);
}

#[test]
fn ignore_upper_repeated_is_the_same_rotor() {
    let m = parse_toml(&format!("{GOAL}[limits]\nignore_upper = [2, 2]\n")).unwrap();
    assert_eq!(m.limits.skip_upper, [false, true, false, false]);
    let m = parse_toml(&format!("{GOAL}[limits]\nignore_upper = []\n")).unwrap();
    assert_eq!(m.limits.skip_upper, [false; 4]);
}

// ---- shape errors ----

#[test]
fn too_many_entries_name_field_count_and_bound() {
    assert_eq!(
        toml_err("[goal]\nx = [1, 2, 3, 4, 5, 6]\n"),
        "goal.x has 6 entries, but degrees 5/9 carry x up to derivative 4 (5 entries)"
    );
    assert_eq!(
        toml_err("[start]\nz = [0, 0, 0, 0]\n[goal]\n"),
        "start.z has 4 entries, but degrees 5/9 carry z up to derivative 2 (3 entries)"
    );
    assert_eq!(
        toml_err("[start]\nyaw = [0, 0, 0, 0]\n[goal]\n"),
        "start.yaw has 4 entries, but degrees 5/9 carry yaw up to derivative 2 (3 entries)"
    );
    assert_eq!(
        toml_err("degrees = \"3/7\"\n[goal]\ny = [1, 2, 3, 4, 5, 6]\n"),
        "goal.y has 6 entries, but degrees 3/7 carry y up to derivative 3 (4 entries)"
    );
    assert_eq!(
        toml_err("degrees = \"3/7\"\n[goal]\nyaw = [1, 2, 3, 4]\n"),
        "goal.yaw has 4 entries, but degrees 3/7 carry yaw up to derivative 1 (2 entries)"
    );
    assert_eq!(
        json_err(r#"{"goal": {"x": [1, 2, 3, 4, 5, 6]}}"#),
        "goal.x has 6 entries, but degrees 5/9 carry x up to derivative 4 (5 entries)"
    );
}

#[test]
fn fixed_length_lists() {
    assert_eq!(
        toml_err(&format!("{GOAL}[limits]\nloss = [0, 0, 0]\n")),
        "limits.loss must have 4 entries, got 3"
    );
    assert_eq!(
        toml_err(&format!("{GOAL}[limits]\nloss = [0, 0, 0, 0, 0]\n")),
        "limits.loss must have 4 entries, got 5"
    );
    assert_eq!(
        toml_err(&format!("{GOAL}[vehicle]\ninertia = [1.25, 1.25]\n")),
        "vehicle.inertia must have 3 entries, got 2"
    );
    assert_eq!(
        json_err(r#"{"goal": {}, "vehicle": {"inertia": []}}"#),
        "vehicle.inertia must have 3 entries, got 0"
    );
}

#[test]
fn rotor_numbers_of_ignore_upper() {
    for v in [0, 5, -1] {
        assert_eq!(
            toml_err(&format!("{GOAL}[limits]\nignore_upper = [1, {v}]\n")),
            format!("limits.ignore_upper contains {v}, but the rotors are numbered 1 to 4")
        );
    }
    let e = parse_toml(&format!("{GOAL}[limits]\nignore_upper = [7]\n")).unwrap_err();
    assert_eq!(e, MissionFileError::RotorNumber { value: 7 });
}

// ---- decode errors ----

#[test]
fn malformed_toml_gives_the_line() {
    let e = toml_err("degrees = \"5/9\"\n[goal]\nx = [1.0\n");
    assert!(e.starts_with("malformed TOML at line 4, column 1: "), "{e}");
    assert!(!e.contains('\n'), "{e}");
    let e = toml_err("[goal]\nx = [1.0]\ny ==\n");
    assert!(e.starts_with("malformed TOML at line 3, column "), "{e}");
    let e = toml_err("[goal]\nx = [1.0]\n[vehicle]\nmass = 1\nmass = 2\n");
    assert!(e.starts_with("malformed TOML at line 5"), "{e}");
    assert!(e.contains("duplicate key `mass`"), "{e}");
}

#[test]
fn missing_goal() {
    assert_eq!(
        toml_err("degrees = \"5/9\"\n"),
        "mission: missing field `goal`"
    );
    assert_eq!(toml_err(""), "mission: missing field `goal`");
    assert_eq!(json_err("{}"), "mission: missing field `goal`");
}

#[test]
fn unknown_fields_are_named_with_their_table() {
    let e = toml_err(&format!("speed = 3\n{GOAL}"));
    assert!(
        e.starts_with("speed (line 1, column 1): unknown field `speed`, expected one of `degrees`"),
        "{e}"
    );
    let e = toml_err(&format!("{GOAL}[vehicle]\nmas = 2\n"));
    assert!(
        e.starts_with(
            "vehicle.mas (line 6, column 1): unknown field `mas`, expected one of `mass`, `arm`"
        ),
        "{e}"
    );
    let e = toml_err("[goal]\nvx = [1]\n");
    assert_eq!(
        e,
        "goal.vx (line 2, column 1): unknown field `vx`, expected one of `x`, `y`, `z`, `yaw`, `duration`"
    );
    let e = toml_err(&format!("{GOAL}[limits]\nrho = 0.1\n"));
    assert!(
        e.starts_with("limits.rho (line 6, column 1): unknown field `rho`"),
        "{e}"
    );
    let e = toml_err(&format!("{GOAL}[fault]\nrotor = 4\n"));
    assert!(
        e.starts_with("fault (line 5, column 2): unknown field `fault`"),
        "{e}"
    );
    let e = json_err(r#"{"goal": {"x": [1]}, "limits": {"margin": 0.1, "bar": 2}}"#);
    assert!(e.starts_with("limits.bar (line 1, column "), "{e}");
    assert!(e.contains("unknown field `bar`"), "{e}");
}

#[test]
fn wrong_types_name_field_and_value() {
    assert_eq!(
        toml_err(&format!("{GOAL}[vehicle]\nmass = \"2\"\n")),
        "vehicle.mass (line 6, column 8): invalid type: string \"2\", expected f64"
    );
    assert_eq!(
        toml_err("[goal]\nx = 1.0\n"),
        "goal.x (line 2, column 5): invalid type: floating point `1.0`, expected a sequence"
    );
    assert_eq!(
        toml_err(&format!("horizon = true\n{GOAL}")),
        "horizon (line 1, column 11): invalid type: boolean `true`, expected f64"
    );
    assert_eq!(
        toml_err(&format!("degrees = \"5/8\"\n{GOAL}")),
        "degrees (line 1, column 11): unknown variant `5/8`, expected `3/7` or `5/9`"
    );
    assert_eq!(
        toml_err(&format!("model = \"linear\"\n{GOAL}")),
        "model (line 1, column 9): unknown variant `linear`, expected `hover` or `small-angle`"
    );
    assert_eq!(
        toml_err(&format!("objective = \"fast\"\n{GOAL}")),
        "objective (line 1, column 13): unknown variant `fast`, expected one of `time`, `energy`, `weighted`"
    );
    let e = toml_err(&format!("objective = {{ weighted = \"half\" }}\n{GOAL}"));
    assert!(e.starts_with("objective"), "{e}");
    assert!(
        e.contains("invalid type: string \"half\", expected f64"),
        "{e}"
    );
    let e = toml_err(&format!("{GOAL}[limits]\nignore_upper = [1.5]\n"));
    assert!(e.starts_with("limits.ignore_upper[0] (line 6"), "{e}");
    assert!(e.contains("expected i64"), "{e}");
    let e = toml_err(&format!("{GOAL}[limits]\npitch_max = [0.3]\n"));
    assert!(e.starts_with("limits.pitch_max (line 6"), "{e}");
    assert_eq!(
        json_err(r#"{"goal": {"x": ["a"]}}"#),
        "goal.x[0] (line 1, column 19): invalid type: string \"a\", expected f64"
    );
    let e = json_err(r#"{"goal": {"x": [1]}, "degrees": 5}"#);
    assert!(e.starts_with("degrees (line 1"), "{e}");
}

#[test]
fn malformed_json_gives_the_column() {
    let e = json_err(r#"{"goal": {"x": [1]}} x"#);
    assert_eq!(
        e,
        "malformed JSON at line 1, column 22: trailing characters"
    );
    let e = json_err(r#"{"goal": {"x": [1]"#);
    assert!(e.starts_with("malformed JSON at line 1, column "), "{e}");
    assert!(e.contains("EOF while parsing"), "{e}");
    let e = json_err("{bad");
    assert_eq!(
        e,
        "malformed JSON at line 1, column 2: key must be a string"
    );
    let e = json_err("");
    assert!(e.starts_with("malformed JSON"), "{e}");
}

#[test]
fn decode_errors_carry_their_position() {
    match decode_toml("[goal]\nx = \"a\"\n").unwrap_err() {
        MissionFileError::Decode {
            format,
            path,
            line,
            column,
            ..
        } => {
            assert_eq!(format, Format::Toml);
            assert_eq!(path, "goal.x");
            assert_eq!((line, column), (Some(2), Some(5)));
        }
        e => panic!("{e:?}"),
    }
}

// ---- the example missions ----

fn example(name: &str) -> Mission {
    let path = format!("{}/missions/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    parse_toml(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn example_missions_parse_to_the_papers_cases() {
    assert_eq!(example("table_i_5_9.toml"), Mission::table_i(Degrees::D5_9));
    assert_eq!(example("table_i_3_7.toml"), Mission::table_i(Degrees::D3_7));
    let mut vb = Mission::table_i(Degrees::D5_9);
    vb.limits.margin = 0.2;
    assert_eq!(example("v_b_rho02.toml"), vb);
    let vd = example("v_d_xy_plane.toml");
    assert_eq!(vd.start.z[0], vd.goal.z[0]);
    assert_eq!((vd.goal.x[0], vd.goal.y[0]), (20.0, 30.0));
    let f = example("fault_replan.toml");
    assert_eq!(f.limits.loss, [0.0, 0.0, 0.0, 0.25]);
    assert_eq!(f.limits.margin, 0.0);
    let ms = example("moving_start.toml");
    assert_eq!(
        (ms.start.x[1], ms.start.y[1], ms.start.z[1]),
        (2.0, 3.0, 0.5)
    );
    let yg = example("yaw_goal.toml");
    assert_eq!(yg.goal.yaw[0], core::f64::consts::FRAC_PI_2);
}

// ---- round trips ----

fn all_fields() -> Mission {
    Mission {
        degrees: Degrees::D3_7,
        model: Model::SmallAngle,
        objective: Objective::Weighted(0.3),
        vehicle: Vehicle {
            mass: 1.7,
            arm: 0.21,
            inertia: [1.2, 1.3, 2.4],
            yaw_moment: 0.9,
            thrust_max: 8.5,
            gravity: 9.81,
        },
        start: FlatState {
            x: [1.0, 0.5, 0.0, 0.25, 0.0],
            y: [-2.0, 0.0, 0.0, 0.0, 0.0],
            z: [3.0, -0.1, 0.0],
            yaw: [0.0, 0.0, 0.01],
        },
        goal: FlatState::at_rest(20.0, 30.0, 4.0, 0.5),
        limits: Limits {
            margin: 0.15,
            loss: [0.0, 0.0, 0.1, 0.25],
            pitch_max: Some(0.3),
            roll_max: None,
            skip_upper: [false, true, false, false],
        },
        horizon: 123.5,
    }
}

#[test]
fn round_trip_through_toml_and_json() {
    for m in [
        Mission::table_i(Degrees::D5_9),
        Mission::table_i(Degrees::D3_7),
        all_fields(),
        Mission {
            objective: Objective::Energy,
            ..Mission::default()
        },
    ] {
        let text = toml::to_string(&to_file(&m)).unwrap();
        assert_eq!(parse_toml(&text).unwrap(), m, "{text}");
        let json = serde_json::to_string(&to_file(&m)).unwrap();
        assert_eq!(parse_json(&json).unwrap(), m, "{json}");
    }
}

#[test]
fn round_trip_keeps_nan_in_toml() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.vehicle.mass = f64::NAN;
    m.goal.x[3] = f64::INFINITY;
    let back = parse_toml(&toml::to_string(&to_file(&m)).unwrap()).unwrap();
    assert!(back.vehicle.mass.is_nan());
    assert_eq!(back.goal.x[3], f64::INFINITY);
}

#[test]
fn to_file_writes_lists_without_trailing_zeros() {
    let f = to_file(&Mission::table_i(Degrees::D5_9));
    assert_eq!(f.goal.x, Some(vec![20.0]));
    assert_eq!(f.start.unwrap().z, Some(vec![0.0]));
    assert_eq!(f.limits.unwrap().ignore_upper, None);
}

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e6..1e6f64,
        Just(0.0),
        any::<f64>().prop_filter("finite", |v| v.is_finite())
    ]
}

fn state() -> impl Strategy<Value = FlatState> {
    (
        proptest::array::uniform5(finite()),
        proptest::array::uniform5(finite()),
        proptest::array::uniform3(finite()),
        proptest::array::uniform3(finite()),
    )
        .prop_map(|(x, y, z, yaw)| FlatState { x, y, z, yaw })
}

fn mission() -> impl Strategy<Value = Mission> {
    (
        (any::<bool>(), any::<bool>(), 0..3u8, finite()),
        proptest::array::uniform6(finite()),
        state(),
        state(),
        (finite(), proptest::array::uniform4(finite())),
        (
            proptest::option::of(finite()),
            proptest::option::of(finite()),
        ),
        (proptest::array::uniform4(any::<bool>()), finite()),
    )
        .prop_map(
            |((d, h, o, alpha), v, start, goal, (margin, loss), (pitch, roll), (skip, horizon))| {
                Mission {
                    degrees: if d { Degrees::D5_9 } else { Degrees::D3_7 },
                    model: if h { Model::Hover } else { Model::SmallAngle },
                    objective: match o {
                        0 => Objective::Time,
                        1 => Objective::Energy,
                        _ => Objective::Weighted(alpha),
                    },
                    vehicle: Vehicle {
                        mass: v[0],
                        arm: v[1],
                        inertia: [v[2], v[3], v[4]],
                        yaw_moment: v[5],
                        thrust_max: v[0] + 1.0,
                        gravity: v[1] - 1.0,
                    },
                    start,
                    goal,
                    limits: Limits {
                        margin,
                        loss,
                        pitch_max: pitch,
                        roll_max: roll,
                        skip_upper: skip,
                    },
                    horizon,
                }
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn any_finite_mission_round_trips(m in mission()) {
        let file = to_file(&m);
        let text = toml::to_string(&file).unwrap();
        prop_assert_eq!(parse_toml(&text).unwrap(), m);
        let json = serde_json::to_string(&file).unwrap();
        prop_assert_eq!(parse_json(&json).unwrap(), m);
    }
}
