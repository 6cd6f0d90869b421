//! Banded LU with partial pivoting (the LAPACK gbtrf scheme) for the iteration matrix of a
//! chain of elements: each node couples to its neighbours only, so in the natural order every
//! entry lies within kl rows below and ku columns above the diagonal. Each row is stored as a
//! dense window of 2kl + ku + 1 columns (the upper part grows by kl under row exchanges), so the
//! factorization and the solves are dense loops without index loads.

use super::SparsePattern;
use super::linear::dot;

/// Widest band handled here (kl + ku); a wider pattern goes to the general sparse LU.
pub const MAX_BANDWIDTH: usize = 64;

/// The factorization of one banded matrix, storage preallocated for its pattern.
#[derive(Clone, Debug)]
pub struct BandLu {
    n: usize,
    kl: usize,
    /// Window width 2kl + ku + 1: row i holds columns i − kl ..= i + ku + kl.
    width: usize,
    band: Vec<f64>,
    pivots: Vec<usize>,
    /// Where each pattern entry goes in `band`.
    index: Vec<usize>,
    /// The multipliers of L, kl per column contiguous (for the forward solve), and how many
    /// of each column's are nonzero.
    lower: Vec<f64>,
    lower_len: Vec<usize>,
    /// How many entries of each row of U, from the diagonal on, can be nonzero: ku plus the
    /// fill of row exchanges, trimmed to the last nonzero (the backward solve's length).
    upper_len: Vec<usize>,
}

impl BandLu {
    /// The band of a pattern, or None if it is wider than [`MAX_BANDWIDTH`].
    pub fn new(p: &SparsePattern) -> Option<Self> {
        let (mut kl, mut ku) = (0, 0);
        for c in 0..p.n {
            for &r in &p.row_idx[p.col_ptr[c]..p.col_ptr[c + 1]] {
                kl = kl.max(r.saturating_sub(c));
                ku = ku.max(c.saturating_sub(r));
            }
        }
        if kl + ku > MAX_BANDWIDTH {
            return None;
        }
        let width = 2 * kl + ku + 1;
        let mut index = Vec::with_capacity(p.nnz());
        for c in 0..p.n {
            for &r in &p.row_idx[p.col_ptr[c]..p.col_ptr[c + 1]] {
                index.push(r * width + c + kl - r);
            }
        }
        Some(BandLu {
            n: p.n,
            kl,
            width,
            band: vec![0.0; p.n * width],
            pivots: vec![0; p.n],
            index,
            lower: vec![0.0; p.n * kl],
            lower_len: vec![0; p.n],
            upper_len: vec![0; p.n],
        })
    }

    /// Position of (i, j) in the band, for |i − j| within the window.
    #[inline]
    fn at(&self, i: usize, j: usize) -> usize {
        i * self.width + j + self.kl - i
    }

    /// Factors the matrix with these values (in pattern order): P A = L U.
    pub fn factor(&mut self, values: &[f64]) -> Result<(), String> {
        self.band.fill(0.0);
        for (&k, &v) in self.index.iter().zip(values) {
            self.band[k] = v;
        }
        let (n, kl) = (self.n, self.kl);
        let last_col = |k: usize| (k + self.width - kl - 1).min(n - 1);
        for k in 0..n {
            let rows = k..=(k + kl).min(n - 1);
            let p = rows
                .clone()
                .max_by(|&a, &b| {
                    let (x, y) = (self.band[self.at(a, k)], self.band[self.at(b, k)]);
                    x.abs().total_cmp(&y.abs())
                })
                .unwrap_or(k);
            let pivot = self.band[self.at(p, k)];
            if pivot == 0.0 || !pivot.is_finite() {
                return Err(format!("iteration matrix is singular at pivot {k}"));
            }
            self.pivots[k] = p;
            let end = last_col(k);
            if p != k {
                for j in k..=end {
                    let (a, b) = (self.at(k, j), self.at(p, j));
                    self.band.swap(a, b);
                }
            }
            let inv = 1.0 / pivot;
            let (first, last) = (self.at(k, k), self.at(k, end));
            let row_k_len = self.band[first..=last]
                .iter()
                .rposition(|&u| u != 0.0)
                .map_or(1, |i| i + 1);
            self.upper_len[k] = row_k_len;
            let (head, tail) = self.band.split_at_mut((k + 1) * self.width);
            let row_k = &head[first..first + row_k_len];
            let multipliers = &mut self.lower[k * kl..(k + 1) * kl];
            multipliers.fill(0.0);
            let mut count = 0;
            for r in k + 1..=(k + kl).min(n - 1) {
                let base = (r - k - 1) * self.width;
                let off = k + kl - r;
                let m = tail[base + off] * inv;
                tail[base + off] = m;
                if m != 0.0 {
                    multipliers[r - k - 1] = m;
                    count = r - k;
                    let row_r = &mut tail[base + off + 1..base + off + row_k_len];
                    for (x, u) in row_r.iter_mut().zip(&row_k[1..]) {
                        *x -= m * u;
                    }
                }
            }
            self.lower_len[k] = count;
        }
        Ok(())
    }

    /// Solves A x = rhs in place with the last factorization.
    pub fn solve(&self, rhs: &mut [f64]) {
        let (n, kl) = (self.n, self.kl);
        for k in 0..n {
            let p = self.pivots[k];
            if p != k {
                rhs.swap(k, p);
            }
            let bk = rhs[k];
            let len = self.lower_len[k];
            let m = &self.lower[k * kl..k * kl + len];
            for (x, l) in rhs[k + 1..k + 1 + len].iter_mut().zip(m) {
                *x -= l * bk;
            }
        }
        for i in (0..n).rev() {
            let first = self.at(i, i);
            let row = &self.band[first..first + self.upper_len[i]];
            let sum = dot(&row[1..], &rhs[i + 1..i + row.len()]);
            rhs[i] = (rhs[i] - sum) / row[0];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::SparseLu;
    use super::*;

    /// A banded n×n pattern (kl below, ku above) with pseudo-random values, zero on some of
    /// the diagonal so that the factorization has to exchange rows.
    fn banded(n: usize, kl: usize, ku: usize) -> (SparsePattern, Vec<f64>) {
        let (mut col_ptr, mut row_idx, mut values) = (vec![0], Vec::new(), Vec::new());
        for c in 0..n {
            for r in c.saturating_sub(ku)..=(c + kl).min(n - 1) {
                row_idx.push(r);
                let x = ((r * 31 + c * 17) % 23) as f64 / 23.0 - 0.5;
                values.push(if r == c && c % 5 == 2 { 0.0 } else { x });
            }
            col_ptr.push(row_idx.len());
        }
        (
            SparsePattern {
                n,
                col_ptr,
                row_idx,
            },
            values,
        )
    }

    /// The residual A x − b of the solution against the matrix itself (an independent check),
    /// and the banded and the sparse LU agreeing.
    #[test]
    fn solves_a_banded_system_that_needs_pivoting() {
        let (p, values) = banded(60, 4, 3);
        let b: Vec<f64> = (0..p.n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut band = SparseLu::new(&p).unwrap();
        assert!(matches!(band.method, super::super::linear::Method::Band(_)));
        band.factor(&values).unwrap();
        let mut x = b.clone();
        band.solve(&mut x);
        let mut ax = vec![0.0; p.n];
        for (c, xc) in x.iter().enumerate() {
            for k in p.col_ptr[c]..p.col_ptr[c + 1] {
                ax[p.row_idx[k]] += values[k] * xc;
            }
        }
        let residual = ax
            .iter()
            .zip(&b)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(residual < 1e-10, "residual {residual:e}");
        let mut sparse = SparseLu::sparse(&p).unwrap();
        sparse.factor(&values).unwrap();
        let mut y = b.clone();
        sparse.solve(&mut y);
        let diff = x
            .iter()
            .zip(&y)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(diff < 1e-9, "band vs sparse {diff:e}");
    }

    #[test]
    fn reports_a_singular_matrix_and_leaves_wide_patterns_to_the_sparse_lu() {
        let (p, mut values) = banded(10, 1, 1);
        values.fill(0.0);
        let mut band = SparseLu::new(&p).unwrap();
        assert!(band.factor(&values).unwrap_err().contains("singular"));
        assert!(BandLu::new(&banded(100, 40, 40).0).is_none());
    }
}
