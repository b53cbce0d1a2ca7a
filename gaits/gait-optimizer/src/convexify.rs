//! Projection of small symmetric element Hessians onto the positive semidefinite
//! cone. A sum of PSD element blocks is PSD, which is what the convex QP solver
//! needs, while each block keeps its exact positive curvature; only the negative
//! curvature directions of each element are dropped (set to zero).

use nalgebra::{DMatrix, SymmetricEigen};

/// Replaces the symmetric matrix `h` by `V max(Λ, 0) Vᵀ`. Only the lower
/// triangle is read (it is symmetrized first, so round-off asymmetry is harmless).
pub fn project_psd(h: &mut DMatrix<f64>) {
    let n = h.nrows();
    if n == 0 {
        return;
    }
    for i in 0..n {
        for j in 0..i {
            let v = h[(i, j)];
            h[(j, i)] = v;
        }
    }
    // Nothing to do for a block that is already diagonal with a nonnegative
    // diagonal (the common case of a zero block) — skips the eigensolver.
    let mut diag_ok = true;
    'outer: for i in 0..n {
        if h[(i, i)] < 0.0 {
            diag_ok = false;
            break;
        }
        for j in 0..i {
            if h[(i, j)] != 0.0 {
                diag_ok = false;
                break 'outer;
            }
        }
    }
    if diag_ok {
        return;
    }
    let eig = SymmetricEigen::new(h.clone());
    let lam = eig.eigenvalues.map(|l| l.max(0.0));
    let v = &eig.eigenvectors;
    *h = v * DMatrix::from_diagonal(&lam) * v.transpose();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_curvature_is_removed_positive_kept() {
        // Eigenvalues 3 and -1 along (1,1)/√2 and (1,-1)/√2.
        let mut h = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        project_psd(&mut h);
        // 3 * (1,1)(1,1)ᵀ/2.
        for v in h.iter() {
            assert!((v - 1.5).abs() < 1e-14, "{h}");
        }
        let mut pd = DMatrix::from_row_slice(2, 2, &[2.0, 0.5, 0.5, 1.0]);
        let before = pd.clone();
        project_psd(&mut pd);
        assert!((pd - before).amax() < 1e-14);
    }
}
