//! Hostile archives: path traversal, links, zip bombs and entry floods are refused, named,
//! and leave nothing behind.

mod common;

use std::fs;
use std::io::Write;

use common::{kind, minimal_xml, Scratch};
use fmi_master::{ImportErrorKind, Limits, OpenOptions, UnpackedFmu, UnsafePath};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

fn hostile_entry(name: &str) -> (ImportErrorKind, String, Scratch) {
    let scratch = Scratch::new();
    let archive = scratch.path("evil.fmu");
    let xml = minimal_xml("M", "{1}");
    common::write_zip(
        &archive,
        &[("modelDescription.xml", xml.as_bytes()), (name, b"pwned")],
    );
    let (kind, message) = kind(UnpackedFmu::open(&archive, &scratch.options()));
    scratch.assert_extraction_root_empty();
    scratch.assert_nothing_escaped("evil.fmu");
    (kind, message, scratch)
}

fn assert_unsafe(name: &str, expected: UnsafePath) {
    let (kind, message, scratch) = hostile_entry(name);
    match kind {
        ImportErrorKind::UnsafeEntry { entry, reason } => {
            assert_eq!(entry, name);
            assert_eq!(reason, expected);
        }
        other => panic!("{name:?}: expected UnsafeEntry, got {other:?}"),
    }
    assert!(message.contains(&format!("{name:?}")), "{message}");
    assert!(
        message.starts_with(&scratch.path("evil.fmu").display().to_string()),
        "{message}"
    );
}

#[test]
fn absolute_path_is_rejected_by_name() {
    assert_unsafe("/tmp/a1-zip-slip-absolute.txt", UnsafePath::Absolute);
    assert!(!std::path::Path::new("/tmp/a1-zip-slip-absolute.txt").exists());
}

#[test]
fn parent_dir_path_is_rejected_by_name() {
    assert_unsafe("../evil.txt", UnsafePath::ParentDir);
    assert_unsafe("resources/../../evil.txt", UnsafePath::ParentDir);
}

#[test]
fn backslash_tricks_and_drive_prefixes_are_rejected_by_name() {
    assert_unsafe("..\\evil.txt", UnsafePath::ParentDir);
    assert_unsafe("resources\\..\\..\\evil.txt", UnsafePath::ParentDir);
    assert_unsafe("\\evil.txt", UnsafePath::Absolute);
    assert_unsafe("C:/evil.txt", UnsafePath::DrivePrefix);
    assert_unsafe("C:\\evil.txt", UnsafePath::DrivePrefix);
}

#[test]
fn backslash_separated_names_extract_as_folders() {
    let scratch = Scratch::new();
    let archive = scratch.path("windows-tool.fmu");
    let xml = minimal_xml("M", "{1}");
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("resources\\data\\table.csv", b"1,2\n"),
        ],
    );
    let fmu = UnpackedFmu::open(&archive, &scratch.options()).unwrap();
    assert!(fmu.dir().join("resources/data/table.csv").is_file());
}

#[test]
fn symlink_entry_is_rejected_by_name() {
    let scratch = Scratch::new();
    let archive = scratch.path("evil.fmu");
    let xml = minimal_xml("M", "{1}");
    let mut zip = ZipWriter::new(fs::File::create(&archive).unwrap());
    let options = SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    zip.write_all(xml.as_bytes()).unwrap();
    zip.add_symlink("resources/passwd", "/etc/passwd", options)
        .unwrap();
    zip.finish().unwrap();

    let (kind, message) = kind(UnpackedFmu::open(&archive, &scratch.options()));
    match kind {
        ImportErrorKind::Symlink { entry } => assert_eq!(entry, "resources/passwd"),
        other => panic!("expected Symlink, got {other:?}"),
    }
    assert!(message.contains("\"resources/passwd\""), "{message}");
    assert!(message.contains("symbolic link"), "{message}");
    scratch.assert_extraction_root_empty();
}

#[test]
fn too_many_entries_is_rejected_at_the_default_limit() {
    let scratch = Scratch::new();
    let archive = scratch.path("many.fmu");
    let limit = Limits::default().max_entries;
    let mut zip = ZipWriter::new(fs::File::create(&archive).unwrap());
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Stored);
    for i in 0..=limit {
        zip.start_file(format!("resources/{i}"), options).unwrap();
    }
    zip.finish().unwrap();

    let (kind, message) = kind(UnpackedFmu::open(&archive, &scratch.options()));
    match kind {
        ImportErrorKind::TooManyEntries { count, limit: l } => {
            assert_eq!(count, limit + 1);
            assert_eq!(l, limit);
        }
        other => panic!("expected TooManyEntries, got {other:?}"),
    }
    assert!(message.contains("10001 entries"), "{message}");
    scratch.assert_extraction_root_empty();
}

#[test]
fn entry_limit_is_configurable() {
    let scratch = Scratch::new();
    let archive = scratch.path("few.fmu");
    let xml = minimal_xml("M", "{1}");
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("resources/a", b"a"),
            ("resources/b", b"b"),
        ],
    );
    let options = OpenOptions {
        limits: Limits {
            max_entries: 2,
            ..Limits::default()
        },
        ..scratch.options()
    };
    let (kind, _) = kind(UnpackedFmu::open(&archive, &options));
    assert!(matches!(
        kind,
        ImportErrorKind::TooManyEntries { count: 3, limit: 2 }
    ));
    // The same archive is fine under the default limits.
    UnpackedFmu::open(&archive, &scratch.options()).unwrap();
}

/// A raw deflate stream that inflates to `1 + 258 * matches` zero bytes: a fixed-Huffman
/// block of one literal 0 and then `matches` copies of (length 258, distance 1), 13 bits
/// each. Built bit by bit, so a 2 GiB bomb costs 13.5 MB and no compressor time.
fn deflate_zeros(matches: u64) -> Vec<u8> {
    struct Bits {
        out: Vec<u8>,
        acc: u64,
        n: u32,
    }
    impl Bits {
        /// `value`'s low `count` bits, least significant first (deflate's header order).
        fn lsb(&mut self, value: u64, count: u32) {
            self.acc |= value << self.n;
            self.n += count;
            while self.n >= 8 {
                self.out.push(self.acc as u8);
                self.acc >>= 8;
                self.n -= 8;
            }
        }
        /// A Huffman code, most significant bit first.
        fn code(&mut self, code: u64, count: u32) {
            let mut reversed = 0;
            for i in 0..count {
                reversed |= ((code >> i) & 1) << (count - 1 - i);
            }
            self.lsb(reversed, count);
        }
    }
    let mut bits = Bits {
        out: Vec::with_capacity((matches * 13 / 8 + 16) as usize),
        acc: 0,
        n: 0,
    };
    bits.lsb(1, 1); // BFINAL
    bits.lsb(1, 2); // BTYPE = fixed Huffman
    bits.code(0b0011_0000, 8); // literal 0
    for _ in 0..matches {
        bits.code(0b1100_0101, 8); // length code 285 = 258
        bits.code(0, 5); // distance code 0 = 1
    }
    bits.code(0, 7); // end of block
    bits.lsb(0, 7); // flush
    bits.out
}

/// A one-entry zip whose headers declare `declared_size` uncompressed bytes, whatever the
/// data really inflates to. CRC left 0: the extractor must give up long before it checks.
fn raw_zip(name: &str, deflated: &[u8], declared_size: u32) -> Vec<u8> {
    let mut z = Vec::new();
    let put16 = |z: &mut Vec<u8>, v: u16| z.extend_from_slice(&v.to_le_bytes());
    let put32 = |z: &mut Vec<u8>, v: u32| z.extend_from_slice(&v.to_le_bytes());
    let csize = deflated.len() as u32;
    // Local file header.
    put32(&mut z, 0x0403_4b50);
    put16(&mut z, 20); // version needed
    put16(&mut z, 0); // flags
    put16(&mut z, 8); // deflate
    put16(&mut z, 0); // time
    put16(&mut z, 0x21); // date 1980-01-01
    put32(&mut z, 0); // crc
    put32(&mut z, csize);
    put32(&mut z, declared_size);
    put16(&mut z, name.len() as u16);
    put16(&mut z, 0);
    z.extend_from_slice(name.as_bytes());
    z.extend_from_slice(deflated);
    // Central directory.
    let cd_start = z.len() as u32;
    put32(&mut z, 0x0201_4b50);
    put16(&mut z, (3 << 8) | 20); // made by unix
    put16(&mut z, 20);
    put16(&mut z, 0);
    put16(&mut z, 8);
    put16(&mut z, 0);
    put16(&mut z, 0x21);
    put32(&mut z, 0);
    put32(&mut z, csize);
    put32(&mut z, declared_size);
    put16(&mut z, name.len() as u16);
    put16(&mut z, 0); // extra
    put16(&mut z, 0); // comment
    put16(&mut z, 0); // disk
    put16(&mut z, 0); // internal attributes
    put32(&mut z, 0o100_644 << 16); // regular file
    put32(&mut z, 0); // local header offset
    z.extend_from_slice(name.as_bytes());
    let cd_size = z.len() as u32 - cd_start;
    // End of central directory.
    put32(&mut z, 0x0605_4b50);
    put16(&mut z, 0);
    put16(&mut z, 0);
    put16(&mut z, 1);
    put16(&mut z, 1);
    put32(&mut z, cd_size);
    put32(&mut z, cd_start);
    put16(&mut z, 0);
    z
}

const TWO_GIB_OF_MATCHES: u64 = (2 << 30) / 258;

#[test]
fn zip_bomb_with_a_lying_header_is_stopped_at_its_declared_size() {
    let scratch = Scratch::new();
    let archive = scratch.path("bomb.fmu");
    let deflated = deflate_zeros(TWO_GIB_OF_MATCHES);
    assert!(deflated.len() < 14 << 20);
    // Claims 1 KiB; inflates to 2 GiB at ~160:1, under the ratio limit. The zip reader stops
    // at the declared size; were it not to, the streaming cap (unit-tested in archive.rs)
    // would stop it at `cap`.
    fs::write(&archive, raw_zip("resources/zeros.bin", &deflated, 1024)).unwrap();
    let cap = 16 << 20;
    let options = OpenOptions {
        limits: Limits {
            max_total_size: cap,
            ..Limits::default()
        },
        ..scratch.options()
    };
    let (kind, message) = kind(UnpackedFmu::open(&archive, &options));
    match kind {
        ImportErrorKind::Decompress { entry, error } => {
            assert_eq!(entry, "resources/zeros.bin");
            assert!(error.to_string().contains("declared"), "{error}");
        }
        ImportErrorKind::TooLarge { entry, limit, .. } => {
            assert_eq!(entry, "resources/zeros.bin");
            assert_eq!(limit, cap);
        }
        other => panic!("expected Decompress or TooLarge, got {other:?}"),
    }
    assert!(message.contains("\"resources/zeros.bin\""), "{message}");
    scratch.assert_extraction_root_empty();
}

#[test]
fn zip_bomb_over_the_cap_is_stopped_with_a_clear_message() {
    let scratch = Scratch::new();
    let archive = scratch.path("bomb.fmu");
    // Honest header, 64 MiB of zeros, under the ratio limit: only the size cap can stop it.
    let matches = (64 << 20) / 258;
    let deflated = deflate_zeros(matches);
    let real = 1 + 258 * matches;
    fs::write(
        &archive,
        raw_zip("resources/zeros.bin", &deflated, real as u32),
    )
    .unwrap();
    let cap = 16 << 20;
    let options = OpenOptions {
        limits: Limits {
            max_total_size: cap,
            ..Limits::default()
        },
        ..scratch.options()
    };
    let (kind, message) = kind(UnpackedFmu::open(&archive, &options));
    assert!(
        matches!(kind, ImportErrorKind::DeclaredTooLarge { declared, limit } if declared == real && limit == cap),
        "{kind:?}"
    );
    assert!(message.contains("zip bomb"), "{message}");
    scratch.assert_extraction_root_empty();
}

#[test]
fn zip_bomb_with_an_honest_header_is_refused_before_extraction() {
    let scratch = Scratch::new();
    let archive = scratch.path("bomb.fmu");
    let deflated = deflate_zeros(TWO_GIB_OF_MATCHES);
    let real = 1 + 258 * TWO_GIB_OF_MATCHES;
    fs::write(
        &archive,
        raw_zip("resources/zeros.bin", &deflated, real as u32),
    )
    .unwrap();
    let (kind, message) = kind(UnpackedFmu::open(&archive, &scratch.options()));
    match kind {
        ImportErrorKind::DeclaredTooLarge { declared, limit } => {
            assert_eq!(declared, real);
            assert_eq!(limit, Limits::default().max_total_size);
        }
        other => panic!("expected DeclaredTooLarge, got {other:?}"),
    }
    assert!(message.contains("zip bomb"), "{message}");
    scratch.assert_extraction_root_empty();
}

#[test]
fn extreme_compression_ratio_is_refused() {
    let scratch = Scratch::new();
    let archive = scratch.path("ratio.fmu");
    let zeros = vec![0u8; 16 << 20];
    let xml = minimal_xml("M", "{1}");
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("resources/zeros.bin", &zeros),
        ],
    );
    let (kind, message) = kind(UnpackedFmu::open(&archive, &scratch.options()));
    match kind {
        ImportErrorKind::CompressionRatio { entry, limit, .. } => {
            assert_eq!(entry, "resources/zeros.bin");
            assert_eq!(limit, 200);
        }
        other => panic!("expected CompressionRatio, got {other:?}"),
    }
    assert!(message.contains("200:1"), "{message}");
    scratch.assert_extraction_root_empty();
}

#[test]
fn a_clean_archive_extracts_privately_and_is_removed_on_drop() {
    let scratch = Scratch::new();
    let archive = scratch.path("ok.fmu");
    let xml = minimal_xml("M", "{1}");
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("./resources/table.csv", b"1,2\n"),
            ("documentation/", b""),
        ],
    );
    let fmu = UnpackedFmu::open(&archive, &scratch.options()).unwrap();
    let dir = fmu.dir().to_path_buf();
    assert!(dir.starts_with(&scratch.temp_root));
    assert_eq!(
        fs::read(dir.join("resources/table.csv")).unwrap(),
        b"1,2\n".to_vec()
    );
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = fs::metadata(&dir).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o700, "extraction folder mode {mode:o}");
    }
    assert_eq!(fmu.model_description().model_name, "M");
    drop(fmu);
    assert!(!dir.exists());
    scratch.assert_extraction_root_empty();
}

#[test]
fn not_a_zip_names_the_file() {
    let scratch = Scratch::new();
    let archive = scratch.path("plain.fmu");
    fs::write(&archive, b"hello").unwrap();
    let (kind, message) = kind(UnpackedFmu::open(&archive, &scratch.options()));
    assert!(matches!(kind, ImportErrorKind::Zip(_)), "{kind:?}");
    assert!(
        message.starts_with(&archive.display().to_string()),
        "{message}"
    );
    assert!(message.contains("not a valid zip archive"), "{message}");
}
