//! Byte streams for checkpoints: the host's `rl_ostream_t` / `rl_istream_t`
//! behind little-endian readers and writers.

use crate::error::{Error, Result};
use crate::ffi;
use std::os::raw::c_void;

/// Writes to a host-owned output stream.
pub struct Writer<'a> {
    stream: &'a ffi::rl_ostream_t,
}

impl<'a> Writer<'a> {
    /// # Safety
    /// `stream` points to a valid `rl_ostream_t` for `'a`.
    pub unsafe fn from_raw(stream: *const ffi::rl_ostream_t) -> Result<Writer<'a>> {
        if stream.is_null() || (*stream).write.is_none() {
            return Err(Error::invalid_argument("output stream is NULL"));
        }
        Ok(Writer { stream: &*stream })
    }

    pub fn bytes(&mut self, mut data: &[u8]) -> Result<()> {
        let write = self.stream.write.unwrap();
        while !data.is_empty() {
            let n = unsafe { write(self.stream, data.as_ptr() as *const c_void, data.len() as u64) };
            if n <= 0 || n as u64 > data.len() as u64 {
                return Err(Error::io("checkpoint: writing to the stream failed"));
            }
            data = &data[n as usize..];
        }
        Ok(())
    }
    pub fn u8(&mut self, v: u8) -> Result<()> {
        self.bytes(&[v])
    }
    pub fn u32(&mut self, v: u32) -> Result<()> {
        self.bytes(&v.to_le_bytes())
    }
    pub fn u64(&mut self, v: u64) -> Result<()> {
        self.bytes(&v.to_le_bytes())
    }
    pub fn f64(&mut self, v: f64) -> Result<()> {
        self.bytes(&v.to_bits().to_le_bytes())
    }
    /// A length (u64) and the elements.
    pub fn f64s(&mut self, v: &[f64]) -> Result<()> {
        self.u64(v.len() as u64)?;
        v.iter().try_for_each(|x| self.f64(*x))
    }
    /// A length (u64) and the UTF-8 bytes.
    pub fn str(&mut self, v: &str) -> Result<()> {
        self.u64(v.len() as u64)?;
        self.bytes(v.as_bytes())
    }
}

/// Reads from a host-owned input stream.
pub struct Reader<'a> {
    stream: &'a ffi::rl_istream_t,
}

impl<'a> Reader<'a> {
    /// # Safety
    /// `stream` points to a valid `rl_istream_t` for `'a`.
    pub unsafe fn from_raw(stream: *const ffi::rl_istream_t) -> Result<Reader<'a>> {
        if stream.is_null() || (*stream).read.is_none() {
            return Err(Error::invalid_argument("input stream is NULL"));
        }
        Ok(Reader { stream: &*stream })
    }

    /// Fills `out` entirely; the end of the stream before that is an error.
    pub fn bytes(&mut self, out: &mut [u8]) -> Result<()> {
        let read = self.stream.read.unwrap();
        let mut done = 0;
        while done < out.len() {
            let rest = &mut out[done..];
            let n = unsafe { read(self.stream, rest.as_mut_ptr() as *mut c_void, rest.len() as u64) };
            if n < 0 || n as u64 > rest.len() as u64 {
                return Err(Error::io("checkpoint: reading from the stream failed"));
            }
            if n == 0 {
                return Err(Error::io("checkpoint: the stream ended early (truncated checkpoint?)"));
            }
            done += n as usize;
        }
        Ok(())
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N]> {
        let mut b = [0u8; N];
        self.bytes(&mut b)?;
        Ok(b)
    }
    pub fn u8(&mut self) -> Result<u8> {
        Ok(self.array::<1>()?[0])
    }
    pub fn u32(&mut self) -> Result<u32> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn u64(&mut self) -> Result<u64> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    pub fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_bits(u64::from_le_bytes(self.array()?)))
    }
    /// A length written by [`Writer::f64s`], which must equal `expected`.
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<()> {
        let n = self.u64()?;
        if n != out.len() as u64 {
            return Err(Error::invalid_argument(format!(
                "checkpoint: holds {} values where {} are expected",
                n,
                out.len()
            )));
        }
        out.iter_mut().try_for_each(|x| {
            *x = self.f64()?;
            Ok(())
        })
    }
    /// A string written by [`Writer::str`], at most `max` bytes.
    pub fn str(&mut self, max: usize) -> Result<String> {
        let n = self.u64()?;
        if n > max as u64 {
            return Err(Error::invalid_argument("checkpoint: string too long (corrupt?)"));
        }
        let mut b = vec![0u8; n as usize];
        self.bytes(&mut b)?;
        String::from_utf8(b).map_err(|_| Error::invalid_argument("checkpoint: string is not UTF-8"))
    }
}
