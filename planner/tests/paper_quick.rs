use planner::*;
#[test]
fn quick() {
    for (d, rho, skip, want) in [
        (Degrees::D3_7, 0.1, false, 7.5253),
        (Degrees::D5_9, 0.1, false, 6.9622),
        (Degrees::D5_9, 0.2, false, 7.7872),
        (Degrees::D5_9, 0.1, true, 6.6744),
        (Degrees::D5_9, 0.2, true, 7.3907),
    ] {
        let mut m = Mission::table_i(d);
        m.limits.margin = rho;
        m.limits.skip_upper[1] = skip;
        let p = plan_min_time(&m).unwrap();
        eprintln!(
            "{:?} rho {rho} skip {skip}: {} (want {want}) binding {:?}",
            d, p.tf, p.binding
        );
        assert!((p.tf - want).abs() < 1e-4);
    }
}
