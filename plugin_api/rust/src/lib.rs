//! `rlplugin` — write an rlhost plugin in Rust, with the standard library
//! only.
//!
//! - [`ffi`]: the `#[repr(C)]` mirror of `rl/plugin.h`.
//! - [`Agent`], [`Env`] and their optional capabilities ([`Checkpoint`],
//!   [`TrainingMetrics`], [`DiscreteAgent`], [`DiscreteEnv`]): the safe layer.
//! - [`export!`]: the library's one symbol, `rl_plugin_entry`, with the
//!   descriptors and parameter schemas.
//!
//! Every call from the host goes through an adapter that checks the call
//! order and buffer lengths, catches panics (`catch_unwind`; nothing unwinds
//! into the host) and writes errors into the host's `rl_error_t`.
//!
//! ```ignore
//! use rlplugin::{Agent, Host, Params, Result, Space};
//!
//! struct First;
//! impl Agent for First {
//!     fn create(_: &Params, _: &Space, _: &Space, _: Host, _: u64) -> Result<Self> { Ok(First) }
//!     fn act(&mut self, _: &[f64], _: bool, action: &mut [f64]) -> Result<()> {
//!         action.iter_mut().for_each(|a| *a = 0.0);
//!         Ok(())
//!     }
//! }
//! rlplugin::export! {
//!     agent First { id: "first", name: "First", version: "1.0.0",
//!                   description: "Always action 0." },
//! }
//! ```
//!
//! Builds with rustc 1.63 (Debian 12) and later.

pub mod error;
pub mod ffi;
pub mod host;
pub mod params;
pub mod plugin;
pub mod rng;
pub mod space;
pub mod stream;

pub use error::{Error, Result, Status};
pub use host::{Host, LogLevel};
pub use params::{ParamSpec, Params};
pub use plugin::{
    guard, Agent, Checkpoint, Descriptor, DiscreteAgent, DiscreteEnv, DiscreteTransition, Env, EpisodeEnd, Factory,
    Metric, PluginRecord, StepResult, TrainingMetrics, Transition,
};
pub use rng::Rng;
pub use space::{BoxSpace, Space};
pub use stream::{Reader, Writer};

#[doc(hidden)]
pub mod __private {
    pub use crate::plugin::{create_agent, create_env};
}

/// Exports the library's one symbol, `rl_plugin_entry`, with one record per
/// plugin. Call it once, at the crate root of a `cdylib`:
///
/// ```ignore
/// rlplugin::export! {
///     agent QLearning {
///         id: "q_learning_rs",
///         name: "Q-learning (Rust)",
///         version: "1.0.0",
///         description: "Tabular Q-learning with an epsilon-greedy policy.",
///         params: [
///             real "gamma" { default 0.99, min 0.0, max 1.0, doc "Discount factor." },
///             string "schedule" { default "constant", choices ["constant", "exponential"],
///                                 doc "How epsilon decays." },
///             int_list "hidden" { default [64, 64], doc "Layer sizes." },
///             real "decay" { min 0.0, max 1.0, doc "Optional: no default, may be absent." },
///             int "size" { required, doc "The scenario must set it." },
///         ],
///     },
///     env MyEnv { id: "my_env", name: "Mine", version: "0.1.0", description: "..." },
/// }
/// ```
///
/// Parameter types: `bool`, `int`, `real`, `string`, `int_list`, `real_list`,
/// `string_list`. Clauses, in any order: `default V` (written as in the
/// scenario file: `0.5`, `true`, `"linear"`, `[1, 2]`, `[[1.0, 0.0]]`),
/// `default_toml "LITERAL"` (the TOML text itself, e.g. for negative list
/// elements), `min X`, `max X`, `required`, `choices ["a", "b"]` and `doc
/// "One sentence."` (needed).
#[macro_export]
macro_rules! export {
    ($(
        $kind:ident $ty:ty {
            id: $id:literal,
            name: $name:literal,
            version: $version:literal,
            description: $description:literal
            $(, params: [ $( $ptype:ident $pname:literal { $($pbody:tt)* } ),* $(,)? ] )?
            $(,)?
        }
    ),+ $(,)?) => {
        #[doc(hidden)]
        static __RLPLUGIN_FACTORY: $crate::Factory = $crate::Factory::new(&[
            $(
                $crate::__rl_record!($kind, $ty, &$crate::Descriptor::new(
                    $crate::__rl_kind!($kind),
                    concat!($id, "\0"),
                    concat!($name, "\0"),
                    concat!($version, "\0"),
                    concat!($description, "\0"),
                    {
                        const PARAMS: &[$crate::ParamSpec] = &[
                            $($( $crate::__rl_param!($ptype $pname { $($pbody)* }), )*)?
                        ];
                        PARAMS
                    },
                ))
            ),+
        ]);

        #[doc(hidden)]
        unsafe extern "C" fn __rlplugin_get_factory(
            factory_id: *const ::std::os::raw::c_char,
        ) -> *const ::std::os::raw::c_void {
            __RLPLUGIN_FACTORY.get(factory_id)
        }

        /// The library's one exported symbol.
        #[no_mangle]
        #[allow(non_upper_case_globals)]
        pub static rl_plugin_entry: $crate::ffi::rl_plugin_entry_t = $crate::ffi::rl_plugin_entry_t {
            abi_version: $crate::ffi::RL_ABI_VERSION_INIT,
            get_factory: Some(__rlplugin_get_factory),
        };
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __rl_kind {
    (agent) => {
        $crate::ffi::RL_PLUGIN_AGENT
    };
    (env) => {
        $crate::ffi::RL_PLUGIN_ENVIRONMENT
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __rl_record {
    (agent, $ty:ty, $descriptor:expr) => {
        $crate::PluginRecord {
            descriptor: $descriptor,
            create_env: None,
            create_agent: Some($crate::__private::create_agent::<$ty>),
        }
    };
    (env, $ty:ty, $descriptor:expr) => {
        $crate::PluginRecord {
            descriptor: $descriptor,
            create_env: Some($crate::__private::create_env::<$ty>),
            create_agent: None,
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __rl_param_type {
    (bool) => {
        $crate::ffi::RL_PARAM_BOOL
    };
    (int) => {
        $crate::ffi::RL_PARAM_INT
    };
    (real) => {
        $crate::ffi::RL_PARAM_REAL
    };
    (string) => {
        $crate::ffi::RL_PARAM_STRING
    };
    (int_list) => {
        $crate::ffi::RL_PARAM_INT_LIST
    };
    (real_list) => {
        $crate::ffi::RL_PARAM_REAL_LIST
    };
    (string_list) => {
        $crate::ffi::RL_PARAM_STRING_LIST
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __rl_param {
    ($ptype:ident $pname:literal { $($body:tt)* }) => {
        $crate::__rl_param!(@ $crate::ParamSpec::new(
            $crate::__rl_param_type!($ptype), concat!($pname, "\0"), "\0") ; $($body)*)
    };
    (@ $s:expr ;) => { $s };
    (@ $s:expr ; default [ $($v:tt)* ] $(, $($rest:tt)*)?) => {
        $crate::__rl_param!(@ $s.default_value(concat!(stringify!([$($v)*]), "\0")) ; $($($rest)*)?)
    };
    (@ $s:expr ; default $v:literal $(, $($rest:tt)*)?) => {
        $crate::__rl_param!(@ $s.default_value(concat!(stringify!($v), "\0")) ; $($($rest)*)?)
    };
    (@ $s:expr ; default_toml $v:literal $(, $($rest:tt)*)?) => {
        $crate::__rl_param!(@ $s.default_value(concat!($v, "\0")) ; $($($rest)*)?)
    };
    (@ $s:expr ; min $v:expr $(, $($rest:tt)*)?) => {
        $crate::__rl_param!(@ $s.min(($v) as f64) ; $($($rest)*)?)
    };
    (@ $s:expr ; max $v:expr $(, $($rest:tt)*)?) => {
        $crate::__rl_param!(@ $s.max(($v) as f64) ; $($($rest)*)?)
    };
    (@ $s:expr ; required $(, $($rest:tt)*)?) => {
        $crate::__rl_param!(@ $s.required() ; $($($rest)*)?)
    };
    (@ $s:expr ; choices [ $($c:literal),* $(,)? ] $(, $($rest:tt)*)?) => {
        $crate::__rl_param!(@ $s.choices({
            const CHOICES: &[*const ::std::os::raw::c_char] = &[
                $( concat!($c, "\0").as_ptr() as *const ::std::os::raw::c_char, )*
                ::std::ptr::null(),
            ];
            CHOICES
        }) ; $($($rest)*)?)
    };
    (@ $s:expr ; doc $v:literal $(, $($rest:tt)*)?) => {
        $crate::__rl_param!(@ $s.doc(concat!($v, "\0")) ; $($($rest)*)?)
    };
}
