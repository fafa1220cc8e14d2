//! `quadplan` / `quadplan report`: the paper report, assembled from each part's section.
//!
//! The sections come from the modules below the command line (the planner's from
//! [`crate::report`], Table I's from [`super::table1`], §V-E's from [`super::simulate`]), so
//! nothing below calls back up here.

use crate::report::{energy_section, planning_section, render, Section};

/// A function that computes a section of the report.
pub type SectionBuilder = fn() -> Section;

/// The sections of the report, in order.
pub const SECTIONS: &[SectionBuilder] = &[
    planning_section,
    energy_section,
    super::table1::table1_section,
    simulation_section,
];

/// §V-E: the closed-loop fault scenario with accommodation and replanning (figures written
/// to a folder the section names).
fn simulation_section() -> Section {
    let (title, body) = super::simulate::report_section();
    Section::new(title, body)
}

/// Every section of [`SECTIONS`], computed.
pub fn sections() -> Vec<Section> {
    SECTIONS.iter().map(|build| build()).collect()
}

/// The whole report: a header, then every section.
pub fn paper_report() -> String {
    let mut s = String::new();
    s.push_str(
        "quadplan: Chamseddine et al., \"Flatness-Based Trajectory Planning/Replanning for a\n\
         Quadrotor UAV\", IEEE TAES 48(4), 2012 -- the paper's numbers beside ours.\n\
         Default vehicle: m = 2 kg, l = 0.2 m, J = (1.25, 1.25, 2.5), C = 1, Tmax = 8 N, g = 9.8.\n\n",
    );
    s.push_str(&render(&sections()));
    s
}
