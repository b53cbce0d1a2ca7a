//! `fmuResourceLocation`: the `resources/` folder as a `file:` URI (RFC 8089), the form
//! FMI 2.0 section 2.1.5 asks for.

use std::path::Path;

/// `file:///abs/path/` for an absolute directory, percent-encoding every byte outside the
/// URI's unreserved set (plus `/`), with the trailing slash that marks a directory so an FMU
/// may append a file name directly.
///
/// Returns `None` for a relative path: a relative URI would be resolved against whatever the
/// FMU thinks its base is.
pub fn directory_uri(dir: &Path) -> Option<String> {
    if !dir.is_absolute() {
        return None;
    }
    let mut uri = String::from("file://");
    for component in path_segments(dir) {
        uri.push('/');
        percent_encode(&component, &mut uri);
    }
    uri.push('/');
    Some(uri)
}

#[cfg(unix)]
fn path_segments(dir: &Path) -> Vec<Vec<u8>> {
    use std::os::unix::ffi::OsStrExt;
    use std::path::Component;
    dir.components()
        .filter_map(|c| match c {
            Component::Normal(s) => Some(s.as_bytes().to_vec()),
            _ => None,
        })
        .collect()
}

#[cfg(windows)]
fn path_segments(dir: &Path) -> Vec<Vec<u8>> {
    use std::path::{Component, Prefix};
    // `file:///C:/dir/`: the drive letter becomes the first segment, kept as written.
    dir.components()
        .filter_map(|c| match c {
            Component::Prefix(p) => match p.kind() {
                Prefix::Disk(d) | Prefix::VerbatimDisk(d) => {
                    Some(format!("{}:", char::from(d)).into_bytes())
                }
                _ => None,
            },
            Component::Normal(s) => Some(s.to_string_lossy().into_owned().into_bytes()),
            _ => None,
        })
        .collect()
}

fn percent_encode(bytes: &[u8], out: &mut String) {
    const HEX: &[u8; 16] = b"0123456789ABCDEF";
    for &b in bytes {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(char::from(b));
        } else if cfg!(windows) && b == b':' {
            out.push(':');
        } else {
            out.push('%');
            out.push(char::from(HEX[usize::from(b >> 4)]));
            out.push(char::from(HEX[usize::from(b & 0x0f)]));
        }
    }
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn plain_path_gets_three_slashes_and_a_trailing_one() {
        assert_eq!(
            directory_uri(Path::new("/tmp/x/resources")).as_deref(),
            Some("file:///tmp/x/resources/")
        );
    }

    #[test]
    fn reserved_and_non_ascii_bytes_are_percent_encoded() {
        assert_eq!(
            directory_uri(Path::new("/tmp/a b/50%/é#?")).as_deref(),
            Some("file:///tmp/a%20b/50%25/%C3%A9%23%3F/")
        );
    }

    #[test]
    fn root_and_relative() {
        assert_eq!(directory_uri(Path::new("/")).as_deref(), Some("file:///"));
        assert_eq!(directory_uri(Path::new("tmp/x")), None);
    }
}
