//! Packaging: release-build every FMU crate and zip it into `target/fmu/<Model>.fmu` with the
//! layout of FMI 2.0.4 section 2.4 (modelDescription.xml, binaries/linux64/<id>.so,
//! resources/, documentation/index.html).
//!
//! Archives are deterministic (sorted entries, fixed timestamps, fixed permissions), so the
//! same sources give the same bytes and the run record's SHA-256 of an FMU means something.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use model_description::ModelDescription;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::{cargo, run_cmd};

/// One FMU the workspace ships.
pub struct FmuSpec {
    /// Cargo package that builds the shared object.
    pub package: &'static str,
    /// modelDescription.xml, relative to the workspace root: the FMU's source of truth.
    pub xml: &'static str,
    /// Folder copied into the FMU's `resources/`, relative to the workspace root.
    pub resources: Option<&'static str>,
    /// The FMU links libmujoco: it carries the library beside its own in `binaries/linux64/`
    /// (found through the `$ORIGIN` run path) and MuJoCo's licences in `documentation/`.
    pub mujoco: bool,
}

/// Every FMU of the workspace. Test FMUs are packaged too: the import and FMPy tests load them.
pub const FMUS: &[FmuSpec] = &[
    FmuSpec {
        package: "fmu-plant",
        xml: "modelDescription/A1Plant.xml",
        resources: None,
        mujoco: false,
    },
    FmuSpec {
        package: "fmu-plant-3d",
        xml: "modelDescription/A1Plant3D.xml",
        resources: Some("fmu-plant/fmu-plant-3d/resources"),
        mujoco: true,
    },
    FmuSpec {
        package: "fmu-bridge",
        xml: "modelDescription/A1Bridge.xml",
        resources: None,
        mujoco: false,
    },
    FmuSpec {
        package: "fmu-tracker",
        xml: "modelDescription/A1JumpTracker.xml",
        resources: Some("gaits/library"),
        mujoco: false,
    },
    FmuSpec {
        package: "fmu-mpc",
        xml: "modelDescription/A1JumpMPC.xml",
        resources: Some("gaits/library"),
        mujoco: false,
    },
    FmuSpec {
        package: "fmu-first-order",
        xml: "tests/fmu-first-order/modelDescription.xml",
        resources: None,
        mujoco: false,
    },
    FmuSpec {
        package: "fmu-stair",
        xml: "tests/fmu-stair/modelDescription.xml",
        resources: None,
        mujoco: false,
    },
    FmuSpec {
        package: "fmu-feedthrough",
        xml: "tests/fmu-feedthrough/modelDescription.xml",
        resources: None,
        mujoco: false,
    },
    FmuSpec {
        package: "fmu-resource",
        xml: "tests/fmu-resource/modelDescription.xml",
        resources: Some("tests/fmu-resource/resources"),
        mujoco: false,
    },
    FmuSpec {
        package: "fmu-bouncing-ball",
        xml: "tests/fmu-bouncing-ball/modelDescription.xml",
        resources: None,
        mujoco: false,
    },
];

pub fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

/// Builds and packages every FMU; returns the paths of the archives.
pub fn package_all(root: &Path) -> Result<Vec<PathBuf>> {
    crate::mujoco::ensure(root)?;
    let mut build = cargo();
    build
        .current_dir(root)
        .args(["build", "--release", "--lib"]);
    for spec in FMUS {
        build.args(["-p", spec.package]);
    }
    run_cmd(&mut build)?;

    let target = target_dir(root);
    let out_dir = target.join("fmu");
    fs::create_dir_all(&out_dir).with_context(|| format!("cannot create {}", out_dir.display()))?;
    let mut written = Vec::new();
    for spec in FMUS {
        let path = package(root, &target, &out_dir, spec)?;
        println!("packaged {}", path.display());
        written.push(path);
    }
    Ok(written)
}

fn package(root: &Path, target: &Path, out_dir: &Path, spec: &FmuSpec) -> Result<PathBuf> {
    let xml_path = root.join(spec.xml);
    let xml = fs::read_to_string(&xml_path)
        .with_context(|| format!("cannot read {}", xml_path.display()))?;
    let md = model_description::parse(&xml).with_context(|| xml_path.display().to_string())?;
    let Some(cs) = &md.co_simulation else {
        bail!("{}: no <CoSimulation> element", xml_path.display());
    };
    let id = &cs.model_identifier;
    let so = target
        .join("release")
        .join(format!("lib{}.so", spec.package.replace('-', "_")));
    let binary = fs::read(&so).with_context(|| {
        format!(
            "cannot read {} (the cdylib of package {})",
            so.display(),
            spec.package
        )
    })?;

    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes(), 0o644),
        (format!("binaries/linux64/{id}.so"), binary, 0o755),
        (
            "documentation/index.html".into(),
            documentation(&md).into_bytes(),
            0o644,
        ),
    ];
    if spec.mujoco {
        let mj = crate::mujoco::dir(root);
        let lib = crate::mujoco::library_name();
        let path = mj.join("lib").join(&lib);
        let bytes = fs::read(&path).with_context(|| format!("cannot read {}", path.display()))?;
        entries.push((format!("binaries/linux64/{lib}"), bytes, 0o755));
        let licences = mj.join("licenses");
        for name in ["LICENSE", "LICENSES_THIRD_PARTY.md"] {
            let path = licences.join(name);
            let bytes =
                fs::read(&path).with_context(|| format!("cannot read {}", path.display()))?;
            entries.push((format!("documentation/mujoco/{name}"), bytes, 0o644));
        }
    }
    if let Some(res) = spec.resources {
        let dir = root.join(res);
        collect_dir(&dir, &dir, &mut entries)?;
    }
    entries.sort_by(|a, b| a.0.cmp(&b.0));

    let out = out_dir.join(format!("{id}.fmu"));
    let tmp = out_dir.join(format!(".{id}.fmu.partial"));
    let file =
        fs::File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, data, mode) in &entries {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options)
            .with_context(|| format!("{}: cannot add {name}", tmp.display()))?;
        zip.write_all(data)
            .with_context(|| format!("{}: cannot write {name}", tmp.display()))?;
    }
    zip.finish()
        .with_context(|| format!("cannot finish {}", tmp.display()))?;
    // Rename last, so a half-written archive never sits under the FMU's name.
    fs::rename(&tmp, &out).with_context(|| format!("cannot move {} into place", out.display()))?;
    Ok(out)
}

/// Adds every file under `dir` as `resources/<relative path>`.
fn collect_dir(base: &Path, dir: &Path, entries: &mut Vec<(String, Vec<u8>, u32)>) -> Result<()> {
    let mut items: Vec<_> = fs::read_dir(dir)
        .with_context(|| format!("cannot list {}", dir.display()))?
        .collect::<Result<_, _>>()
        .with_context(|| format!("cannot list {}", dir.display()))?;
    items.sort_by_key(|e| e.file_name());
    for item in items {
        let path = item.path();
        if path.is_dir() {
            collect_dir(base, &path, entries)?;
        } else {
            let rel = path
                .strip_prefix(base)
                .with_context(|| format!("{} is outside {}", path.display(), base.display()))?;
            let name = format!("resources/{}", rel.to_string_lossy().replace('\\', "/"));
            let data =
                fs::read(&path).with_context(|| format!("cannot read {}", path.display()))?;
            entries.push((name, data, 0o644));
        }
    }
    Ok(())
}

/// documentation/index.html: the interface as a table, generated from the same XML.
fn documentation(md: &ModelDescription) -> String {
    let esc = |s: &str| {
        s.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('"', "&quot;")
    };
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">");
    h.push_str(&format!("<title>{}</title>", esc(&md.model_name)));
    h.push_str("<style>body{font-family:sans-serif}table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px}</style></head><body>\n");
    h.push_str(&format!("<h1>{}</h1>\n", esc(&md.model_name)));
    if let Some(d) = &md.description {
        h.push_str(&format!("<p>{}</p>\n", esc(d)));
    }
    h.push_str(&format!(
        "<p>FMI {} co-simulation FMU, GUID <code>{}</code>.</p>\n",
        esc(&md.fmi_version),
        esc(&md.guid)
    ));
    h.push_str("<table><tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>start</th><th>unit</th><th>description</th></tr>\n");
    for v in &md.model_variables {
        let start = match &v.start {
            None => String::new(),
            Some(model_description::Start::Real(x)) => format!("{x}"),
            Some(model_description::Start::Integer(i)) => format!("{i}"),
            Some(model_description::Start::Boolean(b)) => format!("{b}"),
            Some(model_description::Start::String(s)) => esc(s),
        };
        h.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.value_reference,
            v.var_type,
            v.causality,
            v.variability,
            start,
            esc(v.unit.as_deref().unwrap_or("")),
            esc(v.description.as_deref().unwrap_or("")),
        ));
    }
    h.push_str("</table>\n</body></html>\n");
    h
}
