//! Drives plugins made with `export!` through their C entry, as the host
//! would: call order, panics at the boundary, error messages, parameters.
use rlplugin::ffi::*;
use rlplugin::*;
use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::ptr;

struct Probe {
    n: u64,
    first: i64,
    label: String,
}

impl Agent for Probe {
    fn create(params: &Params, _obs: &Space, action: &Space, _host: Host, _seed: u64) -> Result<Self> {
        let n = action.n().ok_or_else(|| Error::invalid_argument("probe: discrete actions only"))?;
        Ok(Probe { n, first: params.int("first")?, label: params.string("label")? })
    }
    fn act(&mut self, observation: &[f64], _explore: bool, action: &mut [f64]) -> Result<()> {
        match observation[0] as i64 {
            1 => panic!("observation one is forbidden ({})", self.label),
            2 => Err(Error::new(Status::Unsupported, "é".repeat(2000))),
            3 => {
                action[0] = self.n as f64; // outside the space
                Ok(())
            }
            _ => {
                action[0] = (self.first as u64 % self.n) as f64;
                Ok(())
            }
        }
    }
}

struct Line;

impl Env for Line {
    fn create(_: &Params, _: Host) -> Result<Self> {
        Ok(Line)
    }
    fn observation_space(&self) -> Space {
        Space::boxed(&[2], vec![0.0, 0.0], vec![1.0, 1.0]).unwrap()
    }
    fn action_space(&self) -> Space {
        Space::Discrete(2)
    }
    fn reset(&mut self, _seed: u64, observation: &mut [f64]) -> Result<()> {
        observation.copy_from_slice(&[0.0, 1.0]);
        Ok(())
    }
    fn step(&mut self, action: &[f64], observation: &mut [f64]) -> Result<StepResult> {
        observation.copy_from_slice(&[action[0], 0.5]);
        Ok(StepResult { reward: 1.0, terminated: action[0] == 1.0, truncated: false })
    }
    fn episode_metrics(&self, out: &mut Vec<Metric>) {
        out.push(Metric { name: "success", value: 1.0 });
    }
}

rlplugin::export! {
    agent Probe {
        id: "probe",
        name: "Probe",
        version: "0.1.0",
        description: "Misbehaves on request.",
        params: [
            int "first" { default 1, min 0, doc "The action." },
            string "label" { default "a \"quoted\" word", choices ["x", "y"], doc "A label." },
            real_list "weights" { default [[1.0, 2.0], [3.0, 4.0]], doc "A matrix." },
            int_list "negatives" { default_toml "[-1, -2]", doc "Negative elements." },
            real "optional" { min -1.5, max 2, doc "No default." },
            bool "flag" { required, doc "Must be set." },
        ],
    },
    env Line { id: "line", name: "Line", version: "0.1.0", description: "Two steps at most." },
}

fn factory() -> &'static rl_plugin_factory_t {
    let get = rl_plugin_entry.get_factory.unwrap();
    let id = CString::new("rl.plugin_factory.v1").unwrap();
    let f = unsafe { get(id.as_ptr()) } as *const rl_plugin_factory_t;
    assert!(!f.is_null());
    let other = CString::new("rl.plugin_factory.v2").unwrap();
    assert!(unsafe { get(other.as_ptr()) }.is_null());
    unsafe { &*f }
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        return "(null)".into();
    }
    unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
}

fn new_err() -> Box<rl_error_t> {
    Box::new(rl_error_t { message: [0; RL_ERROR_MESSAGE_CAPACITY] })
}

fn message(e: &rl_error_t) -> String {
    unsafe { CStr::from_ptr(e.message.as_ptr()) }.to_str().expect("the message is UTF-8").to_string()
}

fn value(name: &'static [u8], type_: u32) -> rl_param_value_t {
    rl_param_value_t {
        name: name.as_ptr() as *const c_char,
        type_,
        integer: 0,
        real: 0.0,
        string: rl_string_t { ptr: ptr::null(), len: 0 },
        ints: ptr::null(),
        reals: ptr::null(),
        strings: ptr::null(),
        count: 0,
        columns: 0,
    }
}

#[test]
fn descriptors_and_schema() {
    let f = factory();
    assert_eq!(unsafe { f.count.unwrap()(f) }, 2);
    assert!(unsafe { f.descriptor.unwrap()(f, 2) }.is_null());
    let d = unsafe { &*f.descriptor.unwrap()(f, 0) };
    assert_eq!(d.abi_version, RL_ABI_VERSION_INIT);
    assert_eq!(text(d.id), "probe");
    assert_eq!(d.kind, RL_PLUGIN_AGENT);
    let params = unsafe { std::slice::from_raw_parts(d.params, d.param_count) };
    let shown: Vec<String> = params
        .iter()
        .map(|p| {
            let mut choices = Vec::new();
            if !p.choices.is_null() {
                let mut c = p.choices;
                while unsafe { !(*c).is_null() } {
                    choices.push(text(unsafe { *c }));
                    c = unsafe { c.add(1) };
                }
            }
            format!(
                "{} t{} f{} [{}, {}] {} {:?} {}",
                text(p.name),
                p.type_,
                p.flags,
                p.min,
                p.max,
                text(p.default_value),
                choices,
                text(p.doc)
            )
        })
        .collect();
    assert_eq!(
        shown,
        [
            "first t1 f1 [0, 0] 1 [] The action.",
            r#"label t3 f0 [0, 0] "a \"quoted\" word" ["x", "y"] A label."#,
            "weights t5 f0 [0, 0] [[1.0, 2.0], [3.0, 4.0]] [] A matrix.",
            "negatives t4 f0 [0, 0] [-1, -2] [] Negative elements.",
            "optional t2 f3 [-1.5, 2] (null) [] No default.",
            "flag t0 f4 [0, 0] (null) [] Must be set.",
        ]
    );
    let e = unsafe { &*f.descriptor.unwrap()(f, 1) };
    assert_eq!((text(e.id).as_str(), e.kind, e.param_count), ("line", RL_PLUGIN_ENVIRONMENT, 0));
}

fn create_probe(err: &mut rl_error_t) -> (rl_status_t, *mut rl_agent_t) {
    let f = factory();
    let label = "y";
    let mut items = [value(b"first\0", RL_PARAM_INT), value(b"label\0", RL_PARAM_STRING)];
    items[0].integer = 5;
    items[1].string = rl_string_t { ptr: label.as_ptr() as *const c_char, len: label.len() };
    let params = rl_params_t { items: items.as_ptr(), count: items.len() };
    let obs = Space::Discrete(6).to_raw();
    let act = Space::Discrete(3).to_raw();
    let id = CString::new("probe").unwrap();
    let mut out = ptr::null_mut();
    let s = unsafe { f.create_agent.unwrap()(f, id.as_ptr(), &params, &obs, &act, ptr::null(), 7, &mut out, err) };
    (s, out)
}

#[test]
fn agent_call_order_errors_and_panics() {
    let mut err = new_err();
    let (s, agent) = create_probe(&mut err);
    assert_eq!(s, RL_STATUS_OK, "{}", message(&err));
    let a = unsafe { &*agent };
    let mut action = [0.0];
    let act = |obs: f64, action: &mut [f64; 1], err: &mut rl_error_t| unsafe {
        a.act.unwrap()(agent, &obs, 1, 1, action.as_mut_ptr(), 1, err)
    };

    assert_eq!(act(0.0, &mut action, &mut err), RL_STATUS_CALL_ORDER);
    assert_eq!(unsafe { a.end_episode.unwrap()(agent, 0, &mut *err) }, RL_STATUS_CALL_ORDER);
    assert_eq!(unsafe { a.begin_episode.unwrap()(agent, 1, &mut *err) }, RL_STATUS_OK);
    assert_eq!(unsafe { a.begin_episode.unwrap()(agent, 1, &mut *err) }, RL_STATUS_CALL_ORDER);

    // observe before act
    let next = [0.0];
    let t = rl_transition_t {
        action: action.as_ptr(),
        action_length: 1,
        reward: 0.0,
        next_observation: next.as_ptr(),
        observation_length: 1,
        terminated: 0,
        truncated: 0,
        reserved: [0; 6],
    };
    assert_eq!(unsafe { a.observe.unwrap()(agent, &t, &mut *err) }, RL_STATUS_CALL_ORDER);

    assert_eq!(act(0.0, &mut action, &mut err), RL_STATUS_OK);
    assert_eq!(action[0], 2.0); // 5 % 3
    assert_eq!(unsafe { a.observe.unwrap()(agent, &t, &mut *err) }, RL_STATUS_OK);

    // Wrong lengths.
    let two = [0.0, 0.0];
    let s = unsafe { a.act.unwrap()(agent, two.as_ptr(), 2, 1, action.as_mut_ptr(), 1, &mut *err) };
    assert_eq!(s, RL_STATUS_INVALID_ARGUMENT);
    assert_eq!(message(&err), "the observation has 2 elements; the space needs 1");

    // An error message longer than the slot is cut on a character boundary.
    assert_eq!(act(2.0, &mut action, &mut err), RL_STATUS_UNSUPPORTED);
    let m = message(&err);
    assert_eq!(m.len(), 1022, "1023 bytes would split a 2-byte character");
    assert!(m.chars().all(|c| c == 'é'));

    // An action outside the space is the plugin's bug.
    assert_eq!(act(3.0, &mut action, &mut err), RL_STATUS_INTERNAL);
    assert!(message(&err).starts_with("act wrote [3.0], outside discrete(3)"), "{}", message(&err));

    // A panic becomes an internal error with its message, and poisons the instance.
    assert_eq!(act(1.0, &mut action, &mut err), RL_STATUS_INTERNAL);
    assert_eq!(message(&err), "act panicked: observation one is forbidden (y)");
    assert_eq!(act(0.0, &mut action, &mut err), RL_STATUS_INTERNAL);
    assert!(message(&err).contains("an earlier call panicked"), "{}", message(&err));
    assert!(unsafe { a.get_extension.unwrap()(agent, b"rl.agent.state.v1\0".as_ptr() as *const c_char) }.is_null());

    unsafe { a.destroy.unwrap()(agent) };
}

#[test]
fn create_errors() {
    let f = factory();
    let mut err = new_err();
    let mut out = ptr::null_mut();
    let obs = Space::Discrete(6).to_raw();
    let boxed = Space::boxed(&[1], vec![0.0], vec![1.0]).unwrap();
    let act = boxed.to_raw();
    let id = CString::new("probe").unwrap();
    let params = rl_params_t { items: ptr::null(), count: 0 };
    let s = unsafe { f.create_agent.unwrap()(f, id.as_ptr(), &params, &obs, &act, ptr::null(), 1, &mut out, &mut *err) };
    assert_eq!((s, message(&err).as_str()), (RL_STATUS_INVALID_ARGUMENT, "probe: discrete actions only"));
    let act = Space::Discrete(2).to_raw();
    let s = unsafe { f.create_agent.unwrap()(f, id.as_ptr(), &params, &obs, &act, ptr::null(), 1, &mut out, &mut *err) };
    assert_eq!((s, message(&err).as_str()), (RL_STATUS_INVALID_ARGUMENT, "missing parameter 'first'"));
    let line = CString::new("line").unwrap();
    let s = unsafe { f.create_agent.unwrap()(f, line.as_ptr(), &params, &obs, &act, ptr::null(), 1, &mut out, &mut *err) };
    assert_eq!(
        (s, message(&err).as_str()),
        (RL_STATUS_INVALID_ARGUMENT, "plugin 'line' is an environment, not an agent")
    );
    assert!(out.is_null());
}

#[test]
fn env_call_order_and_metrics() {
    let f = factory();
    let mut err = new_err();
    let mut env = ptr::null_mut();
    let id = CString::new("line").unwrap();
    let s = unsafe { f.create_env.unwrap()(f, id.as_ptr(), ptr::null(), ptr::null(), &mut env, &mut *err) };
    assert_eq!(s, RL_STATUS_OK, "{}", message(&err));
    let e = unsafe { &*env };
    let mut space = Space::Discrete(1).to_raw();
    assert_eq!(unsafe { e.observation_space.unwrap()(env, &mut space, &mut *err) }, RL_STATUS_OK);
    assert_eq!((space.kind, space.rank, space.size, space.shape[0]), (RL_SPACE_BOX, 1, 2, 2));
    assert_eq!(unsafe { *space.high.add(1) }, 1.0);

    let mut obs = [9.0, 9.0];
    let mut result = rl_step_result_t::default();
    let step = |a: f64, obs: &mut [f64; 2], result: &mut rl_step_result_t, err: &mut rl_error_t| unsafe {
        e.step.unwrap()(env, &a, 1, obs.as_mut_ptr(), 2, result, err)
    };
    assert_eq!(step(0.0, &mut obs, &mut result, &mut err), RL_STATUS_CALL_ORDER);
    assert_eq!(message(&err), "step before reset");
    assert_eq!(unsafe { e.reset.unwrap()(env, 1, obs.as_mut_ptr(), 2, &mut *err) }, RL_STATUS_OK);
    assert_eq!(obs, [0.0, 1.0]);
    assert_eq!(step(2.0, &mut obs, &mut result, &mut err), RL_STATUS_INVALID_ARGUMENT);
    assert_eq!(step(0.5, &mut obs, &mut result, &mut err), RL_STATUS_INVALID_ARGUMENT);
    assert_eq!(step(0.0, &mut obs, &mut result, &mut err), RL_STATUS_OK);
    assert_eq!((result.reward, result.terminated), (1.0, 0));
    assert_eq!(step(1.0, &mut obs, &mut result, &mut err), RL_STATUS_OK);
    assert_eq!((result.terminated, result.truncated), (1, 0));
    assert_eq!(step(0.0, &mut obs, &mut result, &mut err), RL_STATUS_CALL_ORDER);

    let mut count = 0;
    let s = unsafe { e.episode_metrics.unwrap()(env, ptr::null_mut(), 0, &mut count, &mut *err) };
    assert_eq!((s, count), (RL_STATUS_BUFFER_TOO_SMALL, 1));
    let mut m = [rl_metric_t { name: ptr::null(), value: 0.0 }];
    let s = unsafe { e.episode_metrics.unwrap()(env, m.as_mut_ptr(), 1, &mut count, &mut *err) };
    assert_eq!((s, text(m[0].name).as_str(), m[0].value), (RL_STATUS_OK, "success", 1.0));
    let first_name = m[0].name;
    unsafe { e.episode_metrics.unwrap()(env, m.as_mut_ptr(), 1, &mut count, &mut *err) };
    assert_eq!(m[0].name, first_name, "the same name pointer every call");

    // No extensions.
    assert!(unsafe { e.get_extension.unwrap()(env, b"rl.env.state.v1\0".as_ptr() as *const c_char) }.is_null());
    unsafe { e.destroy.unwrap()(env) };
}

#[test]
fn unknown_status_is_internal() {
    assert_eq!(Status::from_raw(0), Ok(()));
    assert_eq!(Status::from_raw(5), Err(Status::Io));
    assert_eq!(Status::from_raw(7), Err(Status::Internal));
    assert_eq!(Status::from_raw(-1), Err(Status::Internal));
}

#[test]
fn truncation_keeps_characters_whole() {
    assert_eq!(rlplugin::error::truncate_utf8("abc", 4), "abc");
    assert_eq!(rlplugin::error::truncate_utf8("abcd", 4), "abc");
    assert_eq!(rlplugin::error::truncate_utf8("ab€", 4), "ab");
    assert_eq!(rlplugin::error::truncate_utf8("€", 1), "");
}

#[test]
fn rng_is_reproducible_and_uniform() {
    let mut a = Rng::new(42);
    let mut b = Rng::new(42);
    let xs: Vec<u64> = (0..5).map(|_| a.next_u64()).collect();
    assert_eq!(xs, (0..5).map(|_| b.next_u64()).collect::<Vec<_>>());
    assert_ne!(Rng::new(43).next_u64(), xs[0]);
    let mut counts = [0u32; 3];
    for _ in 0..30000 {
        counts[a.below(3) as usize] += 1;
    }
    assert!(counts.iter().all(|c| (9500..10500).contains(c)), "{:?}", counts);
    let u = a.uniform();
    assert!((0.0..1.0).contains(&u));
    let saved = a.state();
    let mut c = Rng::from_state(saved).unwrap();
    assert_eq!(a.next_u64(), c.next_u64());
}

#[test]
fn params_read_typed_values() {
    let ints = [3i64, 4];
    let reals = [1.0, 2.0, 3.0, 4.0];
    let strs = ["ab", "€"];
    let strings: Vec<rl_string_t> =
        strs.iter().map(|s| rl_string_t { ptr: s.as_ptr() as *const c_char, len: s.len() }).collect();
    let mut v = vec![
        value(b"flag\0", RL_PARAM_BOOL),
        value(b"sizes\0", RL_PARAM_INT_LIST),
        value(b"m\0", RL_PARAM_REAL_LIST),
        value(b"names\0", RL_PARAM_STRING_LIST),
        value(b"x\0", RL_PARAM_REAL),
    ];
    v[0].integer = 1;
    v[1].ints = ints.as_ptr();
    v[1].count = 2;
    v[2].reals = reals.as_ptr();
    v[2].count = 4;
    v[2].columns = 2;
    v[3].strings = strings.as_ptr();
    v[3].count = 2;
    v[4].real = 0.25;
    let p = Params::from_values(&v);
    assert!(p.bool("flag").unwrap());
    assert_eq!(p.ints("sizes").unwrap(), vec![3, 4]);
    assert_eq!((p.reals("m").unwrap(), p.columns("m").unwrap()), (reals.to_vec(), 2));
    assert_eq!(p.strings("names").unwrap(), vec!["ab".to_string(), "€".to_string()]);
    assert_eq!(p.opt_real("x").unwrap(), Some(0.25));
    assert_eq!(p.opt_real("absent").unwrap(), None);
    assert_eq!(p.int("x").unwrap_err().message, "parameter 'x' has type real, not int");
}
