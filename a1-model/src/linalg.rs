//! Fixed-size dense Cholesky for the 7×7 joint-space mass matrix.
//!
//! Hand-unrolled over `[[f64; 7]; 7]` because it sits on the plant's hot path
//! (one solve per 0.1 ms internal step) and is several times faster than the
//! generic decomposition. Results agree with `nalgebra::Cholesky` to
//! round-off (see the test).

// Triangular index loops read like the textbook algorithm; iterator chains
// over rows/columns of `l` would obscure which entries are combined.
#![allow(clippy::needless_range_loop)]

use crate::model::{QMat, QVec, NQ};

/// Solves `M x = b` for symmetric positive-definite `M` (only the lower
/// triangle is read). `None` if `M` is not numerically positive definite.
#[inline]
pub fn cholesky_solve(m: &QMat, b: &QVec) -> Option<QVec> {
    let l = cholesky_factor(m)?;
    Some(solve_factored(&l, b))
}

/// Lower-triangular factor `L` with `M = L Lᵀ`, row-major.
///
/// Column by column through const generics, so that every loop has a compile-time trip count
/// and unrolls: the same operations in the same order as the textbook loop (`d` and each
/// `l[i][j]` accumulated over `k` ascending), only without loop control.
#[inline]
pub fn cholesky_factor(m: &QMat) -> Option<[[f64; NQ]; NQ]> {
    let mut l = [[0.0; NQ]; NQ];
    factor_column::<0>(m, &mut l)?;
    factor_column::<1>(m, &mut l)?;
    factor_column::<2>(m, &mut l)?;
    factor_column::<3>(m, &mut l)?;
    factor_column::<4>(m, &mut l)?;
    factor_column::<5>(m, &mut l)?;
    factor_column::<6>(m, &mut l)?;
    Some(l)
}

const _: () = assert!(
    NQ == 7,
    "cholesky_factor and solve_factored are unrolled for NQ = 7"
);

#[inline(always)]
fn factor_column<const J: usize>(m: &QMat, l: &mut [[f64; NQ]; NQ]) -> Option<()> {
    let mut d = m[(J, J)];
    for k in 0..J {
        d -= l[J][k] * l[J][k];
    }
    if d.is_nan() || d <= 0.0 {
        return None;
    }
    let ljj = d.sqrt();
    l[J][J] = ljj;
    let inv = 1.0 / ljj;
    for i in (J + 1)..NQ {
        let mut v = m[(i, J)];
        for k in 0..J {
            v -= l[i][k] * l[J][k];
        }
        l[i][J] = v * inv;
    }
    Some(())
}

#[inline(always)]
fn forward_row<const I: usize>(l: &[[f64; NQ]; NQ], b: &QVec, y: &mut [f64; NQ]) {
    let mut v = b[I];
    for k in 0..I {
        v -= l[I][k] * y[k];
    }
    y[I] = v / l[I][I];
}

#[inline(always)]
fn backward_row<const I: usize>(l: &[[f64; NQ]; NQ], y: &[f64; NQ], x: &mut QVec) {
    let mut v = y[I];
    for k in (I + 1)..NQ {
        v -= l[k][I] * x[k];
    }
    x[I] = v / l[I][I];
}

/// Solves `L Lᵀ x = b` with the factor from [`cholesky_factor`] (forward then back
/// substitution, unrolled like the factorisation).
#[inline]
pub fn solve_factored(l: &[[f64; NQ]; NQ], b: &QVec) -> QVec {
    let mut y = [0.0; NQ];
    forward_row::<0>(l, b, &mut y);
    forward_row::<1>(l, b, &mut y);
    forward_row::<2>(l, b, &mut y);
    forward_row::<3>(l, b, &mut y);
    forward_row::<4>(l, b, &mut y);
    forward_row::<5>(l, b, &mut y);
    forward_row::<6>(l, b, &mut y);
    let mut x = QVec::zeros();
    backward_row::<6>(l, &y, &mut x);
    backward_row::<5>(l, &y, &mut x);
    backward_row::<4>(l, &y, &mut x);
    backward_row::<3>(l, &y, &mut x);
    backward_row::<2>(l, &y, &mut x);
    backward_row::<1>(l, &y, &mut x);
    backward_row::<0>(l, &y, &mut x);
    x
}

/// The textbook loops [`cholesky_factor`] and [`solve_factored`] unroll (kept as the
/// reference the bit-identity test compares against).
#[cfg(test)]
fn reference_solve(m: &QMat, b: &QVec) -> Option<QVec> {
    let mut l = [[0.0; NQ]; NQ];
    for j in 0..NQ {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let ljj = d.sqrt();
        l[j][j] = ljj;
        let inv = 1.0 / ljj;
        for i in (j + 1)..NQ {
            let mut v = m[(i, j)];
            for k in 0..j {
                v -= l[i][k] * l[j][k];
            }
            l[i][j] = v * inv;
        }
    }
    let mut y = [0.0; NQ];
    for i in 0..NQ {
        let mut v = b[i];
        for k in 0..i {
            v -= l[i][k] * y[k];
        }
        y[i] = v / l[i][i];
    }
    let mut x = QVec::zeros();
    for i in (0..NQ).rev() {
        let mut v = y[i];
        for k in (i + 1)..NQ {
            v -= l[k][i] * x[k];
        }
        x[i] = v / l[i][i];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unrolled_is_bit_identical_to_the_loops() {
        let model = crate::PlanarModel::nominal();
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut r = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
        };
        for _ in 0..500 {
            let q = QVec::from_fn(|_, _| r());
            let b = QVec::from_fn(|_, _| 100.0 * r());
            let m = model.mass_matrix(&q);
            let x = cholesky_solve(&m, &b).expect("SPD");
            let y = reference_solve(&m, &b).expect("SPD");
            for k in 0..NQ {
                assert_eq!(x[k].to_bits(), y[k].to_bits());
            }
        }
    }

    #[test]
    fn matches_nalgebra_and_rejects_indefinite() {
        let model = crate::PlanarModel::nominal();
        let q = QVec::from([0.0, 0.3, 0.4, 0.2, -1.2, 2.0, -2.2]);
        let m = model.mass_matrix(&q);
        let b = QVec::from([1.0, -2.0, 3.0, -4.0, 5.0, -6.0, 7.0]);
        let x = cholesky_solve(&m, &b).expect("M is SPD");
        let reference = nalgebra::Cholesky::new(m).expect("SPD").solve(&b);
        // Condition number of M is ~1e4, so agreement to ~1e-12 relative.
        assert!((x - reference).norm() < 1e-11 * reference.norm());
        assert!((m * x - b).norm() < 1e-12 * b.norm());
        let mut bad = m;
        bad[(4, 4)] = -1.0;
        assert!(cholesky_solve(&bad, &b).is_none());
        let mut nan = m;
        nan[(2, 2)] = f64::NAN;
        assert!(cholesky_solve(&nan, &b).is_none());
    }
}
