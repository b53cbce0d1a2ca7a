//! A sparse SQP solver for `min f(x) s.t. c(x) = 0, g(x) ≤ 0, l ≤ x ≤ u`.
//!
//! Design (the choices a user tuning it should know):
//! * **Step**: each iteration solves the convex QP
//!   `min ½ dᵀ(H + ρI)d + ∇fᵀd s.t. c + J_c d = 0, g + J_g d ≤ 0, l ≤ x + d ≤ u`
//!   with clarabel (sparse CSC, its own Ruiz equilibration). `ρ` is a proximal
//!   (Levenberg–Marquardt) term that grows when line searches cut the step and
//!   shrinks when full steps are accepted; it does not move the fixed points.
//! * **Hessian**: far from a solution, the problem's positive semidefinite
//!   approximation of the Lagrangian Hessian (for the gait transcription: the
//!   exact element Hessians, each projected onto the PSD cone,
//!   [`crate::convexify`]); it is robust but converges only linearly, at a
//!   rate set by the negative curvature the projection drops. Once the
//!   iterates are nearly feasible ([`SqpSettings::exact_switch`], after two
//!   full steps, or from the start of a solve warm-started with multipliers,
//!   [`SqpSettings::exact_on_warm_start`]) the *exact* `∇²L` is tried,
//!   convexified by the augmented-Lagrangian term `½σ‖J_A d + c_A‖²` over
//!   the rows active in the previous QP (rows normalized) and, where that is
//!   not enough, an inertia correction `δI` (IPOPT's: negative curvature on
//!   the null space of the active rows, which no σ removes). `(σ, δ)` come
//!   from ladders — σ ×10 from a tenth of its last value, δ from a quarter
//!   of its last value ×10 up to [`SqpSettings::inertia_max`] — and are
//!   accepted when a sparse LDLᵀ of `∇²L + σJ_AᵀWJ_A + δI − margin·I` has
//!   only positive pivots. On the QP's feasible set the σ term is constant
//!   while the active set does not change, so with δ = 0 the step is the
//!   exact-Hessian SQP step and convergence becomes fast. An exact step that
//!   the line search has to shorten is retried with a damping floor on δ
//!   (×10 from [`SqpSettings::exact_damping_init`], a trust-region-like
//!   shrink), and when that is exhausted the switch threshold is tightened
//!   tenfold and the PSD approximation used; an exact QP that clarabel cannot
//!   solve is redone with the PSD approximation.
//! * **Working set**: inequality and bound rows that cannot become active for a
//!   step twice as long as the last one are left out of the QP; if the QP step
//!   violates a left-out row it is added and the QP solved again, so the step
//!   is always the full QP's step.
//! * **Infeasible QPs**: if the linearized constraints are inconsistent the QP
//!   is re-solved in elastic mode (ℓ1 penalty on equality and inequality
//!   slacks), which is always feasible because `x` satisfies its bounds.
//! * **Globalization**: backtracking Armijo line search on the ℓ1 merit
//!   `φ = f + ν (‖c‖₁ + ‖g⁺‖₁)`, `ν` kept above the QP multipliers. A
//!   rejected full step gets up to [`SqpSettings::max_soc`] second-order
//!   corrections against the Maratos effect: QPs with the constraint values
//!   of the last trial point linearized back to `x`
//!   (`c_soc = c(x + d_p) − J d_p`, Nocedal & Wright §18.3), continued while
//!   each reduces the violation. Without them the exact-Hessian steps were
//!   rejected even when they landed within 1e-7 of the optimal cost (the
//!   violation grew by O(‖d‖²)), and the solver fell back to the linearly
//!   converging PSD steps for up to ~100 iterations.
//! * **Termination**: constraint violation `≤ tol_feas`, stationarity of the
//!   Lagrangian with the QP multipliers `≤ tol_opt` (scaled as IPOPT does by
//!   the multiplier size) and complementarity `≤ tol_compl`, inequalities
//!   and bounds. The augmented bound term's gradient `σ(d_i − t_i)` joins a
//!   bound's multiplier only as far as the sum stays a valid (nonnegative)
//!   multiplier (`Sqp::bound_multipliers`; it is a penalty, not a
//!   multiplier, where the step leaves the bound). After a full
//!   step the test is first made with the previous QP's multipliers, which
//!   saves the last QP when they already certify the new point. There is no
//!   time limit, so a solve is a deterministic function of its inputs.

use std::time::Instant;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, SupportedConeT,
    ZeroConeT,
};
use serde::{Deserialize, Serialize};

use clarabel::qdldl::{QDLDLFactorisation, QDLDLSettings};

pub use gaits::gait::{ExitStatus, SolveStats};

use crate::sparse::Pattern;

/// Problem sizes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NlpDims {
    /// Variables.
    pub n: usize,
    /// Equality constraints `c(x) = 0` (rows `0..m_eq`).
    pub m_eq: usize,
    /// Inequality constraints `g(x) ≤ 0` (rows `m_eq..m_eq + m_in`).
    pub m_in: usize,
}

/// A smooth nonlinear program with sparse derivatives of fixed structure.
pub trait Nlp {
    /// Sizes.
    fn dims(&self) -> NlpDims;
    /// Variable bounds `(l, u)`, `±∞` allowed.
    fn bounds(&self) -> (&[f64], &[f64]);
    /// `(row, col)` of the constraint Jacobian entries, rows as in [`NlpDims`].
    fn jacobian_structure(&self) -> &[(usize, usize)];
    /// `(row, col)` with `row ≤ col` of the upper-triangle Hessian entries.
    fn hessian_structure(&self) -> &[(usize, usize)];
    /// Objective, and constraint values into `cons` (equalities, then inequalities).
    fn eval(&self, x: &[f64], cons: &mut [f64]) -> f64;
    /// Objective gradient and Jacobian values (in structure order).
    fn derivatives(&self, x: &[f64], grad: &mut [f64], jac: &mut [f64]);
    /// `∇²(f + yᵀ[c; g])` at `x` (values in structure order): exact if
    /// `convexify` is false, else a positive semidefinite approximation.
    fn hessian(&self, x: &[f64], y: &[f64], convexify: bool, hess: &mut [f64]);
}

/// Solver settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SqpSettings {
    /// Iteration limit.
    pub max_iter: usize,
    /// Max-norm constraint violation accepted at convergence.
    pub tol_feas: f64,
    /// Scaled max-norm stationarity accepted at convergence.
    pub tol_opt: f64,
    /// Max-norm complementarity accepted at convergence.
    pub tol_compl: f64,
    /// Initial proximal weight `ρ`.
    pub prox_init: f64,
    /// Bounds of `ρ`.
    pub prox_min: f64,
    /// Upper bound of `ρ`.
    pub prox_max: f64,
    /// clarabel feasibility and gap tolerance for the QPs. Tighter than
    /// `tol_feas` so that QP inexactness does not limit the SQP's accuracy.
    pub qp_tol: f64,
    /// Try the exact Hessian with augmented-Lagrangian convexification near a
    /// solution (on by default).
    pub exact_hessian: bool,
    /// ... once the constraint violation is below this and the last two steps
    /// were full steps. 1e-3: with the second-order corrections the exact
    /// steps are accepted from there on for every library gait, while a
    /// looser threshold (1e-2) let one start gait (1.0 m) converge to a
    /// different local minimum of 1.6e-5 higher cost.
    pub exact_switch: f64,
    /// ... and from the first iteration when the solve is warm-started with
    /// multipliers (a neighbouring problem's solution: its multipliers are
    /// accurate, and the first exact QP step from its KKT point is the
    /// first-order predictor of the new solution). Dropped like the switch
    /// threshold when an exact step needs a short line search.
    pub exact_on_warm_start: bool,
    /// Smallest eigenvalue the augmented exact Hessian must have.
    pub exact_margin: f64,
    /// Smallest nonzero inertia correction δ added to the augmented exact
    /// Hessian (in the NLP's scaled units, where the cost Hessian's entries
    /// are ~1e-3–1e-1): 1e-8.
    pub inertia_min: f64,
    /// Largest δ tried before falling back to the PSD approximation: 1e-2.
    pub inertia_max: f64,
    /// An exact step whose line search ends below this step length is
    /// retried with a tenfold larger damping δ (from `exact_damping_init` to
    /// `exact_damping_max`), then tightens [`Self::exact_switch`] tenfold.
    pub exact_min_step: f64,
    /// First damping δ after a rejected exact step: 1e-4 (a tenth of the
    /// joint-angle cost curvature in the scaled units).
    pub exact_damping_init: f64,
    /// Largest damping tried before the PSD fallback: 1e-1.
    pub exact_damping_max: f64,
    /// Most second-order corrections tried after a rejected full step (4, as
    /// IPOPT's `max_soc`). One is often not enough: near a solution the exact
    /// step's constraint curvature leaves a violation of O(‖d‖²) that the
    /// ℓ1 merit weighs at ν, and each chord correction only reduces it by
    /// roughly the same factor again.
    pub max_soc: usize,
    /// A correction must reduce the ℓ1 violation of the previous trial point
    /// by this factor for the next one to be tried.
    pub soc_contraction: f64,
    /// Print one line per iteration to stderr.
    pub verbose: bool,
}

impl Default for SqpSettings {
    fn default() -> Self {
        Self {
            max_iter: 300,
            tol_feas: 1e-8,
            tol_opt: 1e-6,
            tol_compl: 1e-6,
            prox_init: 1e-6,
            prox_min: 1e-10,
            prox_max: 1e4,
            qp_tol: 1e-10,
            exact_hessian: true,
            exact_switch: 1e-3,
            exact_on_warm_start: true,
            exact_margin: 1e-6,
            exact_min_step: 0.1,
            exact_damping_init: 1e-4,
            exact_damping_max: 1e-1,
            inertia_min: 1e-8,
            inertia_max: 1e-2,
            max_soc: 4,
            soc_contraction: 0.99,
            verbose: false,
        }
    }
}

/// Result of a solve: the last iterate (the solution if converged), its
/// multipliers, and the statistics.
#[derive(Clone, Debug)]
pub struct Solution {
    /// Primal variables.
    pub x: Vec<f64>,
    /// Constraint multipliers (equalities, then inequalities).
    pub y: Vec<f64>,
    /// Statistics.
    pub stats: SolveStats,
}

/// A finite bound of one variable as a QP row `sign · d_i ≤ gap`, with
/// `gap = u − x` (sign +1) or `x − l` (sign −1).
#[derive(Clone, Copy, Debug, PartialEq)]
struct BoundRow {
    var: usize,
    sign: f64,
}

/// Where a nonzero of the QP constraint matrix comes from.
#[derive(Clone, Copy, Debug)]
enum Src {
    /// Jacobian triplet `t`.
    Jac(usize),
    /// A constant coefficient.
    Const(f64),
}

/// `J_Aᵀ W J_A` over all Jacobian rows (upper triangle), for the
/// augmented-Lagrangian term; `None` if a row repeats a column.
struct Ata {
    entries: Vec<(usize, usize)>,
    /// `(t1, t2, row)`: the entry is `w[row] · jac[t1] · jac[t2]`.
    terms: Vec<(usize, usize, usize)>,
}

impl Ata {
    fn new(jac: &[(usize, usize)], m: usize) -> Option<Self> {
        let mut by_row: Vec<Vec<usize>> = vec![Vec::new(); m];
        for (t, &(r, _)) in jac.iter().enumerate() {
            by_row[r].push(t);
        }
        let mut entries = Vec::new();
        let mut terms = Vec::new();
        for (r, ts) in by_row.iter().enumerate() {
            let mut cols: Vec<usize> = ts.iter().map(|&t| jac[t].1).collect();
            cols.sort_unstable();
            if cols.windows(2).any(|w| w[0] == w[1]) {
                return None;
            }
            for (a, &ta) in ts.iter().enumerate() {
                for &tb in &ts[a..] {
                    let (ca, cb) = (jac[ta].1, jac[tb].1);
                    entries.push((ca.min(cb), ca.max(cb)));
                    terms.push((ta, tb, r));
                }
            }
        }
        Some(Self { entries, terms })
    }
}

/// The QP for one working set.
struct QpLayout {
    n_qp: usize,
    n_zero: usize,
    n_nonneg: usize,
    /// Included NLP inequality rows; QP row `n_zero + k` is `ineq[k]`.
    ineq: Vec<usize>,
    /// Fixed variables (`l = u`): QP rows `m_eq..n_zero`.
    fixed: Vec<usize>,
    /// Included bound rows, QP rows after the inequality rows.
    bounds: Vec<BoundRow>,
    elastic: bool,
    src: Vec<Src>,
    a: Pattern,
}

impl QpLayout {
    fn new(nlp: &dyn Nlp, ineq: Vec<usize>, bounds: Vec<BoundRow>, elastic: bool) -> Self {
        let d = nlp.dims();
        let (lo, hi) = nlp.bounds();
        let fixed: Vec<usize> = (0..d.n).filter(|&i| lo[i] == hi[i]).collect();
        let n_zero = d.m_eq + fixed.len();
        let n_in = ineq.len();
        let n_slack = if elastic { 2 * d.m_eq + n_in } else { 0 };
        let n_qp = d.n + n_slack;
        // NLP row → QP row (usize::MAX when left out).
        let mut row_of = vec![usize::MAX; d.m_eq + d.m_in];
        for (i, r) in row_of.iter_mut().enumerate().take(d.m_eq) {
            *r = i;
        }
        for (k, &i) in ineq.iter().enumerate() {
            row_of[d.m_eq + i] = n_zero + k;
        }
        let mut entries = Vec::new();
        let mut src = Vec::new();
        for (t, &(r, c)) in nlp.jacobian_structure().iter().enumerate() {
            if row_of[r] != usize::MAX {
                entries.push((row_of[r], c));
                src.push(Src::Jac(t));
            }
        }
        for (k, &i) in fixed.iter().enumerate() {
            entries.push((d.m_eq + k, i));
            src.push(Src::Const(1.0));
        }
        let mut row = n_zero + n_in;
        for b in &bounds {
            entries.push((row, b.var));
            src.push(Src::Const(b.sign));
            row += 1;
        }
        if elastic {
            // c + J d − p + n = 0 and g + J d − t ≤ 0, slacks ≥ 0.
            for i in 0..d.m_eq {
                entries.push((i, d.n + i));
                src.push(Src::Const(-1.0));
                entries.push((i, d.n + d.m_eq + i));
                src.push(Src::Const(1.0));
            }
            for k in 0..n_in {
                entries.push((n_zero + k, d.n + 2 * d.m_eq + k));
                src.push(Src::Const(-1.0));
            }
            for s in 0..n_slack {
                entries.push((row + s, d.n + s));
                src.push(Src::Const(-1.0));
            }
            row += n_slack;
        }
        let a = Pattern::new(row, n_qp, &entries);
        Self {
            n_qp,
            n_zero,
            n_nonneg: row - n_zero,
            ineq,
            fixed,
            bounds,
            elastic,
            src,
            a,
        }
    }

    fn same_set(&self, ineq: &[usize], bounds: &[BoundRow], elastic: bool) -> bool {
        self.elastic == elastic && self.ineq == ineq && self.bounds == bounds
    }
}

/// Constraint values and objective at one point.
struct Point {
    f: f64,
    cons: Vec<f64>,
}

fn violation(cons: &[f64], m_eq: usize) -> (f64, f64) {
    let mut inf: f64 = 0.0;
    let mut one = 0.0;
    for (i, &c) in cons.iter().enumerate() {
        let v = if i < m_eq { c.abs() } else { c.max(0.0) };
        inf = inf.max(v);
        one += v;
    }
    (inf, one)
}

fn clamp(x: &mut [f64], lo: &[f64], hi: &[f64]) {
    for i in 0..x.len() {
        x[i] = x[i].clamp(lo[i], hi[i]);
    }
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn amax(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// QP solution in NLP terms.
struct QpStep {
    d: Vec<f64>,
    /// Multipliers of all NLP rows (0 for rows left out).
    y: Vec<f64>,
    /// Multipliers of the included bound rows (layout order).
    zb: Vec<f64>,
    /// ℓ1 violation of the linearized constraints at `d` (elastic slacks).
    lin_viol: f64,
}

/// What the Hessian of this iteration is.
struct HessianChoice {
    /// P values (structure: the chosen P pattern).
    p_vals: Vec<f64>,
    /// Linear term added to ∇f.
    q_shift: Vec<f64>,
    /// Whether the augmented exact Hessian is used.
    exact: bool,
    /// Augmented-Lagrangian weights `σ w_r` per NLP row (exact mode).
    row_weight: Vec<f64>,
    /// `σ` on active bounds and their targets `d_i` (exact mode).
    bound_weight: Vec<f64>,
    bound_target: Vec<f64>,
    /// Per variable, the bound candidate whose augmented term it carries.
    bound_cand: Vec<Option<usize>>,
}

/// Everything a solve carries from one iteration to the next.
struct SolveState {
    /// The iterate and its multipliers (equalities, then inequalities).
    x: Vec<f64>,
    y: Vec<f64>,
    /// Objective and constraints at `x`, and at the line search's trial point.
    cur: Point,
    trial: Point,
    /// Derivative values at `x` (structure order).
    grad: Vec<f64>,
    jac: Vec<f64>,
    hess: Vec<f64>,
    /// Fixed variables (`l = u`), whose multipliers are free.
    fixed: Vec<usize>,
    /// Bound multipliers of the previous QP, per candidate.
    zb_prev: Vec<f64>,
    /// Gradient of the augmented bound term of the previous exact step, as a
    /// multiplier of its bound row (`sign_b σ (d_i − target_i)`, per
    /// candidate), the number of bound rows of its QP, and whether the step
    /// taken from it was a full (possibly corrected) QP step.
    zb_aug: Vec<f64>,
    n_bound_rows: usize,
    full_prev: bool,
    /// ℓ1 merit penalty `ν`.
    penalty: f64,
    /// Proximal weight `ρ`.
    prox: f64,
    /// Augmented-Lagrangian weight σ and inertia correction δ of the last
    /// exact Hessian (δ = 0: none needed).
    sigma: f64,
    delta: f64,
    /// Damping floor of δ after rejected exact steps, and whether the next
    /// iteration retries the exact Hessian with it.
    exact_damping: f64,
    exact_retry: bool,
    /// Max-norm of the last step, for the working set's reach.
    last_step: f64,
    /// Consecutive full steps.
    full_steps: usize,
    /// Violation below which the exact Hessian is tried; tightened each time
    /// an exact step needs a shortened line search.
    switch: f64,
    /// Trust warm-start multipliers enough for the exact Hessian from the start.
    trust_warm: bool,
    /// The last QP's layout, reused while the working set does not change.
    layout: Option<QpLayout>,
    stats: SolveStats,
}

/// Why a solve ends, and the multipliers to report if they are not the
/// iterate's (the converged QP's).
struct Stop {
    status: ExitStatus,
    y: Option<Vec<f64>>,
}

impl Stop {
    fn new(status: ExitStatus) -> Self {
        Self { status, y: None }
    }
}

/// The QP of one iteration, solved.
struct QpOutcome {
    /// The clarabel solver, kept for the second-order corrections.
    solver: DefaultSolver<f64>,
    step: QpStep,
    /// Solved in elastic mode.
    elastic: bool,
    /// With the augmented exact Hessian (false after a fallback to the PSD one).
    exact: bool,
}

/// KKT measures at the iterate with the QP's multipliers.
#[derive(Clone, Copy)]
struct Kkt {
    viol_inf: f64,
    viol1: f64,
    stat: f64,
    compl: f64,
    /// Max-norm of the QP step.
    dnorm: f64,
}

/// Sparse SQP solver bound to one NLP.
pub struct Sqp<'a> {
    nlp: &'a dyn Nlp,
    settings: SqpSettings,
    ata: Option<Ata>,
    /// P patterns: `[plain, with AᵀA]`, for the normal and elastic QPs.
    p_plain: Pattern,
    p_ata: Option<Pattern>,
    p_elastic: Option<(usize, Pattern)>,
    candidates: Vec<BoundRow>,
}

impl<'a> Sqp<'a> {
    /// A solver for `nlp`.
    pub fn new(nlp: &'a dyn Nlp, settings: SqpSettings) -> Self {
        let d = nlp.dims();
        let ata = if settings.exact_hessian {
            Ata::new(nlp.jacobian_structure(), d.m_eq + d.m_in)
        } else {
            None
        };
        let hs = nlp.hessian_structure();
        let mut plain: Vec<(usize, usize)> = hs.to_vec();
        plain.extend((0..d.n).map(|i| (i, i)));
        let p_plain = Pattern::new(d.n, d.n, &plain);
        let p_ata = ata.as_ref().map(|a| {
            let mut e = hs.to_vec();
            e.extend_from_slice(&a.entries);
            e.extend((0..d.n).map(|i| (i, i)));
            Pattern::new(d.n, d.n, &e)
        });
        let (lo, hi) = nlp.bounds();
        let mut candidates = Vec::new();
        for i in 0..d.n {
            if lo[i] == hi[i] {
                continue;
            }
            if hi[i].is_finite() {
                candidates.push(BoundRow { var: i, sign: 1.0 });
            }
            if lo[i].is_finite() {
                candidates.push(BoundRow { var: i, sign: -1.0 });
            }
        }
        Self {
            nlp,
            settings,
            ata,
            p_plain,
            p_ata,
            p_elastic: None,
            candidates,
        }
    }

    fn qp_settings(&self) -> DefaultSettings<f64> {
        let t = self.settings.qp_tol;
        DefaultSettings {
            verbose: false,
            max_iter: 200,
            tol_feas: t,
            tol_gap_abs: t,
            tol_gap_rel: t,
            tol_ktratio: 1e-7,
            presolve_enable: false,
            input_sparse_dropzeros: false,
            ..DefaultSettings::default()
        }
    }

    /// `b` of `A d + s = b` for constraint values `cons` at `x`.
    fn rhs(&self, layout: &QpLayout, x: &[f64], cons: &[f64]) -> Vec<f64> {
        let d = self.nlp.dims();
        let (lo, hi) = self.nlp.bounds();
        let mut b = vec![0.0; layout.n_zero + layout.n_nonneg];
        for i in 0..d.m_eq {
            b[i] = -cons[i];
        }
        for (k, &i) in layout.ineq.iter().enumerate() {
            b[layout.n_zero + k] = -cons[d.m_eq + i];
        }
        let first = layout.n_zero + layout.ineq.len();
        for (k, br) in layout.bounds.iter().enumerate() {
            let i = br.var;
            b[first + k] = if br.sign > 0.0 {
                hi[i] - x[i]
            } else {
                x[i] - lo[i]
            };
        }
        b
    }

    /// Sets up clarabel for `layout` with P values `p_vals` (in the pattern
    /// `p`) and linear term `q`.
    fn setup(
        &self,
        layout: &QpLayout,
        p: &Pattern,
        p_vals: &[f64],
        q: &[f64],
        b: &[f64],
        jac: &[f64],
    ) -> Option<DefaultSolver<f64>> {
        let a_vals: Vec<f64> = layout
            .src
            .iter()
            .map(|s| match *s {
                Src::Jac(t) => jac[t],
                Src::Const(v) => v,
            })
            .collect();
        let a: CscMatrix<f64> = layout.a.matrix(&a_vals);
        let pm = p.matrix(p_vals);
        let cones: Vec<SupportedConeT<f64>> =
            vec![ZeroConeT(layout.n_zero), NonnegativeConeT(layout.n_nonneg)];
        DefaultSolver::new(&pm, q, &a, b, &cones, self.qp_settings()).ok()
    }

    fn extract(&self, layout: &QpLayout, solver: &DefaultSolver<f64>) -> QpStep {
        let dims = self.nlp.dims();
        let sol = &solver.solution;
        let d = sol.x[..dims.n].to_vec();
        let mut y = vec![0.0; dims.m_eq + dims.m_in];
        y[..dims.m_eq].copy_from_slice(&sol.z[..dims.m_eq]);
        for (k, &i) in layout.ineq.iter().enumerate() {
            y[dims.m_eq + i] = sol.z[layout.n_zero + k];
        }
        let first = layout.n_zero + layout.ineq.len();
        let zb = (0..layout.bounds.len()).map(|k| sol.z[first + k]).collect();
        let lin_viol = sol.x[dims.n..].iter().sum::<f64>();
        QpStep { d, y, zb, lin_viol }
    }

    /// Scaled max-norm stationarity `‖∇f + Jᵀy + Σ sign_b z_b e_b‖∞ / s_d`
    /// of multipliers `y` (all rows) and `bound_z` (bound rows with their
    /// multipliers, as read by [`Self::bound_multipliers`]). `s_d` scales by
    /// the mean multiplier size over the `m + n_bound_rows` rows as IPOPT does
    /// (`max(100, mean |mult|)/100`). Fixed variables have free multipliers, so
    /// their rows do not count.
    #[allow(clippy::too_many_arguments)]
    fn stationarity(
        &self,
        grad: &[f64],
        jac: &[f64],
        y: &[f64],
        bound_z: &[(BoundRow, f64)],
        fixed: &[usize],
        n_bound_rows: usize,
    ) -> f64 {
        let mut r = grad.to_vec();
        Pattern::tr_mul_add(self.nlp.jacobian_structure(), jac, y, &mut r);
        for &(b, z) in bound_z {
            r[b.var] += b.sign * z;
        }
        let y_norm1: f64 = y.iter().map(|v| v.abs()).sum::<f64>()
            + bound_z.iter().map(|(_, z)| z.abs()).sum::<f64>();
        let s_d = (y_norm1 / ((y.len() + n_bound_rows).max(1) as f64)).max(100.0) / 100.0;
        for &i in fixed {
            r[i] = 0.0;
        }
        amax(&r) / s_d
    }

    /// The bound multipliers the KKT test may use at `x`, from the QP's bound
    /// multipliers `zb` and the augmented bound term's gradient `zb_aug` (both
    /// per candidate, in multiplier units), and the bounds' complementarity
    /// `max |z_b · gap_b(x)|`.
    ///
    /// The exact-Hessian QP carries `½σ(d_i − t_i)²` on the bounds that were
    /// active in the previous QP (`t_i` the step onto the bound), so its
    /// stationarity has `σ(d_i − t_i)` next to the bound multiplier. On the
    /// QP's feasible side `d_i` stops short of the bound, so that term always
    /// has the sign of a *negative* multiplier of the bound (an upper bound
    /// `x_i ≤ u_i` needs `+z e_i`, `z ≥ 0`, and `σ(d_i − t_i) = −σ·gap_i(x + d) ≤
    /// 0`); it vanishes only when the step lands on the bound. It is a
    /// penalty pulling `x_i` to a bound the QP did not hold it on, not a
    /// multiplier: counted as one, it certified a point 5.9e-7 inside a
    /// 21 rad/s knee-speed bound whose Lagrangian gradient had the wrong sign
    /// for it (periodic 1.0 m: IPOPT lowered the cost by 2.5e-4 from there).
    /// The KKT reading used here: the bound's multiplier is
    /// `z_b + sign_b σ(d_i − t_i)`; only its nonnegative part is a valid
    /// multiplier (a negative part stays in the stationarity residual), and
    /// that part must also satisfy complementarity with the bound's gap at
    /// `x` (the bound active within `tol_compl / z_b`), which the caller tests.
    fn bound_multipliers(
        &self,
        x: &[f64],
        zb: &[f64],
        zb_aug: &[f64],
    ) -> (Vec<(BoundRow, f64)>, f64) {
        let (lo, hi) = self.nlp.bounds();
        let mut compl: f64 = 0.0;
        let mut out = Vec::new();
        let mut worst: Option<(BoundRow, f64, f64, f64)> = None;
        for (k, b) in self.candidates.iter().enumerate() {
            let z = zb[k] + zb_aug[k];
            if z == 0.0 && zb[k] == 0.0 {
                continue;
            }
            let gap = if b.sign > 0.0 {
                hi[b.var] - x[b.var]
            } else {
                x[b.var] - lo[b.var]
            };
            let zp = z.max(0.0);
            if z < 0.0 && worst.is_none_or(|w| z < w.1) {
                worst = Some((*b, z, zb[k], gap));
            }
            compl = compl.max((zp * gap).abs());
            out.push((*b, zp));
        }
        if let (true, Some((b, z, zqp, gap))) = (self.settings.verbose, worst) {
            if -z > self.settings.tol_opt {
                eprintln!(
                    "   augmented bound term not a multiplier: x[{}] {} bound, QP z {zqp:.2e}, \
                     z + sign·σ(d − t) = {z:.2e}, gap {gap:.2e}",
                    b.var,
                    if b.sign > 0.0 { "upper" } else { "lower" }
                );
            }
        }
        (out, compl)
    }

    /// Whether the upper-triangular `p` is positive definite (sparse LDLᵀ
    /// without regularization: all pivots positive).
    fn positive_definite(p: &CscMatrix<f64>) -> bool {
        let settings = QDLDLSettings {
            regularize_enable: false,
            ..QDLDLSettings::default()
        };
        match QDLDLFactorisation::new(p, Some(settings)) {
            Ok(f) => f.positive_inertia() == p.n && f.D.iter().all(|v| v.is_finite()),
            Err(_) => false,
        }
    }

    /// Solves from `x0` (clamped into the bounds).
    pub fn solve(&mut self, x0: &[f64]) -> Solution {
        self.solve_warm(x0, None)
    }

    /// Solves from `x0` with initial multipliers `y0` (e.g. those of a
    /// neighbouring problem's solution; ignored if their length differs).
    pub fn solve_warm(&mut self, x0: &[f64], y0: Option<&[f64]>) -> Solution {
        let start = Instant::now();
        let mut st = self.initial_state(x0, y0);
        let stop = match self.iterate(&mut st) {
            Ok(()) => self.iteration_limit(&mut st),
            Err(stop) => stop,
        };
        let mut stats = st.stats;
        stats.status = stop.status;
        stats.wall_time_s = start.elapsed().as_secs_f64();
        Solution {
            x: st.x,
            y: stop.y.unwrap_or(st.y),
            stats,
        }
    }

    /// The iterations, each a sequence of named steps (everything carried
    /// from one to the next is in [`SolveState`]): evaluate, test the previous
    /// multipliers, build the QP, solve it, test convergence, line search
    /// (with second-order corrections), take the step. `Ok` when the
    /// iteration limit is reached.
    fn iterate(&mut self, st: &mut SolveState) -> Result<(), Stop> {
        if !st.cur.f.is_finite() || !all_finite(&st.cur.cons) {
            return Err(Stop::new(ExitStatus::NonFinite));
        }
        for it in 0..self.settings.max_iter {
            st.stats.iterations = it;
            self.evaluate(st)?;
            if st.full_prev {
                self.test_previous_multipliers(st, it)?;
            }
            let (ineq, bounds) = self.working_set(st);
            let (choice, q) = self.build_qp(st)?;
            let mut qp = self.solve_qp(st, ineq, bounds, &choice, &q)?;
            let kkt = self.kkt_with_qp_multipliers(st, &qp, &choice);
            self.report_iteration(st, it, &qp, &choice, &kkt);
            self.convergence_test(&qp, &kkt)?;
            let (alpha, xt) = self.line_search(st, &mut qp, &kkt)?;
            self.take_step(st, qp, alpha, xt);
            st.stats.iterations = it + 1;
        }
        Ok(())
    }

    /// The state at `x0` (clamped into the bounds) before the first iteration.
    fn initial_state(&self, x0: &[f64], y0: Option<&[f64]>) -> SolveState {
        let nlp = self.nlp;
        let dims = nlp.dims();
        let m = dims.m_eq + dims.m_in;
        let (lo, hi) = nlp.bounds();
        let s = &self.settings;
        let mut x = x0.to_vec();
        clamp(&mut x, lo, hi);
        let y = match y0 {
            Some(v) if v.len() == m => v.to_vec(),
            _ => vec![0.0; m],
        };
        let mut cur = Point {
            f: 0.0,
            cons: vec![0.0; m],
        };
        cur.f = nlp.eval(&x, &mut cur.cons);
        let stats = SolveStats {
            status: ExitStatus::MaxIterations,
            iterations: 0,
            qp_iterations: 0,
            soc_steps: 0,
            elastic_steps: 0,
            exact_hessian_steps: 0,
            wall_time_s: 0.0,
            constraint_violation: violation(&cur.cons, dims.m_eq).0,
            stationarity: f64::INFINITY,
            objective: cur.f,
        };
        SolveState {
            x,
            y,
            cur,
            trial: Point {
                f: 0.0,
                cons: vec![0.0; m],
            },
            grad: vec![0.0; dims.n],
            jac: vec![0.0; nlp.jacobian_structure().len()],
            hess: vec![0.0; nlp.hessian_structure().len()],
            fixed: (0..dims.n).filter(|&i| lo[i] == hi[i]).collect(),
            zb_prev: vec![0.0; self.candidates.len()],
            zb_aug: vec![0.0; self.candidates.len()],
            n_bound_rows: 0,
            full_prev: false,
            penalty: 1.0,
            prox: s.prox_init,
            sigma: 1e-2,
            delta: 0.0,
            exact_damping: 0.0,
            exact_retry: false,
            last_step: f64::INFINITY,
            full_steps: 0,
            switch: s.exact_switch,
            trust_warm: y0.is_some() && s.exact_on_warm_start,
            layout: None,
            stats,
        }
    }

    /// Evaluate: objective gradient and constraint Jacobian at the iterate.
    fn evaluate(&self, st: &mut SolveState) -> Result<(), Stop> {
        self.nlp.derivatives(&st.x, &mut st.grad, &mut st.jac);
        if !all_finite(&st.grad) || !all_finite(&st.jac) {
            return Err(Stop::new(ExitStatus::NonFinite));
        }
        Ok(())
    }

    /// Convergence test with the previous QP's multipliers, after a full step.
    /// They are first-order accurate at the new iterate (the QP's own
    /// stationarity is ∇f + Hd + Jᵀy = 0 at the old one, so the residual here
    /// is O(‖d‖²)): if they already satisfy the KKT tolerances, the solve
    /// ends without another QP.
    fn test_previous_multipliers(&self, st: &mut SolveState, it: usize) -> Result<(), Stop> {
        let dims = self.nlp.dims();
        let s = &self.settings;
        let (viol_inf, _) = violation(&st.cur.cons, dims.m_eq);
        let (bound_z, mut compl) = self.bound_multipliers(&st.x, &st.zb_prev, &st.zb_aug);
        let stat = self.stationarity(
            &st.grad,
            &st.jac,
            &st.y,
            &bound_z,
            &st.fixed,
            st.n_bound_rows,
        );
        let mut dual_ok = true;
        for i in 0..dims.m_in {
            let (yi, gi) = (st.y[dims.m_eq + i], st.cur.cons[dims.m_eq + i]);
            compl = compl.max((yi * gi).abs());
            dual_ok &= yi >= -s.tol_compl;
        }
        if dual_ok && viol_inf <= s.tol_feas && stat <= s.tol_opt && compl <= s.tol_compl {
            st.stats.constraint_violation = viol_inf;
            st.stats.stationarity = stat;
            st.stats.objective = st.cur.f;
            if s.verbose {
                eprintln!(
                    "it {it:3} f {:.6e} viol {viol_inf:.2e} stat {stat:.2e} compl {compl:.1e} \
                     (previous QP's multipliers)",
                    st.cur.f
                );
            }
            return Err(Stop::new(ExitStatus::Converged));
        }
        Ok(())
    }

    /// The working set: inequality and bound rows that are active or can
    /// become active within twice the last step.
    fn working_set(&self, st: &SolveState) -> (Vec<usize>, Vec<BoundRow>) {
        let dims = self.nlp.dims();
        let (lo, hi) = self.nlp.bounds();
        let m = dims.m_eq + dims.m_in;
        // Row norms of the inequality Jacobian.
        let mut row_l1 = vec![0.0; m];
        for (&(r, _), v) in self.nlp.jacobian_structure().iter().zip(&st.jac) {
            row_l1[r] += v.abs();
        }
        let reach = (2.0 * st.last_step).max(1e-3);
        // An interior-point QP leaves tiny positive multipliers on inactive
        // rows; only clearly positive ones mark active rows.
        let act = 1e-7 * amax(&st.y).max(1.0);
        let ineq: Vec<usize> = (0..dims.m_in)
            .filter(|&i| {
                let r = dims.m_eq + i;
                st.y[r] > act || st.cur.cons[r] + row_l1[r] * reach >= 0.0
            })
            .collect();
        let bounds: Vec<BoundRow> = self
            .candidates
            .iter()
            .enumerate()
            .filter(|&(k, b)| {
                let gap = if b.sign > 0.0 {
                    hi[b.var] - st.x[b.var]
                } else {
                    st.x[b.var] - lo[b.var]
                };
                st.zb_prev[k] > act || gap <= reach
            })
            .map(|(_, b)| *b)
            .collect();
        (ineq, bounds)
    }

    /// Build the QP: its Hessian (exact near a solution, else the PSD
    /// approximation) and linear term.
    fn build_qp(&self, st: &mut SolveState) -> Result<(HessianChoice, Vec<f64>), Stop> {
        let m_eq = self.nlp.dims().m_eq;
        // The exact Hessian only pays near a solution: far from one its
        // indefinite curvature and stale multipliers give poor steps.
        let near = st.trust_warm
            || (violation(&st.cur.cons, m_eq).0 <= st.switch
                && (st.full_steps >= 2 || st.exact_retry));
        let choice = self.choose_hessian(
            &st.x,
            &st.y,
            &st.cur.cons,
            &st.jac,
            &st.zb_prev,
            &st.zb_aug,
            st.prox,
            near,
            st.exact_damping,
            &mut st.sigma,
            &mut st.delta,
            &mut st.hess,
        );
        let Some(choice) = choice else {
            return Err(Stop::new(ExitStatus::NonFinite));
        };
        if choice.exact {
            st.stats.exact_hessian_steps += 1;
        }
        let q: Vec<f64> = st
            .grad
            .iter()
            .zip(&choice.q_shift)
            .map(|(a, b)| a + b)
            .collect();
        Ok((choice, q))
    }

    /// Solve the QP on the working set, growing it until the step satisfies
    /// every left-out row; an exact-Hessian QP clarabel cannot solve is redone
    /// with the PSD approximation, an inconsistent one in elastic mode.
    fn solve_qp(
        &mut self,
        st: &mut SolveState,
        mut ineq: Vec<usize>,
        mut bounds: Vec<BoundRow>,
        choice: &HessianChoice,
        q: &[f64],
    ) -> Result<QpOutcome, Stop> {
        let nlp = self.nlp;
        let dims = nlp.dims();
        let m = dims.m_eq + dims.m_in;
        let jac_structure = nlp.jacobian_structure();
        let verbose = self.settings.verbose;
        let p_pat = if choice.exact {
            self.p_ata.as_ref().unwrap_or(&self.p_plain)
        } else {
            &self.p_plain
        };
        let mut elastic = false;
        let mut use_exact = choice.exact;
        let mut fallback: Option<HessianChoice> = None;
        loop {
            let lay = match st.layout.take() {
                Some(l) if l.same_set(&ineq, &bounds, elastic) => l,
                _ => QpLayout::new(nlp, ineq.clone(), bounds.clone(), elastic),
            };
            let b = self.rhs(&lay, &st.x, &st.cur.cons);
            let (pp, pv, qq);
            let el_p;
            if elastic {
                let n_qp = lay.n_qp;
                let rebuild = !matches!(&self.p_elastic, Some((n, _)) if *n == n_qp);
                if rebuild {
                    let mut e: Vec<(usize, usize)> = nlp.hessian_structure().to_vec();
                    e.extend((0..n_qp).map(|i| (i, i)));
                    self.p_elastic = Some((n_qp, Pattern::new(n_qp, n_qp, &e)));
                }
                // Elastic mode always uses the PSD approximation.
                nlp.hessian(&st.x, &st.y, true, &mut st.hess);
                let mut v = st.hess.clone();
                v.extend((0..n_qp).map(|i| if i < dims.n { st.prox } else { 0.0 }));
                pv = v;
                let el_pen = (10.0 * st.penalty).max(100.0);
                let mut qv = st.grad.clone();
                qv.resize(n_qp, el_pen);
                qq = qv;
                el_p = self.p_elastic.as_ref().map(|(_, p)| p.clone());
                pp = el_p.as_ref().unwrap_or(&self.p_plain);
            } else if let (false, Some(fb)) = (use_exact, fallback.as_ref()) {
                pv = fb.p_vals.clone();
                qq = st.grad.clone();
                pp = &self.p_plain;
            } else {
                pv = choice.p_vals.clone();
                qq = q.to_vec();
                pp = p_pat;
            }
            let Some(mut sv) = self.setup(&lay, pp, &pv, &qq, &b, &st.jac) else {
                return Err(Stop::new(ExitStatus::QpFailed("setup".into())));
            };
            sv.solve();
            st.stats.qp_iterations += sv.solution.iterations as usize;
            let status = sv.solution.status;
            if !matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
                if use_exact {
                    // The augmented QP is worse conditioned; retry with
                    // the PSD approximation before anything else.
                    if verbose {
                        eprintln!("   exact-Hessian QP {status:?}, retrying with the PSD one");
                    }
                    use_exact = false;
                    fallback = self.choose_hessian(
                        &st.x,
                        &st.y,
                        &st.cur.cons,
                        &st.jac,
                        &st.zb_prev,
                        &st.zb_aug,
                        st.prox,
                        false,
                        0.0,
                        &mut st.sigma,
                        &mut st.delta,
                        &mut st.hess,
                    );
                    st.layout = Some(lay);
                    continue;
                }
                if elastic {
                    return Err(Stop::new(ExitStatus::QpFailed(format!(
                        "elastic {status:?}"
                    ))));
                }
                if matches!(
                    status,
                    SolverStatus::PrimalInfeasible
                        | SolverStatus::AlmostPrimalInfeasible
                        | SolverStatus::InsufficientProgress
                        | SolverStatus::MaxIterations
                        | SolverStatus::NumericalError
                ) {
                    // Inconsistent linearization: elastic mode on every row.
                    elastic = true;
                    st.stats.elastic_steps += 1;
                    ineq = (0..dims.m_in).collect();
                    bounds = self.candidates.clone();
                    st.layout = Some(lay);
                    continue;
                }
                return Err(Stop::new(ExitStatus::QpFailed(format!("{status:?}"))));
            }
            let mut step = self.extract(&lay, &sv);
            // Left-out rows violated by the step join the working set.
            let mut jd = vec![0.0; m];
            Pattern::mul_add(jac_structure, &st.jac, &step.d, &mut jd);
            if !elastic {
                if let Some((grown_ineq, grown_bounds)) =
                    self.grown_working_set(st, &ineq, &bounds, &step.d, &jd)
                {
                    ineq = grown_ineq;
                    bounds = grown_bounds;
                    st.layout = Some(lay);
                    continue;
                }
            }
            if use_exact {
                // The augmented term's gradient belongs to the
                // multipliers: y_r += σ w_r (J_r d + c_r).
                for (r, yr) in step.y.iter_mut().enumerate() {
                    let w = choice.row_weight[r];
                    if w != 0.0 {
                        *yr += w * (jd[r] + st.cur.cons[r]);
                    }
                }
            }
            st.layout = Some(lay);
            return Ok(QpOutcome {
                solver: sv,
                step,
                elastic,
                exact: use_exact,
            });
        }
    }

    /// The working set grown by the left-out rows the step `d` violates
    /// (`jd = J d`), `None` if it violates none.
    fn grown_working_set(
        &self,
        st: &SolveState,
        ineq: &[usize],
        bounds: &[BoundRow],
        d: &[f64],
        jd: &[f64],
    ) -> Option<(Vec<usize>, Vec<BoundRow>)> {
        let dims = self.nlp.dims();
        let (lo, hi) = self.nlp.bounds();
        let tol = self.settings.qp_tol;
        let mut inc = vec![false; dims.m_in];
        ineq.iter().for_each(|&i| inc[i] = true);
        let mut grew = false;
        for i in 0..dims.m_in {
            if !inc[i] && st.cur.cons[dims.m_eq + i] + jd[dims.m_eq + i] > tol {
                inc[i] = true;
                grew = true;
            }
        }
        let mut new_bounds = Vec::new();
        for b in &self.candidates {
            let i = b.var;
            let inside = if b.sign > 0.0 {
                st.x[i] + d[i] <= hi[i] + tol
            } else {
                st.x[i] + d[i] >= lo[i] - tol
            };
            if bounds.contains(b) || !inside {
                new_bounds.push(*b);
                grew |= !bounds.contains(b);
            }
        }
        grew.then(|| ((0..dims.m_in).filter(|&i| inc[i]).collect(), new_bounds))
    }

    /// KKT measures at the iterate with the QP's multipliers; keeps the bound
    /// multipliers and the augmented bound term's gradient σ(d_i − target_i)
    /// for the next working set and the test at the next iterate (where
    /// [`Self::bound_multipliers`] reads them: the augmented term is a
    /// multiplier only where it has a valid multiplier's sign).
    fn kkt_with_qp_multipliers(
        &self,
        st: &mut SolveState,
        qp: &QpOutcome,
        choice: &HessianChoice,
    ) -> Kkt {
        let dims = self.nlp.dims();
        let Some(lay) = st.layout.as_ref() else {
            unreachable!("solve_qp leaves a layout")
        };
        let step = &qp.step;
        st.zb_prev.iter_mut().for_each(|z| *z = 0.0);
        for (k, b) in lay.bounds.iter().enumerate() {
            if let Some(c) = self.candidates.iter().position(|cb| cb == b) {
                st.zb_prev[c] = step.zb[k];
            }
        }
        st.zb_aug.iter_mut().for_each(|g| *g = 0.0);
        if qp.exact {
            for (i, c) in choice.bound_cand.iter().enumerate() {
                if let Some(k) = *c {
                    let w = choice.bound_weight[i];
                    st.zb_aug[k] =
                        self.candidates[k].sign * w * (step.d[i] - choice.bound_target[i]);
                }
            }
        }
        st.n_bound_rows = lay.bounds.len();
        let (bound_z, mut compl) = self.bound_multipliers(&st.x, &st.zb_prev, &st.zb_aug);
        let stat = self.stationarity(
            &st.grad,
            &st.jac,
            &step.y,
            &bound_z,
            &lay.fixed,
            st.n_bound_rows,
        );
        let (viol_inf, viol1) = violation(&st.cur.cons, dims.m_eq);
        for i in 0..dims.m_in {
            compl = compl.max((step.y[dims.m_eq + i] * st.cur.cons[dims.m_eq + i]).abs());
        }
        st.stats.constraint_violation = viol_inf;
        st.stats.stationarity = stat;
        st.stats.objective = st.cur.f;
        Kkt {
            viol_inf,
            viol1,
            stat,
            compl,
            dnorm: amax(&step.d),
        }
    }

    /// One line per iteration on stderr when `verbose`.
    fn report_iteration(
        &self,
        st: &SolveState,
        it: usize,
        qp: &QpOutcome,
        choice: &HessianChoice,
        kkt: &Kkt,
    ) {
        if !self.settings.verbose {
            return;
        }
        let Some(lay) = st.layout.as_ref() else {
            return;
        };
        let Kkt {
            viol_inf,
            stat,
            compl,
            dnorm,
            ..
        } = *kkt;
        let (prox, penalty, sigma, delta) = (st.prox, st.penalty, st.sigma, st.delta);
        eprintln!(
            "it {it:3} f {:.6e} viol {viol_inf:.2e} stat {stat:.2e} compl {compl:.1e} \
             |d| {dnorm:.2e} rho {prox:.0e} nu {penalty:.1e} {} rows {}+{} qp {}{}",
            st.cur.f,
            if choice.exact {
                format!("exact σ {sigma:.0e} δ {delta:.0e}")
            } else {
                "psd".into()
            },
            lay.ineq.len(),
            lay.bounds.len(),
            qp.solver.solution.iterations,
            if qp.elastic { " elastic" } else { "" }
        );
    }

    /// Convergence test with the QP's multipliers; an elastic QP that cannot
    /// reduce the infeasibility ends the solve as locally infeasible.
    fn convergence_test(&self, qp: &QpOutcome, kkt: &Kkt) -> Result<(), Stop> {
        let s = &self.settings;
        if !qp.elastic
            && kkt.viol_inf <= s.tol_feas
            && kkt.stat <= s.tol_opt
            && kkt.compl <= s.tol_compl
        {
            return Err(Stop {
                status: ExitStatus::Converged,
                y: Some(qp.step.y.clone()),
            });
        }
        if qp.elastic && kkt.dnorm <= 1e-12 && qp.step.lin_viol > s.tol_feas {
            return Err(Stop::new(ExitStatus::LocallyInfeasible));
        }
        Ok(())
    }

    /// Line search: backtracking Armijo on the ℓ1 merit, with second-order
    /// corrections of a rejected full step. Returns the step length and the
    /// accepted point (its values in `st.trial`).
    fn line_search(
        &self,
        st: &mut SolveState,
        qp: &mut QpOutcome,
        kkt: &Kkt,
    ) -> Result<(f64, Vec<f64>), Stop> {
        let nlp = self.nlp;
        let dims = nlp.dims();
        let (lo, hi) = nlp.bounds();
        let s = &self.settings;
        st.penalty = st.penalty.max(1.1 * amax(&qp.step.y) + 1e-8);
        let penalty = st.penalty;
        let m_eq = dims.m_eq;
        let phi = |p: &Point, nu: f64| p.f + nu * violation(&p.cons, m_eq).1;
        let phi0 = phi(&st.cur, penalty);
        let gd: f64 = st.grad.iter().zip(&qp.step.d).map(|(g, d)| g * d).sum();
        let mut slope = gd + penalty * (qp.step.lin_viol - kkt.viol1);
        if slope >= 0.0 {
            // Only possible through QP inexactness; a tiny forced descent
            // requirement keeps the test meaningful.
            slope = -1e-12 * (1.0 + phi0.abs());
        }
        let eta = 1e-4;
        let mut alpha = 1.0;
        let mut xt = vec![0.0; dims.n];
        let mut soc_tried = false;
        while alpha >= 1e-10 {
            for (xi, (x0, di)) in xt.iter_mut().zip(st.x.iter().zip(&qp.step.d)) {
                *xi = x0 + alpha * di;
            }
            clamp(&mut xt, lo, hi);
            st.trial.f = nlp.eval(&xt, &mut st.trial.cons);
            let ok_val = st.trial.f.is_finite() && all_finite(&st.trial.cons);
            if ok_val && phi(&st.trial, penalty) <= phi0 + eta * alpha * slope {
                return Ok((alpha, xt));
            }
            // Between points that are both feasible to tolerance the
            // penalty term only carries round-off (ν times a sum of
            // ~1e-12 residuals can exceed the objective decrease), so
            // there the Armijo test is made on f alone.
            let noise = 10.0 * f64::EPSILON * st.cur.f.abs().max(1.0);
            if ok_val
                && kkt.viol_inf <= s.tol_feas
                && violation(&st.trial.cons, m_eq).0 <= s.tol_feas
                && st.trial.f <= st.cur.f + eta * alpha * gd.min(0.0) + noise
            {
                return Ok((alpha, xt));
            }
            if alpha == 1.0 && !soc_tried && !qp.elastic && ok_val {
                soc_tried = true;
                let accept = |p: &Point| phi(p, penalty) <= phi0 + eta * slope;
                if let Some((xs, pt)) = self.second_order_correction(st, qp, &accept) {
                    st.trial = pt;
                    return Ok((alpha, xs));
                }
            }
            alpha *= 0.5;
        }
        Err(Stop::new(ExitStatus::LineSearchFailed))
    }

    /// Second-order corrections of a rejected full step: re-solve with the
    /// constraint values at the last trial point, linearized back to x
    /// (c_soc = c(x + d_p) − J d_p, so that J d_{p+1} + c_soc = 0 is a chord
    /// step on c(x + d) = 0), at most `max_soc` times and while each reduces
    /// the violation. The first corrected point `accept` takes, if any.
    fn second_order_correction(
        &self,
        st: &mut SolveState,
        qp: &mut QpOutcome,
        accept: &dyn Fn(&Point) -> bool,
    ) -> Option<(Vec<f64>, Point)> {
        let nlp = self.nlp;
        let dims = nlp.dims();
        let m = dims.m_eq + dims.m_in;
        let (lo, hi) = nlp.bounds();
        let s = &self.settings;
        let lay = st.layout.as_ref()?;
        let solver = &mut qp.solver;
        let mut d_p = qp.step.d.clone();
        let mut c_p = st.trial.cons.clone();
        let mut theta_p = violation(&c_p, dims.m_eq).1;
        for _ in 0..s.max_soc {
            let mut shifted = c_p.clone();
            let mut jd = vec![0.0; m];
            Pattern::mul_add(nlp.jacobian_structure(), &st.jac, &d_p, &mut jd);
            for i in 0..m {
                shifted[i] -= jd[i];
            }
            let b = self.rhs(lay, &st.x, &shifted);
            if solver.update_b(&b).is_err() {
                return None;
            }
            solver.solve();
            st.stats.qp_iterations += solver.solution.iterations as usize;
            if !matches!(
                solver.solution.status,
                SolverStatus::Solved | SolverStatus::AlmostSolved
            ) {
                return None;
            }
            let corr = self.extract(lay, solver);
            let mut xs: Vec<f64> = st.x.iter().zip(&corr.d).map(|(x0, di)| x0 + di).collect();
            clamp(&mut xs, lo, hi);
            let mut pt = Point {
                f: 0.0,
                cons: vec![0.0; m],
            };
            pt.f = nlp.eval(&xs, &mut pt.cons);
            if !(pt.f.is_finite() && all_finite(&pt.cons)) {
                return None;
            }
            let theta = violation(&pt.cons, dims.m_eq).1;
            if accept(&pt) {
                st.stats.soc_steps += 1;
                return Some((xs, pt));
            }
            if theta > s.soc_contraction * theta_p {
                return None;
            }
            theta_p = theta;
            d_p = corr.d;
            c_p = pt.cons;
        }
        None
    }

    /// Take the step of length `alpha` to `xt` (values in `st.trial`) and
    /// adapt the exact-Hessian damping and the proximal weight to it.
    fn take_step(&self, st: &mut SolveState, qp: QpOutcome, alpha: f64, mut xt: Vec<f64>) {
        let s = &self.settings;
        st.last_step =
            st.x.iter()
                .zip(&xt)
                .fold(0.0f64, |a, (p, q)| a.max((p - q).abs()));
        std::mem::swap(&mut st.x, &mut xt);
        std::mem::swap(&mut st.cur, &mut st.trial);
        st.y = qp.step.y;
        st.full_steps = if alpha == 1.0 { st.full_steps + 1 } else { 0 };
        st.full_prev = alpha == 1.0 && !qp.elastic;
        if qp.exact && alpha < s.exact_min_step {
            // A rejected exact step: retry with a larger proximal damping
            // δ (a Levenberg–Marquardt / trust-region shrink of the Newton
            // step), and only when that is exhausted go back to the PSD
            // approximation with a tighter switch threshold.
            if st.exact_damping < s.exact_damping_max {
                st.exact_damping = (st.exact_damping * 10.0).max(s.exact_damping_init);
                st.exact_retry = true;
            } else {
                st.exact_damping = 0.0;
                st.exact_retry = false;
                st.switch *= 0.1;
                st.trust_warm = false;
            }
        } else if qp.exact {
            st.exact_retry = alpha == 1.0 && st.exact_damping > 0.0;
            if alpha == 1.0 {
                st.exact_damping *= 0.1;
                if st.exact_damping < s.exact_damping_init {
                    st.exact_damping = 0.0;
                }
            }
        }
        st.prox = if alpha == 1.0 {
            (st.prox * 0.1).max(s.prox_min)
        } else if alpha < 0.1 {
            (st.prox * 10.0).min(s.prox_max)
        } else {
            st.prox
        };
    }

    /// The iteration limit: the statistics of the last iterate.
    fn iteration_limit(&self, st: &mut SolveState) -> Stop {
        let (viol_inf, _) = violation(&st.cur.cons, self.nlp.dims().m_eq);
        st.stats.constraint_violation = viol_inf;
        st.stats.objective = st.cur.f;
        Stop::new(ExitStatus::MaxIterations)
    }

    /// The exact Hessian with the smallest working augmented-Lagrangian weight
    /// from a ladder, else the problem's PSD approximation. `None` on
    /// non-finite values.
    #[allow(clippy::too_many_arguments)]
    fn choose_hessian(
        &self,
        x: &[f64],
        y: &[f64],
        cons: &[f64],
        jac: &[f64],
        zb_prev: &[f64],
        zb_aug: &[f64],
        prox: f64,
        near: bool,
        damping: f64,
        sigma: &mut f64,
        delta: &mut f64,
        hess: &mut [f64],
    ) -> Option<HessianChoice> {
        let nlp = self.nlp;
        let dims = nlp.dims();
        let n = dims.n;
        let (lo, hi) = nlp.bounds();
        let have_multipliers = y.iter().any(|&v| v != 0.0);
        let s_margin = self.settings.exact_margin;
        if let (Some(ata), Some(p_ata), true) = (&self.ata, &self.p_ata, have_multipliers && near) {
            nlp.hessian(x, y, false, hess);
            if !all_finite(hess) {
                return None;
            }
            // Active rows: all equalities, inequalities and bounds with a
            // positive multiplier in the previous QP.
            let m = dims.m_eq + dims.m_in;
            let act = 1e-7 * amax(y).max(1.0);
            // Rows normalized to unit length, so that σ means the same for all.
            let mut norm2 = vec![0.0; m];
            for (&(r, _), v) in nlp.jacobian_structure().iter().zip(jac) {
                norm2[r] += v * v;
            }
            let w: Vec<f64> = (0..m)
                .map(|r| {
                    if (r < dims.m_eq || y[r] > act) && norm2[r] > 0.0 {
                        1.0 / norm2[r]
                    } else {
                        0.0
                    }
                })
                .collect();
            let ata_vals: Vec<f64> = ata
                .terms
                .iter()
                .map(|&(t1, t2, r)| w[r] * jac[t1] * jac[t2])
                .collect();
            let mut bound_diag = vec![0.0; n];
            let mut bound_target = vec![0.0; n];
            let mut bound_cand = vec![None; n];
            for (k, b) in self.candidates.iter().enumerate() {
                // A bound is active when its multiplier as the KKT test reads
                // it ([`Self::bound_multipliers`]: the QP's plus the last
                // augmented term's) is positive. With the QP's alone, a bound
                // that the previous augmented term held (QP z 2e-5 > 0, combined
                // −4e-5) kept the term, whose pull σ·gap toward the bound then
                // balanced the gradient away from it: d = 0 was the QP's
                // solution at a non-KKT point, and the solve stalled there.
                if zb_prev[k] + zb_aug[k] > act {
                    let i = b.var;
                    bound_diag[i] = 1.0;
                    bound_cand[i] = Some(k);
                    bound_target[i] = if b.sign > 0.0 {
                        hi[i] - x[i]
                    } else {
                        lo[i] - x[i]
                    };
                }
            }
            // Ladder: σ from a tenth of the last accepted value up to 1e6 at
            // an inertia correction δ (starting from a quarter of the last
            // accepted δ, IPOPT's decrease), and δ ×10 up to
            // `inertia_max` when no σ makes the matrix definite (negative
            // curvature on the null space of the active rows, which no σ
            // removes).
            let start = (*sigma * 0.1).max(1e-4);
            let mut dl = if *delta > 0.0 {
                (*delta * 0.25).max(self.settings.inertia_min)
            } else {
                0.0
            }
            .max(damping);
            while dl <= self.settings.inertia_max {
                let mut sg = start;
                while sg <= 1e6 {
                    let mut vals = Vec::with_capacity(hess.len() + ata_vals.len() + n);
                    vals.extend_from_slice(hess);
                    vals.extend(ata_vals.iter().map(|v| sg * v));
                    vals.extend((0..n).map(|i| prox + dl + sg * bound_diag[i]));
                    // PD test of P − margin·I: a barely definite P would give
                    // huge steps along its flattest directions.
                    let mut test = vals.clone();
                    for v in test.iter_mut().skip(hess.len() + ata_vals.len()) {
                        *v -= s_margin;
                    }
                    if Self::positive_definite(&p_ata.matrix(&test)) {
                        *sigma = sg;
                        *delta = dl;
                        // q shift: σ Σ_active a_r c_r, and −σ·target on active bounds.
                        let mut q = vec![0.0; n];
                        let wc: Vec<f64> = (0..m).map(|r| w[r] * cons[r]).collect();
                        Pattern::tr_mul_add(nlp.jacobian_structure(), jac, &wc, &mut q);
                        for i in 0..n {
                            q[i] = sg * (q[i] - bound_diag[i] * bound_target[i]);
                        }
                        return Some(HessianChoice {
                            p_vals: vals,
                            q_shift: q,
                            exact: true,
                            row_weight: w.iter().map(|v| sg * v).collect(),
                            bound_weight: bound_diag.iter().map(|v| sg * v).collect(),
                            bound_target,
                            bound_cand,
                        });
                    }
                    sg *= 10.0;
                }
                dl = if dl == 0.0 {
                    self.settings.inertia_min
                } else {
                    dl * 10.0
                };
            }
        }
        nlp.hessian(x, y, true, hess);
        if !all_finite(hess) {
            return None;
        }
        let mut vals = hess.to_vec();
        vals.extend(std::iter::repeat_n(prox, n));
        Some(HessianChoice {
            p_vals: vals,
            q_shift: vec![0.0; n],
            exact: false,
            row_weight: Vec::new(),
            bound_weight: Vec::new(),
            bound_target: Vec::new(),
            bound_cand: Vec::new(),
        })
    }
}
