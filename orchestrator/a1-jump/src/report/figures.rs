//! The evaluation and the paper's figures, from summary.json and results.csv.

use std::fmt::Write as _;

use a1_model::menagerie::MOTOR_TORQUE_LIMIT_N_M;
use run_report::page::table;
use run_report::plot::{esc, short, Band, BarChart, Limit, Style, TimePlot};
use run_report::{Page, Run, Section};

use super::JumpSummary;
use crate::evaluate::MIN_FZ;

/// The evaluation: verdict, landing errors (table and bar chart), maxima.
pub fn add_summary(run: &Run, s: &JumpSummary, page: &mut Page) {
    let mut sec = Section::new("evaluation", "Evaluation (summary.json)");
    let verdict = if s.success {
        r#"<span class="ok">success</span>"#.to_string()
    } else {
        r#"<span class="bad">failure</span>"#.to_string()
    };
    let _ = write!(
        sec.html,
        "<p>Verdict: {verdict}; stones landed by {}: {} of {}.",
        if s.three_d.is_some() {
            "all four feet"
        } else {
            "both feet"
        },
        s.stones_landed,
        s.stones_total
    );
    if let Some((kind, reason, t)) = &s.failure {
        let _ = write!(
            sec.html,
            r#" Failure <b>{}</b> at {} s: {}. The failure time is marked in every plot."#,
            esc(kind),
            short(*t),
            esc(reason)
        );
    }
    sec.html.push_str("</p>");
    let rows: Vec<Vec<String>> = s
        .landings
        .iter()
        .map(|(stone, t, f, r)| vec![stone.to_string(), num(*t, 3), num(*f, 4), num(*r, 4)])
        .collect();
    sec.html.push_str(&table(
        &[
            "stone",
            "front touchdown (s)",
            "front error (m)",
            "rear error (m)",
        ],
        &rows,
    ));
    let misses: Vec<Vec<String>> = s
        .touchdowns
        .iter()
        .filter(|(jump, _, _, stone, _)| *stone != *jump as i64)
        .map(|(jump, foot, t, stone, e)| {
            vec![
                jump.to_string(),
                esc(foot),
                num(*t, 3),
                stone.to_string(),
                num(*e, 4),
            ]
        })
        .collect();
    if !misses.is_empty() {
        sec.html
            .push_str("<p>Touchdowns off their target stone:</p>");
        sec.html.push_str(&table(
            &[
                "jump",
                "foot",
                "time (s)",
                "stone touched (-1: none)",
                "error (m)",
            ],
            &misses,
        ));
    }
    let motors = ["front hip", "front knee", "rear hip", "rear knee"];
    let maxima: Vec<String> = motors
        .iter()
        .zip(&s.max_abs_torque_n_m)
        .map(|(m, v)| format!("{m} {}", short(*v)))
        .collect();
    let _ = write!(
        sec.html,
        "<p>Max |torque| (N m): {}. Max |Fx/Fz| of the MPC forces: {}.",
        maxima.join(", "),
        s.max_abs_fx_over_fz.map_or("–".into(), short)
    );
    if let Some(sp) = &s.mpc_solve_time_ms {
        let _ = write!(
            sec.html,
            " MPC solve time (ms): median {}, p99 {}, max {}.",
            short(sp.median),
            short(sp.p99),
            short(sp.max)
        );
    }
    sec.html.push_str("</p>");
    let bars = BarChart {
        id: "landing-errors".into(),
        title: "Landing error per stone".into(),
        x_label: "landing stone (1)".into(),
        y_label: "landing error (m)".into(),
        categories: s.landings.iter().map(|l| l.0.to_string()).collect(),
        groups: vec![
            (
                "front".into(),
                s.landings.iter().map(|l| Some(l.2)).collect(),
            ),
            (
                "rear".into(),
                s.landings.iter().map(|l| Some(l.3)).collect(),
            ),
        ],
        limits: Vec::new(),
    };
    page.figure(&mut sec, bars.svg());
    let _ = run;
    page.sections.push(sec);
}

/// The time plots in the form of the paper's figures.
pub fn add_paper_figures(run: &Run, summary: &JumpSummary, page: &mut Page) {
    let mut sec = Section::new("figures", "Figures");
    let tab = &run.table;
    let t = tab.time();
    let bands = contact_bands(run);
    let legend = vec![
        ("band-front", "front contact".to_string()),
        ("band-rear", "rear contact".to_string()),
    ];
    let mut missing: Vec<String> = Vec::new();
    let mut want = |name: &str| -> Option<&[f64]> {
        let c = tab.column(name);
        if c.is_none() {
            missing.push(name.to_string());
        }
        c
    };
    // The jumps, as the paper shows them: up to a second after the last landing or the
    // failure, not the standing still that follows.
    let end = t.last().copied().unwrap_or(0.0);
    let last_event = summary
        .landings
        .iter()
        .map(|l| l.1)
        .chain(summary.failure.iter().map(|f| f.2))
        .chain(summary.touchdowns.iter().map(|d| d.2))
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let x_range = (last_event.is_finite() && last_event + 1.0 < end)
        .then(|| [t.first().copied().unwrap_or(0.0), last_event + 1.0]);
    let with_bands = |mut p: TimePlot| {
        p.bands = bands.clone();
        p.band_legend = legend.clone();
        p.x_range = x_range;
        p
    };
    let mut plots: Vec<TimePlot> = Vec::new();
    // CoM and pitch (Figs. 5, 6, 9) against the gait reference: the plant's CoM where
    // logged, else its trunk origin, each against the same point of the reference.
    let reference = super::reference::gait_reference(run);
    let reference_note = match &reference {
        Ok(_) => "The gait reference of the CoM and pitch plots is recomputed from the tracker's logged schedule (gait kind, distance, time, origin) with the gait library inside its FMU, through the controller's own playback.".to_string(),
        Err(why) => format!("No gait reference in the CoM and pitch plots: {why}."),
    };
    let reference = reference.ok();
    for (axis, com, base) in [
        ("x", "Plant.com_x", "Plant.base_x"),
        ("z", "Plant.com_z", "Plant.base_z"),
    ] {
        let mut p = with_bands(TimePlot::new(
            &format!("com-{axis}"),
            &format!("CoM {axis} (Figs. 5, 6, 9)"),
            &format!("{axis} (m)"),
        ));
        let (name, of_com) = if tab.column(com).is_some() {
            (com.to_string(), true)
        } else {
            (format!("{base} (trunk origin)"), false)
        };
        let Some(v) = tab.column(com).or_else(|| want(base)) else {
            plots.push(p);
            continue;
        };
        p = p.line(&name, t, v, Style::Actual, 0);
        if let Some(r) = &reference {
            let rv = match (axis, of_com) {
                ("x", true) => &r.com_x,
                ("x", false) => &r.base_x,
                (_, true) => &r.com_z,
                (_, false) => &r.base_z,
            };
            p = p.line("gait reference", t, rv, Style::Reference, 2);
        }
        plots.push(p);
    }
    let mut p = with_bands(TimePlot::new(
        "pitch",
        "Trunk pitch (Figs. 5, 6, 9)",
        "pitch (rad)",
    ));
    if let Some(v) = want("Plant.base_pitch") {
        p = p.line("Plant.base_pitch", t, v, Style::Actual, 0);
        if let Some(r) = &reference {
            p = p.line("gait reference", t, &r.pitch, Style::Reference, 2);
        }
    }
    plots.push(p);
    // Ground-reaction forces (Figs. 7, 8): MPC output, gait reference, plant's measurement.
    for leg in ["front", "rear"] {
        for axis in ["x", "z"] {
            let mut p = with_bands(TimePlot::new(
                &format!("grf-{leg}-{axis}"),
                &format!("{} F{axis} (Figs. 7, 8)", capital(leg)),
                &format!("F{axis} (N)"),
            ));
            let cols = [
                (format!("Plant.force_{leg}_{axis}"), Style::Actual, 0),
                (format!("MPC.f_{leg}_{axis}"), Style::Command, 1),
                (format!("MPC.f_ref_{leg}_{axis}"), Style::Reference, 2),
            ];
            for (name, style, colour) in cols {
                if let Some(v) = want(&name) {
                    p = p.line(&name, t, v, style, colour);
                }
            }
            plots.push(p);
        }
    }
    // Motor torques against the limit.
    for leg in ["front", "rear"] {
        let mut p = with_bands(TimePlot::new(
            &format!("torque-{leg}"),
            &format!("{} leg motor torques", capital(leg)),
            "torque (N m)",
        ));
        for (joint, colour) in [("hip", 0), ("knee", 1)] {
            let name = format!("Tracker.tau_{leg}_{joint}");
            if let Some(v) = want(&name) {
                p = p.line(&name, t, v, Style::Command, colour);
            }
        }
        let lim = MOTOR_TORQUE_LIMIT_N_M;
        p.limits = vec![
            Limit {
                y: lim,
                label: format!("+{lim} N m"),
            },
            Limit {
                y: -lim,
                label: format!("−{lim} N m"),
            },
        ];
        plots.push(p);
    }
    // Friction ratio of the MPC's forces, where the foot is loaded.
    let mu = run.parameter("MPC", "friction_mu");
    let mut p = with_bands(TimePlot::new(
        "friction",
        "Friction ratio |Fx/Fz| of the MPC forces",
        "|Fx/Fz| (1)",
    ));
    for (leg, colour) in [("front", 0), ("rear", 1)] {
        if let (Some(fx), Some(fz)) = (
            want(&format!("MPC.f_{leg}_x")),
            want(&format!("MPC.f_{leg}_z")),
        ) {
            let ratio: Vec<f64> = fx
                .iter()
                .zip(fz)
                .map(|(x, z)| if *z > MIN_FZ { (x / z).abs() } else { f64::NAN })
                .collect();
            p = p.line(&format!("{leg} |Fx/Fz|"), t, &ratio, Style::Command, colour);
        }
    }
    if let Some(mu) = mu {
        p.limits = vec![Limit {
            y: mu,
            label: format!("cone μ = {mu}"),
        }];
    }
    plots.push(p);
    let mut p = TimePlot::new("solve-time", "MPC solve time per tick", "solve time (ms)");
    p.x_range = x_range;
    if let Some(v) = want("MPC.solve_time_ms") {
        p = p.line("MPC.solve_time_ms", t, v, Style::Actual, 0);
    }
    plots.push(p);
    if !missing.is_empty() {
        let _ = write!(
            sec.html,
            r#"<p class="note">Not logged by this run, so not drawn: {}. Add them to the scenario's <code>[log]</code> to see them.</p>"#,
            esc(&missing.join(", "))
        );
    }
    let _ = write!(
        sec.html,
        r#"<p class="note">{} The force plots' gait reference is the MPC's <code>MPC.f_ref_*</code>.</p>"#,
        esc(&reference_note)
    );
    for p in plots {
        page.figure(&mut sec, p.svg(run.failure.as_ref()));
    }
    page.sections.push(sec);
}

/// Contact phases as bands: front in the upper half's colour, rear in the lower's.
pub fn contact_bands(run: &Run) -> Vec<Band> {
    let t = run.table.time();
    let mut out = Vec::new();
    for (leg, class) in [("front", "band-front"), ("rear", "band-rear")] {
        let Some(c) = run.table.column(&format!("Plant.contact_{leg}")) else {
            continue;
        };
        let mut start = None;
        for (i, v) in c.iter().enumerate() {
            match (start, *v > 0.5) {
                (None, true) => start = Some(t[i]),
                (Some(s), false) => {
                    out.push(Band {
                        from: s,
                        to: t[i],
                        class,
                    });
                    start = None;
                }
                _ => {}
            }
        }
        if let (Some(s), Some(end)) = (start, t.last()) {
            out.push(Band {
                from: s,
                to: *end,
                class,
            });
        }
    }
    out
}

fn capital(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().collect::<String>() + c.as_str())
        .unwrap_or_default()
}

fn num(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!(r#"<span class="num">{v:+.digits$}</span>"#)
    } else {
        "–".into()
    }
}
