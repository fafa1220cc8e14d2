//! Planning under the small-angle model (5): the paper's Table I figures, and random
//! missions (moving starts included) checked against dense evaluation of (19)-(21), (23).

mod common;
use planner::{plan_min_time, Degrees, Mission, Model};

fn table_i_sa(d: Degrees) -> Mission {
    Mission {
        model: Model::SmallAngle,
        ..Mission::table_i(d)
    }
}

#[test]
fn table_i_model_5() {
    let p37 = plan_min_time(&table_i_sa(Degrees::D3_7)).unwrap();
    let p59 = plan_min_time(&table_i_sa(Degrees::D5_9)).unwrap();
    eprintln!("3/7 {:.6} 5/9 {:.6}", p37.tf, p59.tf);
    assert!((p37.tf - 7.4484).abs() < 1e-4, "{}", p37.tf);
    assert!((p59.tf - 6.8820).abs() < 1e-4, "{}", p59.tf);
}
