//! `cargo run --release -p gait-optimizer --example replay`: replays every stored
//! periodic gait and every start gait in the `fmu-plant` physics (feed-forward
//! torques plus the joint PD, `gait_optimizer::replay`) and prints where the feet land.
//!
//! Options: `--kp K --kd K` override the PD gains (per sagittal joint),
//! `--library DIR` replays another library folder, `--trace KIND D` also
//! prints a CSV of plant minus reference at every control step of that gait
//! (coordinates, CoM position and velocity, contact flags, the feet's rolling
//! contact points and the CoM angular momentum of plant and reference).
//!
//! `fmu-plant` is a dev-dependency of `gaits` only, so this is an example
//! rather than a `gaitgen` subcommand: the library and `gaitgen` stay free of
//! the plant.

#[path = "../tests/common/plant.rs"]
mod plant;

use std::path::PathBuf;
use std::process::ExitCode;

use gait_optimizer::model::GaitModel;
use gait_optimizer::replay::{replay, Landing, ReplaySettings, Timeline, TracePoint};
use gaits::gait::GaitKind;
use gaits::library::Library;

struct Args {
    settings: ReplaySettings,
    library: PathBuf,
    trace: Option<(String, f64)>,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        settings: ReplaySettings::default(),
        library: Library::default_dir(),
        trace: None,
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |j: usize| -> Result<f64, String> {
        args.get(j)
            .and_then(|v| v.parse::<f64>().ok())
            .ok_or_else(|| format!("{} needs a number", args[j - 1]))
    };
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--kp" => a.settings.gains.kp_n_m_per_rad = num(i + 1)?,
            "--kd" => a.settings.gains.kd_n_m_s_per_rad = num(i + 1)?,
            "--library" => {
                a.library = args
                    .get(i + 1)
                    .map(PathBuf::from)
                    .ok_or("--library needs a folder")?
            }
            "--trace" => {
                let kind = args
                    .get(i + 1)
                    .cloned()
                    .ok_or("usage: --trace periodic|start D")?;
                a.trace = Some((kind, num(i + 2)?));
                i += 1;
            }
            other => return Err(format!("unknown argument {other}")),
        }
        i += 2;
    }
    Ok(a)
}

fn main() -> ExitCode {
    let args = match parse() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    let model = GaitModel::nominal();
    let lib = match Library::load_dir(&args.library, &model.params) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    let settings = args.settings;
    println!(
        "joint PD K_p {} N m/rad, K_d {} N m s/rad per sagittal joint, {} ms control step; \
         feed-forward tau_k held over [t_k - dt/2, t_k + dt/2); start at t = -dt/2",
        settings.gains.kp_n_m_per_rad,
        settings.gains.kd_n_m_s_per_rad,
        settings.control_step_s * 1e3
    );
    println!("landing error = rolling contact point minus target (sphere centre minus the gait's), time late");
    let mut failed = false;
    for kind in [GaitKind::Periodic, GaitKind::Start] {
        for g in lib.gaits(kind) {
            let Some(p) = lib
                .gaits(GaitKind::Periodic)
                .iter()
                .find(|p| p.distance_m == g.distance_m)
            else {
                eprintln!("no periodic gait for D = {}", g.distance_m);
                failed = true;
                continue;
            };
            let result = Timeline::one_jump(g, p)
                .map_err(|e| e.to_string())
                .and_then(|tl| {
                    let mut pl = plant::FmuPlant::for_timeline(&tl, settings.stone_margin_m)?;
                    replay(&mut pl, &model, &tl, &settings).map_err(|e| e.to_string())
                });
            let r = match result {
                Ok(r) => r,
                Err(e) => {
                    eprintln!("{} D {}: {e}", kind.name(), g.distance_m);
                    failed = true;
                    continue;
                }
            };
            let show =
                |l: &Option<Landing>| l.map_or("did not land".to_string(), |l| l.to_string());
            println!(
                "{:<8} D {:.2} m | front {} | rear {} | max joint err {:.3} rad, saturated {:.0}%{}{}",
                kind.name(),
                g.distance_m,
                show(&r.front),
                show(&r.rear),
                r.max_joint_error_rad,
                r.saturated_fraction * 100.0,
                if r.collision { ", COLLISION" } else { "" },
                if r.fallen { ", FALLEN" } else { "" },
            );
            let traced = args
                .trace
                .as_ref()
                .is_some_and(|(k, d)| k == kind.name() && *d == g.distance_m);
            if traced {
                print_trace(&r.trace);
            }
        }
    }
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

/// CSV of the trace: plant minus reference for the coordinates, the CoM
/// position and velocity (a1-model's centroidal quantities of both states),
/// the contact flags, the plant's rolling contact points and the CoM angular
/// momentum of plant and reference.
fn print_trace(trace: &[TracePoint]) {
    let pm = a1_model::PlanarModel::nominal();
    let qv = |a: &[f64; 7]| a1_model::QVec::from_column_slice(a);
    let com = |q: &[f64; 7], v: &[f64; 7]| {
        let c = a1_model::Centroidal::at(&pm, &qv(q), &qv(v));
        [
            c.com_m.x,
            c.com_m.y,
            c.com_vel_m_s.x,
            c.com_vel_m_s.y,
            c.angular_momentum_com,
        ]
    };
    let r = pm.geometry.foot_radius_m;
    println!(
        "t_s,dx,dz,dpitch,dfh,dfk,drh,drk,dcx,dcz,dcvx,dcvz,dwy,front,rear,cfx,cfz,crx,crz,L,L_ref"
    );
    for e in trace {
        let (dq, dv) = (e.dq(), e.dv());
        let (a, b) = (com(&e.q, &e.v), com(&e.q_ref, &e.v_ref));
        let poses = a1_model::Poses::new(&pm, &qv(&e.q));
        let contact = |leg: a1_model::Leg, j: usize| {
            let f = poses.foot(&pm, leg);
            (f.x - r * (e.q[2] + e.q[j] + e.q[j + 1]), f.y - r)
        };
        let (cf, cr) = (
            contact(a1_model::Leg::Front, 3),
            contact(a1_model::Leg::Rear, 5),
        );
        println!(
            "{:.4},{:.5},{:.5},{:.5},{:.4},{:.4},{:.4},{:.4},{:.5},{:.5},{:.4},{:.4},{:.4},{},{},\
             {:.5},{:.5},{:.5},{:.5},{:.4},{:.4}",
            e.time_s,
            dq[0],
            dq[1],
            dq[2],
            dq[3],
            dq[4],
            dq[5],
            dq[6],
            a[0] - b[0],
            a[1] - b[1],
            a[2] - b[2],
            a[3] - b[3],
            dv[2],
            u8::from(e.foot_contact[0]),
            u8::from(e.foot_contact[1]),
            cf.0,
            cf.1,
            cr.0,
            cr.1,
            a[4],
            b[4]
        );
    }
}
