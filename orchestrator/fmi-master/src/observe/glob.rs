//! Shell-style wildcards for choosing variables to log: `*` any run of characters, `?` one
//! character, `[...]` taken literally (variable names such as `joint[3].q` contain brackets).

/// Whether `name` matches `pattern`.
pub fn matches(pattern: &str, name: &str) -> bool {
    let p: Vec<char> = pattern.chars().collect();
    let n: Vec<char> = name.chars().collect();
    // Iterative matcher with one backtrack point for the last `*`: linear in practice.
    let (mut i, mut j) = (0usize, 0usize);
    let mut star: Option<(usize, usize)> = None;
    while j < n.len() {
        if i < p.len() && (p[i] == '?' || p[i] == n[j]) {
            i += 1;
            j += 1;
        } else if i < p.len() && p[i] == '*' {
            star = Some((i, j));
            i += 1;
        } else if let Some((si, sj)) = star {
            i = si + 1;
            j = sj + 1;
            star = Some((si, sj + 1));
        } else {
            return false;
        }
    }
    while i < p.len() && p[i] == '*' {
        i += 1;
    }
    i == p.len()
}

pub fn is_pattern(s: &str) -> bool {
    s.contains(['*', '?'])
}

#[cfg(test)]
mod tests {
    use super::matches;

    #[test]
    fn wildcards() {
        assert!(matches("*", "anything"));
        assert!(matches("base_*", "base_x"));
        assert!(!matches("base_*", "foot_x"));
        assert!(matches("foot_?_x", "foot_f_x"));
        assert!(matches("*_x", "foot_front_x"));
        assert!(matches("joint[1].*", "joint[1].q"));
        assert!(!matches("joint[1].*", "joint[2].q"));
        assert!(matches("a*b*c", "aXXbYYc"));
        assert!(!matches("a*b*c", "aXXbYY"));
        assert!(matches("y", "y"));
        assert!(!matches("y", "yy"));
        assert!(matches("", ""));
        assert!(!matches("", "x"));
    }
}
