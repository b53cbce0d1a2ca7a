//! Exact first and second derivatives of the transcription against central
//! finite differences. With step ε the central difference has truncation error
//! O(ε² f''') and round-off O(u |f| / ε); ε = 1e-6 on O(1) scaled variables
//! balances them near 1e-9 relative, so agreement is asserted to 1e-6 relative
//! to the magnitude of the compared vectors.

use gait_optimizer::model::GaitModel;
use gait_optimizer::problem::GaitSpec;
use gait_optimizer::sparse::Pattern;
use gait_optimizer::sqp::Nlp;
use gait_optimizer::transcription::Transcription;

struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// A perturbed initial guess: a generic point where no term vanishes.
fn point(t: &Transcription, rng: &mut Rng) -> Vec<f64> {
    t.initial_guess()
        .iter()
        .map(|v| v + rng.uniform(-0.05, 0.05))
        .collect()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

#[test]
fn jacobian_matches_finite_differences() {
    let t = Transcription::new(GaitModel::nominal(), GaitSpec::periodic(0.7));
    let d = t.dims();
    let m = d.m_eq + d.m_in;
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let x = point(&t, &mut rng);
    let mut grad = vec![0.0; d.n];
    let mut jac = vec![0.0; t.jacobian_structure().len()];
    t.derivatives(&x, &mut grad, &mut jac);
    for _ in 0..5 {
        let p: Vec<f64> = (0..d.n).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let mut jp = vec![0.0; m];
        Pattern::mul_add(t.jacobian_structure(), &jac, &p, &mut jp);
        let eps = 1e-6;
        let xp: Vec<f64> = x.iter().zip(&p).map(|(a, b)| a + eps * b).collect();
        let xm: Vec<f64> = x.iter().zip(&p).map(|(a, b)| a - eps * b).collect();
        let (mut cp, mut cm) = (vec![0.0; m], vec![0.0; m]);
        let fp = t.eval(&xp, &mut cp);
        let fm = t.eval(&xm, &mut cm);
        let fd: Vec<f64> = cp
            .iter()
            .zip(&cm)
            .map(|(a, b)| (a - b) / (2.0 * eps))
            .collect();
        let err: Vec<f64> = fd.iter().zip(&jp).map(|(a, b)| a - b).collect();
        assert!(
            max_abs(&err) <= 1e-6 * max_abs(&jp).max(1.0),
            "J p error {}",
            max_abs(&err)
        );
        let gp: f64 = grad.iter().zip(&p).map(|(a, b)| a * b).sum();
        let fdg = (fp - fm) / (2.0 * eps);
        assert!(
            (gp - fdg).abs() <= 1e-6 * gp.abs().max(1.0),
            "∇f·p {gp} vs {fdg}"
        );
    }
}

#[test]
fn exact_hessian_matches_finite_differences_of_the_lagrangian_gradient() {
    let t = Transcription::new(GaitModel::nominal(), GaitSpec::periodic(0.7));
    let d = t.dims();
    let m = d.m_eq + d.m_in;
    let mut rng = Rng(0x0fed_cba9_8765_4321);
    let x = point(&t, &mut rng);
    let y: Vec<f64> = (0..m).map(|_| rng.uniform(-1.0, 1.0)).collect();
    let hs = t.hessian_structure();
    let mut h = vec![0.0; hs.len()];
    t.hessian(&x, &y, false, &mut h);
    let lag_grad = |x: &[f64]| {
        let mut g = vec![0.0; d.n];
        let mut j = vec![0.0; t.jacobian_structure().len()];
        t.derivatives(x, &mut g, &mut j);
        Pattern::tr_mul_add(t.jacobian_structure(), &j, &y, &mut g);
        g
    };
    for _ in 0..5 {
        let p: Vec<f64> = (0..d.n).map(|_| rng.uniform(-1.0, 1.0)).collect();
        // H p from the upper triangle.
        let mut hp = vec![0.0; d.n];
        for (&(r, c), &v) in hs.iter().zip(&h) {
            hp[r] += v * p[c];
            if r != c {
                hp[c] += v * p[r];
            }
        }
        let eps = 1e-6;
        let xp: Vec<f64> = x.iter().zip(&p).map(|(a, b)| a + eps * b).collect();
        let xm: Vec<f64> = x.iter().zip(&p).map(|(a, b)| a - eps * b).collect();
        let (gp, gm) = (lag_grad(&xp), lag_grad(&xm));
        let fd: Vec<f64> = gp
            .iter()
            .zip(&gm)
            .map(|(a, b)| (a - b) / (2.0 * eps))
            .collect();
        let err: Vec<f64> = fd.iter().zip(&hp).map(|(a, b)| a - b).collect();
        let worst =
            err.iter().enumerate().fold(
                (0, 0.0f64),
                |a, (i, e)| if e.abs() > a.1 { (i, e.abs()) } else { a },
            );
        assert!(
            worst.1 <= 1e-6 * max_abs(&hp).max(1.0),
            "H p error {} at variable {} (|Hp| {})",
            worst.1,
            worst.0,
            max_abs(&hp)
        );
    }
}
