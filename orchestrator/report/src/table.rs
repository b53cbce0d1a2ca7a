//! `results.csv` read back as numeric columns, with errors that name the file, the line and
//! the column, since a results file may have been cut short or edited by hand.

use std::path::{Path, PathBuf};

use crate::error::ReportError;

/// A results file: `time` and one column per logged variable, all as `f64` (Booleans and
/// integers are exact in binary64).
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// Where it was read from.
    pub path: PathBuf,
    /// Column names, `time` first.
    pub names: Vec<String>,
    /// `columns[c][row]`.
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// Reads `path` (FMPy's layout, as `fmi-master` writes it).
    pub fn read(path: &Path) -> Result<Table, ReportError> {
        let text = std::fs::read_to_string(path).map_err(|e| ReportError::io(path, e))?;
        Table::parse(&text, path)
    }

    /// Parses the text of a results file; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Table, ReportError> {
        let bad = |line: usize, column: usize, what: String| ReportError::Data {
            path: path.to_path_buf(),
            line,
            column,
            what,
        };
        let mut lines = text.lines();
        let header = lines
            .next()
            .ok_or_else(|| bad(1, 1, "empty file: no header".into()))?;
        let names: Vec<String> = split(header)
            .into_iter()
            .map(|(_, n)| n.trim().to_string())
            .collect();
        if names.first().map(String::as_str) != Some("time") {
            return Err(bad(1, 1, "the first column must be \"time\"".into()));
        }
        let mut columns = vec![Vec::new(); names.len()];
        for (i, line) in lines.enumerate() {
            let line_no = i + 2;
            if line.trim().is_empty() {
                continue;
            }
            let fields = split(line);
            if fields.len() != names.len() {
                return Err(bad(
                    line_no,
                    1,
                    format!("{} fields, the header has {}", fields.len(), names.len()),
                ));
            }
            for (c, (col, field)) in fields.into_iter().enumerate() {
                let v = number(&field).ok_or_else(|| {
                    bad(
                        line_no,
                        col,
                        format!("{:?} (column {:?}) is not a number", field, names[c]),
                    )
                })?;
                columns[c].push(v);
            }
        }
        Ok(Table {
            path: path.to_path_buf(),
            names,
            columns,
        })
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// The time column.
    pub fn time(&self) -> &[f64] {
        &self.columns[0]
    }

    /// A column by name.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }
}

/// A field as a number: Rust's and Python's spellings of the non-finite values too.
fn number(field: &str) -> Option<f64> {
    let f = field.trim();
    match f {
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => f.parse::<f64>().ok(),
    }
}

/// Splits one CSV line (RFC 4180 quoting); each field with its 1-based character column.
fn split(line: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut field = String::new();
    let mut start = 1;
    let mut quoted = false;
    let mut chars = line.chars().enumerate().peekable();
    while let Some((i, c)) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek().map(|p| p.1) == Some('"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => {
                out.push((start, std::mem::take(&mut field)));
                start = i + 2;
            }
            (c, _) => field.push(c),
        }
    }
    out.push((start, field));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_numbers_and_names_the_bad_field() {
        let p = Path::new("r.csv");
        let t = Table::parse("\"time\",\"a.x\"\n0.0,1.5\n0.5,NaN\n", p).unwrap();
        assert_eq!(t.names, ["time", "a.x"]);
        assert_eq!(t.column("a.x").unwrap()[0], 1.5);
        assert!(t.column("a.x").unwrap()[1].is_nan());
        let e = Table::parse("\"time\",\"a.x\"\n0.0,1.5\n0.5,abc\n", p).unwrap_err();
        assert_eq!(
            e.to_string(),
            "r.csv:3:5: \"abc\" (column \"a.x\") is not a number"
        );
        let e = Table::parse("\"time\",\"a.x\"\n0.0\n", p).unwrap_err();
        assert_eq!(e.to_string(), "r.csv:2:1: 1 fields, the header has 2");
        let e = Table::parse("", p).unwrap_err();
        assert!(e.to_string().starts_with("r.csv:1:1: empty file"));
    }
}
