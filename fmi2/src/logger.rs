//! The importer's logger callback, called with a message whose `%` are escaped (the callback
//! treats the message as a printf format).

use crate::{LogSink, Status};
use fmi_sys::fmi2 as c;
use std::ffi::CString;

/// Builds the instance's log sink from the importer's callback and environment.
pub fn sink(
    logger: c::fmi2CallbackLogger,
    env: c::fmi2ComponentEnvironment,
    name: &str,
) -> LogSink {
    let name = CString::new(name.replace('\0', " ")).unwrap_or_default();
    Box::new(move |status: Status, category: &str, message: &str| {
        let Some(log) = logger else { return };
        let category = CString::new(category).unwrap_or_default();
        let message =
            CString::new(message.replace('%', "%%").replace('\0', " ")).unwrap_or_default();
        // SAFETY: the importer gave this callback and environment to fmi2Instantiate for the
        // instance's lifetime; the strings are NUL-terminated and outlive the call, and the
        // message has no format directives left, so no variadic arguments are read.
        unsafe {
            log(
                env,
                name.as_ptr(),
                status_code(status),
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    })
}

/// The C status of a [`Status`].
pub fn status_code(s: Status) -> c::fmi2Status {
    match s {
        Status::Ok => c::fmi2Status_fmi2OK,
        Status::Warning => c::fmi2Status_fmi2Warning,
        Status::Discard => c::fmi2Status_fmi2Discard,
        Status::Error => c::fmi2Status_fmi2Error,
        Status::Fatal => c::fmi2Status_fmi2Fatal,
    }
}
