//! MuJoCo for the 3D plant: `libmujoco` and its headers, taken from PyPI's `mujoco` wheel
//! (the only registry this project may reach that ships the library), unpacked into
//! `target/mujoco/`:
//!
//! - `lib/libmujoco.so.<version>` (the library's soname) and `lib/libmujoco.so` beside it,
//!   the directory `mujoco-rs` links against (`MUJOCO_DYNAMIC_LINK_DIR` in
//!   `.cargo/config.toml` points there);
//! - `include/mujoco/*.h`;
//! - `licenses/` (MuJoCo's Apache-2.0 licence and its third-party notices), which the FMU
//!   carries in `documentation/`.
//!
//! The version is pinned here and in `tests/python/requirements.txt` (the test oracle), and
//! must be the one `mujoco-rs` was generated for (`7.0.0+mj-3.17.0`): the Rust bindings
//! describe that version's structs.

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};

use crate::fmus::target_dir;
use crate::run_cmd;

/// The MuJoCo release the bindings (`mujoco-rs 7.0.0+mj-3.17.0`) describe.
pub const VERSION: &str = "3.17.0";

/// `target/mujoco`, the unpacked library.
pub fn dir(root: &Path) -> PathBuf {
    target_dir(root).join("mujoco")
}

/// The library's file name, as its soname says.
pub fn library_name() -> String {
    format!("libmujoco.so.{VERSION}")
}

/// Makes sure `target/mujoco/` holds this version's library, headers and licences; returns
/// the `lib/` directory.
pub fn ensure(root: &Path) -> Result<PathBuf> {
    let base = dir(root);
    let lib = base.join("lib");
    let stamp = base.join(".version");
    if fs::read_to_string(&stamp).ok().as_deref() == Some(VERSION)
        && lib.join(library_name()).is_file()
        && lib.join("libmujoco.so").exists()
    {
        return Ok(lib);
    }
    let download = base.join("download");
    if download.exists() {
        fs::remove_dir_all(&download)
            .with_context(|| format!("cannot clear {}", download.display()))?;
    }
    fs::create_dir_all(&download)
        .with_context(|| format!("cannot create {}", download.display()))?;
    let python = pip_python(&base)?;
    println!(
        "xtask: fetching MuJoCo {VERSION} (PyPI wheel) into {}",
        base.display()
    );
    run_cmd(
        Command::new(&python)
            .args([
                "-m",
                "pip",
                "download",
                "--quiet",
                "--disable-pip-version-check",
                "--no-deps",
                "--only-binary=:all:",
                &format!("mujoco=={VERSION}"),
                "-d",
            ])
            .arg(&download),
    )
    .context("downloading the mujoco wheel from PyPI (python3 with pip is needed)")?;
    let wheel = fs::read_dir(&download)
        .with_context(|| format!("cannot list {}", download.display()))?
        .flatten()
        .map(|e| e.path())
        .find(|p| p.extension().is_some_and(|e| e == "whl"))
        .with_context(|| format!("pip left no wheel in {}", download.display()))?;
    unpack(&wheel, &base)?;
    let link = lib.join("libmujoco.so");
    if link.exists() || link.symlink_metadata().is_ok() {
        fs::remove_file(&link).with_context(|| format!("cannot replace {}", link.display()))?;
    }
    std::os::unix::fs::symlink(library_name(), &link)
        .with_context(|| format!("cannot link {}", link.display()))?;
    fs::remove_dir_all(&download).ok();
    fs::write(&stamp, VERSION).with_context(|| format!("cannot write {}", stamp.display()))?;
    Ok(lib)
}

/// A Python whose `-m pip` works: the host's (`$PYTHON` or `python3`) if it has pip, else a
/// small venv of its own under `target/mujoco/` (Debian's python3 ships pip only in the venv
/// module's ensurepip, not system-wide).
fn pip_python(base: &Path) -> Result<PathBuf> {
    let host = PathBuf::from(std::env::var("PYTHON").unwrap_or_else(|_| "python3".into()));
    let has_pip = |python: &Path| {
        Command::new(python)
            .args(["-m", "pip", "--version"])
            .output()
            .is_ok_and(|o| o.status.success())
    };
    if has_pip(&host) {
        return Ok(host);
    }
    let venv = base.join("pip-venv");
    let python = venv.join("bin").join("python");
    if !has_pip(&python) {
        run_cmd(Command::new(&host).args(["-m", "venv"]).arg(&venv))
            .context("creating a venv for pip (is python3 with the venv module installed?)")?;
    }
    Ok(python)
}

/// Copies the library, the headers and the licences out of the wheel (a zip archive).
fn unpack(wheel: &Path, base: &Path) -> Result<()> {
    let file = fs::File::open(wheel).with_context(|| format!("cannot open {}", wheel.display()))?;
    let mut zip =
        zip::ZipArchive::new(file).with_context(|| format!("{} is no zip", wheel.display()))?;
    let library = format!("mujoco/{}", library_name());
    let licences = format!("mujoco-{VERSION}.dist-info/licenses/");
    let mut found_library = false;
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .with_context(|| format!("{}: entry {i}", wheel.display()))?;
        let name = entry
            .name()
            .with_context(|| format!("{}: entry {i} has no readable name", wheel.display()))?
            .to_string();
        let dest = if name == library {
            found_library = true;
            base.join("lib").join(library_name())
        } else if let Some(rest) = name.strip_prefix("mujoco/include/") {
            base.join("include").join(rest)
        } else if let Some(rest) = name.strip_prefix(&licences) {
            base.join("licenses").join(rest)
        } else {
            continue;
        };
        if entry.is_dir() || name.ends_with('/') {
            continue;
        }
        if let Some(parent) = dest.parent() {
            fs::create_dir_all(parent)
                .with_context(|| format!("cannot create {}", parent.display()))?;
        }
        let mut bytes = Vec::new();
        entry
            .read_to_end(&mut bytes)
            .with_context(|| format!("{}: cannot read {name}", wheel.display()))?;
        fs::write(&dest, bytes).with_context(|| format!("cannot write {}", dest.display()))?;
    }
    if !found_library {
        bail!("{} holds no {library}", wheel.display());
    }
    Ok(())
}
