//! What reached an FMI 2.0 host's logger in this test binary: fmi-sys's C logger
//! forwards the FMU's messages to `log`, whose one logger per process records them here.
//! Included by the FMI 2.0 boundary tests (`#[path]`, not `mod common`, which holds the
//! plant's helpers).

use std::sync::Mutex;

static MESSAGES: Mutex<Vec<String>> = Mutex::new(Vec::new());

struct Recorder;

impl log::Log for Recorder {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        MESSAGES.lock().unwrap().push(format!("{}", record.args()));
    }
    fn flush(&self) {}
}

/// Records from now on (the first call installs the recorder; later calls keep it).
pub fn install() {
    let _ = log::set_logger(&Recorder).map(|()| log::set_max_level(log::LevelFilter::Trace));
}

/// The host's callbacks: fmi-sys's C logger, which forwards to `log`, recorded here
/// (installed by this call).
pub fn callbacks() -> fmi_sys::fmi2::fmi2CallbackFunctions {
    install();
    fmi_sys::fmi2::fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Has any recorded message contained `fragment`?
pub fn logged(fragment: &str) -> bool {
    MESSAGES.lock().unwrap().iter().any(|m| m.contains(fragment))
}
