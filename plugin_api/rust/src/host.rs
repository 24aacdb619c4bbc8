//! The host's services (`rl_host_t`), valid until the instance is destroyed.

use crate::ffi;
use std::ffi::{CStr, CString};
use std::os::raw::c_void;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogLevel {
    Debug,
    Info,
    Warning,
    Error,
}

/// A handle on the host; cheap to copy. An instance may keep it: the host
/// keeps `rl_host_t` alive until the instance is destroyed.
#[derive(Clone, Copy, Debug)]
pub struct Host {
    raw: *const ffi::rl_host_t,
}

// Calls on one instance never overlap, and the host's services are meant to
// be called from the thread that drives the instance.
unsafe impl Send for Host {}

impl Host {
    /// # Safety
    /// `raw` is NULL or a valid `rl_host_t` for the life of the instance.
    pub unsafe fn from_raw(raw: *const ffi::rl_host_t) -> Host {
        Host { raw }
    }

    /// A host that offers nothing (for tests).
    pub fn none() -> Host {
        Host { raw: std::ptr::null() }
    }

    pub fn raw(&self) -> *const ffi::rl_host_t {
        self.raw
    }

    fn text(&self, f: fn(&ffi::rl_host_t) -> *const std::os::raw::c_char) -> String {
        if self.raw.is_null() {
            return String::new();
        }
        let p = f(unsafe { &*self.raw });
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    }

    /// The host's name ("rlhost"), or "" if none.
    pub fn name(&self) -> String {
        self.text(|h| h.name)
    }
    pub fn version(&self) -> String {
        self.text(|h| h.version)
    }

    /// Writes a line to the host's log (an interior NUL ends the message).
    pub fn log(&self, level: LogLevel, message: &str) {
        if self.raw.is_null() {
            return;
        }
        if let Some(log) = unsafe { (*self.raw).log } {
            let level = match level {
                LogLevel::Debug => ffi::RL_LOG_DEBUG,
                LogLevel::Info => ffi::RL_LOG_INFO,
                LogLevel::Warning => ffi::RL_LOG_WARNING,
                LogLevel::Error => ffi::RL_LOG_ERROR,
            };
            let end = message.find('\0').unwrap_or(message.len());
            let c = CString::new(&message[..end]).unwrap_or_default();
            unsafe { log(self.raw, level, c.as_ptr()) }
        }
    }

    /// The host extension with this id (`ffi::RL_HOST_EXT_*`, with its NUL),
    /// or NULL.
    pub fn extension(&self, id: &[u8]) -> *const c_void {
        if self.raw.is_null() || id.last() != Some(&0) {
            return std::ptr::null();
        }
        match unsafe { (*self.raw).get_extension } {
            Some(get) => unsafe { get(self.raw, id.as_ptr() as *const _) },
            None => std::ptr::null(),
        }
    }
}
