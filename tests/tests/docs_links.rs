//! Every relative link in README.md and docs/**/*.md points at a file or folder that exists,
//! and every `#anchor` at a heading (or an explicit `<a id>` / `<a name>`) of the page it
//! names, with GitHub's heading slugs. Links inside code (fenced blocks and `code spans`) and
//! links to other sites are not checked. A failure names the file, the line and the link.

use std::collections::{HashMap, HashSet};
use std::path::{Component, Path, PathBuf};

use tests::workspace_root;

#[test]
fn every_relative_link_and_anchor_in_the_docs_resolves() {
    let root = workspace_root();
    let mut pages = vec![root.join("README.md")];
    markdown_files(&root.join("docs"), &mut pages);
    let mut anchors: HashMap<PathBuf, HashSet<String>> = HashMap::new();
    let mut broken = Vec::new();
    let mut checked = 0;
    for page in &pages {
        let text =
            std::fs::read_to_string(page).unwrap_or_else(|e| panic!("{}: {e}", page.display()));
        let shown = page
            .strip_prefix(&root)
            .unwrap_or(page)
            .display()
            .to_string();
        for link in links(&text) {
            checked += 1;
            if let Err(why) = check(&root, page, &link.target, &mut anchors) {
                broken.push(format!("{shown}:{}: ({}): {why}", link.line, link.target));
            }
        }
    }
    assert!(checked > 0, "no links found: is the scanner broken?");
    assert!(
        broken.is_empty(),
        "{} broken link(s):\n{}",
        broken.len(),
        broken.join("\n")
    );
}

#[test]
fn slugs_follow_github() {
    let slugs = heading_anchors(
        "# a1-jump — continuous jumping\n\
         ## The plant FMU, A1Plant\n\
         ## `cargo xtask run` and `cargo xtask test`\n\
         ## Cases I–III, through the FMUs\n\
         ## Usage\n\
         ## Usage\n\
         ```\n\
         ## not a heading\n\
         ```\n\
         ### [Linked](other.md) **bold** snake_case\n\
         ## Trailing hashes ##\n\
         <a id=\"explicit\"></a>\n",
    );
    for s in [
        "a1-jump--continuous-jumping",
        "the-plant-fmu-a1plant",
        "cargo-xtask-run-and-cargo-xtask-test",
        "cases-iiii-through-the-fmus",
        "usage",
        "usage-1",
        "linked-bold-snake_case",
        "trailing-hashes",
        "explicit",
    ] {
        assert!(slugs.contains(s), "{s} missing from {slugs:?}");
    }
    assert!(!slugs.contains("not-a-heading"));
}

#[test]
fn links_in_code_and_external_links_are_not_checked() {
    let found: Vec<(usize, String)> = links(
        "See [the guide](docs/user-guide.md#runs) and ![a](docs/a.svg \"title\").\n\
         `[not](checked.md)` and\n\
         ```sh\n\
         [not](checked.md)\n\
         ```\n\
         [web](https://example.com) [mail](mailto:a@b.c) [here](#top)\n\
         [ref]: docs/plant.md\n\
         <img src=\"docs/b.png\">\n",
    )
    .into_iter()
    .map(|l| (l.line, l.target))
    .collect();
    assert_eq!(
        found,
        vec![
            (1, "docs/user-guide.md#runs".to_string()),
            (1, "docs/a.svg".to_string()),
            (6, "#top".to_string()),
            (7, "docs/plant.md".to_string()),
            (8, "docs/b.png".to_string()),
        ]
    );
}

/// A link found in a page: its 1-based line and its destination as written.
struct Link {
    line: usize,
    target: String,
}

/// Every `.md` file below `dir`, sorted.
fn markdown_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<PathBuf> = entries
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            markdown_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "md") {
            out.push(path);
        }
    }
}

/// Checks one link of `page`: the file exists and, for a Markdown page, the anchor too.
fn check(
    root: &Path,
    page: &Path,
    target: &str,
    anchors: &mut HashMap<PathBuf, HashSet<String>>,
) -> Result<(), String> {
    let (path, anchor) = match target.split_once('#') {
        Some((p, a)) => (p, Some(a)),
        None => (target, None),
    };
    let path = percent_decode(path);
    let file = if path.is_empty() {
        page.to_path_buf()
    } else if let Some(from_root) = path.strip_prefix('/') {
        root.join(from_root)
    } else {
        page.parent().unwrap_or(root).join(&path)
    };
    let file = normalize(&file);
    if !file.starts_with(root) {
        return Err("points outside the repository".into());
    }
    if !file.exists() {
        return Err(format!(
            "no such file {}",
            file.strip_prefix(root).unwrap_or(&file).display()
        ));
    }
    let Some(anchor) = anchor else {
        return Ok(());
    };
    if file.is_dir() || file.extension().is_none_or(|e| e != "md") {
        // Anchors into source files (`#L10`) or folders are GitHub's, not headings.
        return Ok(());
    }
    let known = anchors.entry(file.clone()).or_insert_with(|| {
        let text = std::fs::read_to_string(&file).unwrap_or_default();
        heading_anchors(&text)
    });
    let anchor = percent_decode(anchor).to_lowercase();
    if anchor.is_empty() || known.contains(&anchor) {
        Ok(())
    } else {
        Err(format!(
            "no heading with anchor #{anchor} in {}",
            file.strip_prefix(root).unwrap_or(&file).display()
        ))
    }
}

/// `path` with `.` and `..` resolved lexically.
fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

/// `%XX` escapes decoded (as UTF-8); anything malformed is kept as written.
fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = |b: u8| (b as char).to_digit(16);
            if let (Some(h), Some(l)) = (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8(out).unwrap_or_else(|_| s.to_string())
}

/// The lines of `text` outside fenced code blocks, with inline code spans blanked:
/// `(line number, text)`.
fn prose_lines(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fence: Option<(char, usize)> = None;
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim_start();
        let marker = trimmed.chars().next().filter(|c| *c == '`' || *c == '~');
        if let Some(m) = marker {
            let run = trimmed.chars().take_while(|c| *c == m).count();
            if run >= 3 {
                match fence {
                    None => {
                        fence = Some((m, run));
                        continue;
                    }
                    Some((f, n)) if f == m && run >= n && trimmed[run..].trim().is_empty() => {
                        fence = None;
                        continue;
                    }
                    _ => {}
                }
            }
        }
        if fence.is_none() {
            out.push((i + 1, blank_code_spans(line)));
        }
    }
    out
}

/// `line` with the contents of its code spans (`` `x` ``, ``` ``x`` ```) replaced by spaces.
fn blank_code_spans(line: &str) -> String {
    let chars: Vec<char> = line.chars().collect();
    let mut out = String::with_capacity(line.len());
    let mut i = 0;
    while i < chars.len() {
        if chars[i] == '`' {
            let run = chars[i..].iter().take_while(|c| **c == '`').count();
            // The closing run of the same length, if any.
            let mut j = i + run;
            let mut close = None;
            while j < chars.len() {
                if chars[j] == '`' {
                    let r = chars[j..].iter().take_while(|c| **c == '`').count();
                    if r == run {
                        close = Some(j);
                        break;
                    }
                    j += r;
                } else {
                    j += 1;
                }
            }
            match close {
                Some(j) => {
                    out.extend(std::iter::repeat_n(' ', j + run - i));
                    i = j + run;
                }
                None => {
                    out.extend(&chars[i..i + run]);
                    i += run;
                }
            }
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    out
}

/// The relative links of a Markdown text: inline links and images `[..](dest)`, reference
/// definitions `[label]: dest`, and HTML `href` / `src` attributes.
fn links(text: &str) -> Vec<Link> {
    let mut out = Vec::new();
    for (line, prose) in prose_lines(text) {
        let mut found = Vec::new();
        let trimmed = prose.trim_start();
        if trimmed.starts_with('[') {
            if let Some(close) = trimmed.find("]:") {
                let dest = trimmed[close + 2..].split_whitespace().next().unwrap_or("");
                found.push(dest.trim_matches(|c| c == '<' || c == '>').to_string());
            }
        }
        let mut rest = prose.as_str();
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let (dest, used) = destination(after);
            found.push(dest);
            rest = &after[used..];
        }
        for attr in ["href=\"", "src=\""] {
            let mut rest = prose.as_str();
            while let Some(at) = rest.find(attr) {
                let after = &rest[at + attr.len()..];
                let end = after.find('"').unwrap_or(after.len());
                found.push(after[..end].to_string());
                rest = &after[end..];
            }
        }
        for target in found {
            if !target.is_empty() && !is_external(&target) {
                out.push(Link { line, target });
            }
        }
    }
    out
}

/// The destination at the start of `s` (just after `](`) and how many bytes it used.
fn destination(s: &str) -> (String, usize) {
    if let Some(inner) = s.strip_prefix('<') {
        let end = inner.find('>').unwrap_or(inner.len());
        return (inner[..end].to_string(), end + 1);
    }
    let mut depth = 0usize;
    for (i, c) in s.char_indices() {
        match c {
            '(' => depth += 1,
            ')' if depth == 0 => return (s[..i].to_string(), i),
            ')' => depth -= 1,
            c if c.is_whitespace() => return (s[..i].to_string(), i),
            _ => {}
        }
    }
    (s.to_string(), s.len())
}

/// A link to another site, or to anything that is not a path in this repository.
fn is_external(target: &str) -> bool {
    if target.starts_with("//") {
        return true;
    }
    let scheme: String = target
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.'))
        .collect();
    !scheme.is_empty()
        && target[scheme.len()..].starts_with(':')
        && scheme
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic())
}

/// The anchors of a Markdown page: GitHub's slug of every ATX heading (`-1`, `-2`, ...
/// for repeats) and every explicit `<a id="..">` / `<a name="..">`.
fn heading_anchors(text: &str) -> HashSet<String> {
    let mut seen: HashMap<String, usize> = HashMap::new();
    let mut anchors = HashSet::new();
    let mut fence: Option<(char, usize)> = None;
    for line in text.lines() {
        let trimmed = line.trim_start();
        let marker = trimmed.chars().next().filter(|c| *c == '`' || *c == '~');
        if let Some(m) = marker {
            let run = trimmed.chars().take_while(|c| *c == m).count();
            if run >= 3 {
                match fence {
                    None => {
                        fence = Some((m, run));
                        continue;
                    }
                    Some((f, n)) if f == m && run >= n && trimmed[run..].trim().is_empty() => {
                        fence = None;
                        continue;
                    }
                    _ => {}
                }
            }
        }
        if fence.is_some() {
            continue;
        }
        for attr in ["<a id=\"", "<a name=\""] {
            let mut rest = line;
            while let Some(at) = rest.find(attr) {
                let after = &rest[at + attr.len()..];
                let end = after.find('"').unwrap_or(after.len());
                anchors.insert(after[..end].to_lowercase());
                rest = &after[end..];
            }
        }
        if line.len() - trimmed.len() > 3 {
            continue;
        }
        let hashes = trimmed.chars().take_while(|c| *c == '#').count();
        if !(1..=6).contains(&hashes) {
            continue;
        }
        let rest = &trimmed[hashes..];
        if !(rest.is_empty() || rest.starts_with(' ') || rest.starts_with('\t')) {
            continue;
        }
        // An optional closing run of `#` (preceded by a space) is not part of the text.
        let mut title = rest.trim();
        let without_closing = title.trim_end_matches('#');
        if without_closing.is_empty() || without_closing.ends_with(' ') {
            title = without_closing.trim_end();
        }
        let base = slug(&heading_text(title));
        let n = seen.entry(base.clone()).or_insert(0);
        let anchor = if *n == 0 {
            base.clone()
        } else {
            format!("{base}-{n}")
        };
        *n += 1;
        anchors.insert(anchor);
    }
    anchors
}

/// A heading's text as rendered: code spans' backticks dropped, links and images reduced
/// to their text, emphasis markers and HTML tags dropped.
fn heading_text(title: &str) -> String {
    let mut out = String::new();
    let chars: Vec<char> = title.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        match chars[i] {
            '`' | '*' => i += 1,
            '!' if chars.get(i + 1) == Some(&'[') => i += 1,
            '[' => i += 1,
            ']' if chars.get(i + 1) == Some(&'(') => {
                // Skip the destination.
                let mut depth = 0;
                i += 2;
                while i < chars.len() {
                    match chars[i] {
                        '(' => depth += 1,
                        ')' if depth == 0 => break,
                        ')' => depth -= 1,
                        _ => {}
                    }
                    i += 1;
                }
                i += 1;
            }
            '<' => {
                while i < chars.len() && chars[i] != '>' {
                    i += 1;
                }
                i += 1;
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    out
}

/// GitHub's slug (github-slugger): lower case, every character that is not a letter, a
/// number, `_`, `-` or a space dropped, each space a `-`.
fn slug(text: &str) -> String {
    text.trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| {
            if c == ' ' {
                Some('-')
            } else if c.is_alphanumeric() || c == '_' || c == '-' {
                Some(c)
            } else {
                None
            }
        })
        .collect()
}
