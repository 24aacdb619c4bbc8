//! Errors as values inside a plugin, as `rl_status_t` + message at the edge.

use crate::ffi;
use std::fmt;
use std::os::raw::c_char;

/// The failure statuses of `rl_status_t` (success is `Ok`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    InvalidArgument,
    CallOrder,
    Unsupported,
    BufferTooSmall,
    Io,
    Internal,
}

impl Status {
    /// The C value.
    pub fn raw(self) -> ffi::rl_status_t {
        match self {
            Status::InvalidArgument => ffi::RL_STATUS_INVALID_ARGUMENT,
            Status::CallOrder => ffi::RL_STATUS_CALL_ORDER,
            Status::Unsupported => ffi::RL_STATUS_UNSUPPORTED,
            Status::BufferTooSmall => ffi::RL_STATUS_BUFFER_TOO_SMALL,
            Status::Io => ffi::RL_STATUS_IO,
            Status::Internal => ffi::RL_STATUS_INTERNAL,
        }
    }

    /// A status returned by the other side: `Ok` for `RL_STATUS_OK`, and any
    /// value this crate does not know (a newer header, garbage) is `Internal`.
    pub fn from_raw(raw: ffi::rl_status_t) -> std::result::Result<(), Status> {
        match raw {
            ffi::RL_STATUS_OK => Ok(()),
            ffi::RL_STATUS_INVALID_ARGUMENT => Err(Status::InvalidArgument),
            ffi::RL_STATUS_CALL_ORDER => Err(Status::CallOrder),
            ffi::RL_STATUS_UNSUPPORTED => Err(Status::Unsupported),
            ffi::RL_STATUS_BUFFER_TOO_SMALL => Err(Status::BufferTooSmall),
            ffi::RL_STATUS_IO => Err(Status::Io),
            _ => Err(Status::Internal),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Status::InvalidArgument => "invalid argument",
            Status::CallOrder => "call order",
            Status::Unsupported => "unsupported",
            Status::BufferTooSmall => "buffer too small",
            Status::Io => "i/o",
            Status::Internal => "internal",
        }
    }
}

/// A failure: the status the host sees and the message written into its
/// `rl_error_t`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    pub status: Status,
    pub message: String,
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub fn new(status: Status, message: impl Into<String>) -> Error {
        Error { status, message: message.into() }
    }
    pub fn invalid_argument(message: impl Into<String>) -> Error {
        Error::new(Status::InvalidArgument, message)
    }
    pub fn call_order(message: impl Into<String>) -> Error {
        Error::new(Status::CallOrder, message)
    }
    pub fn unsupported(message: impl Into<String>) -> Error {
        Error::new(Status::Unsupported, message)
    }
    pub fn io(message: impl Into<String>) -> Error {
        Error::new(Status::Io, message)
    }
    pub fn internal(message: impl Into<String>) -> Error {
        Error::new(Status::Internal, message)
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({})", self.message, self.status.name())
    }
}

impl std::error::Error for Error {}

/// The longest prefix of `message` that fits in `capacity - 1` bytes and ends
/// on a UTF-8 character boundary.
pub fn truncate_utf8(message: &str, capacity: usize) -> &str {
    let max = capacity.saturating_sub(1);
    if message.len() <= max {
        return message;
    }
    let mut end = max;
    while !message.is_char_boundary(end) {
        end -= 1;
    }
    &message[..end]
}

/// Writes `message` into the host's error slot, NUL-terminated, truncated on
/// a character boundary to fit. An interior NUL ends the message early, as
/// C would read it. A NULL `err` is ignored.
///
/// # Safety
/// `err` is NULL or points to a writable `rl_error_t`.
pub unsafe fn write_error(err: *mut ffi::rl_error_t, message: &str) {
    if err.is_null() {
        return;
    }
    let text = truncate_utf8(message, ffi::RL_ERROR_MESSAGE_CAPACITY);
    let out = std::ptr::addr_of_mut!((*err).message) as *mut c_char;
    std::ptr::copy_nonoverlapping(text.as_ptr() as *const c_char, out, text.len());
    *out.add(text.len()) = 0;
}
