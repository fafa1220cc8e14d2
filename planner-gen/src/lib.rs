//! generated code (placeholder)
