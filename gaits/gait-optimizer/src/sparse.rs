//! Fixed sparsity patterns: an NLP declares its Jacobian and Hessian entries once
//! as `(row, col)` triplets in a fixed order, then fills values in that order
//! every iteration. [`Pattern`] turns the triplets into compressed sparse
//! columns once and keeps the triplet → nonzero map, so assembling a matrix is a
//! scatter-add with no sorting.

use clarabel::algebra::CscMatrix;

/// CSC structure of a list of triplets (duplicates are summed).
#[derive(Clone, Debug)]
pub struct Pattern {
    nrows: usize,
    ncols: usize,
    colptr: Vec<usize>,
    rowval: Vec<usize>,
    /// `map[t]` is the nonzero index that triplet `t` adds into.
    map: Vec<usize>,
}

impl Pattern {
    /// Structure of an `nrows × ncols` matrix with entries at `entries`. Entries
    /// out of range are a programming error of the caller.
    pub fn new(nrows: usize, ncols: usize, entries: &[(usize, usize)]) -> Self {
        let mut order: Vec<usize> = (0..entries.len()).collect();
        // Column-major, rows ascending: the CSC order. Stable sort keeps the
        // construction deterministic for duplicates.
        order.sort_by_key(|&t| (entries[t].1, entries[t].0));
        let mut colptr = vec![0usize; ncols + 1];
        let mut rowval = Vec::with_capacity(entries.len());
        let mut map = vec![0usize; entries.len()];
        let mut last: Option<(usize, usize)> = None;
        for &t in &order {
            let (r, c) = entries[t];
            assert!(
                r < nrows && c < ncols,
                "entry ({r}, {c}) outside {nrows}×{ncols}"
            );
            if last != Some((r, c)) {
                rowval.push(r);
                colptr[c + 1] += 1;
                last = Some((r, c));
            }
            map[t] = rowval.len() - 1;
        }
        for c in 0..ncols {
            colptr[c + 1] += colptr[c];
        }
        Self {
            nrows,
            ncols,
            colptr,
            rowval,
            map,
        }
    }

    /// Number of stored nonzeros.
    pub fn nnz(&self) -> usize {
        self.rowval.len()
    }

    /// Number of triplets the pattern was built from.
    pub fn ntriplets(&self) -> usize {
        self.map.len()
    }

    /// Sums `values` (one per triplet, in triplet order) into CSC nonzeros.
    pub fn scatter(&self, values: &[f64], nz: &mut [f64]) {
        nz.iter_mut().for_each(|v| *v = 0.0);
        for (t, &v) in values.iter().enumerate() {
            nz[self.map[t]] += v;
        }
    }

    /// The matrix with `values` (one per triplet).
    pub fn matrix(&self, values: &[f64]) -> CscMatrix<f64> {
        let mut nz = vec![0.0; self.nnz()];
        self.scatter(values, &mut nz);
        CscMatrix::new(
            self.nrows,
            self.ncols,
            self.colptr.clone(),
            self.rowval.clone(),
            nz,
        )
    }

    /// `y += A x` for the matrix with triplet `values`.
    pub fn mul_add(entries: &[(usize, usize)], values: &[f64], x: &[f64], y: &mut [f64]) {
        for (&(r, c), &v) in entries.iter().zip(values) {
            y[r] += v * x[c];
        }
    }

    /// `y += Aᵀ x` for the matrix with triplet `values`.
    pub fn tr_mul_add(entries: &[(usize, usize)], values: &[f64], x: &[f64], y: &mut [f64]) {
        for (&(r, c), &v) in entries.iter().zip(values) {
            y[c] += v * x[r];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duplicates_are_summed_and_order_is_csc() {
        let e = [(1, 0), (0, 1), (0, 0), (1, 0), (2, 1)];
        let p = Pattern::new(3, 2, &e);
        assert_eq!(p.nnz(), 4);
        let m = p.matrix(&[1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(m.colptr, vec![0, 2, 4]);
        assert_eq!(m.rowval, vec![0, 1, 0, 2]);
        assert_eq!(m.nzval, vec![3.0, 5.0, 2.0, 5.0]);
    }
}
