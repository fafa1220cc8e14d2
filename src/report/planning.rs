//! The report's first section: the paper's minimal-time planning cases (Table I's t_f,
//! §V-B, §V-D, the hover limit (46) of §V-E) planned by us, and why two of them differ.

use planner::{evaluate_at, plan, Degrees, FlatState, Mission, Model, PlanError};

use super::{comparison_table, paragraph, Row, Section};

/// The paper's t_f of Table I, 5/9, model (6).
const PAPER_TABLE_I_5_9: f64 = 6.67;
/// The paper's t_f of §V-B (5/9, model (6), rho = 0.2).
const PAPER_V_B: f64 = 7.39;

/// Table I's mission (rest to rest, (0, 0, 0) -> (20, 30, 4), rho = 0.1) under `degrees`
/// and `model`.
fn table_i(degrees: Degrees, model: Model) -> Mission {
    Mission {
        model,
        ..Mission::table_i(degrees)
    }
}

/// §V-B: Table I's mission, 5/9, model (6), with rho = 0.2.
fn v_b() -> Mission {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.margin = 0.2;
    m
}

/// §V-D: in the xy-plane, F1(t0) = F1(tf) (here 5 m; under model (6) the height does not
/// enter the thrusts), x, y from 0 to (20, 30), rho = 0.1.
pub fn v_d() -> Mission {
    Mission {
        start: FlatState::at_rest(0.0, 0.0, 5.0, 0.0),
        ..Mission::rest_to_rest(FlatState::at_rest(20.0, 30.0, 5.0, 0.0))
    }
}

/// `mission` without rotor 2's upper bound, the reading that reproduces the paper's
/// 6.67 s and 7.39 s.
fn without_rotor_2_upper(mut mission: Mission) -> Mission {
    mission.limits.skip_upper[1] = true;
    mission
}

/// Collects the planner's errors as numbered notes under the table.
struct Notes(Vec<String>);

impl Notes {
    fn tf(&mut self, mission: &Mission, when_failing: &str) -> Result<f64, String> {
        plan(mission)
            .map(|p| p.tf)
            .map_err(|e| self.add(when_failing, &e))
    }

    /// Rotor `rotor`'s (0-based) largest thrust over `[0, tf]` at the given `tf`.
    fn peak(&mut self, mission: &Mission, tf: f64, rotor: usize) -> Result<f64, String> {
        evaluate_at(mission, tf)
            .map(|p| p.extrema[rotor].max)
            .map_err(|e| self.add("pending", &e))
    }

    /// The cell text for a failure; equal messages share a note.
    fn add(&mut self, label: &str, e: &dyn core::fmt::Display) -> String {
        let message = e.to_string();
        let number = match self.0.iter().position(|n| *n == message) {
            Some(i) => i + 1,
            None => {
                self.0.push(message);
                self.0.len()
            }
        };
        format!("{label} [{number}]")
    }
}

/// The largest loss of rotor 4 the planner accepts for hover with rho = 0 (46), found by
/// bisection on its `HoverImpossible` verdict: an independent check of `1 - m g/(4 Tmax)`.
fn hover_limit_from_planner() -> Result<f64, String> {
    let refused = |loss: f64| {
        let mut m = Mission::table_i(Degrees::D5_9);
        m.limits.margin = 0.0;
        m.limits.loss[3] = loss;
        matches!(plan(&m), Err(PlanError::HoverImpossible { .. }))
    };
    let (mut ok, mut bad) = (0.0, 0.999);
    if refused(ok) || !refused(bad) {
        return Err("pending (planner)".to_string());
    }
    for _ in 0..60 {
        let mid = 0.5 * (ok + bad);
        if refused(mid) {
            bad = mid;
        } else {
            ok = mid;
        }
    }
    Ok(ok)
}

/// The section: our t_f of each planning case beside the paper's, the two discrepant cases
/// without rotor 2's upper bound, and the rotor peaks at the paper's t_f.
pub fn planning_section() -> Section {
    let mut notes = Notes(Vec::new());
    let mut body = String::new();

    let d37 = Degrees::D3_7;
    let d59 = Degrees::D5_9;
    let rows = [
        Row::new(
            "Table I, 3/7, model (6), rho = 0.1",
            Some(7.52),
            notes.tf(&table_i(d37, Model::Hover), "no plan"),
            "s",
        ),
        Row::new(
            "Table I, 5/9, model (6), rho = 0.1",
            Some(PAPER_TABLE_I_5_9),
            notes.tf(&table_i(d59, Model::Hover), "no plan"),
            "s",
        ),
        Row::new(
            "Table I, 3/7, model (5), rho = 0.1",
            Some(7.44),
            notes.tf(&table_i(d37, Model::SmallAngle), "pending"),
            "s",
        ),
        Row::new(
            "Table I, 5/9, model (5), rho = 0.1",
            Some(6.88),
            notes.tf(&table_i(d59, Model::SmallAngle), "pending"),
            "s",
        ),
        Row::new(
            "V-B, 5/9, model (6), rho = 0.2",
            Some(PAPER_V_B),
            notes.tf(&v_b(), "no plan"),
            "s",
        ),
        Row::new(
            "V-D, xy-plane, 5/9, model (6), goal (20, 30)",
            Some(6.81),
            notes.tf(&v_d(), "no plan"),
            "s",
        ),
        Row::new(
            "V-E, largest loss keeping hover (46), planner",
            Some(0.3875),
            hover_limit_from_planner(),
            "",
        ),
        Row::new(
            "V-E, 1 - m g / (4 Tmax) (46)",
            Some(0.3875),
            Ok(planner::Vehicle::default().max_loss()),
            "",
        ),
    ];
    body.push_str(&comparison_table(&rows));
    body.push('\n');

    // The two cases where the paper's t_f is below ours.
    let t59 = table_i(d59, Model::Hover);
    let vb = v_b();
    let skip_59 = notes.tf(&without_rotor_2_upper(t59), "no plan");
    let skip_vb = notes.tf(&without_rotor_2_upper(vb), "no plan");
    let reproduced = [(&skip_59, PAPER_TABLE_I_5_9), (&skip_vb, PAPER_V_B)]
        .iter()
        .all(|(ours, paper)| matches!(ours, Ok(v) if (v - paper).abs() < 0.01));
    let r2_59 = notes.peak(&t59, PAPER_TABLE_I_5_9, 1);
    let r4_59 = notes.peak(&t59, PAPER_TABLE_I_5_9, 3);
    let r2_vb = notes.peak(&vb, PAPER_V_B, 1);
    let r4_vb = notes.peak(&vb, PAPER_V_B, 3);
    let peak = |case: &str, v: &Result<f64, String>| Row::new(case, None, v.clone(), "");
    let skip_rows = [
        Row::new(
            "Table I, 5/9, model (6), rotor 2's upper bound left out",
            Some(PAPER_TABLE_I_5_9),
            skip_59.clone(),
            "s",
        ),
        Row::new(
            "V-B, rho = 0.2, rotor 2's upper bound left out",
            Some(PAPER_V_B),
            skip_vb.clone(),
            "s",
        ),
        peak(
            "Table I 5/9: rotor 2's peak at the paper's 6.67 s (bound 0.9)",
            &r2_59,
        ),
        peak(
            "Table I 5/9: rotor 4's peak at the paper's 6.67 s (bound 0.9)",
            &r4_59,
        ),
        peak(
            "V-B: rotor 2's peak at the paper's 7.39 s (bound 0.8)",
            &r2_vb,
        ),
        peak(
            "V-B: rotor 4's peak at the paper's 7.39 s (bound 0.8)",
            &r4_vb,
        ),
    ];
    body.push_str("The two cases where the paper's t_f is shorter than ours:\n\n");
    body.push_str(&comparison_table(&skip_rows));
    body.push('\n');
    body.push_str(&paragraph(
        &explanation(reproduced, &r2_vb, &r4_vb, &rows),
        88,
    ));

    if !notes.0.is_empty() {
        body.push('\n');
        for (i, n) in notes.0.iter().enumerate() {
            body.push_str(&format!("[{}] {n}\n", i + 1));
        }
    }

    Section::new(
        "Minimal-time planning: Table I t_f, V-B, V-D, V-E hover limit",
        body,
    )
}

/// The paragraph under the second table, from the numbers computed: why the paper's 6.67 s
/// and 7.39 s are shorter than ours, and which other cases agree.
fn explanation(
    reproduced: bool,
    r2_vb: &Result<f64, String>,
    r4_vb: &Result<f64, String>,
    rows: &[Row],
) -> String {
    let mut s = String::from(
        "Why: our t_f keeps all four rotors inside [rho, 1 - delta_i - rho] over the whole \
         trajectory, with the thrust extrema found exactly (not on a grid).",
    );
    s.push_str(if reproduced {
        " The paper's 6.67 s and 7.39 s are reproduced when rotor 2's upper bound is left out."
    } else {
        " Leaving out rotor 2's upper bound should reproduce the paper's 6.67 s and 7.39 s \
         (6.6744 s, 7.3907 s); here it does not (yet): see the table."
    });
    match (r2_vb, r4_vb) {
        (Ok(r2), Ok(r4)) => {
            let bound = 0.8;
            s.push_str(&format!(
                " At the paper's 7.39 s (rho = 0.2) rotor 4 peaks at {r4:.4} against its bound \
                 {bound}{}, while rotor 2 peaks at {r2:.4}, {} 0.8.",
                if (r4 - bound).abs() < 5e-4 {
                    " (the paper's t_f is where rotor 4 touches it)"
                } else {
                    ""
                },
                if *r2 > bound { "above" } else { "not above" }
            ));
        }
        _ => s.push_str(" (Rotor peaks at the paper's t_f: pending, see the notes.)"),
    }
    s.push_str(
        " With z rising, rotors 2 and 4 get the same pitch/roll moment with opposite signs on \
         top of a collective thrust that first rises and then falls, so their peaks differ, \
         and no sign convention of (8)/(23) keeps both under 0.8 at 7.39 s.",
    );
    // Which of the cases that do not depend on rotor 2's bound agree with the paper, which
    // reports t_f truncated to two decimals.
    let others = ["Table I, 3/7, model (6)", "model (5)", "V-D"];
    let (mut agree, mut differ) = (Vec::new(), Vec::new());
    for row in rows
        .iter()
        .filter(|r| others.iter().any(|o| r.case.contains(o)))
    {
        let name = row
            .case
            .split(", rho")
            .next()
            .unwrap_or(&row.case)
            .to_string();
        match (&row.ours, row.paper) {
            (Ok(v), Some(p)) if (v - p).abs() < 0.01 => agree.push(name),
            _ => differ.push(name),
        }
    }
    if !agree.is_empty() {
        s.push_str(&format!(
            " The cases that do not depend on this agree with the paper within 0.01 s: {}.",
            agree.join("; ")
        ));
    }
    if !differ.is_empty() {
        s.push_str(&format!(
            " Not (yet) in agreement or pending: {}.",
            differ.join("; ")
        ));
    }
    s
}
