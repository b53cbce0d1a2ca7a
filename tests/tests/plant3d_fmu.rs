//! The packaged A1Plant3D (`target/fmu/A1Plant3D.fmu`, or `$A1_FMU_DIR`): it carries MuJoCo
//! and Menagerie's model, finds the library beside itself (RUNPATH `$ORIGIN`, no
//! LD_LIBRARY_PATH), passes `fmpy validate`, and FMPy's `simulate_fmu` runs it for 1 s with
//! the planar inputs holding the standing pose: the robot stands on all four feet.

use std::process::Command;

use serde_json::Value;
use tests::{fmu, python, workspace_root, zip_entry};

/// DT_RUNPATH of a little-endian ELF64 shared object.
fn runpath(so: &[u8]) -> Option<String> {
    use object::{Object, ObjectSection};
    let file = object::File::parse(so).ok()?;
    let dynamic = file.section_by_name(".dynamic")?.data().ok()?;
    let dynstr = file.section_by_name(".dynstr")?.data().ok()?;
    const DT_RUNPATH: u64 = 29;
    dynamic.chunks_exact(16).find_map(|e| {
        let tag = u64::from_le_bytes(e[..8].try_into().ok()?);
        let val = u64::from_le_bytes(e[8..].try_into().ok()?);
        if tag != DT_RUNPATH {
            return None;
        }
        let start = usize::try_from(val).ok()?;
        let end = start + dynstr.get(start..)?.iter().position(|&b| b == 0)?;
        Some(String::from_utf8_lossy(&dynstr[start..end]).into_owned())
    })
}

#[test]
fn the_archive_carries_mujoco_and_the_model_and_finds_them_itself() {
    let path = fmu("A1Plant3D");
    let so = zip_entry(&path, "binaries/linux64/A1Plant3D.so");
    assert_eq!(
        runpath(&so).as_deref(),
        Some("$ORIGIN"),
        "{}",
        path.display()
    );
    let lib = zip_entry(&path, "binaries/linux64/libmujoco.so.3.17.0");
    assert!(lib.starts_with(b"\x7fELF"), "libmujoco is not an ELF file");
    let shipped = std::fs::read(workspace_root().join("fmu-plant/fmu-plant-3d/resources/a1.xml"))
        .expect("resources/a1.xml");
    assert_eq!(zip_entry(&path, "resources/a1.xml"), shipped);
    for name in [
        "resources/LICENSE-menagerie-a1",
        "resources/SOURCE.md",
        "documentation/mujoco/LICENSE",
    ] {
        assert!(!zip_entry(&path, name).is_empty(), "{name}");
    }
}

#[test]
fn fmpy_validates_it_and_simulates_a_standing_second() {
    let path = fmu("A1Plant3D");
    let script = workspace_root().join("tests/python/plant3d_fmpy.py");
    let out = Command::new(python())
        .arg(&script)
        .arg(&path)
        .env_remove("LD_LIBRARY_PATH")
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    assert!(
        out.status.success(),
        "{}: {}\n{}",
        script.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout).expect("JSON from the script");
    let problems = json["problems"].as_array().cloned().unwrap_or_default();
    assert!(problems.is_empty(), "fmpy validate: {problems:?}");
    let time = json["time"].as_array().expect("time");
    assert_eq!(
        time.last().and_then(Value::as_f64),
        Some(1.0),
        "FMPy stopped early"
    );
    let last = |name: &str| {
        json["final"][name]
            .as_f64()
            .unwrap_or_else(|| panic!("no final {name}: {}", json["final"]))
    };
    assert_eq!(last("fallen"), 0.0);
    assert_eq!(last("collision"), 0.0);
    for leg in ["FR", "FL", "RR", "RL"] {
        assert_eq!(last(&format!("contact_{leg}")), 1.0, "{leg}");
    }
    assert!(last("base_z") > 0.2, "trunk at {} m", last("base_z"));
    assert!(
        (last("imu_acc_z") - 9.81).abs() < 0.1,
        "{}",
        last("imu_acc_z")
    );
    let weight = last("force_front_z") + last("force_rear_z");
    assert!(
        (weight - 12.453 * 9.81).abs() < 3.0,
        "the feet carry {weight} N"
    );
}
