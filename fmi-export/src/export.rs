//! [`export_fmi2!`](crate::export_fmi2): the `extern "C"` surface of one model.

/// Export the complete FMI 2.0 Co-Simulation C API for a model type implementing
/// [`FmuModel`](crate::FmuModel): `fmi_export::export_fmi2!(MyModel);` at the top level of
/// the model's cdylib crate.
///
/// Emits one `#[no_mangle] pub unsafe extern "C" fn fmi2…` per FMI 2.0 function (common
/// and Co-Simulation), each a one-line call of the generic body in [`crate::fmi2`]. Since
/// the symbols are unmangled, one binary can hold only one exported model: link FMUs into
/// a master through `dlopen`, not as two rlibs.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::__export_fmi2_functions! { $model;
            fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char => get_types_platform;
            fn fmi2GetVersion() -> *const ::std::ffi::c_char => get_version;
        }
        $crate::__export_fmi2_generic! { $model;
            fn fmi2SetDebugLogging(c: $crate::types::fmi2Component, logging_on: $crate::types::fmi2Boolean, n_categories: usize, categories: *const $crate::types::fmi2String) -> $crate::types::fmi2Status => set_debug_logging;
            fn fmi2Instantiate(instance_name: $crate::types::fmi2String, fmu_type: $crate::types::fmi2Type, fmu_guid: $crate::types::fmi2String, fmu_resource_location: $crate::types::fmi2String, functions: *const $crate::types::fmi2CallbackFunctions, visible: $crate::types::fmi2Boolean, logging_on: $crate::types::fmi2Boolean) -> $crate::types::fmi2Component => instantiate;
            fn fmi2FreeInstance(c: $crate::types::fmi2Component) -> () => free_instance;
            fn fmi2SetupExperiment(c: $crate::types::fmi2Component, tolerance_defined: $crate::types::fmi2Boolean, tolerance: $crate::types::fmi2Real, start_time: $crate::types::fmi2Real, stop_time_defined: $crate::types::fmi2Boolean, stop_time: $crate::types::fmi2Real) -> $crate::types::fmi2Status => setup_experiment;
            fn fmi2EnterInitializationMode(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status => enter_initialization_mode;
            fn fmi2ExitInitializationMode(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status => exit_initialization_mode;
            fn fmi2Terminate(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status => terminate;
            fn fmi2Reset(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status => reset;
            fn fmi2GetReal(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, value: *mut $crate::types::fmi2Real) -> $crate::types::fmi2Status => get_real;
            fn fmi2GetInteger(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, value: *mut $crate::types::fmi2Integer) -> $crate::types::fmi2Status => get_integer;
            fn fmi2GetBoolean(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, value: *mut $crate::types::fmi2Boolean) -> $crate::types::fmi2Status => get_boolean;
            fn fmi2GetString(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, value: *mut $crate::types::fmi2String) -> $crate::types::fmi2Status => get_string;
            fn fmi2SetReal(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, value: *const $crate::types::fmi2Real) -> $crate::types::fmi2Status => set_real;
            fn fmi2SetInteger(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, value: *const $crate::types::fmi2Integer) -> $crate::types::fmi2Status => set_integer;
            fn fmi2SetBoolean(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, value: *const $crate::types::fmi2Boolean) -> $crate::types::fmi2Status => set_boolean;
            fn fmi2SetString(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, value: *const $crate::types::fmi2String) -> $crate::types::fmi2Status => set_string;
            fn fmi2GetFMUstate(c: $crate::types::fmi2Component, state: *mut $crate::types::fmi2FMUstate) -> $crate::types::fmi2Status => get_fmu_state;
            fn fmi2SetFMUstate(c: $crate::types::fmi2Component, state: $crate::types::fmi2FMUstate) -> $crate::types::fmi2Status => set_fmu_state;
            fn fmi2FreeFMUstate(c: $crate::types::fmi2Component, state: *mut $crate::types::fmi2FMUstate) -> $crate::types::fmi2Status => free_fmu_state;
            fn fmi2SerializedFMUstateSize(c: $crate::types::fmi2Component, state: $crate::types::fmi2FMUstate, size: *mut usize) -> $crate::types::fmi2Status => serialized_fmu_state_size;
            fn fmi2SerializeFMUstate(c: $crate::types::fmi2Component, state: $crate::types::fmi2FMUstate, serialized: *mut $crate::types::fmi2Byte, size: usize) -> $crate::types::fmi2Status => serialize_fmu_state;
            fn fmi2DeSerializeFMUstate(c: $crate::types::fmi2Component, serialized: *const $crate::types::fmi2Byte, size: usize, state: *mut $crate::types::fmi2FMUstate) -> $crate::types::fmi2Status => de_serialize_fmu_state;
            fn fmi2GetDirectionalDerivative(c: $crate::types::fmi2Component, unknowns: *const $crate::types::fmi2ValueReference, n_unknown: usize, knowns: *const $crate::types::fmi2ValueReference, n_known: usize, dv_known: *const $crate::types::fmi2Real, dv_unknown: *mut $crate::types::fmi2Real) -> $crate::types::fmi2Status => get_directional_derivative;
            fn fmi2SetRealInputDerivatives(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, order: *const $crate::types::fmi2Integer, value: *const $crate::types::fmi2Real) -> $crate::types::fmi2Status => set_real_input_derivatives;
            fn fmi2GetRealOutputDerivatives(c: $crate::types::fmi2Component, vr: *const $crate::types::fmi2ValueReference, nvr: usize, order: *const $crate::types::fmi2Integer, value: *mut $crate::types::fmi2Real) -> $crate::types::fmi2Status => get_real_output_derivatives;
            fn fmi2DoStep(c: $crate::types::fmi2Component, current_communication_point: $crate::types::fmi2Real, communication_step_size: $crate::types::fmi2Real, no_set_fmu_state_prior_to_current_point: $crate::types::fmi2Boolean) -> $crate::types::fmi2Status => do_step;
            fn fmi2CancelStep(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status => cancel_step;
            fn fmi2GetStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2Status) -> $crate::types::fmi2Status => get_status;
            fn fmi2GetRealStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2Real) -> $crate::types::fmi2Status => get_real_status;
            fn fmi2GetIntegerStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2Integer) -> $crate::types::fmi2Status => get_integer_status;
            fn fmi2GetBooleanStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2Boolean) -> $crate::types::fmi2Status => get_boolean_status;
            fn fmi2GetStringStatus(c: $crate::types::fmi2Component, kind: $crate::types::fmi2StatusKind, value: *mut $crate::types::fmi2String) -> $crate::types::fmi2Status => get_string_status;
        }
    };
}

/// Implementation detail of [`export_fmi2!`]: the two non-generic inquiry functions.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_functions {
    ($model:ty; $(fn $c_name:ident() -> $ret:ty => $body:ident;)*) => {
        $(
            #[doc = concat!("FMI 2.0 `", stringify!($c_name), "`, exported by `fmi_export::export_fmi2!`.")]
            #[allow(non_snake_case)]
            #[unsafe(no_mangle)]
            pub extern "C" fn $c_name() -> $ret {
                $crate::fmi2::$body()
            }
        )*
    };
}

/// Implementation detail of [`export_fmi2!`]: the functions generic over the model.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_generic {
    ($model:ty; $(fn $c_name:ident($($arg:ident: $arg_ty:ty),*) -> $ret:ty => $body:ident;)*) => {
        $(
            #[doc = concat!("FMI 2.0 `", stringify!($c_name), "`, exported by `fmi_export::export_fmi2!`.")]
            #[doc = ""]
            #[doc = "# Safety"]
            #[doc = "The pointer arguments must be as the FMI 2.0 standard requires (see `fmi_export::fmi2`)."]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $c_name($($arg: $arg_ty),*) -> $ret {
                unsafe { $crate::fmi2::$body::<$model>($($arg),*) }
            }
        )*
    };
}
