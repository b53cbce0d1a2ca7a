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
