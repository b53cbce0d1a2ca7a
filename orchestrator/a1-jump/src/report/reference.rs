//! The gait reference the tracker followed, recomputed for the CoM and pitch figures: no
//! FMU outputs the reference trunk pose, but the tracker logs its schedule (gait kind,
//! distance, gait time and the world origin it placed the gait at), and its FMU carries the
//! gait library it plays (`resources/*.json`). The same library through the controller's
//! own playback (`fmu_controller::reference::GaitPlayback`, the interpolation (3a)–(3b))
//! gives the reference at every logged row.

use std::collections::HashMap;

use a1_model::{idx, A1Params, PlanarModel};
use fmu_controller::reference::GaitPlayback;
use fmu_controller::schedule::kind_from_code;
use gaits::gait::GaitKind;
use gaits::library::Library;
use run_report::Run;

/// The reference per logged row: CoM x, z, the trunk origin x, z and pitch; NaN where the
/// schedule names no gait.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GaitReference {
    /// CoM x (m).
    pub com_x: Vec<f64>,
    /// CoM z (m).
    pub com_z: Vec<f64>,
    /// Trunk origin x (m).
    pub base_x: Vec<f64>,
    /// Trunk origin z (m).
    pub base_z: Vec<f64>,
    /// Pitch (rad).
    pub pitch: Vec<f64>,
}

/// The reference, or why there is none (for the page).
pub fn gait_reference(run: &Run) -> Result<GaitReference, String> {
    let names = [
        "Tracker.gait_kind",
        "Tracker.jump_distance",
        "Tracker.gait_time",
        "Tracker.gait_origin_x",
        "Tracker.gait_origin_z",
    ];
    let cols: Vec<&[f64]> = names
        .iter()
        .map(|n| run.table.column(n).ok_or(*n))
        .collect::<Result<_, _>>()
        .map_err(|n| format!("{n} is not logged"))?;
    let fmu = run
        .fmus
        .get("Tracker")
        .ok_or("the Tracker's FMU cannot be opened for its gait library")?;
    let dir = fmu.dir().join("resources");
    let library = Library::load_dir(&dir, &A1Params::nominal())
        .map_err(|e| format!("the Tracker FMU's gait library: {e}"))?;
    let prelanding = library
        .gaits(GaitKind::Periodic)
        .first()
        .map(|g| g.settings.prelanding_knots)
        .ok_or("the Tracker FMU's gait library has no periodic gait")?;
    let model = PlanarModel::nominal();
    let mut cache: HashMap<(i32, u64), Option<GaitPlayback>> = HashMap::new();
    let rows = run.table.rows();
    let mut r = GaitReference {
        com_x: Vec::with_capacity(rows),
        com_z: Vec::with_capacity(rows),
        base_x: Vec::with_capacity(rows),
        base_z: Vec::with_capacity(rows),
        pitch: Vec::with_capacity(rows),
    };
    let schedule = cols[0]
        .iter()
        .zip(cols[1])
        .zip(cols[2])
        .zip(cols[3])
        .zip(cols[4]);
    for ((((&code, &d), &t), &ox), &oz) in schedule {
        let code = code as i32;
        let playback = cache.entry((code, d.to_bits())).or_insert_with(|| {
            let kind = kind_from_code(code)?;
            let reference = library.interpolate(kind, d).ok()?;
            GaitPlayback::new(&reference, prelanding, &model).ok()
        });
        match playback {
            Some(p) if t.is_finite() => {
                let k = p.knot_at(t);
                r.com_x.push(k.com_m.x + ox);
                r.com_z.push(k.com_m.y + oz);
                r.base_x.push(k.q[idx::X] + ox);
                r.base_z.push(k.q[idx::Z] + oz);
                r.pitch.push(k.q[idx::PITCH]);
            }
            _ => {
                for v in [
                    &mut r.com_x,
                    &mut r.com_z,
                    &mut r.base_x,
                    &mut r.base_z,
                    &mut r.pitch,
                ] {
                    v.push(f64::NAN);
                }
            }
        }
    }
    Ok(r)
}
