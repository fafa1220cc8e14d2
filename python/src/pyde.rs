//! A serde `Deserializer` over Python values (dict, list, tuple, float, int, str, bool,
//! None; any other mapping, iterable or number): the data-format half of decoding a mission
//! dict, the schema being `quadplan::mission_file::MissionFile`.
//!
//! pythonize's deserializer would do, but probes every dict for `__dataclass_fields__`
//! (a failed attribute lookup, an exception raised and cleared, about a microsecond each):
//! it decoded a random mission in some 12 µs, this one in about one. Type errors read as
//! serde_json's ("invalid type: string \"a\", expected f64").

use std::fmt;

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyMapping, PyString, PyTuple};
use serde::de::{self, DeserializeSeed, IntoDeserializer, Visitor};

/// A decoding error: serde's message, or the Python exception's.
#[derive(Debug)]
pub struct Error(String);

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

impl de::Error for Error {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Error(msg.to_string())
    }
}

impl From<PyErr> for Error {
    fn from(e: PyErr) -> Self {
        Error(e.to_string())
    }
}

/// Deserialize from one Python value.
pub struct PyDe<'a, 'py>(pub &'a Bound<'py, PyAny>);

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string())
}

impl<'de> de::Deserializer<'de> for PyDe<'_, '_> {
    type Error = Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        let obj = self.0;
        if obj.is_none() {
            return visitor.visit_unit();
        }
        if let Ok(b) = obj.cast::<PyBool>() {
            return visitor.visit_bool(b.is_true());
        }
        if let Ok(i) = obj.cast::<PyInt>() {
            if let Ok(v) = i.extract::<i64>() {
                return visitor.visit_i64(v);
            }
            return visitor.visit_f64(i.extract::<f64>()?);
        }
        if let Ok(f) = obj.cast::<PyFloat>() {
            return visitor.visit_f64(f.value());
        }
        if let Ok(s) = obj.cast::<PyString>() {
            return visitor.visit_str(&s.to_cow()?);
        }
        if let Ok(l) = obj.cast::<PyList>() {
            return visitor.visit_seq(Seq::new(l.iter().collect()));
        }
        if let Ok(t) = obj.cast::<PyTuple>() {
            return visitor.visit_seq(Seq::new(t.iter().collect()));
        }
        if let Ok(d) = obj.cast::<PyDict>() {
            return visitor.visit_map(Map::new(d));
        }
        if let Ok(m) = obj.cast::<PyMapping>() {
            let d = PyDict::new(obj.py());
            d.update(m)?;
            return visitor.visit_map(Map::new(&d));
        }
        // numpy arrays, ranges, generators ...
        if let Ok(items) = obj.try_iter() {
            let items = items.collect::<PyResult<Vec<_>>>()?;
            return visitor.visit_seq(Seq::new(items));
        }
        // numpy scalars and other numbers
        if let Ok(v) = obj.extract::<f64>() {
            return visitor.visit_f64(v);
        }
        Err(Error(format!("unexpected type: {}", type_name(obj))))
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        if self.0.is_none() {
            visitor.visit_none()
        } else {
            visitor.visit_some(self)
        }
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        let obj = self.0;
        if let Ok(s) = obj.cast::<PyString>() {
            let s: String = s.to_cow()?.into_owned();
            return visitor.visit_enum(s.into_deserializer());
        }
        if let Ok(d) = obj.cast::<PyDict>() {
            if d.len() == 1 {
                if let Some((k, v)) = d.iter().next() {
                    return visitor.visit_enum(Enum { key: k, value: v });
                }
            }
            return Err(Error(
                "a variant is a string or a dict with one key".to_string(),
            ));
        }
        Err(Error(format!(
            "invalid type: {}, expected a string or a dict with one key",
            type_name(obj)
        )))
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, Error> {
        visitor.visit_newtype_struct(self)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf unit unit_struct seq tuple tuple_struct map struct identifier
        ignored_any
    }
}

/// The items of a list, tuple or iterable.
struct Seq<'py> {
    items: std::vec::IntoIter<Bound<'py, PyAny>>,
}

impl<'py> Seq<'py> {
    fn new(items: Vec<Bound<'py, PyAny>>) -> Self {
        Seq {
            items: items.into_iter(),
        }
    }
}

impl<'de> de::SeqAccess<'de> for Seq<'_> {
    type Error = Error;

    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, Error> {
        match self.items.next() {
            Some(item) => seed.deserialize(PyDe(&item)).map(Some),
            None => Ok(None),
        }
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.items.len())
    }
}

/// The entries of a dict; keys must be strings.
struct Map<'py> {
    entries: std::vec::IntoIter<(Bound<'py, PyAny>, Bound<'py, PyAny>)>,
    value: Option<Bound<'py, PyAny>>,
}

impl<'py> Map<'py> {
    fn new(d: &Bound<'py, PyDict>) -> Self {
        Map {
            entries: d.iter().collect::<Vec<_>>().into_iter(),
            value: None,
        }
    }
}

impl<'de> de::MapAccess<'de> for Map<'_> {
    type Error = Error;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Error> {
        let Some((k, v)) = self.entries.next() else {
            return Ok(None);
        };
        if !k.is_instance_of::<PyString>() {
            return Err(Error(format!(
                "dict keys must be strings, got {} {}",
                type_name(&k),
                k.repr().map_or_else(|_| "?".to_string(), |r| r.to_string())
            )));
        }
        self.value = Some(v);
        seed.deserialize(PyDe(&k)).map(Some)
    }

    fn next_value_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<T::Value, Error> {
        match self.value.take() {
            Some(v) => seed.deserialize(PyDe(&v)),
            None => Err(Error("a value without its key".to_string())),
        }
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.entries.len())
    }
}

/// `{variant: value}`.
struct Enum<'py> {
    key: Bound<'py, PyAny>,
    value: Bound<'py, PyAny>,
}

impl<'de, 'py> de::EnumAccess<'de> for Enum<'py> {
    type Error = Error;
    type Variant = Variant<'py>;

    fn variant_seed<V: DeserializeSeed<'de>>(
        self,
        seed: V,
    ) -> Result<(V::Value, Variant<'py>), Error> {
        let v = seed.deserialize(PyDe(&self.key))?;
        Ok((v, Variant(self.value)))
    }
}

/// The value of `{variant: value}`.
struct Variant<'py>(Bound<'py, PyAny>);

impl<'de> de::VariantAccess<'de> for Variant<'_> {
    type Error = Error;

    fn unit_variant(self) -> Result<(), Error> {
        de::Deserialize::deserialize(PyDe(&self.0))
    }

    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, seed: T) -> Result<T::Value, Error> {
        seed.deserialize(PyDe(&self.0))
    }

    fn tuple_variant<V: Visitor<'de>>(self, _len: usize, visitor: V) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_seq(PyDe(&self.0), visitor)
    }

    fn struct_variant<V: Visitor<'de>>(
        self,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_map(PyDe(&self.0), visitor)
    }
}
