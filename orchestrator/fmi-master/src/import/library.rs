//! Loading an FMU's shared library and resolving its FMI 2.0 co-simulation functions into a
//! typed table.

use std::ffi::{c_char, c_void, CStr};
use std::path::Path;

use fmi2::abi;

use super::error::ImportErrorKind;

/// The FMI 2.0 platform folder under `binaries/` for the platform this master runs on, and
/// the shared-library suffix there (FMI 2.0.4 section 2.4).
pub const PLATFORM: &str = if cfg!(windows) {
    if cfg!(target_pointer_width = "64") {
        "win64"
    } else {
        "win32"
    }
} else if cfg!(target_os = "macos") {
    "darwin64"
} else if cfg!(target_pointer_width = "64") {
    "linux64"
} else {
    "linux32"
};

/// The file extension of shared libraries on this platform (`so`, `dylib`, `dll`).
pub const LIBRARY_SUFFIX: &str = if cfg!(windows) {
    "dll"
} else if cfg!(target_os = "macos") {
    "dylib"
} else {
    "so"
};

macro_rules! function_table {
    ($($field:ident: $ty:ident = $name:literal,)*) => {
        /// Every co-simulation function of FMI 2.0, resolved from one loaded library. The
        /// pointers are valid for as long as that library stays loaded.
        #[derive(Clone, Copy, Debug)]
        pub(crate) struct Functions {
            $(pub(crate) $field: abi::$ty,)*
        }

        /// The symbols [`Functions`] holds, in its field order.
        #[cfg(test)]
        const TABLE_NAMES: &[&str] = &[$($name,)*];

        impl Functions {
            /// # Safety
            /// `library` must be an FMI 2.0 co-simulation library whose exported symbols have
            /// the standard's signatures (which is what loading it as an FMU asserts).
            unsafe fn resolve_all(library: &libloading::Library) -> Result<Functions, Vec<&'static str>> {
                let missing: Vec<&'static str> = abi::CS_FUNCTION_NAMES
                    .iter()
                    .copied()
                    // SAFETY: looking a symbol up as a bare address reads nothing through it.
                    .filter(|name| unsafe { library.get::<*const c_void>(name.as_bytes()) }.is_err())
                    .collect();
                if !missing.is_empty() {
                    return Err(missing);
                }
                Ok(Functions {
                    $(
                        // SAFETY: the caller vouches that the symbol has this standard
                        // signature; the pointer is copied out and kept no longer than the
                        // library (the owner stores both together and drops the library last).
                        $field: match unsafe { library.get::<abi::$ty>($name.as_bytes()) } {
                            Ok(symbol) => *symbol,
                            Err(_) => return Err(vec![$name]),
                        },
                    )*
                })
            }
        }
    };
}

function_table! {
    get_types_platform: fmi2GetTypesPlatformTYPE = "fmi2GetTypesPlatform",
    get_version: fmi2GetVersionTYPE = "fmi2GetVersion",
    set_debug_logging: fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
    free_instance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    setup_experiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    enter_initialization_mode: fmi2EnterInitializationModeTYPE = "fmi2EnterInitializationMode",
    exit_initialization_mode: fmi2ExitInitializationModeTYPE = "fmi2ExitInitializationMode",
    terminate: fmi2TerminateTYPE = "fmi2Terminate",
    reset: fmi2ResetTYPE = "fmi2Reset",
    get_real: fmi2GetRealTYPE = "fmi2GetReal",
    get_integer: fmi2GetIntegerTYPE = "fmi2GetInteger",
    get_boolean: fmi2GetBooleanTYPE = "fmi2GetBoolean",
    get_string: fmi2GetStringTYPE = "fmi2GetString",
    set_real: fmi2SetRealTYPE = "fmi2SetReal",
    set_integer: fmi2SetIntegerTYPE = "fmi2SetInteger",
    set_boolean: fmi2SetBooleanTYPE = "fmi2SetBoolean",
    set_string: fmi2SetStringTYPE = "fmi2SetString",
    get_fmu_state: fmi2GetFMUstateTYPE = "fmi2GetFMUstate",
    set_fmu_state: fmi2SetFMUstateTYPE = "fmi2SetFMUstate",
    free_fmu_state: fmi2FreeFMUstateTYPE = "fmi2FreeFMUstate",
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE = "fmi2SerializedFMUstateSize",
    serialize_fmu_state: fmi2SerializeFMUstateTYPE = "fmi2SerializeFMUstate",
    deserialize_fmu_state: fmi2DeSerializeFMUstateTYPE = "fmi2DeSerializeFMUstate",
    get_directional_derivative: fmi2GetDirectionalDerivativeTYPE = "fmi2GetDirectionalDerivative",
    set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE = "fmi2SetRealInputDerivatives",
    get_real_output_derivatives: fmi2GetRealOutputDerivativesTYPE = "fmi2GetRealOutputDerivatives",
    do_step: fmi2DoStepTYPE = "fmi2DoStep",
    cancel_step: fmi2CancelStepTYPE = "fmi2CancelStep",
    get_status: fmi2GetStatusTYPE = "fmi2GetStatus",
    get_real_status: fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
    get_integer_status: fmi2GetIntegerStatusTYPE = "fmi2GetIntegerStatus",
    get_boolean_status: fmi2GetBooleanStatusTYPE = "fmi2GetBooleanStatus",
    get_string_status: fmi2GetStringStatusTYPE = "fmi2GetStringStatus",
}

/// A loaded FMU library with its function table.
pub(crate) struct Library {
    pub(crate) functions: Functions,
    /// What `fmi2GetTypesPlatform` and `fmi2GetVersion` reported at load time.
    pub(crate) types_platform: String,
    pub(crate) version: String,
    // Last field: the table above points into it, and fields drop in declaration order.
    _library: libloading::Library,
}

impl Library {
    /// Loads the library at `path`, resolves all of `fmi2::abi::CS_FUNCTION_NAMES` and checks
    /// that it speaks FMI 2.0 with the default types platform.
    ///
    /// # Safety
    /// Loading a library runs its initialisers, and the resolved symbols are trusted to have
    /// the standard's signatures: the caller asserts the file is an FMI 2.0 FMU binary.
    pub(crate) unsafe fn load(path: &Path) -> Result<Library, ImportErrorKind> {
        // SAFETY: forwarded to the caller (see above).
        let library = unsafe { open(path) }.map_err(|error| ImportErrorKind::LoadLibrary {
            library: path.to_path_buf(),
            error,
        })?;
        let library_name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| path.display().to_string());
        // SAFETY: forwarded to the caller (see above).
        let functions = unsafe { Functions::resolve_all(&library) }.map_err(|missing| {
            ImportErrorKind::MissingSymbols {
                library: library_name,
                missing,
            }
        })?;

        // SAFETY: both functions take no arguments and return a static C string (or, from
        // a broken FMU, NULL, which `owned_c_string` handles).
        let types_platform = unsafe { owned_c_string((functions.get_types_platform)()) };
        if types_platform != abi::TYPES_PLATFORM {
            return Err(ImportErrorKind::Abi {
                function: "fmi2GetTypesPlatform",
                found: types_platform,
                expected: abi::TYPES_PLATFORM,
            });
        }
        // SAFETY: as above.
        let version = unsafe { owned_c_string((functions.get_version)()) };
        if version != abi::VERSION {
            return Err(ImportErrorKind::Abi {
                function: "fmi2GetVersion",
                found: version,
                expected: abi::VERSION,
            });
        }
        Ok(Library {
            functions,
            types_platform,
            version,
            _library: library,
        })
    }
}

/// Opens with every symbol bound now (so a library with unresolvable dependencies fails here
/// with the loader's message, not in the middle of a simulation step) and kept local (so two
/// FMUs exporting the same `fmi2*` names cannot interpose on each other).
#[cfg(unix)]
unsafe fn open(path: &Path) -> Result<libloading::Library, libloading::Error> {
    use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};
    // SAFETY: forwarded to the caller of `Library::load`.
    unsafe { Library::open(Some(path), RTLD_NOW | RTLD_LOCAL) }.map(Into::into)
}

#[cfg(not(unix))]
unsafe fn open(path: &Path) -> Result<libloading::Library, libloading::Error> {
    // SAFETY: forwarded to the caller of `Library::load`.
    unsafe { libloading::Library::new(path) }
}

/// # Safety
/// `ptr` is NULL or a NUL-terminated string valid for the duration of this call.
unsafe fn owned_c_string(ptr: *const c_char) -> String {
    if ptr.is_null() {
        return "(NULL)".to_string();
    }
    // SAFETY: non-NULL and NUL-terminated per this function's contract.
    unsafe { CStr::from_ptr(ptr) }
        .to_string_lossy()
        .into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_resolves_exactly_the_standard_names_in_order() {
        assert_eq!(TABLE_NAMES, abi::CS_FUNCTION_NAMES);
    }
}
