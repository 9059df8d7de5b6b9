//! Log categories and the logger every instance and model writes through.
//!
//! The host's callback sits behind [`LogSink`] so the state machine and the models
//! stay free of C types; the FMI boundary supplies the sink that calls the host.
//!
//! Every status worse than `fmi2OK` that a call returns comes with a message at that
//! status: errors, discards and warnings are always logged, whatever
//! `fmi2SetDebugLogging` says, since a master cannot explain a status it got without
//! one. The debug categories switch only the rest (events, the call trace).

use std::cell::Cell;

use super::Status;

/// The log categories declared in `<LogCategories>`, in that order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// Errors: always logged, whatever `fmi2SetDebugLogging` says.
    Error,
    /// Warnings from the model (an end stop reached, a valve saturating, ...): always logged.
    Warning,
    /// Model events worth knowing in a normal run (initialization summary, ...).
    Events,
    /// Every FMI call, with its arguments: for debugging a master.
    Calls,
}

impl Category {
    pub const ALL: [Category; 4] = [Category::Error, Category::Warning, Category::Events, Category::Calls];

    pub fn name(self) -> &'static str {
        match self {
            Category::Error => "logStatusError",
            Category::Warning => "logStatusWarning",
            Category::Events => "logEvents",
            Category::Calls => "logCalls",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Category::Error => "Errors: illegal calls, rejected values, failed steps (always logged)",
            Category::Warning => "Warnings from the model, e.g. a leg reaching an end stop (always logged)",
            Category::Events => "Model events: initialization summary and similar notices",
            Category::Calls => "Every FMI function call with its arguments (verbose)",
        }
    }

    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// Where log messages go: the host's callback, or a test's buffer.
pub trait LogSink {
    fn log(&self, status: Status, category: Category, message: &str);
}

/// A sink that drops everything (the host gave no logger callback).
pub struct NoSink;

impl LogSink for NoSink {
    fn log(&self, _: Status, _: Category, _: &str) {}
}

/// The per-instance logger: category switches plus the sink.
pub struct Logger {
    sink: Box<dyn LogSink>,
    enabled: [bool; 4],
    /// Set when a warning was logged since the last [`Logger::take_warned`].
    warned: Cell<bool>,
    /// `loggingOn` of `fmi2Instantiate`, restored by `fmi2Reset`.
    logging_on_at_instantiation: bool,
}

impl Logger {
    pub fn new(sink: Box<dyn LogSink>, logging_on: bool) -> Self {
        let mut logger =
            Logger { sink, enabled: [false; 4], warned: Cell::new(false), logging_on_at_instantiation: logging_on };
        logger.enable_all(logging_on);
        logger
    }

    /// `fmi2SetDebugLogging(loggingOn, 0, NULL)`: every category on or off
    /// (FMI 2.0, section 2.1.5). Errors and warnings stay on regardless.
    pub fn enable_all(&mut self, on: bool) {
        self.enabled = [true, true, on, on];
    }

    /// Back to the settings `fmi2Instantiate` gave, as `fmi2Reset` requires.
    pub fn reset(&mut self) {
        self.enable_all(self.logging_on_at_instantiation);
        self.warned.set(false);
    }

    pub fn set(&mut self, category: Category, on: bool) {
        self.enabled[category.index()] = on || Self::always_on(category);
    }

    /// The categories that carry the reason of a non-OK status.
    fn always_on(category: Category) -> bool {
        matches!(category, Category::Error | Category::Warning)
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled[category.index()]
    }

    pub fn error(&self, message: &str) {
        self.sink.log(Status::Error, Category::Error, message);
    }

    /// The reason of a call that returns `status` (`Discard`, `Error`, `Fatal`).
    pub fn failure(&self, status: Status, message: &str) {
        self.sink.log(status, Category::Error, message);
    }

    pub fn fatal(&self, message: &str) {
        self.sink.log(Status::Fatal, Category::Error, message);
    }

    /// A warning from the model; the call that logged it returns fmi2Warning.
    pub fn warning(&self, message: &str) {
        self.warned.set(true);
        self.sink.log(Status::Warning, Category::Warning, message);
    }

    pub fn event(&self, message: &str) {
        if self.is_enabled(Category::Events) {
            self.sink.log(Status::Ok, Category::Events, message);
        }
    }

    /// Trace of an FMI call; the message is only built when the category is on.
    pub fn call(&self, message: impl FnOnce() -> String) {
        if self.is_enabled(Category::Calls) {
            self.sink.log(Status::Ok, Category::Calls, &message());
        }
    }

    pub fn take_warned(&self) -> bool {
        self.warned.replace(false)
    }
}
