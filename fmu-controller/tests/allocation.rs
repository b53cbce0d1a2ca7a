//! The 1 kHz loop allocates nothing on the heap in a tick without a schedule event: the
//! plant's step and the tracker's schedule and law never, the MPC's tick not outside clarabel
//! (issue 15: "no allocation per tick"). A schedule event (a touchdown placing the next gait
//! segment) may allocate the new segment's playback; those ticks are counted apart, and there
//! are a handful per jump. clarabel 0.11 itself allocates in `solve` (its `Timers` clear and
//! rebuild their nested maps each solve: 1–11 allocations per solve here), so an MPC tick is
//! held to zero only when it needs no QP (flight), and a QP tick's allocations are checked to
//! come from the solve alone by the zero count of everything around it.
//!
//! Counted with a global allocator that counts calls in this test binary only; the loop is
//! the in-process one of `closed_loop` reduced to what a tick does (no recording).

#[path = "closed_loop/mod.rs"]
mod closed_loop;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use a1_model::{idx, PlanarModel};
use closed_loop::{library, KnownCourse, RunConfig};
use fmu_controller::gait_mpc::{GaitMpc, MeasuredRobot};
use fmu_controller::schedule::Scheduler;
use fmu_controller::srb::LegForces;
use fmu_controller::tracker::{Sensed, Tracker, TrackerInput};
use fmu_plant::{InitialPose, MotorCommand, Plant, PlantConfig, Terrain};

/// Counts allocations (and reallocations) of the whole process while `COUNTING` is set.
struct Counting;

static COUNTING: AtomicUsize = AtomicUsize::new(0);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call unchanged to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) > 0 {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: the caller's contract for `alloc` is passed on as it is.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System.alloc` with this layout (see `alloc`).
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) > 0 {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: the caller's contract for `realloc` is passed on as it is.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f`.
fn allocations<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    COUNTING.fetch_add(1, Ordering::Relaxed);
    let out = f();
    COUNTING.fetch_sub(1, Ordering::Relaxed);
    (out, ALLOCATIONS.load(Ordering::Relaxed) - before)
}

#[test]
fn a_tick_without_a_schedule_event_allocates_nothing() {
    let cfg = RunConfig::case(1);
    let lib = library();
    let stones = cfg.course.stones();
    let mut pc = PlantConfig::on(Terrain::new(&stones).expect("valid terrain"));
    pc.initial = InitialPose {
        x_m: Some(cfg.initial_x_m),
        ..InitialPose::default()
    };
    let mut plant = Plant::new(pc).expect("valid plant");
    let scheduler = Scheduler::new(
        Arc::clone(&lib),
        PlanarModel::nominal(),
        cfg.course.known(),
        cfg.scheduler,
    )
    .expect("valid scheduler")
    // With the slip detector running, as in the FMU.
    .with_low_friction(closed_loop::low_friction_library())
    .expect("the low-friction library matches");
    let tracker = Tracker::new(scheduler, cfg.tracker);
    let mut mpc = GaitMpc::new(Arc::clone(&lib), cfg.mpc)
        .expect("valid MPC")
        .with_low_friction(closed_loop::low_friction_library());
    let robot_params = a1_model::A1Params::nominal();

    let (mut force, mut reference) = (LegForces::zeros(), LegForces::zeros());
    let mut state = None;
    let (mut quiet, mut quiet_allocating, mut events, mut mpc_ticks) = (0, 0, 0, 0);
    let (mut qp_free_ticks, mut qp_free_allocating) = (0, 0);
    let mut first_allocating = None;
    // 4 s of Case I: standing, the start jump and five landings.
    for i in 0..4000u64 {
        let (tick, n) = allocations(|| {
            let out = plant.outputs();
            let st = plant.state();
            let mut q = st.q;
            let mut qd = st.qd;
            for k in 0..4 {
                q[idx::JOINTS + k] = out.joint_angles_rad[k];
                qd[idx::JOINTS + k] = out.joint_rates_rad_s[k];
            }
            let contact = out.foot_contact;
            let sensed = Sensed {
                q,
                qd,
                contact,
                joint_torque_n_m: a1_model::JointVec::from(out.applied_motor_torques_n_m)
                    * a1_model::model::LEGS_PER_SAGITTAL_LEG,
            };
            let s = match &state {
                None => tracker.initial(&q, contact),
                Some(prev) => tracker.advance(prev, &sensed, 1),
            }
            .expect("schedule advances");
            let cmd = s.command(1e-3);
            // The MPC's ticks at k/30 s on the millisecond grid (every 100/3 ms).
            let mut solved = None;
            if (3 * i) % 100 < 3 {
                let robot = MeasuredRobot { q, qd, contact };
                // Counted apart (and taken off the tick's count below): clarabel allocates in
                // its solve (see the module docs).
                let (o, n) = allocations(|| mpc.tick(&robot, &cmd).expect("MPC tick"));
                (force, reference) = (o.force_n, o.reference_force_n);
                solved = Some((o.iterations > 0, n));
            }
            let o = tracker.law(
                &s,
                &TrackerInput {
                    q,
                    qd,
                    contact,
                    mpc_force_n: force,
                    mpc_reference_force_n: reference,
                },
            );
            let m = o.joint_pd.per_motor(&robot_params);
            let command = MotorCommand {
                torque_n_m: m.feedforward.motor_torque_n_m.into(),
                q_des_rad: m.q_des_rad,
                qd_des_rad_s: m.qd_des_rad_s,
                kp_n_m_per_rad: m.kp_n_m_per_rad,
                kd_n_m_s_per_rad: m.kd_n_m_s_per_rad,
            };
            plant.do_step_command(1e-3, &command).expect("plant steps");
            let event = state
                .as_ref()
                .is_none_or(|p: &fmu_controller::schedule::ScheduleState| p.seq != s.seq);
            state = Some(s);
            (event, solved)
        });
        let (event, solved) = tick;
        let n = n - solved.map_or(0, |(_, mpc)| mpc);
        if let Some((qp, n)) = solved {
            mpc_ticks += 1;
            if !qp {
                qp_free_ticks += 1;
                qp_free_allocating += usize::from(n > 0);
            }
        }
        if event {
            events += 1;
        } else {
            quiet += 1;
            if n > 0 {
                quiet_allocating += 1;
                first_allocating.get_or_insert((i, n, solved));
            }
        }
    }
    let s = state.expect("ran");
    assert!(s.jumps >= 4, "only {} jumps in 4 s", s.jumps);
    assert!(mpc_ticks >= 120, "{mpc_ticks} MPC ticks");
    assert!(qp_free_ticks >= 10, "{qp_free_ticks} MPC ticks in flight");
    assert_eq!(
        qp_free_allocating, 0,
        "{qp_free_allocating} of {qp_free_ticks} MPC ticks without a QP allocated"
    );
    assert!(events < 40, "{events} schedule events");
    assert_eq!(
        quiet_allocating, 0,
        "{quiet_allocating} of {quiet} ticks without a schedule event allocated outside the MPC's \
         solve; the first (millisecond, allocations, MPC tick): {first_allocating:?}"
    );
}
