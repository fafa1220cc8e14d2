//! Errors of the exact algebra.

use crate::Var;
use std::fmt;

/// An operation of [`crate::Poly`] that has no polynomial result.
#[derive(Debug, Clone, PartialEq)]
pub enum AlgebraError {
    /// [`crate::Poly::integrate`] met a term in `var^-1`, whose antiderivative is a logarithm.
    LogarithmicIntegral {
        /// Variable of integration.
        var: Var,
    },
    /// [`crate::Poly::subst`] would have to invert a polynomial that is not a single monomial
    /// (the variable appears with a negative exponent).
    NonMonomialInverse {
        /// Variable being substituted.
        var: Var,
        /// Most negative exponent of `var` in the polynomial.
        exponent: i32,
        /// Number of terms of the replacement.
        terms: usize,
    },
    /// [`crate::Poly::powi`] with a negative exponent of a polynomial that is not a single
    /// monomial (zero included).
    NotInvertible {
        /// The requested exponent.
        exponent: i32,
        /// Number of terms of the polynomial.
        terms: usize,
    },
    /// Division by zero: a zero polynomial raised to a negative power, or an evaluation of a
    /// negative power at zero.
    DivisionByZero {
        /// Variable whose negative power met zero.
        var: Var,
    },
}

impl fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AlgebraError::LogarithmicIntegral { var } => write!(
                f,
                "cannot integrate a term in variable #{}^-1: the antiderivative is a logarithm",
                var.0
            ),
            AlgebraError::NonMonomialInverse { var, exponent, terms } => write!(
                f,
                "cannot substitute variable #{} (exponent {exponent}) by a polynomial of {terms} terms: \
                 a negative power needs a single-monomial replacement",
                var.0
            ),
            AlgebraError::NotInvertible { exponent, terms } => write!(
                f,
                "cannot raise a polynomial of {terms} terms to the power {exponent}: \
                 only a single monomial has a polynomial inverse"
            ),
            AlgebraError::DivisionByZero { var } => {
                write!(f, "division by zero: negative power of variable #{} at zero", var.0)
            }
        }
    }
}

impl std::error::Error for AlgebraError {}
