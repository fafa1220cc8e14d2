//! The report's §V-C section: minimal-energy planning (39), paper against this planner.

use super::{comparison_table, paragraph, Row, Section};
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
    let rows = [
        Row::new(
            "unconstrained minimal-energy t_f (34)",
            Some(5.96),
            Ok(o.tf),
            "s",
        ),
        Row::new("J there", Some(10.24), Ok(o.energy), ""),
        Row::new(
            "J at the paper's t_f = 7.39 s",
            Some(11.38),
            Ok(j.at(7.39)),
            "",
        ),
        Row::new(
            "constrained minimal-energy t_f (39), rho = 0.2",
            Some(7.39),
            Ok(e.tf),
            "s",
        ),
        Row::new("J there", Some(11.38), Ok(e.energy), ""),
        Row::new("minimal time (29), rho = 0.2", Some(7.39), Ok(t.tf), "s"),
    ];
    let mut body = String::from(
        "Table I mission (5/9, hover model (6)); J of (34) from the generated primitive (37)-(38).\n\n",
    );
    body.push_str(&comparison_table(&rows));
    body.push('\n');
    body.push_str(&paragraph(
        &format!(
            "{o}. The constrained energy optimum equals the minimal time, as in the paper: J \
             grows with t_f beyond its unconstrained minimum, which lies below the minimal time. \
             The paper's 7.39 s (and so its J = 11.38) holds only without rotor 2's upper bound \
             (see the planning section)."
        ),
        92,
    ));
    Ok(("Minimal-energy planning (paper §V-C)".to_string(), body))
}

/// The section for the report (an error becomes its body).
pub fn section() -> Section {
    match report_section() {
        Ok((title, body)) => Section::new(title, body),
        Err(e) => Section::new(
            "Minimal-energy planning (paper §V-C)",
            format!("error: {e}\n"),
        ),
    }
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
