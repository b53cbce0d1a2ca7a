//! Transcription of problem (2) into a sparse NLP for [`crate::sqp`].
//!
//! **Grid.** `N` steps of `dt` (knots `0..=N`). Knot `k` carries `q_k` and
//! `v_k`; the joint torques `τ_k` and the contact forces `f_k` of the feet in
//! contact in step `k` belong to knot `k`, `k = 0..N−1`.
//!
//! **Integration: central differences** (Störmer–Verlet), eq. (1) with the
//! contact forces of (2e) as unknowns:
//! `q_{k+1} = q_k + dt v_{k+1}` and
//! `M(q_k) (v_{k+1} − v_k)/dt + C(q_k, v̄_k) v̄_k + g(q_k) = S τ_k + Σ_feet J_c(q_k)ᵀ f_k`
//! with `v̄_k = (v_k + v_{k+1})/2`. So `v_{k+1}` is the mean velocity of step
//! `k` (the velocity at `t_k + dt/2`), `(v_{k+1} − v_k)/dt` the acceleration
//! at `t_k`, and `τ_k`, `f_k` act over `[t_k − dt/2, t_k + dt/2]`: the scheme
//! is second-order accurate. A first version integrated backward Euler
//! (dynamics at `q_{k+1}`); its O(dt) error at 10 ms (an impulse-like take-off
//! push whose force depends strongly on the leg's configuration) made the
//! stored gaits jump 0.1–0.3 m/s faster in the plant than planned and land
//! 4–12 cm off (see [`crate::replay`]).
//!
//! Contacts are enforced on **positions** at every knot a foot is on the
//! ground ((2b), (2c)), so there is no drift and a touchdown at knot `k` is a
//! plastic impact: `v_k` is the velocity before it and `v_{k+1}` after it,
//! the impulse `f_k dt`. The contact point is the sphere's rolling point
//! `foot − (r φ_calf, r)` (see [`crate::model::Points::contact`]): holding it
//! fixed is rolling without slip.
//!
//! **Regularization.** The cost gets `Σ_k w_a ‖q̇_J,k+1 − q̇_J,k‖²/dt`
//! (`= Σ dt w_a ‖q̈_J‖²`, [`crate::problem::Settings::w_acc`]) and
//! `Σ w_f ‖(f_k+1 − f_k)/(m g)‖²` over consecutive stance knots of each foot,
//! the last one against zero at lift-off
//! ([`crate::problem::Settings::w_force_rate`]). Without the first the light
//! legs had near-free motions (velocity reversals within one step, which a
//! 10 ms grid cannot represent and the plant cannot reproduce, and directions
//! of ~1e-6 curvature that stalled the SQP); without the second the rigid
//! contact let the take-off end in a one-step kick (half of the flight's
//! angular momentum in the last 10 ms of push) that a compliant foot cannot
//! deliver the same way, so the replayed jumps landed up to 4.4 cm off
//! ([`crate::replay`]). The paper's cost is reported on its own
//! ([`Transcription::cost`]).
//!
//! **Rows** (all scaled to O(1) units): the kinematic rows are divided by `dt`
//! (m/s), the dynamics rows by the robot weight `m g` (dimensionless), foot and
//! geometric rows are in metres. Variables are scaled too: torques by the
//! torque limit, forces by `m g`; [`Transcription::scales`] maps them back.
//!
//! **Derivatives.** Exact first derivatives by forward-mode AD (`num-dual`)
//! of [`GaitModel`]; the Hessian of the Lagrangian exactly, element by element
//! (one element per step: `(θ_k, v_{k+1}, v_k, f_k)` with the kinematic rows
//! of knot `k` merged in; the Hessian in the primitives `(θ_k, v̄_k, a_k, f_k)`
//! mapped through their linear relation to the variables), each element
//! projected onto the PSD cone for the approximation
//! ([`crate::convexify`]), plus the exact cost Hessian.

use nalgebra::DMatrix;
use num_dual::{Dual2SVec64, DualSVec64};

use crate::convexify::project_psd;
use crate::model::{GaitModel, Points, Real, NJ, NQ, NTH};
use crate::problem::{Boundary, GaitSpec, Stance, StandingPose};
use crate::sqp::{Nlp, NlpDims};

/// Number of flattened point components of [`Points`].
const NCOMP: usize = 28;

/// Index of a flattened point component: `field * 4 + leg * 2 + axis`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Field {
    Hip = 0,
    Knee = 1,
    Contact = 3,
    KneeBody = 4,
    FootBody = 5,
    TrunkBottom = 6,
}

const fn comp(f: Field, leg: usize, axis: usize) -> usize {
    (f as usize) * 4 + leg * 2 + axis
}

fn flatten<T: Real>(p: &Points<T>) -> [T; NCOMP] {
    let mut out = [T::zero(); NCOMP];
    let fields = [
        &p.hip,
        &p.knee,
        &p.foot,
        &p.contact,
        &p.knee_body,
        &p.foot_body,
        &p.trunk_bottom,
    ];
    for (fi, f) in fields.iter().enumerate() {
        for leg in 0..2 {
            for axis in 0..2 {
                out[fi * 4 + leg * 2 + axis] = f[leg][axis];
            }
        }
    }
    out
}

/// A constraint row that is an affine function of point components of one
/// knot: `Σ coef · comp + coef_b · base[axis] + constant`.
#[derive(Clone, Debug)]
struct KinRow {
    knot: usize,
    terms: Vec<(usize, f64)>,
    base: Option<(usize, f64)>,
    constant: f64,
}

/// A linear row `Σ coef · x_phys[col] − rhs`.
#[derive(Clone, Debug)]
struct LinRow {
    terms: Vec<(usize, f64)>,
    rhs: f64,
}

/// Offsets of the variables in the NLP vector.
#[derive(Clone, Debug)]
pub struct Layout {
    /// Offset of `q_k` (7 entries), `k = 0..=N`.
    pub q: Vec<usize>,
    /// Offset of `v_k`.
    pub v: Vec<usize>,
    /// Offset of `τ_k` (4), `k = 0..N`.
    pub tau: Vec<usize>,
    /// Offset of `f_k` of leg `l` (2: x, z) if the leg is in stance in step
    /// `k` (`k = 0..N`).
    pub f: Vec<[Option<usize>; 2]>,
    /// Total number of variables.
    pub n: usize,
}

impl Layout {
    fn new(stances: &[Stance]) -> Self {
        let n_steps = stances.len();
        let mut off = 0;
        let (mut q, mut v, mut tau, mut f) = (vec![], vec![], vec![], vec![]);
        // Interleaved by knot: keeps each step's variables together.
        for k in 0..=n_steps {
            q.push(off);
            off += NQ;
            v.push(off);
            off += NQ;
            if let Some(stance) = stances.get(k) {
                tau.push(off);
                off += NJ;
                let mut fk = [None, None];
                for (l, slot) in fk.iter_mut().enumerate() {
                    if stance.has(l) {
                        *slot = Some(off);
                        off += 2;
                    }
                }
                f.push(fk);
            }
        }
        Self {
            q,
            v,
            tau,
            f,
            n: off,
        }
    }
}

/// Where a value goes: recording the structure, or writing values in it.
enum Sink<'a> {
    Structure(&'a mut Vec<(usize, usize)>),
    Values(&'a mut [f64], usize),
}

impl Sink<'_> {
    #[inline]
    fn push(&mut self, r: usize, c: usize, v: f64) {
        match self {
            Sink::Structure(s) => s.push((r, c)),
            Sink::Values(vals, k) => {
                vals[*k] = v;
                *k += 1;
            }
        }
    }
}

/// The NLP of one gait.
pub struct Transcription {
    /// Robot model.
    pub model: GaitModel,
    /// The problem.
    pub spec: GaitSpec,
    /// Standing pose and foot distance `d`.
    pub stand: StandingPose,
    /// Variable layout.
    pub layout: Layout,
    stances: Vec<Stance>,
    scale: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    obj_scale: f64,
    kin_eq: Vec<KinRow>,
    kin_in: Vec<KinRow>,
    lin_eq: Vec<LinRow>,
    lin_in: Vec<LinRow>,
    jac: Vec<(usize, usize)>,
    hess: Vec<(usize, usize)>,
}

/// Torque and force scales of the NLP variables.
fn variable_scales(model: &GaitModel, layout: &Layout) -> Vec<f64> {
    let mut s = vec![1.0; layout.n];
    for &t in &layout.tau {
        s[t..t + NJ].iter_mut().for_each(|v| *v = model.tau_max);
    }
    for fk in &layout.f {
        for o in fk.iter().flatten() {
            s[*o] = model.weight();
            s[*o + 1] = model.weight();
        }
    }
    s
}

impl Transcription {
    /// Builds the NLP of `spec` for `model`.
    pub fn new(model: GaitModel, spec: GaitSpec) -> Self {
        let st = &spec.settings;
        let stand = StandingPose::new(&model, &st.q_ref);
        let stances = spec.step_stances();
        let n_steps = stances.len();
        let layout = Layout::new(&stances);
        let scale = variable_scales(&model, &layout);
        let n = layout.n;
        let (mut lo, mut hi) = (vec![f64::NEG_INFINITY; n], vec![f64::INFINITY; n]);
        for k in 0..=n_steps {
            for j in 0..NJ {
                // (2g) joint angle limits, (2h) joint speed limits.
                let r = model.joint_range(j);
                lo[layout.q[k] + 3 + j] = r[0];
                hi[layout.q[k] + 3 + j] = r[1];
                lo[layout.v[k] + 3 + j] = -model.qd_max;
                hi[layout.v[k] + 3 + j] = model.qd_max;
            }
            if k < n_steps {
                for j in 0..NJ {
                    // (2i) torque limits (both motors of a sagittal joint).
                    lo[layout.tau[k] + j] = -model.tau_max;
                    hi[layout.tau[k] + j] = model.tau_max;
                }
                for o in layout.f[k].iter().flatten() {
                    // (2j) normal force bounds.
                    lo[o + 1] = st.f_min;
                    hi[o + 1] = st.f_max_body_weights * model.weight();
                }
            }
        }
        for i in 0..n {
            lo[i] /= scale[i];
            hi[i] /= scale[i];
        }

        // Which knots have their configuration fixed or implied by the boundary
        // conditions: kinematic rows there would be duplicates.
        let fixed_knot = |k: usize| match spec.boundary {
            Boundary::Periodic { .. } | Boundary::Start { .. } => k == n_steps,
            Boundary::Stop { .. } => k == 0,
        };
        let targets = [[0.0, 0.0], [-stand.foot_distance, 0.0]];
        let mut kin_eq = Vec::new();
        let mut kin_in = Vec::new();
        let g = &model;
        for k in 0..=n_steps {
            if fixed_knot(k) {
                continue;
            }
            for (l, target) in targets.iter().enumerate() {
                let before = k > 0 && stances[k - 1].has(l);
                let after = k < n_steps && stances[k].has(l);
                if before || after {
                    // (2b), (2c): contact point on its stone point.
                    for (axis, t) in target.iter().enumerate() {
                        kin_eq.push(KinRow {
                            knot: k,
                            terms: vec![(comp(Field::Contact, l, axis), 1.0)],
                            base: Some((axis, 1.0)),
                            constant: -t,
                        });
                    }
                } else {
                    // (2d): above the ground (stone tops at z = 0).
                    kin_in.push(KinRow {
                        knot: k,
                        terms: vec![(comp(Field::Contact, l, 1), -1.0)],
                        base: Some((1, -1.0)),
                        constant: 0.0,
                    });
                }
            }
            let c = st.terrain_clearance;
            for l in 0..2 {
                // (2l) knees and hips clear the stones.
                kin_in.push(KinRow {
                    knot: k,
                    terms: vec![(comp(Field::Knee, l, 1), -1.0)],
                    base: Some((1, -1.0)),
                    constant: g.knee_radius + c,
                });
                kin_in.push(KinRow {
                    knot: k,
                    terms: vec![(comp(Field::Hip, l, 1), -1.0)],
                    base: Some((1, -1.0)),
                    constant: g.hip_radius + c,
                });
                // (2l) trunk box bottom corners clear the stones.
                kin_in.push(KinRow {
                    knot: k,
                    terms: vec![(comp(Field::TrunkBottom, l, 1), -1.0)],
                    base: Some((1, -1.0)),
                    constant: c,
                });
                // (2l) knees and feet stay below the trunk box.
                kin_in.push(KinRow {
                    knot: k,
                    terms: vec![(comp(Field::KneeBody, l, 1), 1.0)],
                    base: None,
                    constant: g.trunk_half[1] + g.knee_radius + st.trunk_margin,
                });
                kin_in.push(KinRow {
                    knot: k,
                    terms: vec![(comp(Field::FootBody, l, 1), 1.0)],
                    base: None,
                    constant: g.trunk_half[1] + g.foot_radius + st.trunk_margin,
                });
            }
            // (2l) front-leg points stay ahead of rear-leg points in the trunk frame.
            for (fa, ra) in [Field::KneeBody, Field::FootBody]
                .iter()
                .flat_map(|a| [(*a, Field::KneeBody), (*a, Field::FootBody)])
            {
                let radius = |f: Field| {
                    if f == Field::KneeBody {
                        g.knee_radius
                    } else {
                        g.foot_radius
                    }
                };
                kin_in.push(KinRow {
                    knot: k,
                    terms: vec![(comp(fa, 0, 0), -1.0), (comp(ra, 1, 0), 1.0)],
                    base: None,
                    constant: radius(fa) + radius(ra) + st.leg_separation,
                });
            }
        }

        // Linear rows: boundary conditions, (2f), friction cones (2k).
        let mut lin_eq = Vec::new();
        let mut lin_in = Vec::new();
        let q = &layout.q;
        let v = &layout.v;
        let n_last = n_steps;
        let pin = |rows: &mut Vec<LinRow>, col: usize, value: f64| {
            rows.push(LinRow {
                terms: vec![(col, 1.0)],
                rhs: value,
            })
        };
        match &spec.boundary {
            Boundary::Periodic { distance } => {
                // (2a).
                for i in 0..NQ {
                    lin_eq.push(LinRow {
                        terms: vec![(q[n_last] + i, 1.0), (q[0] + i, -1.0)],
                        rhs: if i == 0 { *distance } else { 0.0 },
                    });
                }
                for i in 0..NQ {
                    lin_eq.push(LinRow {
                        terms: vec![(v[n_last] + i, 1.0), (v[0] + i, -1.0)],
                        rhs: 0.0,
                    });
                }
            }
            Boundary::Start { end } => {
                for i in 0..3 {
                    pin(&mut lin_eq, q[0] + i, stand.q[i]);
                }
                for i in 0..NQ {
                    pin(&mut lin_eq, v[0] + i, 0.0);
                }
                for i in 0..NQ {
                    pin(&mut lin_eq, q[n_last] + i, end.q[i]);
                    pin(&mut lin_eq, v[n_last] + i, end.v[i]);
                }
            }
            Boundary::Stop { start } => {
                for i in 0..NQ {
                    pin(&mut lin_eq, q[0] + i, start.q[i]);
                    pin(&mut lin_eq, v[0] + i, start.v[i]);
                }
                for i in 0..3 {
                    pin(&mut lin_eq, q[n_last] + i, stand.q[i]);
                }
                for i in 0..NQ {
                    pin(&mut lin_eq, v[n_last] + i, 0.0);
                    pin(&mut lin_eq, v[n_last - 1] + i, 0.0);
                }
            }
        }
        // (2f): joint velocities zero over the last knots before a touchdown
        // that ends the gait (periodic and start gaits end in flight).
        if stances[n_steps - 1]
            == (Stance {
                front: false,
                rear: false,
            })
        {
            let first = (n_steps + 1).saturating_sub(st.prelanding_knots);
            // The start gait's fixed end state already has zero joint velocity.
            let last = if matches!(spec.boundary, Boundary::Start { .. }) {
                n_steps - 1
            } else {
                n_steps
            };
            for &vk in &v[first..=last] {
                for j in 0..NJ {
                    pin(&mut lin_eq, vk + 3 + j, 0.0);
                }
            }
        }
        for k in 0..n_steps {
            for o in layout.f[k].iter().flatten() {
                // (2k) linearized friction cone |f_x| ≤ μ f_z.
                lin_in.push(LinRow {
                    terms: vec![(*o, 1.0), (o + 1, -st.mu)],
                    rhs: 0.0,
                });
                lin_in.push(LinRow {
                    terms: vec![(*o, -1.0), (o + 1, -st.mu)],
                    rhs: 0.0,
                });
            }
        }

        // Cost normalization: full torque on every joint at every step is 4.
        let obj_scale = 1.0 / (n_steps as f64 * st.w_tau * model.tau_max * model.tau_max);
        let mut t = Self {
            model,
            spec,
            stand,
            layout,
            stances,
            scale,
            lo,
            hi,
            obj_scale,
            kin_eq,
            kin_in,
            lin_eq,
            lin_in,
            jac: Vec::new(),
            hess: Vec::new(),
        };
        let y0 = t.initial_guess();
        let mut jac = Vec::new();
        t.jacobian_into(&y0, &mut Sink::Structure(&mut jac));
        let mut hess = Vec::new();
        let ydual = vec![0.0; t.dims().m_eq + t.dims().m_in];
        t.hessian_into(&y0, &ydual, true, &mut Sink::Structure(&mut hess));
        t.jac = jac;
        t.hess = hess;
        t
    }

    /// Number of steps `N`.
    pub fn steps(&self) -> usize {
        self.stances.len()
    }

    /// Stance of each step.
    pub fn stances(&self) -> &[Stance] {
        &self.stances
    }

    /// Physical value of NLP variable `i` is `scales()[i] * y[i]`.
    pub fn scales(&self) -> &[f64] {
        &self.scale
    }

    /// Converts scaled NLP variables to physical ones.
    pub fn physical(&self, y: &[f64]) -> Vec<f64> {
        y.iter().zip(&self.scale).map(|(a, b)| a * b).collect()
    }

    /// Converts physical variables to scaled NLP ones.
    pub fn scaled(&self, x: &[f64]) -> Vec<f64> {
        x.iter().zip(&self.scale).map(|(a, b)| a / b).collect()
    }

    /// The paper's cost `Σ w_q ‖q_J − q_J,ref‖² + w_τ ‖τ‖²` (unscaled) of
    /// physical variables `x`.
    pub fn cost(&self, x: &[f64]) -> f64 {
        let st = &self.spec.settings;
        let l = &self.layout;
        let mut j = 0.0;
        for k in 0..self.steps() {
            for i in 0..NJ {
                let e = x[l.q[k] + 3 + i] - st.q_ref[i];
                let t = x[l.tau[k] + i];
                j += st.w_q * e * e + st.w_tau * t * t;
            }
        }
        j
    }

    /// Pitch rate and joint rates at knot `k`, `(v_k + v_{k+1})/2`: the mean
    /// of the velocities of the steps before and after it.
    fn omega_mid(&self, x: &[f64], k: usize) -> [f64; NTH] {
        let (v0, v1) = (self.layout.v[k], self.layout.v[k + 1]);
        std::array::from_fn(|i| 0.5 * (x[v0 + 2 + i] + x[v1 + 2 + i]))
    }

    /// The regularization `Σ_k w_a ‖q̇_J,k+1 − q̇_J,k‖²/dt
    /// + w_f Σ ‖(f_k+1 − f_k)/(m g)‖²` of physical `x` (see the module docs);
    /// the NLP minimizes `cost + regularization`.
    pub fn regularization(&self, x: &[f64]) -> f64 {
        let wa = self.spec.settings.w_acc;
        let l = &self.layout;
        let h = self.spec.settings.dt;
        let mut j = 0.0;
        for k in 0..self.steps() {
            for i in 0..NJ {
                let d = x[l.v[k + 1] + 3 + i] - x[l.v[k] + 3 + i];
                j += wa / h * d * d;
            }
        }
        let wf = self.spec.settings.w_force_rate;
        if wf != 0.0 {
            let inv = 1.0 / self.model.weight();
            for (a, b) in self.force_pairs() {
                for ax in 0..2 {
                    let fa = x[a + ax] * inv;
                    let fb = b.map_or(0.0, |b| x[b + ax] * inv);
                    j += wf * (fb - fa) * (fb - fa);
                }
            }
        }
        j
    }

    /// Offsets of the forces of one leg at consecutive knots `(f_k, f_{k+1})`
    /// of a stance, and `(f_k, None)` for its last knot before a lift-off
    /// (the force then falls to zero). A stance that ends the gait (the stop
    /// gait's) has no lift-off; a touchdown (the force rising from zero) is an
    /// impact and is not penalized.
    fn force_pairs(&self) -> Vec<(usize, Option<usize>)> {
        let l = &self.layout;
        let n = self.steps();
        let mut out = Vec::new();
        for k in 0..n {
            for leg in 0..2 {
                if let Some(a) = l.f[k][leg] {
                    if k + 1 < n {
                        out.push((a, l.f[k + 1][leg]));
                    }
                }
            }
        }
        out
    }

    fn theta(&self, x: &[f64], k: usize) -> [f64; NTH] {
        let o = self.layout.q[k] + 2;
        [x[o], x[o + 1], x[o + 2], x[o + 3], x[o + 4]]
    }

    fn kin_value(&self, row: &KinRow, comps: &[f64; NCOMP], x: &[f64]) -> f64 {
        let mut v = row.constant;
        for &(c, a) in &row.terms {
            v += a * comps[c];
        }
        if let Some((axis, a)) = row.base {
            v += a * x[self.layout.q[row.knot] + axis];
        }
        v
    }

    /// Dynamics residual of step `k` (7 rows, divided by `m g`), generic in the
    /// scalar so that it can be differentiated.
    fn dynamics_residual<T: Real>(
        &self,
        th: &[T; NTH],
        w: &[T; NTH],
        acc: &[T; NQ],
        tau: &[f64; NJ],
        forces: &[[f64; 2]; 2],
        k: usize,
    ) -> [T; NQ] {
        let m = &self.model;
        let q = [T::zero(), T::zero(), th[0], th[1], th[2], th[3], th[4]];
        let v = [T::zero(), T::zero(), w[0], w[1], w[2], w[3], w[4]];
        let mut r = m.inverse_dynamics(&q, &v, acc, m.gravity);
        for j in 0..NJ {
            r[3 + j] -= T::from(tau[j]);
        }
        for (l, f) in forces.iter().enumerate() {
            if self.layout.f[k][l].is_some() {
                let jf = m.contact_force(th, l, [T::from(f[0]), T::from(f[1])]);
                for i in 0..NQ {
                    r[i] -= jf[i];
                }
            }
        }
        let inv_w = 1.0 / m.weight();
        r.map(|e| e * inv_w)
    }

    fn step_inputs(&self, x: &[f64], k: usize) -> ([f64; NJ], [[f64; 2]; 2]) {
        let l = &self.layout;
        let tau = std::array::from_fn(|j| x[l.tau[k] + j]);
        let mut f = [[0.0; 2]; 2];
        for (leg, fl) in f.iter_mut().enumerate() {
            if let Some(o) = l.f[k][leg] {
                *fl = [x[o], x[o + 1]];
            }
        }
        (tau, f)
    }

    /// All constraint values at physical `x`.
    fn constraints(&self, x: &[f64], cons: &mut [f64]) {
        let l = &self.layout;
        let h = self.spec.settings.dt;
        let n_steps = self.steps();
        let mut row = 0;
        for k in 0..n_steps {
            let (q0, q1, v0, v1) = (l.q[k], l.q[k + 1], l.v[k], l.v[k + 1]);
            for i in 0..NQ {
                cons[row + i] = (x[q1 + i] - x[q0 + i]) / h - x[v1 + i];
            }
            row += NQ;
            let th = self.theta(x, k);
            let w = self.omega_mid(x, k);
            let acc = std::array::from_fn(|i| (x[v1 + i] - x[v0 + i]) / h);
            let (tau, f) = self.step_inputs(x, k);
            let r = self.dynamics_residual(&th, &w, &acc, &tau, &f, k);
            cons[row..row + NQ].copy_from_slice(&r);
            row += NQ;
        }
        let comps: Vec<[f64; NCOMP]> = (0..=n_steps)
            .map(|k| flatten(&self.model.points(&self.theta(x, k))))
            .collect();
        for r in &self.kin_eq {
            cons[row] = self.kin_value(r, &comps[r.knot], x);
            row += 1;
        }
        for r in &self.lin_eq {
            cons[row] = r.terms.iter().map(|&(c, a)| a * x[c]).sum::<f64>() - r.rhs;
            row += 1;
        }
        for r in &self.kin_in {
            cons[row] = self.kin_value(r, &comps[r.knot], x);
            row += 1;
        }
        for r in &self.lin_in {
            cons[row] = r.terms.iter().map(|&(c, a)| a * x[c]).sum::<f64>() - r.rhs;
            row += 1;
        }
    }

    /// Jacobian entries at scaled `y` (structure and values share this code, so
    /// they can never disagree).
    fn jacobian_into(&self, y: &[f64], sink: &mut Sink<'_>) {
        let x = self.physical(y);
        let s = &self.scale;
        let l = &self.layout;
        let h = self.spec.settings.dt;
        let n_steps = self.steps();
        let mut row = 0;
        for k in 0..n_steps {
            let (q0, q1, v0, v1) = (l.q[k], l.q[k + 1], l.v[k], l.v[k + 1]);
            for i in 0..NQ {
                sink.push(row + i, q1 + i, s[q1 + i] / h);
                sink.push(row + i, q0 + i, -s[q0 + i] / h);
                sink.push(row + i, v1 + i, -s[v1 + i]);
            }
            row += NQ;
            // AD seeds: θ_k (0..5), ω at knot k (5..10), a (10..17).
            type D17 = DualSVec64<17>;
            let thk = self.theta(&x, k);
            let wk = self.omega_mid(&x, k);
            let th: [D17; NTH] = std::array::from_fn(|i| D17::from_re(thk[i]).derivative(i));
            let w: [D17; NTH] = std::array::from_fn(|i| D17::from_re(wk[i]).derivative(NTH + i));
            let acc: [D17; NQ] = std::array::from_fn(|i| {
                D17::from_re((x[v1 + i] - x[v0 + i]) / h).derivative(2 * NTH + i)
            });
            let (tau, f) = self.step_inputs(&x, k);
            let r = self.dynamics_residual(&th, &w, &acc, &tau, &f, k);
            let inv_w = 1.0 / self.model.weight();
            for (i, ri) in r.iter().enumerate() {
                let d = grad17(ri);
                for j in 0..NTH {
                    sink.push(row + i, q0 + 2 + j, d[j] * s[q0 + 2 + j]);
                }
                // ω = (ω_k + ω_{k+1})/2 and a = (v_{k+1} − v_k)/dt.
                for j in 0..NQ {
                    let dw = if j >= 2 { d[NTH + j - 2] } else { 0.0 };
                    let da = d[2 * NTH + j];
                    sink.push(row + i, v1 + j, (0.5 * dw + da / h) * s[v1 + j]);
                    sink.push(row + i, v0 + j, (0.5 * dw - da / h) * s[v0 + j]);
                }
                for j in 0..NJ {
                    let t = l.tau[k] + j;
                    let val = if i == 3 + j { -inv_w * s[t] } else { 0.0 };
                    sink.push(row + i, t, val);
                }
            }
            for leg in 0..2 {
                if let Some(o) = l.f[k][leg] {
                    let jx = self.model.contact_force(&thk, leg, [1.0, 0.0]);
                    let jz = self.model.contact_force(&thk, leg, [0.0, 1.0]);
                    for i in 0..NQ {
                        sink.push(row + i, o, -jx[i] * inv_w * s[o]);
                        sink.push(row + i, o + 1, -jz[i] * inv_w * s[o + 1]);
                    }
                }
            }
            row += NQ;
        }
        // Point components and their θ-derivatives at every knot.
        type D5 = DualSVec64<NTH>;
        let dcomps: Vec<[[f64; NTH]; NCOMP]> = (0..=n_steps)
            .map(|k| {
                let t = self.theta(&x, k);
                let th: [D5; NTH] = std::array::from_fn(|i| D5::from_re(t[i]).derivative(i));
                flatten(&self.model.points(&th)).map(|c| grad5(&c))
            })
            .collect();
        let kin = |rows: &[KinRow], row: &mut usize, sink: &mut Sink<'_>| {
            for r in rows {
                let qo = l.q[r.knot];
                for j in 0..NTH {
                    let d: f64 = r.terms.iter().map(|&(c, a)| a * dcomps[r.knot][c][j]).sum();
                    sink.push(*row, qo + 2 + j, d * s[qo + 2 + j]);
                }
                if let Some((axis, a)) = r.base {
                    sink.push(*row, qo + axis, a * s[qo + axis]);
                }
                *row += 1;
            }
        };
        let lin = |rows: &[LinRow], row: &mut usize, sink: &mut Sink<'_>| {
            for r in rows {
                for &(c, a) in &r.terms {
                    sink.push(*row, c, a * s[c]);
                }
                *row += 1;
            }
        };
        kin(&self.kin_eq, &mut row, sink);
        lin(&self.lin_eq, &mut row, sink);
        kin(&self.kin_in, &mut row, sink);
        lin(&self.lin_in, &mut row, sink);
    }

    /// Element Hessians of the Lagrangian (PSD-projected) and the cost Hessian.
    fn hessian_into(&self, yv: &[f64], mult: &[f64], convexify: bool, sink: &mut Sink<'_>) {
        let x = self.physical(yv);
        let s = &self.scale;
        let l = &self.layout;
        let h = self.spec.settings.dt;
        let n_steps = self.steps();
        let st = &self.spec.settings;
        // Multiplier weights of point components per knot, from the kinematic rows.
        let m_eq_dyn = 2 * NQ * n_steps;
        let mut weights = vec![[0.0; NCOMP]; n_steps + 1];
        for (i, r) in self.kin_eq.iter().enumerate() {
            for &(c, a) in &r.terms {
                weights[r.knot][c] += a * mult[m_eq_dyn + i];
            }
        }
        let in0 = self.dims().m_eq;
        for (i, r) in self.kin_in.iter().enumerate() {
            for &(c, a) in &r.terms {
                weights[r.knot][c] += a * mult[in0 + i];
            }
        }
        let kin_hess = |k: usize| -> [[f64; NTH]; NTH] {
            let wk = &weights[k];
            if wk.iter().all(|&w| w == 0.0) {
                return [[0.0; NTH]; NTH];
            }
            type H5 = Dual2SVec64<NTH>;
            let t = self.theta(&x, k);
            let th: [H5; NTH] = std::array::from_fn(|i| H5::from_re(t[i]).derivative(i));
            let c = flatten(&self.model.points(&th));
            let mut phi = H5::from_re(0.0);
            for (ci, wi) in c.iter().zip(wk) {
                if *wi != 0.0 {
                    phi += *ci * *wi;
                }
            }
            hess_of::<NTH>(&phi)
        };
        let push_block = |sink: &mut Sink<'_>, cols: &[usize], hm: &DMatrix<f64>| {
            for b in 0..cols.len() {
                for a in 0..=b {
                    let (r, c) = if cols[a] <= cols[b] {
                        (cols[a], cols[b])
                    } else {
                        (cols[b], cols[a])
                    };
                    sink.push(r, c, hm[(a, b)]);
                }
            }
        };
        // Knot N's kinematic element on its own (no step's dynamics are
        // evaluated there).
        {
            let cols: Vec<usize> = (0..NTH).map(|j| l.q[n_steps] + 2 + j).collect();
            let kh = kin_hess(n_steps);
            let mut hm = DMatrix::from_fn(NTH, NTH, |a, b| kh[a][b] * s[cols[a]] * s[cols[b]]);
            if convexify {
                project_psd(&mut hm);
            }
            push_block(sink, &cols, &hm);
        }
        for k in 0..n_steps {
            let (q0, v0, v1) = (l.q[k], l.v[k], l.v[k + 1]);
            let lam: [f64; NQ] = std::array::from_fn(|i| mult[2 * NQ * k + NQ + i]);
            // Element variables: θ_k (5), v_{k+1} (7), v_k (7), f_k.
            let mut cols: Vec<usize> = (0..NTH).map(|j| q0 + 2 + j).collect();
            cols.extend((0..NQ).map(|j| v1 + j));
            cols.extend((0..NQ).map(|j| v0 + j));
            let mut fcols = Vec::new();
            for leg in 0..2 {
                if let Some(o) = l.f[k][leg] {
                    fcols.push((leg, o));
                    cols.push(o);
                    cols.push(o + 1);
                }
            }
            let nf = 2 * fcols.len();
            let (iv1, iv0, if0) = (NTH, NTH + NQ, NTH + 2 * NQ);
            let ne = cols.len();
            let mut hm = DMatrix::<f64>::zeros(ne, ne);
            if lam.iter().any(|&v| v != 0.0) {
                let thk = self.theta(&x, k);
                let wk = self.omega_mid(&x, k);
                let acc: [f64; NQ] = std::array::from_fn(|i| (x[v1 + i] - x[v0 + i]) / h);
                let (tau, f) = self.step_inputs(&x, k);
                // Hessian of φ = λᵀ r in the primitives p = (θ_k, ω, a, f):
                // θθ, θω, ωω by second-order AD; r is linear in a and f, so
                // the rest is θ–a: ∂(M(θ) λ)/∂θ / (m g) and
                // θ–f: −∂(J_c(θ) λ)/∂θ / (m g).
                type H10 = Dual2SVec64<10>;
                let th: [H10; NTH] = std::array::from_fn(|i| H10::from_re(thk[i]).derivative(i));
                let w: [H10; NTH] =
                    std::array::from_fn(|i| H10::from_re(wk[i]).derivative(NTH + i));
                let accd = acc.map(H10::from_re);
                let r = self.dynamics_residual(&th, &w, &accd, &tau, &f, k);
                let mut phi = H10::from_re(0.0);
                for i in 0..NQ {
                    phi += r[i] * lam[i];
                }
                let hz = hess_of::<10>(&phi);
                type D5 = DualSVec64<NTH>;
                let thd: [D5; NTH] = std::array::from_fn(|i| D5::from_re(thk[i]).derivative(i));
                let lamd = lam.map(D5::from_re);
                let zero = [D5::from_re(0.0); NQ];
                let q = [zero[0], zero[0], thd[0], thd[1], thd[2], thd[3], thd[4]];
                let ml = self.model.inverse_dynamics(&q, &zero, &lamd, 0.0);
                let inv_w = 1.0 / self.model.weight();
                let ca: Vec<[f64; NTH]> = ml.iter().map(|e| grad5(e).map(|g| g * inv_w)).collect();
                let np = 2 * NTH + NQ + nf;
                let (pw, pa, pf) = (NTH, 2 * NTH, 2 * NTH + NQ);
                let mut hp = DMatrix::<f64>::zeros(np, np);
                for a in 0..2 * NTH {
                    for b in 0..2 * NTH {
                        hp[(a, b)] = hz[a][b];
                    }
                }
                for a in 0..NTH {
                    for j in 0..NQ {
                        hp[(a, pa + j)] = ca[j][a];
                        hp[(pa + j, a)] = ca[j][a];
                    }
                }
                for (fi, &(leg, _)) in fcols.iter().enumerate() {
                    for axis in 0..2 {
                        let mut e = [D5::from_re(0.0); 2];
                        e[axis] = D5::from_re(1.0);
                        let jf = self.model.contact_force(&thd, leg, e);
                        let mut jl = D5::from_re(0.0);
                        for i in 0..NQ {
                            jl += jf[i] * lam[i];
                        }
                        let gj = grad5(&jl);
                        for a in 0..NTH {
                            hp[(a, pf + 2 * fi + axis)] = -gj[a] * inv_w;
                            hp[(pf + 2 * fi + axis, a)] = -gj[a] * inv_w;
                        }
                    }
                }
                // p = P e for the element variables e (ω = (ω_k + ω_{k+1})/2,
                // a = (v_{k+1} − v_k)/dt), so the element Hessian is Pᵀ H_p P.
                let mut pm = DMatrix::<f64>::zeros(np, ne);
                for i in 0..NTH {
                    pm[(i, i)] = 1.0;
                    pm[(pw + i, iv1 + 2 + i)] = 0.5;
                    pm[(pw + i, iv0 + 2 + i)] = 0.5;
                }
                for j in 0..NQ {
                    pm[(pa + j, iv1 + j)] = 1.0 / h;
                    pm[(pa + j, iv0 + j)] = -1.0 / h;
                }
                for i in 0..nf {
                    pm[(pf + i, if0 + i)] = 1.0;
                }
                hm = pm.transpose() * hp * &pm;
            }
            // Kinematic rows of knot k share θ_k.
            let kh = kin_hess(k);
            for a in 0..NTH {
                for b in 0..NTH {
                    hm[(a, b)] += kh[a][b];
                }
            }
            // Scale and project (hm is symmetric).
            for a in 0..ne {
                for b in 0..ne {
                    hm[(a, b)] *= s[cols[a]] * s[cols[b]];
                }
            }
            if convexify {
                project_psd(&mut hm);
            }
            push_block(sink, &cols, &hm);
        }
        // Regularization: 2×2 blocks on (v_J,k, v_J,k+1); left out of the
        // structure when w_a = 0.
        if st.w_acc != 0.0 {
            let c2 = 2.0 * st.w_acc / h * self.obj_scale;
            for k in 0..n_steps {
                for j in 0..NJ {
                    let (a, b) = (l.v[k] + 3 + j, l.v[k + 1] + 3 + j);
                    sink.push(a, a, c2 * s[a] * s[a]);
                    sink.push(b, b, c2 * s[b] * s[b]);
                    sink.push(a.min(b), a.max(b), -c2 * s[a] * s[b]);
                }
            }
        }
        let wf = st.w_force_rate;
        if wf != 0.0 {
            let inv = 1.0 / self.model.weight();
            let c2 = 2.0 * wf * inv * inv * self.obj_scale;
            for (a, b) in self.force_pairs() {
                for ax in 0..2 {
                    let ia = a + ax;
                    sink.push(ia, ia, c2 * s[ia] * s[ia]);
                    if let Some(b) = b {
                        let ib = b + ax;
                        sink.push(ib, ib, c2 * s[ib] * s[ib]);
                        sink.push(ia.min(ib), ia.max(ib), -c2 * s[ia] * s[ib]);
                    }
                }
            }
        }
        // Cost: diagonal, exact.
        for k in 0..n_steps {
            for j in 0..NJ {
                let c = l.q[k] + 3 + j;
                sink.push(c, c, 2.0 * st.w_q * self.obj_scale * s[c] * s[c]);
                let t = l.tau[k] + j;
                sink.push(t, t, 2.0 * st.w_tau * self.obj_scale * s[t] * s[t]);
            }
        }
    }

    /// The simple initial guess of the issue: the standing pose throughout,
    /// the base moving linearly between its boundary positions, the weight
    /// shared by the feet in contact, zero torques.
    pub fn initial_guess(&self) -> Vec<f64> {
        let l = &self.layout;
        let n_steps = self.steps();
        let stand = self.stand.q;
        let (x_start, x_end) = match &self.spec.boundary {
            Boundary::Periodic { distance } => (stand[0], stand[0] + distance),
            Boundary::Start { end } => (stand[0], end.q[0]),
            Boundary::Stop { start } => (start.q[0], stand[0]),
        };
        let duration = n_steps as f64 * self.spec.settings.dt;
        let vx = (x_end - x_start) / duration;
        let mut x = vec![0.0; l.n];
        for k in 0..=n_steps {
            let s = k as f64 / n_steps as f64;
            x[l.q[k]..l.q[k] + NQ].copy_from_slice(&stand);
            x[l.q[k]] = x_start + s * (x_end - x_start);
            x[l.v[k]] = vx;
            if k < n_steps {
                let nc = l.f[k].iter().flatten().count();
                for o in l.f[k].iter().flatten() {
                    x[o + 1] = self.model.weight() / nc as f64;
                }
            }
        }
        self.scaled(&x)
    }
}

fn grad17(d: &DualSVec64<17>) -> [f64; 17] {
    match &d.eps.0 {
        Some(m) => std::array::from_fn(|i| m[i]),
        None => [0.0; 17],
    }
}

fn grad5(d: &DualSVec64<NTH>) -> [f64; NTH] {
    match &d.eps.0 {
        Some(m) => std::array::from_fn(|i| m[i]),
        None => [0.0; NTH],
    }
}

fn hess_of<const N: usize>(d: &Dual2SVec64<N>) -> [[f64; N]; N] {
    match &d.v2.0 {
        Some(m) => std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])),
        None => [[0.0; N]; N],
    }
}

impl Nlp for Transcription {
    fn dims(&self) -> NlpDims {
        NlpDims {
            n: self.layout.n,
            m_eq: 2 * NQ * self.steps() + self.kin_eq.len() + self.lin_eq.len(),
            m_in: self.kin_in.len() + self.lin_in.len(),
        }
    }

    fn bounds(&self) -> (&[f64], &[f64]) {
        (&self.lo, &self.hi)
    }

    fn jacobian_structure(&self) -> &[(usize, usize)] {
        &self.jac
    }

    fn hessian_structure(&self) -> &[(usize, usize)] {
        &self.hess
    }

    fn eval(&self, y: &[f64], cons: &mut [f64]) -> f64 {
        let x = self.physical(y);
        self.constraints(&x, cons);
        (self.cost(&x) + self.regularization(&x)) * self.obj_scale
    }

    fn derivatives(&self, y: &[f64], grad: &mut [f64], jac: &mut [f64]) {
        let x = self.physical(y);
        let st = &self.spec.settings;
        let l = &self.layout;
        grad.iter_mut().for_each(|g| *g = 0.0);
        for k in 0..self.steps() {
            for j in 0..NJ {
                let c = l.q[k] + 3 + j;
                grad[c] = 2.0 * st.w_q * (x[c] - st.q_ref[j]) * self.obj_scale * self.scale[c];
                let t = l.tau[k] + j;
                grad[t] = 2.0 * st.w_tau * x[t] * self.obj_scale * self.scale[t];
            }
        }
        let wf = st.w_force_rate;
        if wf != 0.0 {
            let inv = 1.0 / self.model.weight();
            for (a, b) in self.force_pairs() {
                for ax in 0..2 {
                    let fa = x[a + ax] * inv;
                    let fb = b.map_or(0.0, |b| x[b + ax] * inv);
                    let g = 2.0 * wf * (fb - fa) * inv * self.obj_scale;
                    grad[a + ax] -= g * self.scale[a + ax];
                    if let Some(b) = b {
                        grad[b + ax] += g * self.scale[b + ax];
                    }
                }
            }
        }
        if st.w_acc != 0.0 {
            let h = st.dt;
            for k in 0..self.steps() {
                for j in 0..NJ {
                    let (a, b) = (l.v[k] + 3 + j, l.v[k + 1] + 3 + j);
                    let g = 2.0 * st.w_acc / h * (x[b] - x[a]) * self.obj_scale;
                    grad[b] += g * self.scale[b];
                    grad[a] -= g * self.scale[a];
                }
            }
        }
        self.jacobian_into(y, &mut Sink::Values(jac, 0));
    }

    fn hessian(&self, y: &[f64], mult: &[f64], convexify: bool, hess: &mut [f64]) {
        self.hessian_into(y, mult, convexify, &mut Sink::Values(hess, 0));
    }
}
