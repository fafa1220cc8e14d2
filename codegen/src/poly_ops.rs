//! Ring operations on [`Poly`]: `+`, `-`, `*`, unary `-` for owned and borrowed operands, the
//! compound assignments, and `Sum` / `Product`.

use crate::poly::{mono_mul, Mono, Poly};
use crate::rational::Q;
use num_traits::Zero;
use std::collections::BTreeMap;
use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// Merge two sorted term lists, combining `a + sign * b`.
fn merge(a: &Poly, b: &Poly, negate_b: bool) -> Poly {
    let (x, y) = (&a.terms, &b.terms);
    let mut out: Vec<(Mono, Q)> = Vec::with_capacity(x.len() + y.len());
    let (mut i, mut j) = (0, 0);
    let fb = |c: &Q| if negate_b { -c } else { c.clone() };
    while i < x.len() && j < y.len() {
        match x[i].0.cmp(&y[j].0) {
            std::cmp::Ordering::Less => {
                out.push(x[i].clone());
                i += 1;
            }
            std::cmp::Ordering::Greater => {
                out.push((y[j].0.clone(), fb(&y[j].1)));
                j += 1;
            }
            std::cmp::Ordering::Equal => {
                let c = if negate_b {
                    &x[i].1 - &y[j].1
                } else {
                    &x[i].1 + &y[j].1
                };
                if !c.is_zero() {
                    out.push((x[i].0.clone(), c));
                }
                i += 1;
                j += 1;
            }
        }
    }
    out.extend(x[i..].iter().cloned());
    out.extend(y[j..].iter().map(|(m, c)| (m.clone(), fb(c))));
    Poly { terms: out }
}

fn product(a: &Poly, b: &Poly) -> Poly {
    if a.is_zero() || b.is_zero() {
        return Poly::zero();
    }
    let mut map: BTreeMap<Mono, Q> = BTreeMap::new();
    for (ma, ca) in &a.terms {
        for (mb, cb) in &b.terms {
            let m = mono_mul(ma, mb);
            let c = ca * cb;
            match map.get_mut(&m) {
                Some(slot) => *slot += c,
                None => {
                    map.insert(m, c);
                }
            }
        }
    }
    Poly::from_map(map)
}

macro_rules! binop {
    ($Trait:ident, $method:ident, $f:expr) => {
        impl $Trait<&Poly> for &Poly {
            type Output = Poly;
            fn $method(self, rhs: &Poly) -> Poly {
                $f(self, rhs)
            }
        }
        impl $Trait<Poly> for &Poly {
            type Output = Poly;
            fn $method(self, rhs: Poly) -> Poly {
                $f(self, &rhs)
            }
        }
        impl $Trait<&Poly> for Poly {
            type Output = Poly;
            fn $method(self, rhs: &Poly) -> Poly {
                $f(&self, rhs)
            }
        }
        impl $Trait<Poly> for Poly {
            type Output = Poly;
            fn $method(self, rhs: Poly) -> Poly {
                $f(&self, &rhs)
            }
        }
    };
}

binop!(Add, add, |a: &Poly, b: &Poly| merge(a, b, false));
binop!(Sub, sub, |a: &Poly, b: &Poly| merge(a, b, true));
binop!(Mul, mul, product);

macro_rules! assignop {
    ($Trait:ident, $method:ident, $op:tt) => {
        impl $Trait<&Poly> for Poly {
            fn $method(&mut self, rhs: &Poly) {
                *self = &*self $op rhs;
            }
        }
        impl $Trait<Poly> for Poly {
            fn $method(&mut self, rhs: Poly) {
                *self = &*self $op &rhs;
            }
        }
    };
}

assignop!(AddAssign, add_assign, +);
assignop!(SubAssign, sub_assign, -);
assignop!(MulAssign, mul_assign, *);

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        Poly {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), -c)).collect(),
        }
    }
}

impl Neg for Poly {
    type Output = Poly;
    fn neg(mut self) -> Poly {
        for (_, c) in &mut self.terms {
            *c = -&*c;
        }
        self
    }
}

impl std::iter::Sum for Poly {
    fn sum<I: Iterator<Item = Poly>>(iter: I) -> Poly {
        iter.fold(Poly::zero(), |a, b| a + b)
    }
}

impl<'a> std::iter::Sum<&'a Poly> for Poly {
    fn sum<I: Iterator<Item = &'a Poly>>(iter: I) -> Poly {
        iter.fold(Poly::zero(), |a, b| a + b)
    }
}

impl std::iter::Product for Poly {
    fn product<I: Iterator<Item = Poly>>(iter: I) -> Poly {
        iter.fold(Poly::one(), |a, b| a * b)
    }
}

impl<'a> std::iter::Product<&'a Poly> for Poly {
    fn product<I: Iterator<Item = &'a Poly>>(iter: I) -> Poly {
        iter.fold(Poly::one(), |a, b| a * b)
    }
}
