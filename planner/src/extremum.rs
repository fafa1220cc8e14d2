//! Closed-form roots and polynomial extrema on [0, 1] (temporary: the templates included
//! directly; the generated file replaces this).
#![allow(missing_docs, dead_code)]
include!("../../planner-gen/src/templates/roots.rs");
include!("../../planner-gen/src/templates/extrema.rs");
