//! An environment's state extension through the C entry: the adapter saves
//! its phase ahead of the plugin's state and restores it only once the
//! plugin's state has loaded.
use rlplugin::ffi::*;
use rlplugin::*;
use std::ffi::CStr;
use std::os::raw::{c_char, c_void};
use std::ptr;

struct Counter {
    steps: u64,
}

impl Env for Counter {
    fn create(_: &Params, _: Host) -> Result<Self> {
        Ok(Counter { steps: 0 })
    }
    fn observation_space(&self) -> Space {
        Space::Discrete(3)
    }
    fn action_space(&self) -> Space {
        Space::Discrete(2)
    }
    fn reset(&mut self, _seed: u64, observation: &mut [f64]) -> Result<()> {
        self.steps = 0;
        observation[0] = 0.0;
        Ok(())
    }
    fn step(&mut self, _action: &[f64], observation: &mut [f64]) -> Result<StepResult> {
        self.steps += 1;
        observation[0] = (self.steps % 3) as f64;
        Ok(StepResult { reward: 1.0, terminated: false, truncated: false })
    }
    fn as_checkpoint(&mut self) -> Option<&mut dyn Checkpoint> {
        Some(self)
    }
}

impl Checkpoint for Counter {
    fn save(&self, out: &mut Writer) -> Result<()> {
        out.u64(self.steps)
    }
    fn load(&mut self, input: &mut Reader) -> Result<()> {
        self.steps = input.u64()?;
        Ok(())
    }
}

rlplugin::export! {
    env Counter { id: "counter", name: "Counter", version: "0.1.0", description: "Counts its steps." },
}

unsafe extern "C" fn write_vec(stream: *const rl_ostream_t, buffer: *const c_void, size: u64) -> i64 {
    let out = &mut *((*stream).ctx as *mut Vec<u8>);
    out.extend_from_slice(std::slice::from_raw_parts(buffer as *const u8, size as usize));
    size as i64
}

/// `ctx` is a `(&[u8], usize)`: the bytes and how many were read.
unsafe extern "C" fn read_slice(stream: *const rl_istream_t, buffer: *mut c_void, size: u64) -> i64 {
    let (bytes, at) = &mut *((*stream).ctx as *mut (&[u8], usize));
    let n = (bytes.len() - *at).min(size as usize);
    ptr::copy_nonoverlapping(bytes[*at..].as_ptr(), buffer as *mut u8, n);
    *at += n;
    n as i64
}

fn message(e: &rl_error_t) -> String {
    unsafe { CStr::from_ptr(e.message.as_ptr()) }.to_str().unwrap().to_string()
}

struct Instance {
    env: *mut rl_env_t,
    state: &'static rl_env_state_t,
    err: Box<rl_error_t>,
}

impl Instance {
    fn new() -> Instance {
        let get = rl_plugin_entry.get_factory.unwrap();
        let f = unsafe { &*(get(b"rl.plugin_factory.v1\0".as_ptr() as *const c_char) as *const rl_plugin_factory_t) };
        let mut err = Box::new(rl_error_t { message: [0; RL_ERROR_MESSAGE_CAPACITY] });
        let params = rl_params_t { items: ptr::null(), count: 0 };
        let mut env = ptr::null_mut();
        let id = b"counter\0".as_ptr() as *const c_char;
        let s = unsafe { f.create_env.unwrap()(f, id, &params, ptr::null(), &mut env, &mut *err) };
        assert_eq!(s, RL_STATUS_OK, "{}", message(&err));
        let e = unsafe { &*env };
        let state = unsafe { e.get_extension.unwrap()(env, RL_EXT_ENV_STATE.as_ptr() as *const c_char) };
        assert!(!state.is_null(), "the state extension is offered");
        let discrete = unsafe { e.get_extension.unwrap()(env, RL_EXT_ENV_DISCRETE.as_ptr() as *const c_char) };
        assert!(discrete.is_null(), "no discrete calls without as_discrete");
        Instance { env, state: unsafe { &*(state as *const rl_env_state_t) }, err }
    }
    fn reset(&mut self) -> rl_status_t {
        let mut obs = [0.0];
        unsafe { (*self.env).reset.unwrap()(self.env, 1, obs.as_mut_ptr(), 1, &mut *self.err) }
    }
    fn step(&mut self) -> (rl_status_t, f64) {
        let (action, mut obs) = ([1.0], [0.0]);
        let mut result = rl_step_result_t { reward: 0.0, terminated: 0, truncated: 0, reserved: [0; 6] };
        let step = unsafe { (*self.env).step.unwrap() };
        let s = unsafe { step(self.env, action.as_ptr(), 1, obs.as_mut_ptr(), 1, &mut result, &mut *self.err) };
        (s, obs[0])
    }
    fn save(&mut self) -> Vec<u8> {
        let mut bytes = Vec::new();
        let out = rl_ostream_t { ctx: &mut bytes as *mut Vec<u8> as *mut c_void, write: Some(write_vec) };
        let s = unsafe { self.state.save.unwrap()(self.env, &out, &mut *self.err) };
        assert_eq!(s, RL_STATUS_OK, "{}", message(&self.err));
        bytes
    }
    fn load(&mut self, bytes: &[u8]) -> rl_status_t {
        let mut ctx = (bytes, 0usize);
        let input = rl_istream_t { ctx: &mut ctx as *mut (&[u8], usize) as *mut c_void, read: Some(read_slice) };
        unsafe { self.state.load.unwrap()(self.env, &input, &mut *self.err) }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { (*self.env).destroy.unwrap()(self.env) };
    }
}

#[test]
fn the_phase_goes_first_and_is_restored_after_the_plugin_state() {
    let mut a = Instance::new();
    // Created: byte 0, then the plugin's counter.
    assert_eq!(a.save(), [0, 0, 0, 0, 0, 0, 0, 0, 0]);
    assert_eq!(a.reset(), RL_STATUS_OK);
    assert_eq!(a.step(), (RL_STATUS_OK, 1.0));
    let saved = a.save();
    assert_eq!(saved, [1, 1, 0, 0, 0, 0, 0, 0, 0], "Running, one step");

    // A fresh instance resumes mid-episode, without a reset.
    let mut b = Instance::new();
    assert_eq!(b.step().0, RL_STATUS_CALL_ORDER, "step before reset");
    assert_eq!(b.load(&saved), RL_STATUS_OK, "{}", message(&b.err));
    assert_eq!(b.step(), (RL_STATUS_OK, 2.0));

    // A corrupt phase, or a plugin state cut short, leaves the phase alone.
    let mut c = Instance::new();
    let mut corrupt = saved.clone();
    corrupt[0] = 7;
    assert_eq!(c.load(&corrupt), RL_STATUS_IO);
    assert_eq!(message(&c.err), "checkpoint: corrupt environment phase");
    assert_eq!(c.load(&saved[..5]), RL_STATUS_IO);
    assert!(message(&c.err).contains("ended early"), "{}", message(&c.err));
    assert_eq!(c.step().0, RL_STATUS_CALL_ORDER, "still before reset");
    assert_eq!(message(&c.err), "step before reset");
}
