//! Parameters: the schema a plugin declares (`ParamSpec`, normally written
//! with the `params` list of [`export!`](crate::export)), and the typed view
//! of the values the host hands to `create` (`Params`).

use crate::error::{Error, Result};
use crate::ffi;
use std::ffi::CStr;
use std::os::raw::c_char;

/// One entry of a plugin's parameter schema: an `rl_param_spec_t` that may
/// live in a `static` (its pointers all point to `'static` NUL-terminated
/// literals).
#[repr(transparent)]
#[derive(Clone, Copy)]
pub struct ParamSpec(pub ffi::rl_param_spec_t);

// The pointers inside point to immutable 'static data.
unsafe impl Sync for ParamSpec {}
unsafe impl Send for ParamSpec {}

impl ParamSpec {
    /// A parameter of type `type_` (an `RL_PARAM_*`), with no bounds, no
    /// default and no choices. `name` and `doc` must end with a NUL
    /// (`export!` appends it).
    pub const fn new(type_: ffi::rl_param_type_t, name: &'static str, doc: &'static str) -> ParamSpec {
        ParamSpec(ffi::rl_param_spec_t {
            name: name.as_ptr() as *const c_char,
            type_,
            flags: 0,
            min: 0.0,
            max: 0.0,
            default_value: std::ptr::null(),
            choices: std::ptr::null(),
            doc: doc.as_ptr() as *const c_char,
        })
    }
    /// A TOML value literal, NUL-terminated: `"0.1\0"`, `"\"linear\"\0"`.
    pub const fn default_value(mut self, literal: &'static str) -> ParamSpec {
        self.0.default_value = literal.as_ptr() as *const c_char;
        self
    }
    pub const fn min(mut self, min: f64) -> ParamSpec {
        self.0.min = min;
        self.0.flags |= ffi::RL_PARAM_HAS_MIN;
        self
    }
    pub const fn max(mut self, max: f64) -> ParamSpec {
        self.0.max = max;
        self.0.flags |= ffi::RL_PARAM_HAS_MAX;
        self
    }
    pub const fn required(mut self) -> ParamSpec {
        self.0.flags |= ffi::RL_PARAM_REQUIRED;
        self
    }
    /// NUL-terminated.
    pub const fn doc(mut self, doc: &'static str) -> ParamSpec {
        self.0.doc = doc.as_ptr() as *const c_char;
        self
    }
    /// A NULL-terminated array of NUL-terminated strings.
    pub const fn choices(mut self, choices: &'static [*const c_char]) -> ParamSpec {
        self.0.choices = choices.as_ptr();
        self
    }
}

/// The parameter values handed to `create`, already validated against the
/// schema by the host, with defaults filled in. Borrowed for the create call.
pub struct Params<'a> {
    items: &'a [ffi::rl_param_value_t],
}

fn type_name(t: u32) -> &'static str {
    match t {
        ffi::RL_PARAM_BOOL => "bool",
        ffi::RL_PARAM_INT => "int",
        ffi::RL_PARAM_REAL => "real",
        ffi::RL_PARAM_STRING => "string",
        ffi::RL_PARAM_INT_LIST => "int list",
        ffi::RL_PARAM_REAL_LIST => "real list",
        ffi::RL_PARAM_STRING_LIST => "string list",
        _ => "unknown type",
    }
}

/// # Safety
/// `ptr` is valid for `len` elements, or `len` is 0.
unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> &'a [T] {
    if len == 0 || ptr.is_null() {
        &[]
    } else {
        std::slice::from_raw_parts(ptr, len)
    }
}

unsafe fn string_of(s: &ffi::rl_string_t, what: &str) -> Result<String> {
    let bytes = slice(s.ptr as *const u8, s.len);
    String::from_utf8(bytes.to_vec()).map_err(|_| Error::invalid_argument(format!("{} is not UTF-8", what)))
}

impl<'a> Params<'a> {
    /// # Safety
    /// `raw` is NULL or a valid `rl_params_t` whose data outlives `'a`.
    pub unsafe fn from_raw(raw: *const ffi::rl_params_t) -> Params<'a> {
        if raw.is_null() {
            return Params { items: &[] };
        }
        Params { items: slice((*raw).items, (*raw).count) }
    }

    /// An empty set (for tests).
    pub fn empty() -> Params<'static> {
        Params { items: &[] }
    }

    /// Builds a view over values made in Rust (for tests).
    pub fn from_values(items: &'a [ffi::rl_param_value_t]) -> Params<'a> {
        Params { items }
    }

    fn find(&self, name: &str) -> Option<&'a ffi::rl_param_value_t> {
        self.items.iter().find(|v| !v.name.is_null() && unsafe { CStr::from_ptr(v.name) }.to_bytes() == name.as_bytes())
    }

    /// Whether the host handed this parameter (it has a default, or the
    /// scenario set it).
    pub fn has(&self, name: &str) -> bool {
        self.find(name).is_some()
    }

    fn get(&self, name: &str, t: u32) -> Result<&'a ffi::rl_param_value_t> {
        let v = self
            .find(name)
            .ok_or_else(|| Error::invalid_argument(format!("missing parameter '{}'", name)))?;
        if v.type_ != t {
            return Err(Error::invalid_argument(format!(
                "parameter '{}' has type {}, not {}",
                name,
                type_name(v.type_),
                type_name(t)
            )));
        }
        Ok(v)
    }

    pub fn bool(&self, name: &str) -> Result<bool> {
        Ok(self.get(name, ffi::RL_PARAM_BOOL)?.integer != 0)
    }
    pub fn int(&self, name: &str) -> Result<i64> {
        Ok(self.get(name, ffi::RL_PARAM_INT)?.integer)
    }
    pub fn real(&self, name: &str) -> Result<f64> {
        Ok(self.get(name, ffi::RL_PARAM_REAL)?.real)
    }
    pub fn string(&self, name: &str) -> Result<String> {
        let v = self.get(name, ffi::RL_PARAM_STRING)?;
        unsafe { string_of(&v.string, &format!("parameter '{}'", name)) }
    }
    pub fn ints(&self, name: &str) -> Result<Vec<i64>> {
        let v = self.get(name, ffi::RL_PARAM_INT_LIST)?;
        Ok(unsafe { slice(v.ints, v.count) }.to_vec())
    }
    /// The elements of a real list, row-major if it was given as a matrix.
    pub fn reals(&self, name: &str) -> Result<Vec<f64>> {
        let v = self.get(name, ffi::RL_PARAM_REAL_LIST)?;
        Ok(unsafe { slice(v.reals, v.count) }.to_vec())
    }
    /// Row length of a real list given as a matrix (`[[..], [..]]`); 0 if flat.
    pub fn columns(&self, name: &str) -> Result<usize> {
        Ok(self.get(name, ffi::RL_PARAM_REAL_LIST)?.columns)
    }
    pub fn strings(&self, name: &str) -> Result<Vec<String>> {
        let v = self.get(name, ffi::RL_PARAM_STRING_LIST)?;
        unsafe { slice(v.strings, v.count) }
            .iter()
            .enumerate()
            .map(|(i, s)| unsafe { string_of(s, &format!("element {} of parameter '{}'", i, name)) })
            .collect()
    }

    /// `Some(value)` if present, `None` if absent (e.g. an optional parameter
    /// without default); an error if present with another type.
    pub fn opt_real(&self, name: &str) -> Result<Option<f64>> {
        if self.has(name) {
            self.real(name).map(Some)
        } else {
            Ok(None)
        }
    }
    pub fn opt_int(&self, name: &str) -> Result<Option<i64>> {
        if self.has(name) {
            self.int(name).map(Some)
        } else {
            Ok(None)
        }
    }
    pub fn opt_string(&self, name: &str) -> Result<Option<String>> {
        if self.has(name) {
            self.string(name).map(Some)
        } else {
            Ok(None)
        }
    }
}
