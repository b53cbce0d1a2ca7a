//! `orchestrator sweep` with the packaged FMUs, on a handful of short courses: the same seed
//! gives the same sweep.csv (but for the wall-clock column), and shard + merge gives what the
//! unsharded sweep gives. No success count is asserted: it depends on the controller, which
//! is being changed (the shipped sweeps measure it).

use std::path::{Path, PathBuf};

use a1_jump::sweep::{self, Shard, SweepOptions, SweepSpec};
use tests::{jumping_fmus, workspace_root};

/// Four courses of two jumps, with every kind of draw the shipped sweeps use.
fn spec() -> SweepSpec {
    let file = workspace_root().join("scenarios/sweeps/test-small.toml");
    let text = r#"
system = "../a1_jumping"
stop_time = 5
courses = 4
seed = 11
jumps = 2
[draw]
gap_m = { uniform = [0.60, 0.90] }
height_m = { uniform = [-0.06, 0.06] }
payload_mass_kg = { uniform = [0.0, 2.0] }
friction_mu = { uniform = [0.5, 0.9] }
latency_s = { uniform = [0.0, 0.002] }
[parameters.Plant]
init_on_first_stone = false
init_x = 0.0
"#;
    SweepSpec::parse(&file, text.to_string()).unwrap_or_else(|e| panic!("{e}"))
}

fn out(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("a1-sweep-{name}-{}", std::process::id()))
}

fn run(spec: &SweepSpec, name: &str, shard: Option<Shard>) -> PathBuf {
    let output = out(name);
    let options = SweepOptions {
        output: output.clone(),
        shard,
        threads: Some(2),
        replace: jumping_fmus(),
    };
    sweep::run(spec, &options, &|_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    output
}

/// sweep.csv without its wall-clock column (the last, `wall_time_s`).
fn csv_without_wall_clock(dir: &Path) -> String {
    let text = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(header.ends_with(",wall_time_s"), "{header}");
    let mut out = String::new();
    for line in text.lines() {
        let cut = line.rfind(',').unwrap();
        out.push_str(&line[..cut]);
        out.push('\n');
    }
    assert_eq!(text.lines().count(), 5, "{text}");
    out
}

#[test]
fn same_seed_same_sweep_and_shards_merge_into_the_unsharded_sweep() {
    let spec = spec();
    let a = run(&spec, "a", None);
    let b = run(&spec, "b", None);
    let csv = csv_without_wall_clock(&a);
    assert_eq!(
        csv,
        csv_without_wall_clock(&b),
        "two runs of one seed differ"
    );
    let json = std::fs::read_to_string(a.join("sweep.json")).unwrap();
    assert_eq!(json, std::fs::read_to_string(b.join("sweep.json")).unwrap());
    // Every course is an ordinary scenario that reruns alone.
    assert!(a.join("courses/00003/scenario.toml").is_file());
    assert!(a.join("courses/00003/summary.json").is_file());

    let s0 = run(&spec, "s0", Some(Shard { k: 0, n: 2 }));
    let s1 = run(&spec, "s1", Some(Shard { k: 1, n: 2 }));
    let merged = out("merged");
    sweep::merge(&[s1.clone(), s0.clone()], &merged).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(csv_without_wall_clock(&merged), csv);
    assert_eq!(
        std::fs::read_to_string(merged.join("sweep.json")).unwrap(),
        json
    );
    // A shard missing, or given twice, is refused.
    let e = sweep::merge(std::slice::from_ref(&s0), &out("bad")).unwrap_err();
    assert!(e.to_string().contains("1/2 are missing"), "{e}");
    let e = sweep::merge(&[s0.clone(), s0.clone()], &out("bad")).unwrap_err();
    assert!(e.to_string().contains("given twice"), "{e}");

    for d in [a, b, s0, s1, merged, out("bad")] {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// Sensor-noise draws reach the plant: each course's scenario sets the drawn levels on the
/// plant's parameters and a noise seed of its own, and the course runs.
#[test]
fn noise_draws_set_the_plants_noise_parameters_with_a_seed_per_course() {
    let file = workspace_root().join("scenarios/sweeps/test-noise.toml");
    let text = "system = \"../a1_jumping\"\nstop_time = 0.5\ncourses = 2\nseed = 1\njumps = 1\n\
                [draw]\ngap_m = { value = 0.7 }\njoint_noise_std_rad = { value = 0.001 }\n\
                imu_gyro_noise_std_rad_s = { uniform = [0.0, 0.01] }\n";
    let spec = SweepSpec::parse(&file, text.to_string()).unwrap_or_else(|e| panic!("{e}"));
    let output = run(&spec, "noise", None);
    let scenario = |i: usize| {
        let path = output.join(format!("courses/{i:05}/scenario.toml"));
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
    };
    let seed_of = |text: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix("\"noise_seed\" = "))
            .map(str::to_string)
            .unwrap_or_else(|| panic!("no noise_seed in\n{text}"))
    };
    let (a, b) = (scenario(0), scenario(1));
    for t in [&a, &b] {
        assert!(t.contains("\"joint_noise_std\" = 0.001"), "{t}");
        assert!(t.contains("\"imu_gyro_noise_std\" = "), "{t}");
    }
    assert_ne!(seed_of(&a), seed_of(&b), "each course its own noise");
    let _ = std::fs::remove_dir_all(output);
}
