//! An FMU on disk: unpacked ([`UnpackedFmu`]: archive checked and extracted,
//! modelDescription.xml read, no code of it run) and then loaded ([`Fmu`]: its binary
//! loaded, ready to instantiate).

use std::fs;
use std::mem::ManuallyDrop;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use model_description::{CoSimulation, ModelDescription};
use tempfile::TempDir;

use super::archive::{self, Limits};
use super::error::{ImportError, ImportErrorKind};
use super::instance::{self, Instance};
use super::library::{Library, LIBRARY_SUFFIX, PLATFORM};
use super::logger::VariableNames;
use super::uri;

/// How to open an FMU.
#[derive(Clone, Debug, Default)]
pub struct OpenOptions {
    /// Extraction limits (entries, sizes, compression ratio).
    pub limits: Limits,
    /// Where the private extraction folder is created; the system's temporary folder when
    /// `None`.
    pub temp_root: Option<PathBuf>,
}

/// An FMU extracted into a private temporary folder (mode 0700, removed on drop) with its
/// modelDescription.xml parsed. Nothing from the FMU has been executed yet, which makes this
/// the stage to inspect an FMU one does not trust.
#[derive(Debug)]
pub struct UnpackedFmu {
    path: PathBuf,
    description: ModelDescription,
    dir: TempDir,
}

impl UnpackedFmu {
    /// Extracts the archive safely (zip-slip and zip-bomb checks) and parses its
    /// modelDescription.xml; loads no code.
    pub fn open(path: impl AsRef<Path>, options: &OpenOptions) -> Result<UnpackedFmu, ImportError> {
        let path = path.as_ref();
        let fail = |kind| ImportError::new(path, kind);

        let root = match &options.temp_root {
            Some(root) => root.clone(),
            None => std::env::temp_dir(),
        };
        // A relative TMPDIR would make the resource URI relative, and the FMU would resolve
        // it against its own idea of the working directory.
        let root = std::path::absolute(&root).map_err(|error| {
            fail(ImportErrorKind::TempDir {
                dir: root.clone(),
                error,
            })
        })?;
        let dir = private_temp_dir(&root).map_err(|error| {
            fail(ImportErrorKind::TempDir {
                dir: root.clone(),
                error,
            })
        })?;

        archive::extract(path, dir.path(), &options.limits).map_err(fail)?;

        let xml_path = dir.path().join("modelDescription.xml");
        if !xml_path.is_file() {
            return Err(fail(ImportErrorKind::MissingModelDescription));
        }
        let bytes =
            fs::read(&xml_path).map_err(|e| fail(ImportErrorKind::ReadModelDescription(e)))?;
        let xml = String::from_utf8(bytes).map_err(|e| {
            fail(ImportErrorKind::ModelDescriptionEncoding {
                offset: e.utf8_error().valid_up_to(),
            })
        })?;
        let xml = xml.strip_prefix('\u{feff}').unwrap_or(&xml);
        let description = model_description::parse(xml)
            .map_err(|e| fail(ImportErrorKind::ModelDescription(e)))?;

        Ok(UnpackedFmu {
            path: path.to_path_buf(),
            description,
            dir,
        })
    }

    /// The `.fmu` file this came from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Its parsed modelDescription.xml.
    pub fn model_description(&self) -> &ModelDescription {
        &self.description
    }

    /// The extraction folder.
    pub fn dir(&self) -> &Path {
        self.dir.path()
    }

    /// The platforms under `binaries/`, each with the files it holds, e.g.
    /// `("linux64", ["M.so"])`, sorted.
    pub fn platforms(&self) -> Vec<(String, Vec<String>)> {
        list_platforms(self.dir.path())
    }

    /// Where the co-simulation binary for this platform must be, relative to the FMU root.
    /// `None` when the FMU has no `<CoSimulation>`.
    pub fn binary_relative_path(&self) -> Option<String> {
        let cs = self.description.co_simulation.as_ref()?;
        Some(format!(
            "binaries/{PLATFORM}/{}.{LIBRARY_SUFFIX}",
            cs.model_identifier
        ))
    }

    /// Loads the co-simulation binary for this platform, resolving all FMI 2.0 functions.
    ///
    /// This runs the FMU's code (its library initialisers) in this process.
    pub fn load(self) -> Result<Fmu, ImportError> {
        let fail = |kind| ImportError::new(&self.path, kind);
        let cs = match &self.description.co_simulation {
            Some(cs) => cs.clone(),
            None => {
                return Err(fail(ImportErrorKind::NotCoSimulation {
                    model_exchange: self.description.model_exchange_identifier.clone(),
                }))
            }
        };
        if !is_c_identifier(&cs.model_identifier) {
            return Err(fail(ImportErrorKind::ModelIdentifier(
                cs.model_identifier.clone(),
            )));
        }
        if self.description.guid.contains('\0') {
            return Err(fail(ImportErrorKind::GuidNul));
        }
        let relative = format!(
            "binaries/{PLATFORM}/{}.{LIBRARY_SUFFIX}",
            cs.model_identifier
        );
        let binary = self.dir.path().join(&relative);
        if !binary.is_file() {
            let available = list_platforms(self.dir.path())
                .into_iter()
                .map(|(platform, files)| {
                    if files.is_empty() {
                        format!("{platform} (empty)")
                    } else {
                        format!("{platform} ({})", files.join(", "))
                    }
                })
                .collect();
            return Err(fail(ImportErrorKind::MissingBinary {
                expected: relative,
                available,
            }));
        }

        let resources = self.dir.path().join("resources");
        // FMUs may assume the folder they are pointed at exists, even when they ship none.
        if !resources.is_dir() {
            fs::create_dir(&resources).map_err(|error| {
                fail(ImportErrorKind::Extract {
                    entry: "resources/".to_string(),
                    path: resources.clone(),
                    error,
                })
            })?;
        }
        let resource_uri = uri::directory_uri(&resources)
            .ok_or_else(|| fail(ImportErrorKind::ResourceLocation(resources.clone())))?;

        // SAFETY: the file is the FMU's binary for this platform, which the FMU (by being an
        // FMI 2.0 co-simulation FMU) declares to export the standard's functions with the
        // standard's signatures. Running its initialisers is what importing an FMU means.
        let library = unsafe { Library::load(&binary) }.map_err(fail)?;

        Ok(Fmu {
            path: self.path,
            names: Arc::new(VariableNames::of(&self.description)),
            description: self.description,
            co_simulation: cs,
            resource_uri,
            dir_path: self.dir.path().to_path_buf(),
            shared: Arc::new(Shared {
                library: ManuallyDrop::new(library),
                fatal: AtomicBool::new(false),
                live_instances: AtomicUsize::new(0),
                _dir: self.dir,
            }),
        })
    }
}

/// A loaded co-simulation FMU. Instances keep what they need alive by themselves, so this
/// may be dropped before them: the library is unloaded, and then the extraction folder
/// removed, when the last of the `Fmu` and its instances is gone.
#[derive(Debug)]
pub struct Fmu {
    path: PathBuf,
    names: Arc<VariableNames>,
    description: ModelDescription,
    co_simulation: CoSimulation,
    resource_uri: String,
    dir_path: PathBuf,
    shared: Arc<Shared>,
}

impl Fmu {
    /// Opens, extracts and loads with default limits.
    pub fn open(path: impl AsRef<Path>) -> Result<Fmu, ImportError> {
        Fmu::open_with(path, &OpenOptions::default())
    }

    /// Opens, extracts and loads with these options.
    pub fn open_with(path: impl AsRef<Path>, options: &OpenOptions) -> Result<Fmu, ImportError> {
        UnpackedFmu::open(path, options)?.load()
    }

    /// The `.fmu` file this came from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Its parsed modelDescription.xml.
    pub fn model_description(&self) -> &ModelDescription {
        &self.description
    }

    /// The `<CoSimulation>` capabilities (always present on a loaded FMU).
    pub fn co_simulation(&self) -> &CoSimulation {
        &self.co_simulation
    }

    /// The extraction folder.
    pub fn dir(&self) -> &Path {
        &self.dir_path
    }

    /// The `fmuResourceLocation` passed to every instance, e.g. `file:///tmp/fmi-master-fmu-x/resources/`.
    pub fn resource_uri(&self) -> &str {
        &self.resource_uri
    }

    /// What the binary's `fmi2GetTypesPlatform` returned (checked to be "default").
    pub fn types_platform(&self) -> &str {
        &self.shared.library.types_platform
    }

    /// What the binary's `fmi2GetVersion` returned (checked to be "2.0").
    pub fn version(&self) -> &str {
        &self.shared.library.version
    }

    /// Whether a call into this FMU has returned fmi2Fatal, after which FMI 2.0 allows no
    /// further calls to any of its instances.
    pub fn is_fatal(&self) -> bool {
        self.shared.fatal.load(Ordering::Acquire)
    }

    /// `fmi2Instantiate` as a co-simulation slave, with the modelDescription's GUID and this
    /// FMU's resource location.
    pub fn instantiate(
        &self,
        name: &str,
        visible: bool,
        logging_on: bool,
    ) -> Result<Instance, ImportError> {
        instance::instantiate(
            instance::Spec {
                fmu_path: &self.path,
                guid: &self.description.guid,
                resource_uri: &self.resource_uri,
                co_simulation: &self.co_simulation,
                names: &self.names,
            },
            self.shared.clone(),
            name,
            visible,
            logging_on,
        )
    }
}

/// What an FMU and all its instances share. Dropped when the last of them goes: first the
/// library is unloaded (in `Drop`), then the extraction folder is removed (the field).
pub(crate) struct Shared {
    library: ManuallyDrop<Library>,
    pub(crate) fatal: AtomicBool,
    pub(crate) live_instances: AtomicUsize,
    _dir: TempDir,
}

impl Shared {
    pub(crate) fn library(&self) -> &Library {
        &self.library
    }
}

impl Drop for Shared {
    fn drop(&mut self) {
        // After fmi2Fatal the FMU's state is undefined, and it may have threads or handlers
        // still pointing into its code: unmapping it could turn an error into a crash.
        // Leaking one library after a fatal error is the lesser harm.
        if !*self.fatal.get_mut() {
            // SAFETY: this is the last use of the library: every instance holds an Arc to
            // this struct, so none is left, and `library` is not touched again.
            unsafe { ManuallyDrop::drop(&mut self.library) };
        }
    }
}

impl std::fmt::Debug for Shared {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Shared")
            .field("fatal", &self.fatal)
            .field("live_instances", &self.live_instances)
            .finish_non_exhaustive()
    }
}

fn private_temp_dir(root: &Path) -> std::io::Result<TempDir> {
    let mut builder = tempfile::Builder::new();
    builder.prefix("fmi-master-fmu-");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(fs::Permissions::from_mode(0o700));
    }
    builder.tempdir_in(root)
}

fn list_platforms(dir: &Path) -> Vec<(String, Vec<String>)> {
    let Ok(entries) = fs::read_dir(dir.join("binaries")) else {
        return Vec::new();
    };
    let mut platforms: Vec<(String, Vec<String>)> = entries
        .filter_map(Result::ok)
        .filter(|e| e.path().is_dir())
        .map(|e| {
            let mut files: Vec<String> = fs::read_dir(e.path())
                .map(|files| {
                    files
                        .filter_map(Result::ok)
                        .map(|f| f.file_name().to_string_lossy().into_owned())
                        .collect()
                })
                .unwrap_or_default();
            files.sort();
            (e.file_name().to_string_lossy().into_owned(), files)
        })
        .collect();
    platforms.sort();
    platforms
}

/// FMI 2.0 requires modelIdentifier to be usable as a C function-name prefix; checking it
/// also keeps an attacker's `../../x` out of the binary's path.
fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_identifiers() {
        assert!(is_c_identifier("FirstOrder"));
        assert!(is_c_identifier("_x1"));
        assert!(!is_c_identifier(""));
        assert!(!is_c_identifier("1abc"));
        assert!(!is_c_identifier("../../x"));
        assert!(!is_c_identifier("a.b"));
    }
}
