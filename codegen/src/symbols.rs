//! Symbol table: names of the variables that polynomials are written in.

use std::collections::HashMap;

/// A variable of a polynomial: an index into a [`Symbols`] table.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Var(pub u16);

/// Interned variable names, in order of creation.
///
/// ```
/// use codegen::Symbols;
/// let mut s = Symbols::new();
/// let tau = s.var("tau");
/// assert_eq!(s.var("tau"), tau);
/// assert_eq!(s.name(tau), "tau");
/// assert_eq!(s.len(), 1);
/// ```
#[derive(Clone, Default, Debug)]
pub struct Symbols {
    names: Vec<String>,
    index: HashMap<String, Var>,
}

impl Symbols {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// The variable called `name`, created on first use.
    ///
    /// # Panics
    /// Panics if `name` is not a valid Rust identifier (names end up in generated code and in
    /// [`crate::Poly::display`]) or if more than 65536 variables are created.
    pub fn var(&mut self, name: &str) -> Var {
        if let Some(v) = self.index.get(name) {
            return *v;
        }
        assert!(
            syn::parse_str::<syn::Ident>(name).is_ok(),
            "codegen::Symbols::var: {name:?} is not a Rust identifier"
        );
        let id =
            u16::try_from(self.names.len()).expect("codegen::Symbols: more than 65536 variables");
        let v = Var(id);
        self.names.push(name.to_owned());
        self.index.insert(name.to_owned(), v);
        v
    }

    /// The variable called `name`, if it exists.
    pub fn get(&self, name: &str) -> Option<Var> {
        self.index.get(name).copied()
    }

    /// The name of `v`.
    ///
    /// # Panics
    /// Panics if `v` was not created by this table.
    pub fn name(&self, v: Var) -> &str {
        &self.names[usize::from(v.0)]
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// True if no variable was created.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// All variables in order of creation.
    pub fn iter(&self) -> impl Iterator<Item = (Var, &str)> {
        self.names
            .iter()
            .enumerate()
            .map(|(i, n)| (Var(i as u16), n.as_str()))
    }
}
