//! Results as CSV in FMPy's layout: a header of quoted names, `"time"` first, then one
//! `"component.variable"` column per logged variable, and one row per output period.
//!
//! Reals are written in Rust's shortest round-trip form (`0.001`, `1e-7`, `NaN`, `inf`), so
//! the file holds exactly the binary64 values the master read and two identical runs give
//! identical files. Integers as integers, Booleans as `1`/`0`.
//!
//! String variables go to a file of their own beside it, `strings.csv` (same time column,
//! values quoted with `""` for a quote): FMPy's `read_csv` (and its plotting) converts every
//! field of a results file to a number, and FMPy itself records no Strings.
//!
//! Rows reach the file whole: they are buffered here and written in blocks, and a block
//! that fails (a full disk) is cut back off the file, so it ends after the last whole row
//! and [`CsvWriter::kept`] says which.

use std::fs::File;
use std::io::{self, Write};
use std::path::Path;

/// Bytes buffered before a block is written.
const BLOCK: usize = 1 << 16;

use crate::master::{Kind, Master, SlotRef, ValueRef};

/// The file String columns go to, beside results.csv.
pub const STRINGS_FILE: &str = "strings.csv";

pub struct CsvWriter {
    out: File,
    /// Whole rows not yet written.
    pending: Vec<u8>,
    /// Bytes of the file known written: the header and whole rows.
    on_disk: u64,
    /// Rows known written, and the time of the last of them.
    rows_on_disk: u64,
    last_on_disk: Option<f64>,
    columns: Vec<SlotRef>,
    decimation: u32,
    /// Output-period rows offered so far (kept or not).
    offered: u64,
    rows: u64,
    last_time: Option<f64>,
    line: String,
    /// The String columns' file, when there are any.
    strings: Option<Box<CsvWriter>>,
}

impl CsvWriter {
    /// Creates the file (and [`STRINGS_FILE`] beside it for String columns) and writes the
    /// header.
    pub fn create(
        path: &Path,
        names: &[String],
        columns: Vec<SlotRef>,
        decimation: u32,
    ) -> io::Result<CsvWriter> {
        let (text, numbers): (Vec<_>, Vec<_>) = names
            .iter()
            .cloned()
            .zip(columns)
            .partition(|(_, c)| c.kind == Kind::Str);
        let strings = if text.is_empty() {
            None
        } else {
            let (n, c): (Vec<String>, Vec<SlotRef>) = text.into_iter().unzip();
            Some(Box::new(CsvWriter::create_plain(
                &path.with_file_name(STRINGS_FILE),
                &n,
                c,
                decimation,
            )?))
        };
        let (n, c): (Vec<String>, Vec<SlotRef>) = numbers.into_iter().unzip();
        let mut w = CsvWriter::create_plain(path, &n, c, decimation)?;
        w.strings = strings;
        Ok(w)
    }

    fn create_plain(
        path: &Path,
        names: &[String],
        columns: Vec<SlotRef>,
        decimation: u32,
    ) -> io::Result<CsvWriter> {
        let mut out = File::create(path)?;
        let mut header = String::from("\"time\"");
        for n in names {
            header.push(',');
            quote(&mut header, n);
        }
        header.push('\n');
        out.write_all(header.as_bytes())?;
        Ok(CsvWriter {
            out,
            pending: Vec::with_capacity(BLOCK),
            on_disk: header.len() as u64,
            rows_on_disk: 0,
            last_on_disk: None,
            strings: None,
            columns,
            decimation: decimation.max(1),
            offered: 0,
            rows: 0,
            last_time: None,
            line: String::new(),
        })
    }

    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// An output-period tick: written if it is one of every `decimation`.
    pub fn offer(&mut self, time: f64, master: &Master) -> io::Result<()> {
        let keep = self.offered.is_multiple_of(u64::from(self.decimation));
        self.offered += 1;
        if keep {
            self.write_row(time, master)?;
        }
        Ok(())
    }

    /// The final time, written whether or not it falls on the output grid (once).
    pub fn last(&mut self, time: f64, master: &Master) -> io::Result<()> {
        if self.last_time != Some(time) {
            self.write_row(time, master)?;
        }
        Ok(())
    }

    fn write_row(&mut self, time: f64, master: &Master) -> io::Result<()> {
        use std::fmt::Write as _;
        if let Some(s) = self.strings.as_mut() {
            s.write_row(time, master)?;
        }
        let line = &mut self.line;
        line.clear();
        // Writing to a String cannot fail.
        let _ = write!(line, "{time:?}");
        for &slot in &self.columns {
            line.push(',');
            match master.value(slot) {
                ValueRef::Real(x) => {
                    let _ = write!(line, "{x:?}");
                }
                ValueRef::Int(i) => {
                    let _ = write!(line, "{i}");
                }
                ValueRef::Bool(b) => line.push(if b { '1' } else { '0' }),
                ValueRef::Str(s) => quote(line, s),
            }
        }
        line.push('\n');
        self.pending.extend_from_slice(line.as_bytes());
        self.rows += 1;
        self.last_time = Some(time);
        if self.pending.len() >= BLOCK {
            self.write_block()?;
        }
        Ok(())
    }

    /// Writes the buffered rows; on failure cuts the file back to its last whole row.
    fn write_block(&mut self) -> io::Result<()> {
        if self.pending.is_empty() {
            return Ok(());
        }
        match self.out.write_all(&self.pending) {
            Ok(()) => {
                self.on_disk += self.pending.len() as u64;
                self.rows_on_disk = self.rows;
                self.last_on_disk = self.last_time;
                self.pending.clear();
                Ok(())
            }
            Err(e) => {
                // A cut row would be read as data; the truncation frees space, so it works
                // on a full disk. Later rows are dropped: the file must end where it is whole.
                let _ = self.out.set_len(self.on_disk);
                self.pending.clear();
                self.rows = self.rows_on_disk;
                self.last_time = self.last_on_disk;
                Err(e)
            }
        }
    }

    pub fn flush(&mut self) -> io::Result<()> {
        if let Some(s) = self.strings.as_mut() {
            s.flush()?;
        }
        self.write_block()?;
        self.out.flush()
    }

    /// What the file holds for certain: whole rows, and the time of the last.
    pub fn kept(&self) -> (u64, Option<f64>) {
        (self.rows_on_disk, self.last_on_disk)
    }
}

fn quote(out: &mut String, s: &str) {
    out.push('"');
    for c in s.chars() {
        if c == '"' {
            out.push('"');
        }
        out.push(c);
    }
    out.push('"');
}

/// A parsed results file: header names and rows of raw fields (for tests and tools).
pub fn read(path: &Path) -> io::Result<(Vec<String>, Vec<Vec<String>>)> {
    let text = std::fs::read_to_string(path)?;
    let mut lines = text.lines();
    let header = lines
        .next()
        .map(|h| split(h).into_iter().collect())
        .unwrap_or_default();
    Ok((header, lines.map(split).collect()))
}

fn split(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut field)),
            (c, _) => field.push(c),
        }
    }
    out.push(field);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting_round_trips() {
        let mut s = String::new();
        quote(&mut s, "a \"b\", c");
        assert_eq!(s, "\"a \"\"b\"\", c\"");
        assert_eq!(split(&format!("1.5,{s},2")), vec!["1.5", "a \"b\", c", "2"]);
    }
}
