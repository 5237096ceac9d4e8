//! The real shared library, loaded as a master loads it, with a logger callback that
//! records every log line by instance name: the harness of the C-boundary tests.

use std::ffi::CString;
use std::sync::OnceLock;

use fmi_sys::fmi2 as sys;
use rov_fmu::fmi::variables::ModelInfo;
use rov_fmu::fmi::Model;
use rov_fmu::models::RovPlant;

// Re-exported for the tests that read the log lines; not every test binary does.
#[allow(unused_imports)]
pub use super::library::{take_log, RECORDS};

pub const OK: sys::fmi2Status = sys::fmi2Status_fmi2OK;
pub const WARNING: sys::fmi2Status = sys::fmi2Status_fmi2Warning;
pub const DISCARD: sys::fmi2Status = sys::fmi2Status_fmi2Discard;
pub const ERROR: sys::fmi2Status = sys::fmi2Status_fmi2Error;

/// The library under test (see `library::under_test`), built by fmu-build on first use
/// unless it is given, with the log lines of its instances captured by instance name.
pub fn library() -> &'static sys::Fmi2Binding {
    static LIB: OnceLock<sys::Fmi2Binding> = OnceLock::new();
    super::library::capture_log();
    LIB.get_or_init(|| {
        let path = super::library_under_test();
        super::library::load(path).unwrap_or_else(|e| panic!("{e}"))
    })
}

/// Callbacks with fmi-sys's printf-style logger, which forwards to the `log` crate.
pub const CALLBACKS: &sys::fmi2CallbackFunctions = &super::library::LOGGING.0;

/// One instance with a unique name, so that its log lines can be told apart.
pub struct Raw {
    pub lib: &'static sys::Fmi2Binding,
    pub c: sys::fmi2Component,
    pub name: String,
    pub info: &'static ModelInfo,
}

impl Raw {
    /// fmi2Instantiate of the model described by `info`, as a master calls it: the
    /// component, or NULL where the FMU refused.
    pub fn instantiate(info: &ModelInfo, name: &str) -> sys::fmi2Component {
        let cname = CString::new(name).unwrap();
        let guid = CString::new(info.guid.as_str()).unwrap();
        unsafe {
            library().fmi2Instantiate(
                cname.as_ptr(),
                sys::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                CALLBACKS,
                0,
                0,
            )
        }
    }

    /// fmi2Instantiate of `info` as interface `kind` with no logger callback (the benches:
    /// nothing to log, nothing to pay for it); panics where the FMU refuses.
    pub fn instantiate_silent(info: &ModelInfo, kind: sys::fmi2Type) -> sys::fmi2Component {
        let guid = CString::new(info.guid.as_str()).unwrap();
        let c = unsafe {
            library().fmi2Instantiate(
                c"bench".as_ptr(),
                kind,
                guid.as_ptr(),
                std::ptr::null(),
                &super::library::SILENT.0,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{} refused fmi2Instantiate", info.model_name);
        c
    }

    /// A co-simulation instance of the model described by `info`.
    pub fn of(info: &'static ModelInfo, name: &str) -> Self {
        let c = Self::instantiate(info, name);
        assert!(!c.is_null(), "instantiate {}", info.model_name);
        Self { lib: library(), c, name: name.into(), info }
    }

    /// A RovPlant instance.
    pub fn new(name: &str) -> Self {
        Self::of(RovPlant::info(), name)
    }

    /// Set up, initialized, ready for fmi2DoStep at t = 0.
    pub fn initialize(self) -> Self {
        unsafe {
            assert_eq!(self.lib.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(self.lib.fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(self.lib.fmi2ExitInitializationMode(self.c), OK);
        }
        self
    }

    /// An initialized RovPlant instance.
    pub fn initialized(name: &str) -> Self {
        Self::new(name).initialize()
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.info.by_name(name).unwrap_or_else(|| panic!("{} has no {name}", self.info.model_name))
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut v = [f64::NAN];
        let vr = self.vr(name);
        assert_eq!(unsafe { self.lib.fmi2GetReal(self.c, &vr, 1, v.as_mut_ptr()) }, OK);
        v[0]
    }

    pub fn set(&self, name: &str, value: f64) -> sys::fmi2Status {
        unsafe { self.lib.fmi2SetReal(self.c, &self.vr(name), 1, &value) }
    }

    pub fn step(&self, t: f64, h: f64) -> sys::fmi2Status {
        unsafe { self.lib.fmi2DoStep(self.c, t, h, 1) }
    }

    /// The log lines of this instance since the last call, emptied.
    pub fn take_log(&self) -> Vec<String> {
        take_log(&self.name)
    }

    /// Asserts one bad call: its status and a log line that mentions `reason`.
    pub fn expect(&self, status: sys::fmi2Status, expected: sys::fmi2Status, reason: &str) {
        assert_eq!(status, expected, "status for: {reason}");
        let log = self.take_log();
        assert!(log.iter().any(|m| m.contains(reason)), "no log line containing {reason:?} in {log:?}");
    }
}

impl Drop for Raw {
    fn drop(&mut self) {
        unsafe { self.lib.fmi2FreeInstance(self.c) };
    }
}
