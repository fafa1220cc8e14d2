//! Fuzzing both mission decoders (issue 13): arbitrary bytes and mission-like text, TOML and
//! JSON. Never a panic; a decoded mission's plan is finite and certified by `planner::verify`.

use planner::verify;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use quadplan::mission_file::{parse_json, parse_toml};

fn check_decoded(m: Result<planner::Mission, quadplan::mission_file::MissionFileError>) {
    if let Ok(m) = m {
        if let Ok(p) = planner::plan(&m) {
            assert!(p.tf.is_finite() && p.energy.is_finite(), "{p:?}");
            let c = verify::certify(&p);
            assert!(c.verified(), "{m:?}: {c:?}");
        }
    }
}

/// Mission-like text: keys and values of the schema in random order and nesting.
fn mission_text(json: bool) -> impl Strategy<Value = String> {
    let key = prop::sample::select(vec![
        "goal",
        "start",
        "x",
        "y",
        "z",
        "yaw",
        "limits",
        "margin",
        "loss",
        "vehicle",
        "mass",
        "degrees",
        "model",
        "objective",
        "weighted",
        "horizon",
        "ignore_upper",
        "pitch_max",
        "gravity",
        "inertia",
        "\u{feff}",
        "unknown",
    ]);
    let value = prop::sample::select(vec![
        "20",
        "-0.0",
        "1e308",
        "1e-400",
        "nan",
        "inf",
        "[20, 30]",
        "[]",
        "\"5/9\"",
        "\"time\"",
        "{ weighted = 0.5 }",
        "{\"weighted\": 2}",
        "[1, 2, 3, 4]",
        "[[1]]",
        "true",
        "null",
        "\"",
        "[",
        "{",
        "0x10",
        "1_000",
    ]);
    proptest::collection::vec((key, value, any::<bool>()), 0..12).prop_map(move |kv| {
        let mut s = String::new();
        if json {
            s.push('{');
            for (i, (k, v, nest)) in kv.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                if *nest {
                    s += &format!("\"{k}\": {{\"x\": {v}}}");
                } else {
                    s += &format!("\"{k}\": {v}");
                }
            }
            s.push('}');
        } else {
            for (k, v, nest) in kv {
                if nest {
                    s += &format!("[{k}]\nx = {v}\n");
                } else {
                    s += &format!("{k} = {v}\n");
                }
            }
        }
        s
    })
}

proptest! {
    #![proptest_config(Config {
        cases: 1000,
        rng_seed: RngSeed::Fixed(13),
        failure_persistence: None,
        ..Config::default()
    })]

    #[test]
    fn fuzz_decoders_arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        check_decoded(parse_toml(&text));
        check_decoded(parse_json(&text));
    }

    #[test]
    fn fuzz_decoders_mission_like_text_never_panic(t in mission_text(false), j in mission_text(true)) {
        check_decoded(parse_toml(&t));
        check_decoded(parse_json(&j));
        check_decoded(parse_json(&t));
        check_decoded(parse_toml(&j));
    }
}
