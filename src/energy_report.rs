//! The report's §V-C section: minimal-energy planning (39), paper against this planner.

use planner::{
    plan, plan_min_time, unconstrained_energy_optimum, Degrees, EnergyIndex, Mission, Objective,
    PlanError,
};

/// `(title, markdown body)` of the §V-C section: the unconstrained energy optimum, J at the
/// paper's 7.39 s, and the constrained minimal-energy t_f at rho = 0.2 (= the minimal time),
/// each with the paper's figure beside the planner's.
pub fn report_section() -> Result<(String, String), PlanError> {
    let m = Mission::table_i(Degrees::D5_9);
    let o = unconstrained_energy_optimum(&m)?;
    let j = EnergyIndex::new(&m)?;
    let mut m2 = m;
    m2.limits.margin = 0.2;
    let t = plan_min_time(&m2)?;
    m2.objective = Objective::Energy;
    let e = plan(&m2)?;
    let mut body = String::new();
    body.push_str(
        "Table I mission (5/9, hover model (6)), energy index J of (34) from the generated \
         primitive (37)-(38).\n\n",
    );
    body.push_str("| quantity | paper | ours |\n|---|---|---|\n");
    body.push_str(&format!(
        "| unconstrained minimal-energy t_f | 5.96 s | {:.4} s |\n",
        o.tf
    ));
    body.push_str(&format!("| J there | 10.24 | {:.4} |\n", o.energy));
    body.push_str(&format!("| J(7.39 s) | 11.38 | {:.4} |\n", j.at(7.39)));
    body.push_str(&format!(
        "| constrained minimal-energy t_f (39), rho = 0.2 | 7.39 s | {:.4} s (J = {:.4}) |\n",
        e.tf, e.energy
    ));
    body.push_str(&format!(
        "| minimal time (29), rho = 0.2 | 7.39 s | {:.4} s |\n\n",
        t.tf
    ));
    body.push_str(&format!("{o}.\n\n"));
    body.push_str(
        "The constrained energy optimum equals the minimal time, as in the paper: J increases \
         with t_f beyond its unconstrained minimum, which lies below the minimal time. The \
         paper's 7.39 s holds only without rotor 2's upper bound (paper-numbers.md).\n",
    );
    Ok(("§V-C Minimal-energy trajectory planning".to_string(), body))
}

#[cfg(test)]
mod tests {
    #[test]
    fn section_holds_the_papers_figures() {
        let (title, body) = super::report_section().unwrap();
        assert!(title.contains("V-C"));
        for s in ["5.9637", "10.2393", "11.3833", "7.7872"] {
            assert!(body.contains(s), "{s} missing in\n{body}");
        }
    }
}
