//! Extracting an `.fmu` (a zip archive) without trusting it.
//!
//! Every entry name is checked before anything is written (no absolute paths, `..`, drive
//! prefixes, backslashes, NUL bytes, links or device files), and sizes are enforced on the
//! bytes actually produced while streaming, because a zip header's declared size is just a
//! number the archive's author chose.

use std::collections::HashSet;
use std::fs::{self, File, OpenOptions};
use std::io::{self, BufReader, Read, Write};
use std::path::{Path, PathBuf};

use zip::ZipArchive;

use super::error::{ImportErrorKind, UnsafePath};

/// Resource limits for extraction. The defaults are far above any real FMU of this project
/// (tens of MiB) yet stop a zip bomb long before it can fill a disk.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Bytes written for all entries together.
    pub max_total_size: u64,
    /// Entries in the central directory, folders included.
    pub max_entries: usize,
    /// Largest uncompressed:compressed ratio of one entry. Deflate tops out near 1032:1 and
    /// real FMU contents (XML, shared objects, tables) stay well under 100:1.
    pub max_compression_ratio: u64,
    /// Entries smaller than this (uncompressed) are exempt from the ratio check: a small run
    /// of zeros is harmless however well it compresses.
    pub ratio_exempt_size: u64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_total_size: 512 * 1024 * 1024,
            max_entries: 10_000,
            max_compression_ratio: 200,
            ratio_exempt_size: 1024 * 1024,
        }
    }
}

/// Extracts the archive at `fmu` into the empty folder `dest`.
pub(crate) fn extract(fmu: &Path, dest: &Path, limits: &Limits) -> Result<(), ImportErrorKind> {
    // Linux opens a folder for reading; the zip reader then fails with EINVAL, which says
    // nothing about the cause.
    if fmu.is_dir() {
        return Err(ImportErrorKind::Read(std::io::Error::other(
            "it is a folder, not an .fmu file (an FMU is a zip archive; an unpacked one must \
             be zipped again)",
        )));
    }
    let file = File::open(fmu).map_err(ImportErrorKind::Read)?;
    let mut archive = ZipArchive::new(BufReader::new(file)).map_err(ImportErrorKind::Zip)?;

    let count = archive.len();
    if count > limits.max_entries {
        return Err(ImportErrorKind::TooManyEntries {
            count,
            limit: limits.max_entries,
        });
    }

    // Pass 1, central directory only: refuse the whole archive before writing a byte.
    let mut plan = Vec::with_capacity(count);
    let mut seen = HashSet::new();
    let mut declared: u64 = 0;
    for index in 0..count {
        let entry = archive
            .by_index_data(index)
            .map_err(|error| ImportErrorKind::Entry {
                entry: format!("#{index}"),
                error,
            })?;
        let raw = entry.name_raw();
        let display = String::from_utf8_lossy(raw).into_owned();
        let name = entry.name().map_err(|_| ImportErrorKind::UnsafeEntry {
            entry: display.clone(),
            reason: UnsafePath::NotUtf8,
        })?;
        let components = safe_components(&name).map_err(|reason| ImportErrorKind::UnsafeEntry {
            entry: name.to_string(),
            reason,
        })?;
        let is_dir = entry.is_dir() || name.ends_with('\\');
        let mut executable = false;
        if let Some(mode) = entry.unix_mode() {
            match mode & S_IFMT {
                S_IFLNK => {
                    return Err(ImportErrorKind::Symlink {
                        entry: name.to_string(),
                    })
                }
                // Zero means "type not recorded"; plenty of writers leave it out.
                0 | S_IFREG | S_IFDIR => {}
                _ => {
                    return Err(ImportErrorKind::SpecialFile {
                        entry: name.to_string(),
                        mode,
                    })
                }
            }
            executable = mode & 0o111 != 0;
        }
        let relative: PathBuf = components.iter().collect();
        if !is_dir && !seen.insert(relative.clone()) {
            return Err(ImportErrorKind::DuplicateEntry {
                entry: name.to_string(),
            });
        }
        if !is_dir {
            declared = declared.saturating_add(entry.size());
        }
        plan.push(Planned {
            index,
            name: name.to_string(),
            relative,
            is_dir,
            executable,
        });
    }
    if declared > limits.max_total_size {
        return Err(ImportErrorKind::DeclaredTooLarge {
            declared,
            limit: limits.max_total_size,
        });
    }

    // Pass 2: stream each entry out, counting what the decompressor really produces.
    let mut total: u64 = 0;
    for item in &plan {
        let target = dest.join(&item.relative);
        let extract_err = |error: io::Error| ImportErrorKind::Extract {
            entry: item.name.clone(),
            path: target.clone(),
            error,
        };
        if item.is_dir {
            create_dirs(&target).map_err(extract_err)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            create_dirs(parent).map_err(extract_err)?;
        }
        let mut reader = archive
            .by_index(item.index)
            .map_err(|error| ImportErrorKind::Entry {
                entry: item.name.clone(),
                error,
            })?;
        let compressed = reader.compressed_size();
        let declared = reader.size();
        let mut out = create_file(&target, item.executable).map_err(extract_err)?;
        let entry = Entry {
            name: &item.name,
            compressed,
            declared,
        };
        copy_limited(&mut reader, &mut out, &entry, limits, &mut total).map_err(|e| match e {
            CopyError::Kind(kind) => kind,
            CopyError::Write(error) => extract_err(error),
        })?;
        out.flush().map_err(extract_err)?;
    }
    Ok(())
}

/// What the size checks need to know about the entry being streamed.
struct Entry<'a> {
    name: &'a str,
    compressed: u64,
    declared: u64,
}

enum CopyError {
    Kind(ImportErrorKind),
    Write(io::Error),
}

/// Copies one entry, counting the bytes the decompressor really produces against the
/// archive-wide `total` and the entry's compression ratio. Nothing past a limit is written.
fn copy_limited(
    reader: &mut impl Read,
    out: &mut impl Write,
    entry: &Entry<'_>,
    limits: &Limits,
    total: &mut u64,
) -> Result<u64, CopyError> {
    let mut buf = vec![0u8; 64 * 1024];
    let mut written: u64 = 0;
    loop {
        let n = match reader.read(&mut buf) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(error) => {
                return Err(CopyError::Kind(ImportErrorKind::Decompress {
                    entry: entry.name.to_string(),
                    error,
                }))
            }
        };
        let chunk = n as u64;
        if total.saturating_add(chunk) > limits.max_total_size {
            return Err(CopyError::Kind(ImportErrorKind::TooLarge {
                entry: entry.name.to_string(),
                declared: entry.declared,
                limit: limits.max_total_size,
            }));
        }
        let expanded = written + chunk;
        if expanded > limits.ratio_exempt_size
            && expanded
                > entry
                    .compressed
                    .saturating_mul(limits.max_compression_ratio)
        {
            return Err(CopyError::Kind(ImportErrorKind::CompressionRatio {
                entry: entry.name.to_string(),
                compressed: entry.compressed,
                expanded,
                limit: limits.max_compression_ratio,
            }));
        }
        out.write_all(&buf[..n]).map_err(CopyError::Write)?;
        written = expanded;
        *total += chunk;
    }
    out.flush().map_err(CopyError::Write)?;
    Ok(written)
}

struct Planned {
    index: usize,
    name: String,
    relative: PathBuf,
    is_dir: bool,
    executable: bool,
}

const S_IFMT: u32 = 0o170_000;
const S_IFLNK: u32 = 0o120_000;
const S_IFREG: u32 = 0o100_000;
const S_IFDIR: u32 = 0o040_000;

/// The normal components of an entry name, or why it cannot be used as a relative path.
///
/// Stricter than `zip`'s `enclosed_name`, which accepts `a/../b`: an FMU has no reason to
/// contain a `..`, and a name that needs resolving is a name that is trying something.
///
/// A backslash counts as a separator, as the FMI guides ask of importers (some Windows tools
/// write `binaries\win64\M.dll`). Every check then runs on the split name, so `..\x`,
/// `\\server\share` and `C:\x` are refused as the traversal, absolute path and drive
/// prefix they are on Windows, instead of slipping through as one odd file name.
pub(crate) fn safe_components(name: &str) -> Result<Vec<&str>, UnsafePath> {
    if name.is_empty() {
        return Err(UnsafePath::Empty);
    }
    if name.contains('\0') {
        return Err(UnsafePath::Nul);
    }
    let is_separator = |c: char| c == '/' || c == '\\';
    if name.starts_with(is_separator) {
        return Err(UnsafePath::Absolute);
    }
    let first = name.split(is_separator).next().unwrap_or_default();
    let bytes = first.as_bytes();
    if bytes.len() >= 2 && bytes[0].is_ascii_alphabetic() && bytes[1] == b':' {
        return Err(UnsafePath::DrivePrefix);
    }
    let mut components = Vec::new();
    for part in name.split(is_separator) {
        match part {
            "" | "." => {}
            ".." => return Err(UnsafePath::ParentDir),
            _ => components.push(part),
        }
    }
    if components.is_empty() {
        return Err(UnsafePath::Empty);
    }
    Ok(components)
}

fn create_dirs(dir: &Path) -> io::Result<()> {
    let mut builder = fs::DirBuilder::new();
    builder.recursive(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::DirBuilderExt;
        builder.mode(0o700);
    }
    builder.create(dir)
}

/// `create_new`: an existing path (a duplicate that normalised to the same name, or a
/// folder of that name) is an error, never something to write through.
fn create_file(path: &Path, executable: bool) -> io::Result<File> {
    let mut options = OpenOptions::new();
    options.write(true).create_new(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.mode(if executable { 0o700 } else { 0o600 });
    }
    #[cfg(not(unix))]
    let _ = executable;
    options.open(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A decompressor that produces more than its header declared must still be stopped at
    /// the cap, with nothing beyond it written.
    #[test]
    fn streaming_cap_holds_whatever_the_header_says() {
        let limits = Limits {
            max_total_size: 8 << 20,
            ..Limits::default()
        };
        let entry = Entry {
            name: "resources/zeros.bin",
            compressed: 1 << 20,
            declared: 1024,
        };
        let mut reader = io::repeat(0).take(100 << 20);
        let mut out = Vec::new();
        let mut total = 0;
        let err = copy_limited(&mut reader, &mut out, &entry, &limits, &mut total);
        assert!(matches!(
            err,
            Err(CopyError::Kind(ImportErrorKind::TooLarge {
                declared: 1024,
                ..
            }))
        ));
        assert!(out.len() as u64 <= limits.max_total_size);
        assert_eq!(total, out.len() as u64);
    }

    #[test]
    fn streaming_cap_counts_earlier_entries() {
        let limits = Limits {
            max_total_size: 1000,
            ..Limits::default()
        };
        let entry = Entry {
            name: "b",
            compressed: 100,
            declared: 100,
        };
        let mut total = 950;
        let mut out = Vec::new();
        let err = copy_limited(
            &mut io::repeat(1).take(100),
            &mut out,
            &entry,
            &limits,
            &mut total,
        );
        assert!(matches!(
            err,
            Err(CopyError::Kind(ImportErrorKind::TooLarge { .. }))
        ));
        assert!(out.is_empty());
    }

    #[test]
    fn ratio_is_enforced_past_the_exempt_size() {
        let limits = Limits::default();
        let entry = Entry {
            name: "z",
            compressed: 1000,
            declared: 0,
        };
        let mut total = 0;
        let mut out = io::sink();
        let err = copy_limited(
            &mut io::repeat(0).take(4 << 20),
            &mut out,
            &entry,
            &limits,
            &mut total,
        );
        assert!(matches!(
            err,
            Err(CopyError::Kind(ImportErrorKind::CompressionRatio {
                limit: 200,
                ..
            }))
        ));
        // Under the exempt size, any ratio is fine.
        let mut total = 0;
        let small = copy_limited(
            &mut io::repeat(0).take(512 << 10),
            &mut out,
            &entry,
            &limits,
            &mut total,
        );
        assert!(matches!(small, Ok(n) if n == 512 << 10));
    }

    #[test]
    fn ordinary_names_pass() {
        assert_eq!(
            safe_components("binaries/linux64/M.so"),
            Ok(vec!["binaries", "linux64", "M.so"])
        );
        assert_eq!(
            safe_components("./modelDescription.xml"),
            Ok(vec!["modelDescription.xml"])
        );
        assert_eq!(safe_components("resources/"), Ok(vec!["resources"]));
        assert_eq!(safe_components("a//b"), Ok(vec!["a", "b"]));
        assert_eq!(
            safe_components("resources/a:b"),
            Ok(vec!["resources", "a:b"])
        );
    }

    #[test]
    fn hostile_names_fail_with_their_reason() {
        assert_eq!(safe_components(""), Err(UnsafePath::Empty));
        assert_eq!(safe_components("./"), Err(UnsafePath::Empty));
        assert_eq!(safe_components("/etc/passwd"), Err(UnsafePath::Absolute));
        assert_eq!(safe_components("../x"), Err(UnsafePath::ParentDir));
        assert_eq!(safe_components("a/../../x"), Err(UnsafePath::ParentDir));
        assert_eq!(safe_components("a/.."), Err(UnsafePath::ParentDir));
        assert_eq!(
            safe_components("C:/Windows/x"),
            Err(UnsafePath::DrivePrefix)
        );
        assert_eq!(safe_components("c:x"), Err(UnsafePath::DrivePrefix));
        assert_eq!(safe_components("..\\x"), Err(UnsafePath::ParentDir));
        assert_eq!(safe_components("a\\..\\..\\x"), Err(UnsafePath::ParentDir));
        assert_eq!(
            safe_components("\\\\server\\share"),
            Err(UnsafePath::Absolute)
        );
        assert_eq!(safe_components("\\x"), Err(UnsafePath::Absolute));
        assert_eq!(safe_components("C:\\x"), Err(UnsafePath::DrivePrefix));
        assert_eq!(safe_components("a\0b"), Err(UnsafePath::Nul));
    }
}
