//! LU of the iteration matrix: a banded LU when the pattern is a narrow band (a chain of
//! elements), else faer's sparse LU with its symbolic factorization computed once per pattern;
//! numeric factorizations and solves into preallocated workspaces (no allocation in the step
//! loop).

use faer::Par;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::SymbolicSparseColMatRef;
use faer::sparse::linalg::lu::{NumericLu, SymbolicLu, factorize_symbolic_lu};
use faer::sparse::{SparseColMatRef, linalg::LuError};

use super::band::BandLu;

/// Compressed-sparse-column pattern of a square matrix (row indices sorted in each column).
#[derive(Clone, Debug, PartialEq)]
pub struct SparsePattern {
    /// Number of rows and columns.
    pub n: usize,
    /// Start of each column in `row_idx` (n + 1 entries).
    pub col_ptr: Vec<usize>,
    /// Row index of each stored entry, column by column.
    pub row_idx: Vec<usize>,
}

impl SparsePattern {
    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Position of entry (row, col) in the value array, if it is in the pattern.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let (lo, hi) = (self.col_ptr[col], self.col_ptr[col + 1]);
        self.row_idx[lo..hi]
            .binary_search(&row)
            .ok()
            .map(|k| lo + k)
    }
}

/// A pattern's columns as runs of consecutive rows. A banded matrix (each node couples to its
/// neighbours only) has one or two runs per column, so products over runs are dense dot
/// products instead of an index load per entry.
#[derive(Clone, Debug)]
pub struct ColumnRuns {
    col_ptr: Vec<usize>,
    /// (first row, position of its value, length).
    runs: Vec<(usize, usize, usize)>,
}

impl ColumnRuns {
    pub fn new(p: &SparsePattern) -> Self {
        let mut col_ptr = vec![0];
        let mut runs: Vec<(usize, usize, usize)> = Vec::new();
        for c in 0..p.n {
            let first = runs.len();
            for k in p.col_ptr[c]..p.col_ptr[c + 1] {
                let row = p.row_idx[k];
                match runs[first..].last_mut() {
                    Some((r0, _, len)) if *r0 + *len == row => *len += 1,
                    _ => runs.push((row, k, 1)),
                }
            }
            col_ptr.push(runs.len());
        }
        ColumnRuns { col_ptr, runs }
    }

    /// y = Aᵀ x for values in the pattern the runs were made from.
    pub fn mul_vec_transposed(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        for (c, yc) in y.iter_mut().enumerate() {
            let runs = &self.runs[self.col_ptr[c]..self.col_ptr[c + 1]];
            *yc = runs
                .iter()
                .map(|&(row, k, len)| dot(&values[k..k + len], &x[row..row + len]))
                .sum();
        }
    }
}

/// a·b in four independent sums, so that the additions do not wait on each other.
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    for (u, v) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        for j in 0..4 {
            acc[j] += u[j] * v[j];
        }
    }
    let tail = a.len() - a.len() % 4;
    let rest: f64 = a[tail..].iter().zip(&b[tail..]).map(|(u, v)| u * v).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + rest
}

/// A reusable LU factorization for one sparsity pattern.
pub struct SparseLu {
    pub(super) method: Method,
    factored: bool,
}

pub(super) enum Method {
    Band(BandLu),
    Sparse(Box<FaerLu>),
}

/// faer's sparse LU with its workspaces.
pub(super) struct FaerLu {
    pattern: SparsePattern,
    symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    factor_mem: MemBuffer,
    solve_mem: MemBuffer,
}

impl SparseLu {
    /// The banded LU if the pattern is a narrow band, else the sparse one.
    pub fn new(pattern: &SparsePattern) -> Result<Self, String> {
        match BandLu::new(pattern) {
            Some(band) => Ok(SparseLu {
                method: Method::Band(band),
                factored: false,
            }),
            None => Self::sparse(pattern),
        }
    }

    /// faer's sparse LU whatever the pattern (simplicial for this banded matrix: measured
    /// faster than the supernodal variant, docs/numerics.md).
    pub fn sparse(pattern: &SparsePattern) -> Result<Self, String> {
        Ok(SparseLu {
            method: Method::Sparse(Box::new(FaerLu::new(pattern)?)),
            factored: false,
        })
    }

    /// Numeric factorization of the matrix with these values (in pattern order).
    pub fn factor(&mut self, values: &[f64]) -> Result<(), String> {
        self.factored = false;
        if values.iter().any(|v| !v.is_finite()) {
            return Err("iteration matrix has non-finite entries".into());
        }
        match &mut self.method {
            Method::Band(b) => b.factor(values)?,
            Method::Sparse(s) => s.factor(values)?,
        }
        self.factored = true;
        Ok(())
    }

    /// Whether a numeric factorization is there to solve with.
    pub fn is_factored(&self) -> bool {
        self.factored
    }

    /// Solves A x = rhs in place with the last factorization.
    pub fn solve(&mut self, rhs: &mut [f64]) {
        debug_assert!(self.factored);
        match &mut self.method {
            Method::Band(b) => b.solve(rhs),
            Method::Sparse(s) => s.solve(rhs),
        }
    }
}

impl FaerLu {
    /// Computes the symbolic factorization (fill-reducing ordering, elimination structure).
    fn new(pattern: &SparsePattern) -> Result<Self, String> {
        let sym = SymbolicSparseColMatRef::new_checked(
            pattern.n,
            pattern.n,
            &pattern.col_ptr,
            None,
            &pattern.row_idx,
        );
        let symbolic = factorize_symbolic_lu(sym, Default::default())
            .map_err(|e| format!("symbolic LU failed: {e:?}"))?;
        let factor_mem = MemBuffer::try_new(
            symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
        )
        .map_err(|_| "out of memory for the LU workspace".to_string())?;
        let solve_mem = MemBuffer::try_new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq))
            .map_err(|_| "out of memory for the solve workspace".to_string())?;
        Ok(FaerLu {
            pattern: pattern.clone(),
            symbolic,
            numeric: NumericLu::new(),
            factor_mem,
            solve_mem,
        })
    }

    fn factor(&mut self, values: &[f64]) -> Result<(), String> {
        let p = &self.pattern;
        let sym = SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.col_ptr, None, &p.row_idx);
        let mat = SparseColMatRef::new(sym, values);
        self.symbolic
            .factorize_numeric_lu(
                &mut self.numeric,
                mat,
                Par::Seq,
                MemStack::new(&mut self.factor_mem),
                Default::default(),
            )
            .map_err(|e| match e {
                LuError::SymbolicSingular { index } => {
                    format!("iteration matrix is singular at pivot {index}")
                }
                LuError::Generic(g) => format!("LU failed: {g:?}"),
            })?;
        Ok(())
    }

    fn solve(&mut self, rhs: &mut [f64]) {
        let n = self.pattern.n;
        let lu = faer::sparse::linalg::lu::LuRef::new_unchecked(&self.symbolic, &self.numeric);
        lu.solve_in_place_with_conj(
            faer::Conj::No,
            faer::MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(&mut self.solve_mem),
        );
    }
}
