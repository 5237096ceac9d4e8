//! The master's side of the FMU shared library, in one place: where cargo puts the library,
//! loading it as a master does, the callback functions handed to fmi2Instantiate, and a
//! capture of the log lines the FMUs send through the logger callback, by instance name.
//!
//! Used by the integration tests (`tests/common`), and included by path by the lifecycle
//! example, the benchmark and the fuzz target:
//!
//!     #[path = "../tests/common/library.rs"]
//!     mod library;
//!
//! It needs only `fmi-sys` and `log`, which all of them depend on.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, Once};

use fmi_sys::fmi2 as sys;

/// The file name of the library on this platform: `librov_fmu.so`, `librov_fmu.dylib` or
/// `rov_fmu.dll`.
pub fn file_name() -> String {
    format!("{}rov_fmu{}", std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX)
}

/// The release build of the library under the crate root `root` (the rov-fmu package's
/// `CARGO_MANIFEST_DIR`): `target/release/librov_fmu.so` on Linux.
pub fn release_path(root: &Path) -> PathBuf {
    root.join("target").join("release").join(file_name())
}

/// The variable naming the library the C-boundary tests load instead of the release build:
/// the binary that goes into the FMUs of another platform, run under wine or qemu-user
/// (scripts/platforms.sh).
pub const LIBRARY_VARIABLE: &str = "ROV_FMU_LIBRARY";

/// The library under test: `$ROV_FMU_LIBRARY` if set, else [`release_path`].
pub fn under_test(root: &Path) -> PathBuf {
    std::env::var_os(LIBRARY_VARIABLE).map(PathBuf::from).unwrap_or_else(|| release_path(root))
}

/// Loads the library at `path` as a master does: by its exported `fmi2*` symbols.
pub fn load(path: impl AsRef<Path>) -> Result<sys::Fmi2Binding, String> {
    let path = path.as_ref();
    // SAFETY: the library is this project's FMU binary, whose initialisers are harmless.
    unsafe { sys::Fmi2Binding::new(path) }.map_err(|e| format!("load {}: {e}", path.display()))
}

/// Callback functions as fmi2Instantiate takes them; read-only, with a null environment.
pub struct Callbacks(pub sys::fmi2CallbackFunctions);
// SAFETY: never written, and the environment pointer is null.
unsafe impl Sync for Callbacks {}

/// With fmi-sys's printf-style logger, which forwards each line to the `log` crate with
/// the instance name as its target (see [`capture_log`]).
pub static LOGGING: Callbacks = Callbacks(sys::fmi2CallbackFunctions {
    logger: Some(sys::logger::callback_logger_handler),
    allocateMemory: None,
    freeMemory: None,
    stepFinished: None,
    componentEnvironment: std::ptr::null_mut(),
});

/// Without a logger: the FMU has no one to tell.
pub static SILENT: Callbacks = Callbacks(sys::fmi2CallbackFunctions {
    logger: None,
    allocateMemory: None,
    freeMemory: None,
    stepFinished: None,
    componentEnvironment: std::ptr::null_mut(),
});

/// Log records routed from the FMU's logger callback: (instance name, message).
pub static RECORDS: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());
/// Every log line since the capture started, taken or not.
static LINES: AtomicUsize = AtomicUsize::new(0);

struct Capture;
impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        LINES.fetch_add(1, Ordering::Relaxed);
        records().push((record.target().to_string(), record.args().to_string()));
    }
    fn flush(&self) {}
}

fn records() -> std::sync::MutexGuard<'static, Vec<(String, String)>> {
    // A failed assertion elsewhere must not hide the log lines from the other tests.
    RECORDS.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Routes the `log` crate, and so the lines of [`LOGGING`], into [`RECORDS`]; once per
/// process, later calls do nothing.
pub fn capture_log() {
    static LOGGER: Once = Once::new();
    LOGGER.call_once(|| {
        log::set_boxed_logger(Box::new(Capture)).expect("no other logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// The number of log lines captured so far.
pub fn lines_logged() -> usize {
    LINES.load(Ordering::Relaxed)
}

/// The log lines of instance `name` since the last call, emptied; other instances' lines
/// stay for their own callers (tests in parallel threads use distinct instance names).
pub fn take_log(name: &str) -> Vec<String> {
    let mut records = records();
    let (mine, rest): (Vec<_>, Vec<_>) = records.drain(..).partition(|(who, _)| who == name);
    *records = rest;
    mine.into_iter().map(|(_, m)| m).collect()
}

/// Forgets the captured lines of every instance.
pub fn clear_log() {
    records().clear();
}
