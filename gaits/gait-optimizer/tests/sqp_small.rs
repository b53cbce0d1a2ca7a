//! The SQP solver on small problems with known solutions.

use gait_optimizer::convexify::project_psd;
use gait_optimizer::sqp::{ExitStatus, Nlp, NlpDims, Sqp, SqpSettings};
use nalgebra::DMatrix;

/// Hock–Schittkowski problem 71: min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 ≥ 25,
/// Σ xi² = 40, 1 ≤ x ≤ 5. Published solution x* = (1, 4.74299963, 3.82114998, 1.37940829),
/// f* = 17.0140173.
struct Hs071 {
    lo: Vec<f64>,
    hi: Vec<f64>,
    jac: Vec<(usize, usize)>,
    hess: Vec<(usize, usize)>,
}

impl Hs071 {
    fn new() -> Self {
        let mut jac = Vec::new();
        for r in 0..2 {
            for c in 0..4 {
                jac.push((r, c));
            }
        }
        let mut hess = Vec::new();
        for c in 0..4 {
            for r in 0..=c {
                hess.push((r, c));
            }
        }
        Self {
            lo: vec![1.0; 4],
            hi: vec![5.0; 4],
            jac,
            hess,
        }
    }
}

impl Nlp for Hs071 {
    fn dims(&self) -> NlpDims {
        NlpDims {
            n: 4,
            m_eq: 1,
            m_in: 1,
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
    fn eval(&self, x: &[f64], c: &mut [f64]) -> f64 {
        c[0] = x.iter().map(|v| v * v).sum::<f64>() - 40.0;
        c[1] = 25.0 - x[0] * x[1] * x[2] * x[3];
        x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]
    }
    fn derivatives(&self, x: &[f64], g: &mut [f64], j: &mut [f64]) {
        g[0] = x[3] * (2.0 * x[0] + x[1] + x[2]);
        g[1] = x[0] * x[3];
        g[2] = x[0] * x[3] + 1.0;
        g[3] = x[0] * (x[0] + x[1] + x[2]);
        for i in 0..4 {
            j[i] = 2.0 * x[i];
        }
        j[4] = -x[1] * x[2] * x[3];
        j[5] = -x[0] * x[2] * x[3];
        j[6] = -x[0] * x[1] * x[3];
        j[7] = -x[0] * x[1] * x[2];
    }
    fn hessian(&self, x: &[f64], y: &[f64], convexify: bool, out: &mut [f64]) {
        let mut h = DMatrix::zeros(4, 4);
        // Objective.
        h[(0, 0)] = 2.0 * x[3];
        h[(1, 0)] = x[3];
        h[(2, 0)] = x[3];
        h[(3, 0)] = 2.0 * x[0] + x[1] + x[2];
        h[(3, 1)] = x[0];
        h[(3, 2)] = x[0];
        for i in 0..4 {
            h[(i, i)] += 2.0 * y[0];
        }
        let p = [
            (1, 0, x[2] * x[3]),
            (2, 0, x[1] * x[3]),
            (3, 0, x[1] * x[2]),
            (2, 1, x[0] * x[3]),
            (3, 1, x[0] * x[2]),
            (3, 2, x[0] * x[1]),
        ];
        for (r, c, v) in p {
            h[(r, c)] -= y[1] * v;
        }
        if convexify {
            project_psd(&mut h);
        }
        let mut k = 0;
        for c in 0..4 {
            for r in 0..=c {
                out[k] = h[(r, c)];
                k += 1;
            }
        }
    }
}

#[test]
fn hs071_reaches_the_published_solution() {
    let nlp = Hs071::new();
    let mut sqp = Sqp::new(&nlp, SqpSettings::default());
    let sol = sqp.solve(&[1.0, 5.0, 5.0, 1.0]);
    assert_eq!(sol.stats.status, ExitStatus::Converged, "{}", sol.stats);
    let want = [1.0, 4.74299963, 3.82114998, 1.37940829];
    // Stationarity is met to 1e-6 with O(1) curvature, so x is within ~1e-6 of the optimum
    // (the published digits themselves are rounded at 1e-8).
    for (i, (x, w)) in sol.x.iter().zip(want).enumerate() {
        assert!((x - w).abs() < 1e-6, "x[{i}] = {x}");
    }
    assert!((sol.stats.objective - 17.0140173).abs() < 1e-6);
    assert!(sol.stats.constraint_violation <= 1e-8);
}

/// x = 1 and x = 2 at once: the elastic QP must detect it instead of looping.
struct Inconsistent {
    lo: Vec<f64>,
    hi: Vec<f64>,
    jac: Vec<(usize, usize)>,
    hess: Vec<(usize, usize)>,
}

impl Nlp for Inconsistent {
    fn dims(&self) -> NlpDims {
        NlpDims {
            n: 1,
            m_eq: 2,
            m_in: 0,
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
    fn eval(&self, x: &[f64], c: &mut [f64]) -> f64 {
        c[0] = x[0] - 1.0;
        c[1] = x[0] - 2.0;
        x[0] * x[0]
    }
    fn derivatives(&self, x: &[f64], g: &mut [f64], j: &mut [f64]) {
        g[0] = 2.0 * x[0];
        j[0] = 1.0;
        j[1] = 1.0;
    }
    fn hessian(&self, _x: &[f64], _y: &[f64], _convexify: bool, out: &mut [f64]) {
        out[0] = 2.0;
    }
}

#[test]
fn inconsistent_constraints_are_reported_not_converged() {
    let nlp = Inconsistent {
        lo: vec![-10.0],
        hi: vec![10.0],
        jac: vec![(0, 0), (1, 0)],
        hess: vec![(0, 0)],
    };
    let mut sqp = Sqp::new(
        &nlp,
        SqpSettings {
            max_iter: 50,
            ..SqpSettings::default()
        },
    );
    let sol = sqp.solve(&[0.0]);
    assert!(!sol.stats.converged(), "{}", sol.stats);
    // Whatever the exit, it stops at the least-violation point x ∈ [1, 2] with violation ≥ 0.5.
    assert!(
        sol.stats.constraint_violation >= 0.5 - 1e-9,
        "{}",
        sol.stats
    );
    assert!(sol.stats.to_string().contains("NOT CONVERGED"));
}

/// `min ψ(x₀) − x₁ s.t. x₁ = 1, x₀ ≤ 0.6`, `ψ' = x₀ − ½` for `x₀ ≥ 0` and
/// `ψ' = −½ + 0.1 x₀` below (C¹, curvature 1 and 0.1). The optimum x₀ = ½ is
/// inside the bound. From x₀ = −1 the flat piece's Newton step overshoots onto
/// the bound (positive QP multiplier), so the next exact QP carries the
/// augmented bound term `½σ(d₀ − 0)²`; its step d₀ ≈ −0.1 leaves the bound and
/// stops short of ½ by σ·0.1, where ψ' = −σ d₀ (about 1e-5 with σ = 1e-4). The
/// old termination test counted σ d₀ as the bound's multiplier (of the wrong
/// sign for an upper bound, at a bound 0.1 away) and stopped there; the fixed
/// one rejects it and takes the Newton step to ½.
struct ReleasedBound {
    lo: Vec<f64>,
    hi: Vec<f64>,
    jac: Vec<(usize, usize)>,
    hess: Vec<(usize, usize)>,
}

impl ReleasedBound {
    fn new() -> Self {
        Self {
            lo: vec![f64::NEG_INFINITY; 2],
            hi: vec![0.6, f64::INFINITY],
            jac: vec![(0, 1)],
            hess: vec![(0, 0)],
        }
    }
    fn psi(x: f64) -> (f64, f64, f64) {
        if x >= 0.0 {
            (0.5 * (x - 0.5).powi(2), x - 0.5, 1.0)
        } else {
            (0.125 - 0.5 * x + 0.05 * x * x, -0.5 + 0.1 * x, 0.1)
        }
    }
}

impl Nlp for ReleasedBound {
    fn dims(&self) -> NlpDims {
        NlpDims {
            n: 2,
            m_eq: 1,
            m_in: 0,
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
    fn eval(&self, x: &[f64], c: &mut [f64]) -> f64 {
        c[0] = x[1] - 1.0;
        Self::psi(x[0]).0 - x[1]
    }
    fn derivatives(&self, x: &[f64], g: &mut [f64], j: &mut [f64]) {
        g[0] = Self::psi(x[0]).1;
        g[1] = -1.0;
        j[0] = 1.0;
    }
    fn hessian(&self, x: &[f64], _y: &[f64], _convexify: bool, out: &mut [f64]) {
        out[0] = Self::psi(x[0]).2;
    }
}

#[test]
fn an_augmented_bound_term_of_the_wrong_sign_is_not_a_multiplier() {
    let nlp = ReleasedBound::new();
    let mut sqp = Sqp::new(
        &nlp,
        SqpSettings {
            verbose: true,
            ..SqpSettings::default()
        },
    );
    // Warm-started with the equality's multiplier: exact Hessian from the start.
    let sol = sqp.solve_warm(&[-1.0, 1.0], Some(&[1.0]));
    assert_eq!(sol.stats.status, ExitStatus::Converged, "{}", sol.stats);
    assert!(
        sol.stats.exact_hessian_steps >= 2,
        "the case needs the augmented bound term: {}",
        sol.stats
    );
    // At the optimum ψ' = 0; the old test stopped at x₀ ≈ 0.5 + 1e-5 (ψ' ≈ 1e-5).
    assert!((sol.x[0] - 0.5).abs() < 1e-8, "x0 = {}", sol.x[0]);
    assert!((sol.x[1] - 1.0).abs() < 1e-12);
}
