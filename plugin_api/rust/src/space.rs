//! Observation and action spaces.

use crate::error::{Error, Result};
use crate::ffi;

/// A box: real vectors of `shape` (row-major) within `[low, high]`.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxSpace {
    pub shape: Vec<u64>,
    pub low: Vec<f64>,
    pub high: Vec<f64>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Space {
    /// The integers `0 .. n`, one element.
    Discrete(u64),
    Box(BoxSpace),
}

impl Space {
    pub fn discrete(n: u64) -> Result<Space> {
        if n == 0 {
            return Err(Error::invalid_argument("a discrete space needs n >= 1"));
        }
        Ok(Space::Discrete(n))
    }

    /// A box; `low` and `high` hold one bound per element (±infinity allowed).
    pub fn boxed(shape: &[u64], low: Vec<f64>, high: Vec<f64>) -> Result<Space> {
        if shape.is_empty() || shape.len() > ffi::RL_SPACE_MAX_RANK {
            return Err(Error::invalid_argument(format!(
                "a box needs 1 to {} dimensions, not {}",
                ffi::RL_SPACE_MAX_RANK,
                shape.len()
            )));
        }
        let size = shape.iter().try_fold(1u64, |a, &d| a.checked_mul(d));
        let size = size.ok_or_else(|| Error::invalid_argument("box size overflows"))?;
        if size == 0 || low.len() as u64 != size || high.len() as u64 != size {
            return Err(Error::invalid_argument(format!(
                "a box of {} elements needs as many bounds (got {} low, {} high)",
                size,
                low.len(),
                high.len()
            )));
        }
        if low.iter().zip(&high).any(|(l, h)| l.is_nan() || h.is_nan() || l > h) {
            return Err(Error::invalid_argument("box bounds must satisfy low <= high, no NaN"));
        }
        Ok(Space::Box(BoxSpace { shape: shape.to_vec(), low, high }))
    }

    /// Elements of a flat value.
    pub fn size(&self) -> usize {
        match self {
            Space::Discrete(_) => 1,
            Space::Box(b) => b.low.len(),
        }
    }

    pub fn is_discrete(&self) -> bool {
        matches!(self, Space::Discrete(_))
    }

    /// `n` of a discrete space.
    pub fn n(&self) -> Option<u64> {
        match self {
            Space::Discrete(n) => Some(*n),
            Space::Box(_) => None,
        }
    }

    /// The index a discrete value holds, if it is one of this space's.
    pub fn index_of(&self, value: &[f64]) -> Option<u64> {
        match self {
            Space::Discrete(_) if self.contains(value) => Some(value[0] as u64),
            _ => None,
        }
    }

    /// Whether `value` lies in the space (a discrete value is an exact
    /// integer index below n).
    pub fn contains(&self, value: &[f64]) -> bool {
        match self {
            Space::Discrete(n) => {
                value.len() == 1 && {
                    let v = value[0];
                    v >= 0.0 && v < *n as f64 && v.floor() == v
                }
            }
            Space::Box(b) => {
                value.len() == b.low.len()
                    && value.iter().zip(b.low.iter().zip(&b.high)).all(|(v, (l, h))| *v >= *l && *v <= *h)
            }
        }
    }

    /// Copies a space the host handed over (borrowed for the call),
    /// validating it.
    ///
    /// # Safety
    /// `raw` points to a valid `rl_space_t` whose bounds (for a box) hold
    /// `size` doubles.
    pub unsafe fn from_raw(raw: *const ffi::rl_space_t) -> Result<Space> {
        if raw.is_null() {
            return Err(Error::invalid_argument("space is NULL"));
        }
        let s = &*raw;
        match s.kind {
            ffi::RL_SPACE_DISCRETE => Space::discrete(s.n),
            ffi::RL_SPACE_BOX => {
                if s.rank == 0 || s.rank as usize > ffi::RL_SPACE_MAX_RANK {
                    return Err(Error::invalid_argument(format!("box of rank {}", s.rank)));
                }
                if s.low.is_null() || s.high.is_null() {
                    return Err(Error::invalid_argument("box without bounds"));
                }
                let shape = &s.shape[..s.rank as usize];
                let size = shape.iter().try_fold(1u64, |a, &d| a.checked_mul(d));
                if size != Some(s.size) || s.size > (isize::MAX as u64) / 8 {
                    return Err(Error::invalid_argument("box size does not match its shape"));
                }
                let n = s.size as usize;
                let low = std::slice::from_raw_parts(s.low, n).to_vec();
                let high = std::slice::from_raw_parts(s.high, n).to_vec();
                Space::boxed(shape, low, high)
            }
            k => Err(Error::unsupported(format!("unknown space kind {}", k))),
        }
    }

    /// The C view; a box's bounds point into `self`, which must outlive it.
    pub fn to_raw(&self) -> ffi::rl_space_t {
        let mut out = ffi::rl_space_t {
            kind: ffi::RL_SPACE_DISCRETE,
            rank: 0,
            n: 0,
            shape: [0; ffi::RL_SPACE_MAX_RANK],
            size: 1,
            low: std::ptr::null(),
            high: std::ptr::null(),
        };
        match self {
            Space::Discrete(n) => out.n = *n,
            Space::Box(b) => {
                out.kind = ffi::RL_SPACE_BOX;
                out.rank = b.shape.len() as u32;
                out.shape[..b.shape.len()].copy_from_slice(&b.shape);
                out.size = b.low.len() as u64;
                out.low = b.low.as_ptr();
                out.high = b.high.as_ptr();
            }
        }
        out
    }
}

impl std::fmt::Display for Space {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Space::Discrete(n) => write!(f, "discrete({})", n),
            Space::Box(b) => write!(f, "box{:?}", b.shape),
        }
    }
}
