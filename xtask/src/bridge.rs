//! `cargo xtask bridge`: Case I through the hardware bridge, over loopback, in real time.
//!
//! Starts `a1-emulator` (the packaged A1Plant.fmu, or the 3D MuJoCo A1, behind the A1's UDP
//! interface) on a free port, runs the scenario with the plant replaced by A1Bridge.fmu under
//! `--real-time`, lets the emulator stop on its own (it exits a second after the commands
//! stop), and evaluates the jumps on the emulator's ground truth (`a1-emulator evaluate`),
//! with the estimator's errors against that truth. Results in `target/bridge/<name>/`.
//!
//! Options: `--physics planar|mujoco` (the emulator's physics: the packaged A1Plant, default,
//! or the A1 in 3D on MuJoCo; its results then go to `target/bridge/case1_mujoco/` unless
//! `--name` says otherwise), `--loss P`, `--latency S`, `--jitter S`, `--cut-at S` (drop
//! everything for 50 ms at S s after the first command), `--seed N`, `--stop-time T`,
//! `--watchdog S` (the bridge's, default 10 ms), `--set COMPONENT.VAR=VALUE` (to the
//! orchestrator), `--scenario FILE`, `--name NAME` (output folder), `--rt-priority P` (run the
//! emulator and the orchestrator, not the builds, under `chrt -f P`: SCHED_FIFO, so other load
//! on the machine cannot stall the real-time loops; needs the privilege to, e.g. root).

use std::net::UdpSocket;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};

use crate::fmus::{package_all, target_dir};
use crate::{cargo, run_cmd};

/// Runs the bridge job.
pub fn bridge(root: &Path, args: &[String]) -> Result<()> {
    let mut emulator_args: Vec<String> = Vec::new();
    let mut orchestrator_args: Vec<String> = Vec::new();
    let mut scenario = root.join("scenarios/case1.toml");
    let mut name: Option<String> = None;
    let mut physics = String::from("planar");
    let mut rt_priority: Option<u32> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || {
            it.next()
                .cloned()
                .with_context(|| format!("{a} needs a value"))
        };
        match a.as_str() {
            "--loss" | "--latency" | "--jitter" | "--cut-at" | "--seed" => {
                emulator_args.push(a.clone());
                emulator_args.push(value()?);
            }
            "--stop-time" => {
                orchestrator_args.push(a.clone());
                orchestrator_args.push(value()?);
            }
            "--set" => {
                orchestrator_args.push("--set".into());
                orchestrator_args.push(value()?);
            }
            "--watchdog" => {
                orchestrator_args.push("--set".into());
                orchestrator_args.push(format!("Plant.watchdog={}", value()?));
            }
            "--scenario" => scenario = root.join(value()?),
            "--physics" => {
                physics = value()?;
                if physics != "planar" && physics != "mujoco" {
                    bail!("--physics {physics}: the emulator has planar and mujoco");
                }
            }
            "--rt-priority" => {
                let v = value()?;
                rt_priority = Some(
                    v.parse()
                        .with_context(|| format!("--rt-priority {v}: not a priority (1-99)"))?,
                );
            }
            "--name" => name = Some(value()?),
            other => bail!(
                "cargo xtask bridge: unknown option {other} (options: --physics planar|mujoco, \
                 --loss P, --latency S, --jitter S, --cut-at S, --seed N, --stop-time T, \
                 --watchdog S, --set C.V=X, --scenario FILE, --name NAME, --rt-priority P)"
            ),
        }
    }
    // A 3D run's results beside, not over, the planar run's.
    let name = name.unwrap_or_else(|| match physics.as_str() {
        "mujoco" => "case1_mujoco".to_string(),
        _ => "case1".to_string(),
    });
    package_all(root)?;
    run_cmd(cargo().current_dir(root).args([
        "build",
        "--release",
        "-p",
        "a1-emulator",
        "-p",
        "orchestrator",
    ]))?;
    let target = target_dir(root);
    let bin = target.join("release");
    let out = target.join("bridge").join(&name);
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;

    // The scenario, logging every millisecond and the bridge's own signals too.
    let text = std::fs::read_to_string(&scenario)
        .with_context(|| format!("reading {}", scenario.display()))?;
    let dir = scenario.parent().unwrap_or(root);
    let mut lines = Vec::new();
    let mut system_done = false;
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("system =") && !system_done {
            let rel = t
                .trim_start_matches("system =")
                .trim()
                .trim_matches('"')
                .to_string();
            lines.push(format!(
                "system = {:?}",
                dir.join(rel).display().to_string()
            ));
            system_done = true;
        } else if t.starts_with("decimation =") {
            lines.push("decimation = 1".into());
        } else if t.starts_with("variables =") && t.contains("Plant = [") {
            lines.push(line.replacen(
                "Plant = [",
                "Plant = [\"link_*\", \"est_*\", \"contact_confidence_*\", \"watchdog_fired\", \"stopped\", ",
                1,
            ));
        } else {
            lines.push(line.to_string());
        }
    }
    if !system_done {
        bail!("{}: no `system = ...` line", scenario.display());
    }
    let bridge_scenario = out.join("scenario.toml");
    std::fs::write(&bridge_scenario, lines.join("\n") + "\n")?;

    // A free UDP port on loopback for the emulated robot.
    let port = UdpSocket::bind("127.0.0.1:0")?.local_addr()?.port();
    let robot = format!("127.0.0.1:{port}");
    let truth = out.join("truth.csv");
    println!(
        "xtask: a1-emulator ({physics} physics) on {robot} {}",
        emulator_args.join(" ")
    );
    if let Some(p) = rt_priority {
        println!("xtask: the emulator and the orchestrator run under chrt -f {p} (SCHED_FIFO)");
    }
    let mut emulator = realtime(&bin.join("a1-emulator"), rt_priority)
        .arg("run")
        .arg("--physics")
        .arg(&physics)
        .arg("--fmu")
        .arg(target.join("fmu/A1Plant.fmu"))
        .arg("--scenario")
        .arg(&bridge_scenario)
        .arg("--listen")
        .arg(&robot)
        .arg("--truth")
        .arg(&truth)
        .arg("--summary")
        .arg(out.join("emulator.json"))
        .args(&emulator_args)
        .stdin(Stdio::null())
        .spawn()
        .context("starting a1-emulator")?;
    std::thread::sleep(Duration::from_millis(500));
    println!(
        "xtask: orchestrator run {} --replace Plant=A1Bridge.fmu --real-time",
        bridge_scenario.display()
    );
    let status = realtime(&bin.join("orchestrator"), rt_priority)
        .arg("run")
        .arg(&bridge_scenario)
        .arg("--replace")
        .arg(format!(
            "Plant={}",
            target.join("fmu/A1Bridge.fmu").display()
        ))
        .arg("--real-time")
        .arg("--fmu-logging")
        .arg("--set")
        .arg(format!("Plant.robot_address={robot}"))
        .arg("--output")
        .arg(&out)
        .args(&orchestrator_args)
        .status()
        .context("starting orchestrator")?;
    println!(
        "xtask: orchestrator exited with {status} (its evaluation above judges the bridge's \
         estimates; the ground truth follows)"
    );
    // The emulator exits a second after the last command.
    let started = Instant::now();
    let emulator_status = loop {
        if let Some(s) = emulator.try_wait()? {
            break s;
        }
        if started.elapsed() > Duration::from_secs(30) {
            emulator.kill().ok();
            bail!("a1-emulator did not stop within 30 s of the run's end (killed)");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    if !emulator_status.success() {
        bail!("a1-emulator failed: {emulator_status}");
    }
    println!(
        "xtask: evaluation on the emulator's ground truth ({})",
        truth.display()
    );
    let eval = Command::new(bin.join("a1-emulator"))
        .arg("evaluate")
        .arg("--scenario")
        .arg(&bridge_scenario)
        .arg("--truth")
        .arg(&truth)
        .arg("--results")
        .arg(out.join("results.csv"))
        .arg("--output")
        .arg(out.join("bridge_summary.json"))
        .status()
        .context("starting a1-emulator evaluate")?;
    println!("xtask: results in {}", out.display());
    if !eval.success() || !status.success() {
        bail!(
            "Case I through the bridge did not succeed (orchestrator: {status}, evaluation on \
             the truth: {eval})"
        );
    }
    Ok(())
}

/// `bin` as a command, under `chrt -f P` (SCHED_FIFO at priority P) when asked.
fn realtime(bin: &Path, priority: Option<u32>) -> Command {
    match priority {
        Some(p) => {
            let mut c = Command::new("chrt");
            c.arg("-f").arg(p.to_string()).arg(bin);
            c
        }
        None => Command::new(bin),
    }
}
