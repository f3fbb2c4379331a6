//! Messages to the host's logger callback: FMI 2.0's variadic `fmi2CallbackLogger` (section
//! 2.1.5) or FMI 3.0's `fmi3LogMessageCallback` (FMI 3.0.1 section 2.3.1), whichever the
//! instance was created with.
//!
//! Status categories (warnings, errors) are always delivered, so a host that instantiated with
//! loggingOn = false still learns why a call failed; the debug categories (calls, solver) only
//! when debug logging is on for them.

use super::fmi2::types::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, FMI2_ERROR, FMI2_FATAL, FMI2_OK,
    FMI2_WARNING,
};
use super::fmi3::types::fmi3LogMessageCallback;
use std::ffi::{c_void, CString};

/// Where messages go: the two versions' callbacks differ in arguments and in how they read the
/// message (FMI 2.0's is printf-style, FMI 3.0's takes the text as it is).
#[derive(Clone, Copy)]
enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

/// The host's logger with the instance's name and the enabled debug categories.
#[derive(Clone)]
pub struct Logger {
    callback: Sink,
    env: *mut c_void,
    instance_name: CString,
    categories: &'static [(&'static str, &'static str)],
    enabled: Vec<bool>,
    /// Whether any category is enabled: the usual answer (none) without comparing names, on every
    /// fmi2DoStep's debug message.
    any: bool,
}

// SAFETY: the environment pointer is the host's, passed back verbatim and never dereferenced by us;
// FMI requires the host to call one instance from one thread at a time.
unsafe impl Send for Logger {}

/// Makes `s` a C string: '%' doubled (hosts treat messages as printf formats), NUL removed.
pub fn c_message(s: &str) -> CString {
    let escaped = s.replace('%', "%%").replace('\0', " ");
    CString::new(escaped).expect("NUL bytes were removed")
}

/// Makes `s` a C string as it is but for NUL (FMI 3.0's logger is not printf-style).
pub fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NUL bytes were removed")
}

impl Logger {
    /// A logger for one instance; `logging_on` enables every debug category.
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        categories: &'static [(&'static str, &'static str)],
        logging_on: bool,
    ) -> Self {
        Self::with_sink(
            Sink::Fmi2(callback),
            env,
            instance_name,
            categories,
            logging_on,
        )
    }

    /// A logger for one FMI 3.0 instance (its callback gets no instance name: the host's
    /// environment pointer identifies the instance).
    pub fn new_fmi3(
        callback: fmi3LogMessageCallback,
        env: *mut c_void,
        instance_name: &str,
        categories: &'static [(&'static str, &'static str)],
        logging_on: bool,
    ) -> Self {
        Self::with_sink(
            Sink::Fmi3(callback),
            env,
            instance_name,
            categories,
            logging_on,
        )
    }

    fn with_sink(
        callback: Sink,
        env: *mut c_void,
        instance_name: &str,
        categories: &'static [(&'static str, &'static str)],
        logging_on: bool,
    ) -> Self {
        Self {
            callback,
            env,
            instance_name: CString::new(instance_name.replace('\0', " ")).expect("no NUL"),
            categories,
            enabled: vec![logging_on; categories.len()],
            any: logging_on && !categories.is_empty(),
        }
    }

    /// fmi2SetDebugLogging: `names` empty means every category.
    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        if names.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            self.any = self.enabled.contains(&true);
            return Ok(());
        }
        let mut idx = Vec::with_capacity(names.len());
        for n in names {
            let i = self
                .categories
                .iter()
                .position(|(c, _)| c == n)
                .ok_or_else(|| {
                    let known: Vec<&str> = self.categories.iter().map(|c| c.0).collect();
                    format!("unknown log category '{n}' (known: {})", known.join(", "))
                })?;
            idx.push(i);
        }
        for i in idx {
            self.enabled[i] = on;
        }
        self.any = self.enabled.contains(&true);
        Ok(())
    }

    fn enabled(&self, category: &str) -> bool {
        if !self.any {
            return false;
        }
        let on = |c: &str| {
            self.categories
                .iter()
                .position(|(n, _)| *n == c)
                .is_some_and(|i| self.enabled[i])
        };
        on(category) || on("logAll")
    }

    /// Logs a debug message in `category` if that category is enabled (the message is only built
    /// then, keeping the per-step cost of disabled logging to a lookup).
    pub fn debug(&self, category: &str, msg: impl FnOnce() -> String) {
        if self.enabled(category) {
            self.emit(FMI2_OK, category, &msg());
        }
    }

    /// Logs a message with `status`; warnings and errors are always delivered.
    pub fn status(&self, status: fmi2Status, msg: &str) {
        let category = match status {
            FMI2_WARNING => "logStatusWarning",
            FMI2_ERROR => "logStatusError",
            FMI2_FATAL => "logStatusFatal",
            _ => "logAll",
        };
        if status >= FMI2_WARNING || self.enabled(category) {
            self.emit(status, category, msg);
        }
    }

    fn emit(&self, status: fmi2Status, category: &str, msg: &str) {
        match self.callback {
            Sink::Fmi2(Some(cb)) => {
                let cat = c_message(category);
                let text = c_message(msg);
                // SAFETY: the host gave this callback for exactly this purpose; every string is a
                // valid NUL-terminated C string alive for the call, and the message has no
                // conversion specifiers left ('%' escaped), so no variadic argument is read.
                unsafe {
                    cb(
                        self.env,
                        self.instance_name.as_ptr(),
                        status,
                        cat.as_ptr(),
                        text.as_ptr(),
                    )
                };
            }
            Sink::Fmi3(Some(cb)) => {
                let cat = c_text(category);
                let text = c_text(msg);
                // SAFETY: the host gave this callback for exactly this purpose (FMI 3.0.1
                // section 2.3.1); both strings are valid NUL-terminated C strings alive for the
                // call, and the status is one of the enum's values.
                unsafe { cb(self.env, status, cat.as_ptr(), text.as_ptr()) };
            }
            Sink::Fmi2(None) | Sink::Fmi3(None) => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_is_escaped_and_nul_removed() {
        assert_eq!(c_message("100% done").to_str().unwrap(), "100%% done");
        assert_eq!(c_message("a\0b").to_str().unwrap(), "a b");
        // FMI 3.0's logger is not printf-style: the text goes as it is.
        assert_eq!(c_text("100% done").to_str().unwrap(), "100% done");
        assert_eq!(c_text("a\0b").to_str().unwrap(), "a b");
    }

    thread_local! {
        static SEEN: std::cell::RefCell<Vec<(i32, String, String)>> = const { std::cell::RefCell::new(Vec::new()) };
    }

    unsafe extern "C" fn record3(
        _env: *mut c_void,
        status: i32,
        category: *const std::ffi::c_char,
        message: *const std::ffi::c_char,
    ) {
        // SAFETY: the logger passes valid C strings.
        let (c, m) = unsafe {
            (
                std::ffi::CStr::from_ptr(category)
                    .to_string_lossy()
                    .into_owned(),
                std::ffi::CStr::from_ptr(message)
                    .to_string_lossy()
                    .into_owned(),
            )
        };
        SEEN.with(|s| s.borrow_mut().push((status, c, m)));
    }

    /// The FMI 3.0 sink gets status, category and the unescaped text.
    #[test]
    fn fmi3_sink_gets_the_text_unescaped() {
        let l = Logger::new_fmi3(Some(record3), std::ptr::null_mut(), "x", &[], false);
        l.status(FMI2_ERROR, "50% of 4");
        l.debug("logAll", || "not enabled".into());
        SEEN.with(|s| {
            assert_eq!(
                *s.borrow(),
                vec![(3, "logStatusError".to_string(), "50% of 4".to_string())]
            )
        });
    }

    #[test]
    fn debug_categories_switch() {
        const CATS: &[(&str, &str)] = &[("logStatusError", ""), ("logSolver", ""), ("logAll", "")];
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", CATS, false);
        assert!(!l.enabled("logSolver"));
        l.set_debug_logging(true, &["logSolver".into()]).unwrap();
        assert!(l.enabled("logSolver"));
        assert!(l
            .set_debug_logging(true, &["nope".into()])
            .unwrap_err()
            .contains("nope"));
        l.set_debug_logging(false, &[]).unwrap();
        assert!(!l.enabled("logSolver"));
        l.set_debug_logging(true, &["logAll".into()]).unwrap();
        assert!(l.enabled("logSolver"));
    }
}
