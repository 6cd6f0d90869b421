//! The 34 FMI 2.0 Co-Simulation functions, generic over the model: each checks its pointers,
//! runs inside `catch_unwind` and hands safe Rust values to [`Instance`]. [`export_fmi2!`](crate::export_fmi2)
//! instantiates them for one model under their C names.

use crate::logger::{sink, status_code};
use crate::{Call, FmuState, Instance, Kind, Model, Phase, Status};
use fmi_sys::fmi2 as c;
use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

const ERROR: c::fmi2Status = c::fmi2Status_fmi2Error;

/// Runs `f` on the instance behind `comp`; a null instance or a panic gives fmi2Error.
fn with<M: Model>(
    comp: c::fmi2Component,
    call: &str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> c::fmi2Status {
    if comp.is_null() {
        return ERROR;
    }
    // SAFETY: a non-null fmi2Component is a pointer this library returned from fmi2Instantiate
    // (Box<Instance>::into_raw) and not yet freed; the importer calls one instance from one
    // thread at a time, so the exclusive borrow is unique.
    let inst = unsafe { &mut *(comp as *mut Instance<M>) };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(s) => status_code(s),
        Err(p) => {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.fail(&format!("{call}: internal error: {what}"))
            }));
            ERROR
        }
    }
}

/// A slice from a C array; None for a null pointer with n > 0.
///
/// # Safety
/// `p` must be null or point to `n` valid elements that outlive the returned slice.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the caller guarantees n valid elements at p.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; None for a null pointer with n > 0.
///
/// # Safety
/// `p` must be null or point to `n` writable elements not aliased elsewhere.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the caller guarantees n writable, unaliased elements at p.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string as Rust text (lossy); None for null.
///
/// # Safety
/// `p` must be null or a NUL-terminated string.
unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller guarantees a NUL-terminated string.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

fn null_argument<M: Model>(inst: &mut Instance<M>, call: &str) -> Status {
    inst.error(&format!("{call}: a required pointer argument is NULL"))
}

/// The generic functions behind [`export_fmi2!`](crate::export_fmi2), one per FMI function, named as in C.
///
/// # Safety
/// Each takes the arguments of the FMI 2.0 function of the same name, and is sound when the
/// importer passes them as the standard requires: an `fmi2Component` from this library's
/// fmi2Instantiate, arrays of the given lengths, NUL-terminated strings, one thread per
/// instance at a time.
// Each is documented by its name: the FMI 2.0 function it implements.
#[allow(non_snake_case, missing_docs, clippy::missing_safety_doc)]
pub mod raw {
    use super::*;

    pub fn fmi2GetTypesPlatform() -> c::fmi2String {
        c"default".as_ptr()
    }

    pub fn fmi2GetVersion() -> c::fmi2String {
        c"2.0".as_ptr()
    }

    pub unsafe fn fmi2SetDebugLogging<M: Model>(
        comp: c::fmi2Component,
        logging_on: c::fmi2Boolean,
        n: usize,
        categories: *const c::fmi2String,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2SetDebugLogging", |inst| {
            // SAFETY: the standard passes n category strings.
            let Some(cats) = (unsafe { slice(categories, n) }) else {
                return null_argument(inst, "fmi2SetDebugLogging");
            };
            // SAFETY: each category is a NUL-terminated string (or null, skipped).
            let names: Vec<String> = cats.iter().filter_map(|&p| unsafe { text(p) }).collect();
            inst.set_debug_logging(logging_on != 0, &names)
        })
    }

    pub unsafe fn fmi2Instantiate<M: Model>(
        instance_name: c::fmi2String,
        fmu_type: c::fmi2Type,
        guid: c::fmi2String,
        resource_location: c::fmi2String,
        functions: *const c::fmi2CallbackFunctions,
        _visible: c::fmi2Boolean,
        logging_on: c::fmi2Boolean,
    ) -> c::fmi2Component {
        let made = catch_unwind(|| {
            // SAFETY: the callback struct, if given, is valid for the instance's lifetime (standard).
            let cb = unsafe { functions.as_ref() }.copied();
            let (logger, env) = cb.map_or((None, std::ptr::null_mut()), |f| {
                (f.logger, f.componentEnvironment)
            });
            // SAFETY: the standard passes NUL-terminated strings (or null).
            let name = unsafe { text(instance_name) }.unwrap_or_else(|| M::NAME.into());
            let mut log = sink(logger, env, &name);
            if fmu_type != c::fmi2Type_fmi2CoSimulation {
                log(
                    Status::Error,
                    "logStatusError",
                    "fmi2Instantiate: this FMU supports Co-Simulation only",
                );
                return std::ptr::null_mut();
            }
            // SAFETY: as above.
            let Some(guid) = (unsafe { text(guid) }) else {
                log(
                    Status::Error,
                    "logStatusError",
                    "fmi2Instantiate: GUID is NULL",
                );
                return std::ptr::null_mut();
            };
            // SAFETY: as above.
            let resources = unsafe { text(resource_location) };
            match Instance::<M>::new(&name, &guid, resources.as_deref(), logging_on != 0, log) {
                Ok(inst) => Box::into_raw(Box::new(inst)) as c::fmi2Component,
                Err(_) => std::ptr::null_mut(),
            }
        });
        made.unwrap_or(std::ptr::null_mut())
    }

    pub unsafe fn fmi2FreeInstance<M: Model>(comp: c::fmi2Component) {
        if comp.is_null() {
            return;
        }
        // SAFETY: comp came from Box::into_raw in fmi2Instantiate and is freed once (standard).
        let inst = unsafe { Box::from_raw(comp as *mut Instance<M>) };
        let _ = catch_unwind(AssertUnwindSafe(move || drop(inst)));
    }

    pub unsafe fn fmi2SetupExperiment<M: Model>(
        comp: c::fmi2Component,
        tolerance_defined: c::fmi2Boolean,
        tolerance: c::fmi2Real,
        start_time: c::fmi2Real,
        stop_time_defined: c::fmi2Boolean,
        stop_time: c::fmi2Real,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            )
        })
    }

    pub unsafe fn fmi2EnterInitializationMode<M: Model>(comp: c::fmi2Component) -> c::fmi2Status {
        with(
            comp,
            "fmi2EnterInitializationMode",
            Instance::<M>::enter_initialization,
        )
    }

    pub unsafe fn fmi2ExitInitializationMode<M: Model>(comp: c::fmi2Component) -> c::fmi2Status {
        with(
            comp,
            "fmi2ExitInitializationMode",
            Instance::<M>::exit_initialization,
        )
    }

    pub unsafe fn fmi2Terminate<M: Model>(comp: c::fmi2Component) -> c::fmi2Status {
        with::<M>(comp, "fmi2Terminate", Instance::<M>::terminate)
    }

    pub unsafe fn fmi2Reset<M: Model>(comp: c::fmi2Component) -> c::fmi2Status {
        with::<M>(comp, "fmi2Reset", Instance::<M>::reset)
    }

    pub unsafe fn fmi2GetReal<M: Model>(
        comp: c::fmi2Component,
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *mut c::fmi2Real,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2GetReal", |inst| {
            // SAFETY: the standard passes n value references and room for n values.
            match unsafe { (slice(vr, n), slice_mut(value, n)) } {
                (Some(v), Some(out)) => inst.get_numbers(Call::GetReal, Kind::Real, v, out),
                _ => null_argument(inst, "fmi2GetReal"),
            }
        })
    }

    pub unsafe fn fmi2SetReal<M: Model>(
        comp: c::fmi2Component,
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *const c::fmi2Real,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2SetReal", |inst| {
            // SAFETY: the standard passes n value references and n values.
            match unsafe { (slice(vr, n), slice(value, n)) } {
                (Some(v), Some(x)) => inst.set_numbers(Call::SetReal, Kind::Real, v, x),
                _ => null_argument(inst, "fmi2SetReal"),
            }
        })
    }

    /// Get of Integer and Boolean: the instance's numbers (f64) cast to the C type.
    fn get_as<M: Model, T>(
        comp: c::fmi2Component,
        (call, which, kind): (&'static str, Call, Kind),
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *mut T,
        cast: fn(f64) -> T,
    ) -> c::fmi2Status {
        with::<M>(comp, call, |inst| {
            // SAFETY: the standard passes n value references and room for n values.
            let (Some(v), Some(out)) = (unsafe { (slice(vr, n), slice_mut(value, n)) }) else {
                return null_argument(inst, call);
            };
            let mut numbers = vec![0.0; n];
            let s = inst.get_numbers(which, kind, v, &mut numbers);
            for (o, &x) in out.iter_mut().zip(&numbers) {
                *o = cast(x);
            }
            s
        })
    }

    /// Set of Integer and Boolean: the C values as the instance's numbers (f64).
    fn set_as<M: Model, T: Copy>(
        comp: c::fmi2Component,
        (call, which, kind): (&'static str, Call, Kind),
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *const T,
        cast: fn(T) -> f64,
    ) -> c::fmi2Status {
        with::<M>(comp, call, |inst| {
            // SAFETY: the standard passes n value references and n values.
            let (Some(v), Some(x)) = (unsafe { (slice(vr, n), slice(value, n)) }) else {
                return null_argument(inst, call);
            };
            let numbers: Vec<f64> = x.iter().map(|&x| cast(x)).collect();
            inst.set_numbers(which, kind, v, &numbers)
        })
    }

    pub unsafe fn fmi2GetInteger<M: Model>(
        comp: c::fmi2Component,
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *mut c::fmi2Integer,
    ) -> c::fmi2Status {
        let call = ("fmi2GetInteger", Call::GetInteger, Kind::Integer);
        get_as::<M, _>(comp, call, vr, n, value, |x| x as c::fmi2Integer)
    }

    pub unsafe fn fmi2SetInteger<M: Model>(
        comp: c::fmi2Component,
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *const c::fmi2Integer,
    ) -> c::fmi2Status {
        let call = ("fmi2SetInteger", Call::SetInteger, Kind::Integer);
        set_as::<M, _>(comp, call, vr, n, value, f64::from)
    }

    pub unsafe fn fmi2GetBoolean<M: Model>(
        comp: c::fmi2Component,
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *mut c::fmi2Boolean,
    ) -> c::fmi2Status {
        let call = ("fmi2GetBoolean", Call::GetBoolean, Kind::Boolean);
        get_as::<M, _>(comp, call, vr, n, value, |x| c::fmi2Boolean::from(x != 0.0))
    }

    pub unsafe fn fmi2SetBoolean<M: Model>(
        comp: c::fmi2Component,
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *const c::fmi2Boolean,
    ) -> c::fmi2Status {
        let call = ("fmi2SetBoolean", Call::SetBoolean, Kind::Boolean);
        set_as::<M, _>(comp, call, vr, n, value, |b| f64::from(u8::from(b != 0)))
    }

    pub unsafe fn fmi2GetString<M: Model>(
        comp: c::fmi2Component,
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *mut c::fmi2String,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2GetString", |inst| {
            // SAFETY: the standard passes n value references and room for n string pointers.
            let (Some(v), Some(out)) = (unsafe { (slice(vr, n), slice_mut(value, n)) }) else {
                return null_argument(inst, "fmi2GetString");
            };
            match inst.get_strings(v) {
                Ok(ptrs) => {
                    out.copy_from_slice(&ptrs);
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }

    pub unsafe fn fmi2SetString<M: Model>(
        comp: c::fmi2Component,
        vr: *const c::fmi2ValueReference,
        n: usize,
        value: *const c::fmi2String,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2SetString", |inst| {
            // SAFETY: the standard passes n value references and n strings.
            let (Some(v), Some(x)) = (unsafe { (slice(vr, n), slice(value, n)) }) else {
                return null_argument(inst, "fmi2SetString");
            };
            // SAFETY: each string is NUL-terminated or null.
            let strings: Vec<Option<String>> = x.iter().map(|&p| unsafe { text(p) }).collect();
            inst.set_strings(v, &strings)
        })
    }

    pub unsafe fn fmi2GetFMUstate<M: Model>(
        comp: c::fmi2Component,
        state: *mut c::fmi2FMUstate,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2GetFMUstate", |inst| {
            if state.is_null() {
                return null_argument(inst, "fmi2GetFMUstate");
            }
            match inst.get_state() {
                Ok(s) => {
                    // SAFETY: state points to an fmi2FMUstate slot (checked non-null). A non-null
                    // previous state there is one of ours, which the standard says to overwrite.
                    unsafe {
                        let old = *state;
                        if !old.is_null() {
                            *(old as *mut FmuState<M::State>) = s;
                        } else {
                            *state = Box::into_raw(Box::new(s)) as c::fmi2FMUstate;
                        }
                    }
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }

    pub unsafe fn fmi2SetFMUstate<M: Model>(
        comp: c::fmi2Component,
        state: c::fmi2FMUstate,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2SetFMUstate", |inst| {
            if state.is_null() {
                return null_argument(inst, "fmi2SetFMUstate");
            }
            // SAFETY: a non-null fmi2FMUstate is a Box<FmuState<M::State>> from fmi2GetFMUstate or
            // fmi2DeSerializeFMUstate, not yet freed.
            let s = unsafe { &*(state as *const FmuState<M::State>) };
            inst.set_state(s)
        })
    }

    pub unsafe fn fmi2FreeFMUstate<M: Model>(
        comp: c::fmi2Component,
        state: *mut c::fmi2FMUstate,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2FreeFMUstate", |inst| {
            if state.is_null() {
                return null_argument(inst, "fmi2FreeFMUstate");
            }
            // SAFETY: state points to a slot holding null or one of our Box<FmuState<M::State>>, freed once.
            unsafe {
                let s = *state;
                if !s.is_null() {
                    drop(Box::from_raw(s as *mut FmuState<M::State>));
                }
                *state = std::ptr::null_mut();
            }
            Status::Ok
        })
    }

    pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
        comp: c::fmi2Component,
        state: c::fmi2FMUstate,
        size: *mut usize,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2SerializedFMUstateSize", |inst| {
            if state.is_null() || size.is_null() {
                return null_argument(inst, "fmi2SerializedFMUstateSize");
            }
            // SAFETY: state is one of our Box<FmuState<M::State>>; size points to a usize (both non-null).
            unsafe {
                *size = Instance::<M>::serialize(&*(state as *const FmuState<M::State>)).len()
            };
            Status::Ok
        })
    }

    pub unsafe fn fmi2SerializeFMUstate<M: Model>(
        comp: c::fmi2Component,
        state: c::fmi2FMUstate,
        bytes: *mut c::fmi2Byte,
        size: usize,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2SerializeFMUstate", |inst| {
            if state.is_null() {
                return null_argument(inst, "fmi2SerializeFMUstate");
            }
            // SAFETY: state is one of our Box<FmuState<M::State>> (non-null).
            let data = Instance::<M>::serialize(unsafe { &*(state as *const FmuState<M::State>) });
            if data.len() != size {
                return inst.error(&format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes, the state needs {}",
                    data.len()
                ));
            }
            // SAFETY: the importer passes a buffer of `size` bytes.
            let Some(out) = (unsafe { slice_mut(bytes as *mut u8, size) }) else {
                return null_argument(inst, "fmi2SerializeFMUstate");
            };
            out.copy_from_slice(data);
            Status::Ok
        })
    }

    pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
        comp: c::fmi2Component,
        bytes: *const c::fmi2Byte,
        size: usize,
        state: *mut c::fmi2FMUstate,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2DeSerializeFMUstate", |inst| {
            // SAFETY: the importer passes `size` bytes.
            let (Some(data), false) = (unsafe { slice(bytes as *const u8, size) }, state.is_null())
            else {
                return null_argument(inst, "fmi2DeSerializeFMUstate");
            };
            match inst.deserialize(data) {
                Ok(s) => {
                    // SAFETY: state points to an fmi2FMUstate slot (checked non-null).
                    unsafe { *state = Box::into_raw(Box::new(s)) as c::fmi2FMUstate };
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }

    fn unsupported<M: Model>(
        comp: c::fmi2Component,
        call: &'static str,
        why: &str,
    ) -> c::fmi2Status {
        with::<M>(comp, call, |inst| {
            inst.error(&format!("{call}: not supported ({why})"))
        })
    }

    pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
        comp: c::fmi2Component,
        _unknown: *const c::fmi2ValueReference,
        _n_unknown: usize,
        _known: *const c::fmi2ValueReference,
        _n_known: usize,
        _dv_known: *const c::fmi2Real,
        _dv_unknown: *mut c::fmi2Real,
    ) -> c::fmi2Status {
        unsupported::<M>(
            comp,
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative is false",
        )
    }

    pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
        comp: c::fmi2Component,
        _vr: *const c::fmi2ValueReference,
        _n: usize,
        _order: *const c::fmi2Integer,
        _value: *const c::fmi2Real,
    ) -> c::fmi2Status {
        unsupported::<M>(
            comp,
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs is false",
        )
    }

    pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
        comp: c::fmi2Component,
        _vr: *const c::fmi2ValueReference,
        _n: usize,
        _order: *const c::fmi2Integer,
        _value: *mut c::fmi2Real,
    ) -> c::fmi2Status {
        unsupported::<M>(
            comp,
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder is 0",
        )
    }

    pub unsafe fn fmi2DoStep<M: Model>(
        comp: c::fmi2Component,
        t: c::fmi2Real,
        h: c::fmi2Real,
        _no_set_prior: c::fmi2Boolean,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2DoStep", |inst| inst.do_step(t, h))
    }

    pub unsafe fn fmi2CancelStep<M: Model>(comp: c::fmi2Component) -> c::fmi2Status {
        unsupported::<M>(comp, "fmi2CancelStep", "steps are never asynchronous")
    }

    pub unsafe fn fmi2GetStatus<M: Model>(
        comp: c::fmi2Component,
        _kind: c::fmi2StatusKind,
        _value: *mut c::fmi2Status,
    ) -> c::fmi2Status {
        unsupported::<M>(
            comp,
            "fmi2GetStatus",
            "steps are never asynchronous, so no step is pending",
        )
    }

    pub unsafe fn fmi2GetRealStatus<M: Model>(
        comp: c::fmi2Component,
        kind: c::fmi2StatusKind,
        value: *mut c::fmi2Real,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2GetRealStatus", |inst| {
            if kind != c::fmi2StatusKind_fmi2LastSuccessfulTime {
                return inst.error("fmi2GetRealStatus: only fmi2LastSuccessfulTime is available");
            }
            if value.is_null() {
                return null_argument(inst, "fmi2GetRealStatus");
            }
            // SAFETY: value points to an fmi2Real (checked non-null).
            unsafe { *value = inst.last_successful_time() };
            Status::Ok
        })
    }

    pub unsafe fn fmi2GetIntegerStatus<M: Model>(
        comp: c::fmi2Component,
        _kind: c::fmi2StatusKind,
        _value: *mut c::fmi2Integer,
    ) -> c::fmi2Status {
        unsupported::<M>(comp, "fmi2GetIntegerStatus", "no integer status is defined")
    }

    pub unsafe fn fmi2GetBooleanStatus<M: Model>(
        comp: c::fmi2Component,
        kind: c::fmi2StatusKind,
        value: *mut c::fmi2Boolean,
    ) -> c::fmi2Status {
        with::<M>(comp, "fmi2GetBooleanStatus", |inst| {
            if kind != c::fmi2StatusKind_fmi2Terminated {
                return inst.error("fmi2GetBooleanStatus: only fmi2Terminated is available");
            }
            if value.is_null() {
                return null_argument(inst, "fmi2GetBooleanStatus");
            }
            // SAFETY: value points to an fmi2Boolean (checked non-null).
            unsafe { *value = c::fmi2Boolean::from(inst.phase == Phase::Terminated) };
            Status::Ok
        })
    }

    pub unsafe fn fmi2GetStringStatus<M: Model>(
        comp: c::fmi2Component,
        _kind: c::fmi2StatusKind,
        _value: *mut c::fmi2String,
    ) -> c::fmi2Status {
        unsupported::<M>(comp, "fmi2GetStringStatus", "steps are never asynchronous")
    }
}

/// Exports the 34 FMI 2.0 Co-Simulation functions for a [`Model`](crate::Model) type, each a
/// thin `extern "C"` wrapper of the generic function of the same name in the layer; invoke it
/// once, in the crate built as the FMU's shared library. Each signature is checked against
/// fmi-sys's typedef at compile time. The wrappers take the importer's raw pointers as the
/// standard defines them and pass them on; the layer checks them for NULL.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// FMI 2.0 `fmi2GetTypesPlatform`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetTypesPlatform() -> $crate::c::fmi2String {
            $crate::raw::fmi2GetTypesPlatform()
        }
        /// FMI 2.0 `fmi2GetVersion`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetVersion() -> $crate::c::fmi2String {
            $crate::raw::fmi2GetVersion()
        }
        /// FMI 2.0 `fmi2SetDebugLogging`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SetDebugLogging(
            comp: $crate::c::fmi2Component,
            logging_on: $crate::c::fmi2Boolean,
            n: usize,
            categories: *const $crate::c::fmi2String,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2SetDebugLogging::<$model>(comp, logging_on, n, categories) }
        }
        /// FMI 2.0 `fmi2Instantiate`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2Instantiate(
            instance_name: $crate::c::fmi2String,
            fmu_type: $crate::c::fmi2Type,
            guid: $crate::c::fmi2String,
            resource_location: $crate::c::fmi2String,
            functions: *const $crate::c::fmi2CallbackFunctions,
            _visible: $crate::c::fmi2Boolean,
            logging_on: $crate::c::fmi2Boolean,
        ) -> $crate::c::fmi2Component {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe {
                $crate::raw::fmi2Instantiate::<$model>(
                    instance_name,
                    fmu_type,
                    guid,
                    resource_location,
                    functions,
                    _visible,
                    logging_on,
                )
            }
        }
        /// FMI 2.0 `fmi2FreeInstance`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2FreeInstance(comp: $crate::c::fmi2Component) {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2FreeInstance::<$model>(comp) }
        }
        /// FMI 2.0 `fmi2SetupExperiment`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SetupExperiment(
            comp: $crate::c::fmi2Component,
            tolerance_defined: $crate::c::fmi2Boolean,
            tolerance: $crate::c::fmi2Real,
            start_time: $crate::c::fmi2Real,
            stop_time_defined: $crate::c::fmi2Boolean,
            stop_time: $crate::c::fmi2Real,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe {
                $crate::raw::fmi2SetupExperiment::<$model>(
                    comp,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }
        /// FMI 2.0 `fmi2EnterInitializationMode`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2EnterInitializationMode(
            comp: $crate::c::fmi2Component,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2EnterInitializationMode::<$model>(comp) }
        }
        /// FMI 2.0 `fmi2ExitInitializationMode`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2ExitInitializationMode(
            comp: $crate::c::fmi2Component,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2ExitInitializationMode::<$model>(comp) }
        }
        /// FMI 2.0 `fmi2Terminate`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2Terminate(comp: $crate::c::fmi2Component) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2Terminate::<$model>(comp) }
        }
        /// FMI 2.0 `fmi2Reset`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2Reset(comp: $crate::c::fmi2Component) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2Reset::<$model>(comp) }
        }
        /// FMI 2.0 `fmi2GetReal`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetReal(
            comp: $crate::c::fmi2Component,
            vr: *const $crate::c::fmi2ValueReference,
            n: usize,
            value: *mut $crate::c::fmi2Real,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetReal::<$model>(comp, vr, n, value) }
        }
        /// FMI 2.0 `fmi2SetReal`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SetReal(
            comp: $crate::c::fmi2Component,
            vr: *const $crate::c::fmi2ValueReference,
            n: usize,
            value: *const $crate::c::fmi2Real,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2SetReal::<$model>(comp, vr, n, value) }
        }
        /// FMI 2.0 `fmi2GetInteger`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetInteger(
            comp: $crate::c::fmi2Component,
            vr: *const $crate::c::fmi2ValueReference,
            n: usize,
            value: *mut $crate::c::fmi2Integer,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetInteger::<$model>(comp, vr, n, value) }
        }
        /// FMI 2.0 `fmi2SetInteger`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SetInteger(
            comp: $crate::c::fmi2Component,
            vr: *const $crate::c::fmi2ValueReference,
            n: usize,
            value: *const $crate::c::fmi2Integer,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2SetInteger::<$model>(comp, vr, n, value) }
        }
        /// FMI 2.0 `fmi2GetBoolean`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetBoolean(
            comp: $crate::c::fmi2Component,
            vr: *const $crate::c::fmi2ValueReference,
            n: usize,
            value: *mut $crate::c::fmi2Boolean,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetBoolean::<$model>(comp, vr, n, value) }
        }
        /// FMI 2.0 `fmi2SetBoolean`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SetBoolean(
            comp: $crate::c::fmi2Component,
            vr: *const $crate::c::fmi2ValueReference,
            n: usize,
            value: *const $crate::c::fmi2Boolean,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2SetBoolean::<$model>(comp, vr, n, value) }
        }
        /// FMI 2.0 `fmi2GetString`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetString(
            comp: $crate::c::fmi2Component,
            vr: *const $crate::c::fmi2ValueReference,
            n: usize,
            value: *mut $crate::c::fmi2String,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetString::<$model>(comp, vr, n, value) }
        }
        /// FMI 2.0 `fmi2SetString`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SetString(
            comp: $crate::c::fmi2Component,
            vr: *const $crate::c::fmi2ValueReference,
            n: usize,
            value: *const $crate::c::fmi2String,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2SetString::<$model>(comp, vr, n, value) }
        }
        /// FMI 2.0 `fmi2GetFMUstate`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetFMUstate(
            comp: $crate::c::fmi2Component,
            state: *mut $crate::c::fmi2FMUstate,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetFMUstate::<$model>(comp, state) }
        }
        /// FMI 2.0 `fmi2SetFMUstate`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SetFMUstate(
            comp: $crate::c::fmi2Component,
            state: $crate::c::fmi2FMUstate,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2SetFMUstate::<$model>(comp, state) }
        }
        /// FMI 2.0 `fmi2FreeFMUstate`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2FreeFMUstate(
            comp: $crate::c::fmi2Component,
            state: *mut $crate::c::fmi2FMUstate,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2FreeFMUstate::<$model>(comp, state) }
        }
        /// FMI 2.0 `fmi2SerializedFMUstateSize`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SerializedFMUstateSize(
            comp: $crate::c::fmi2Component,
            state: $crate::c::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2SerializedFMUstateSize::<$model>(comp, state, size) }
        }
        /// FMI 2.0 `fmi2SerializeFMUstate`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SerializeFMUstate(
            comp: $crate::c::fmi2Component,
            state: $crate::c::fmi2FMUstate,
            bytes: *mut $crate::c::fmi2Byte,
            size: usize,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2SerializeFMUstate::<$model>(comp, state, bytes, size) }
        }
        /// FMI 2.0 `fmi2DeSerializeFMUstate`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2DeSerializeFMUstate(
            comp: $crate::c::fmi2Component,
            bytes: *const $crate::c::fmi2Byte,
            size: usize,
            state: *mut $crate::c::fmi2FMUstate,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2DeSerializeFMUstate::<$model>(comp, bytes, size, state) }
        }
        /// FMI 2.0 `fmi2GetDirectionalDerivative`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetDirectionalDerivative(
            comp: $crate::c::fmi2Component,
            _unknown: *const $crate::c::fmi2ValueReference,
            _n_unknown: usize,
            _known: *const $crate::c::fmi2ValueReference,
            _n_known: usize,
            _dv_known: *const $crate::c::fmi2Real,
            _dv_unknown: *mut $crate::c::fmi2Real,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe {
                $crate::raw::fmi2GetDirectionalDerivative::<$model>(
                    comp,
                    _unknown,
                    _n_unknown,
                    _known,
                    _n_known,
                    _dv_known,
                    _dv_unknown,
                )
            }
        }
        /// FMI 2.0 `fmi2SetRealInputDerivatives`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2SetRealInputDerivatives(
            comp: $crate::c::fmi2Component,
            _vr: *const $crate::c::fmi2ValueReference,
            _n: usize,
            _order: *const $crate::c::fmi2Integer,
            _value: *const $crate::c::fmi2Real,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe {
                $crate::raw::fmi2SetRealInputDerivatives::<$model>(comp, _vr, _n, _order, _value)
            }
        }
        /// FMI 2.0 `fmi2GetRealOutputDerivatives`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetRealOutputDerivatives(
            comp: $crate::c::fmi2Component,
            _vr: *const $crate::c::fmi2ValueReference,
            _n: usize,
            _order: *const $crate::c::fmi2Integer,
            _value: *mut $crate::c::fmi2Real,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe {
                $crate::raw::fmi2GetRealOutputDerivatives::<$model>(comp, _vr, _n, _order, _value)
            }
        }
        /// FMI 2.0 `fmi2DoStep`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2DoStep(
            comp: $crate::c::fmi2Component,
            t: $crate::c::fmi2Real,
            h: $crate::c::fmi2Real,
            _no_set_prior: $crate::c::fmi2Boolean,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2DoStep::<$model>(comp, t, h, _no_set_prior) }
        }
        /// FMI 2.0 `fmi2CancelStep`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2CancelStep(comp: $crate::c::fmi2Component) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2CancelStep::<$model>(comp) }
        }
        /// FMI 2.0 `fmi2GetStatus`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetStatus(
            comp: $crate::c::fmi2Component,
            _kind: $crate::c::fmi2StatusKind,
            _value: *mut $crate::c::fmi2Status,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetStatus::<$model>(comp, _kind, _value) }
        }
        /// FMI 2.0 `fmi2GetRealStatus`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetRealStatus(
            comp: $crate::c::fmi2Component,
            kind: $crate::c::fmi2StatusKind,
            value: *mut $crate::c::fmi2Real,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetRealStatus::<$model>(comp, kind, value) }
        }
        /// FMI 2.0 `fmi2GetIntegerStatus`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetIntegerStatus(
            comp: $crate::c::fmi2Component,
            _kind: $crate::c::fmi2StatusKind,
            _value: *mut $crate::c::fmi2Integer,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetIntegerStatus::<$model>(comp, _kind, _value) }
        }
        /// FMI 2.0 `fmi2GetBooleanStatus`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetBooleanStatus(
            comp: $crate::c::fmi2Component,
            kind: $crate::c::fmi2StatusKind,
            value: *mut $crate::c::fmi2Boolean,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetBooleanStatus::<$model>(comp, kind, value) }
        }
        /// FMI 2.0 `fmi2GetStringStatus`.
        #[unsafe(no_mangle)]
        #[allow(clippy::not_unsafe_ptr_arg_deref)] // the pointers' contract is the FMI standard's
        pub extern "C" fn fmi2GetStringStatus(
            comp: $crate::c::fmi2Component,
            _kind: $crate::c::fmi2StatusKind,
            _value: *mut $crate::c::fmi2String,
        ) -> $crate::c::fmi2Status {
            // SAFETY: the importer passes the arguments as the FMI 2.0 standard requires.
            unsafe { $crate::raw::fmi2GetStringStatus::<$model>(comp, _kind, _value) }
        }

        /// Every export against its fmi-sys typedef: a signature that drifts does not compile.
        const _: () = {
            let _: $crate::c::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
            let _: $crate::c::fmi2GetVersionTYPE = Some(fmi2GetVersion);
            let _: $crate::c::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
            let _: $crate::c::fmi2InstantiateTYPE = Some(fmi2Instantiate);
            let _: $crate::c::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
            let _: $crate::c::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
            let _: $crate::c::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
            let _: $crate::c::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
            let _: $crate::c::fmi2TerminateTYPE = Some(fmi2Terminate);
            let _: $crate::c::fmi2ResetTYPE = Some(fmi2Reset);
            let _: $crate::c::fmi2GetRealTYPE = Some(fmi2GetReal);
            let _: $crate::c::fmi2SetRealTYPE = Some(fmi2SetReal);
            let _: $crate::c::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
            let _: $crate::c::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
            let _: $crate::c::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
            let _: $crate::c::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
            let _: $crate::c::fmi2GetStringTYPE = Some(fmi2GetString);
            let _: $crate::c::fmi2SetStringTYPE = Some(fmi2SetString);
            let _: $crate::c::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
            let _: $crate::c::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
            let _: $crate::c::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
            let _: $crate::c::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
            let _: $crate::c::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
            let _: $crate::c::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
            let _: $crate::c::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
            let _: $crate::c::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
            let _: $crate::c::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
            let _: $crate::c::fmi2DoStepTYPE = Some(fmi2DoStep);
            let _: $crate::c::fmi2CancelStepTYPE = Some(fmi2CancelStep);
            let _: $crate::c::fmi2GetStatusTYPE = Some(fmi2GetStatus);
            let _: $crate::c::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
            let _: $crate::c::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
            let _: $crate::c::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
            let _: $crate::c::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
        };
    };
}
