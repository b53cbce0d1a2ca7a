//! An FMU must not read the process environment: its behaviour is fixed by its
//! modelDescription, its parameters and its inputs, so the same FMU gives the same results
//! in any master and on any machine. This scans every source file of the FMU crates
//! (including their `#[cfg(test)]` modules) for run-time environment reads and fails naming
//! each file and line. `env!(...)` and `option_env!(...)` are compile-time and allowed.

use std::path::{Path, PathBuf};

use tests::workspace_root;

/// The FMU crates' source folders. A folder that does not exist (yet) is skipped.
const FMU_SOURCES: &[&str] = &[
    "fmu-plant/src",
    "fmu-plant/fmu-plant-3d/src",
    "fmu-plant/fmu-bridge/src",
    "fmu-controller/src",
    "fmu-controller/fmu-mpc/src",
    "fmu-controller/fmu-tracker/src",
];

/// Run-time reads of the environment, as they appear in code with its whitespace removed
/// (comments and string literals are blanked before matching). Any path into `std::env` is
/// refused, not only `var`: `temp_dir` and `current_dir` depend on the environment too, and
/// `env::` after `use std::{env, ..}` is caught by the reads themselves.
const FORBIDDEN: &[&str] = &[
    "std::env",
    "env::var(",
    "env::var_os(",
    "env::vars(",
    "env::vars_os(",
    "env::var::<",
    "getenv(",
    "secure_getenv(",
];

#[test]
fn no_fmu_source_reads_the_environment() {
    let root = workspace_root();
    let mut files = Vec::new();
    let mut scanned_dirs = 0;
    for dir in FMU_SOURCES {
        let dir = root.join(dir);
        if dir.is_dir() {
            scanned_dirs += 1;
            rust_files(&dir, &mut files);
        }
    }
    assert!(
        scanned_dirs >= 5,
        "the FMU source folders moved: update FMU_SOURCES"
    );
    assert!(
        !files.is_empty(),
        "no Rust source found under the FMU crates"
    );

    let mut hits = Vec::new();
    for file in &files {
        let text =
            std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        for (line, what) in environment_reads(&text) {
            let shown = file.strip_prefix(&root).unwrap_or(file);
            hits.push(format!(
                "{}:{line}: reads the environment ({what})",
                shown.display()
            ));
        }
    }
    assert!(
        hits.is_empty(),
        "FMU code must not read the process environment (make it a parameter instead):\n{}",
        hits.join("\n")
    );
}

#[test]
fn the_scanner_finds_reads_and_ignores_comments_strings_and_env_macros() {
    let src = r####"
use std::path::Path;
const A: &str = env!("CARGO_PKG_NAME"); // env::var("X") in a comment
const B: Option<&str> = option_env!("Y");
/* std::env::var("Z") in a block comment */
fn f() -> String {
    let s = "std::env::var(\"W\")";
    let r = r#"env::var_os("V")"#;
    let c = '"';
    let q = '\'';
    let x = std::env::var("START_LOW").is_ok();
    let y = env::var_os("HOME");
    let z: Vec<_> = std::env::vars().collect();
    let t = std::env::temp_dir();
    format!("{s}{r}{c}{q}{x}{y:?}{z:?}{t:?}")
}
fn g<'a>(v: &'a str) -> &'a str { v }
use std::{collections::HashMap, env};
fn h() -> Option<std::ffi::OsString> { env :: var_os("U") }
"####;
    let found: Vec<usize> = environment_reads(src).into_iter().map(|(l, _)| l).collect();
    assert_eq!(found, vec![11, 12, 13, 14, 19]);
}

/// Every `.rs` file below `dir`.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The (1-based) lines of `text` holding a forbidden read, with the pattern found.
fn environment_reads(text: &str) -> Vec<(usize, &'static str)> {
    let code = blank_comments_and_strings(text);
    let mut hits = Vec::new();
    for (i, line) in code.lines().enumerate() {
        let squeezed: String = line.chars().filter(|c| !c.is_whitespace()).collect();
        if let Some(what) = FORBIDDEN.iter().find(|p| squeezed.contains(*p)) {
            hits.push((i + 1, *what));
        }
    }
    hits
}

/// `text` with comments and the contents of string and character literals replaced by
/// spaces, line breaks kept, so that matches in the result are code and keep their lines.
fn blank_comments_and_strings(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let blank = |c: char| if c == '\n' { '\n' } else { ' ' };
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            // Block comments nest in Rust.
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && !chars[..i]
                .last()
                .is_some_and(|p| p.is_alphanumeric() || *p == '_')
            && raw_string_hashes(&chars[i + 1..]).is_some()
        {
            let hashes = raw_string_hashes(&chars[i + 1..]).unwrap_or(0);
            let opening = 2 + hashes;
            out.extend(std::iter::repeat_n(' ', opening));
            i += opening;
            while i < chars.len() {
                if chars[i] == '"'
                    && chars[i + 1..]
                        .iter()
                        .take(hashes)
                        .filter(|&&h| h == '#')
                        .count()
                        == hashes
                {
                    out.extend(std::iter::repeat_n(' ', 1 + hashes));
                    i += 1 + hashes;
                    break;
                }
                out.push(blank(chars[i]));
                i += 1;
            }
        } else if c == '"' {
            out.push(' ');
            i += 1;
            while i < chars.len() {
                if chars[i] == '\\' {
                    out.push(' ');
                    if let Some(&e) = chars.get(i + 1) {
                        out.push(blank(e));
                    }
                    i += 2;
                } else if chars[i] == '"' {
                    out.push(' ');
                    i += 1;
                    break;
                } else {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
        } else if c == '\'' {
            // A character literal ('x', '\n', '\u{..}') or a lifetime ('a).
            let len = if next == Some('\\') {
                chars
                    .get(i + 3..)
                    .and_then(|rest| rest.iter().position(|&ch| ch == '\''))
                    .map(|p| p + 4)
            } else if chars.get(i + 2) == Some(&'\'') {
                Some(3)
            } else {
                None
            };
            match len {
                Some(n) => {
                    out.extend(std::iter::repeat_n(' ', n));
                    i += n;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// For a raw string starting after its `r`, the number of `#` before its opening quote.
fn raw_string_hashes(after_r: &[char]) -> Option<usize> {
    let hashes = after_r.iter().take_while(|&&c| c == '#').count();
    (after_r.get(hashes) == Some(&'"')).then_some(hashes)
}
