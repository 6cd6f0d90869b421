//! Four f64 lanes as a plain array, for kernels that do the same arithmetic at four points at
//! once (an element's four Gauss points). The operations are written lane by lane on
//! `[f64; 4]`; LLVM turns each into packed instructions (two SSE2 ones on the baseline x86-64
//! the FMU is built for, one AVX2 one where the element loop runs under `pulp`'s dispatch), so
//! the physics keeps its scalar formulas, in stable Rust and without `unsafe`. (Measured: two
//! lanes, or the lane count as a const generic with loops, compiled to more instructions;
//! docs/numerics.md.)

#![deny(missing_docs)]

use std::ops::{Add, Div, Mul, Neg, Sub};

/// Four f64 values, one per lane.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(align(32))]
pub struct F4(pub [f64; 4]);

impl F4 {
    /// The same value in every lane.
    #[inline(always)]
    pub fn splat(v: f64) -> Self {
        F4([v; 4])
    }

    /// The square root of each lane.
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        let [a, b, c, d] = self.0;
        F4([a.sqrt(), b.sqrt(), c.sqrt(), d.sqrt()])
    }

    /// The sum of the four lanes, (l0 + l1) + (l2 + l3).
    #[inline(always)]
    pub fn sum(self) -> f64 {
        let [a, b, c, d] = self.0;
        (a + b) + (c + d)
    }
}

/// The binary operator `$op` lane by lane, between lanes and with a scalar on either side.
macro_rules! lanewise {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for F4 {
            type Output = F4;
            #[inline(always)]
            fn $method(self, o: F4) -> F4 {
                let (a, b) = (self.0, o.0);
                F4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
        impl $trait<f64> for F4 {
            type Output = F4;
            #[inline(always)]
            fn $method(self, o: f64) -> F4 {
                self $op F4::splat(o)
            }
        }
        impl $trait<F4> for f64 {
            type Output = F4;
            #[inline(always)]
            fn $method(self, o: F4) -> F4 {
                F4::splat(self) $op o
            }
        }
    };
}

lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);
lanewise!(Div, div, /);

impl Neg for F4 {
    type Output = F4;
    #[inline(always)]
    fn neg(self) -> F4 {
        let [a, b, c, d] = self.0;
        F4([-a, -b, -c, -d])
    }
}

/// What the interpolation and scatter code shared by one point and four needs of a value per
/// point: `f64` for one point, [`F4`] for four.
pub trait Lane: Copy + Add<Output = Self> + Mul<Output = Self> + Mul<f64, Output = Self> {
    /// The value v at every point.
    fn splat(v: f64) -> Self;
    /// The sum over the points.
    fn sum(self) -> f64;
}

impl Lane for f64 {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn sum(self) -> f64 {
        self
    }
}

impl Lane for F4 {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        F4::splat(v)
    }
    #[inline(always)]
    fn sum(self) -> f64 {
        F4::sum(self)
    }
}

/// [f(0), f(1), f(2)], always inlined (`std::array::from_fn` is not, inside large kernels).
#[inline(always)]
pub fn array3<T>(mut f: impl FnMut(usize) -> T) -> [T; 3] {
    [f(0), f(1), f(2)]
}

/// N quantities of four points as N lanes: point p's value i goes to lane p of the i-th.
pub fn transpose<const N: usize>(v: [[f64; N]; 4]) -> [F4; N] {
    std::array::from_fn(|i| F4(v.map(|p| p[i])))
}

/// a·b of two 3-vectors of lanes.
#[inline(always)]
pub fn dot(a: &[F4; 3], b: &[F4; 3]) -> F4 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_compute_what_scalars_do() {
        let (a, b) = ([1.5, -2.0, 3.25, 1e-3], [0.5, 4.0, -1.0, 7.0]);
        let (x, y) = (F4(a), F4(b));
        for l in 0..4 {
            assert_eq!((x + y).0[l], a[l] + b[l]);
            assert_eq!((x - y).0[l], a[l] - b[l]);
            assert_eq!((x * y).0[l], a[l] * b[l]);
            assert_eq!((x / y).0[l], a[l] / b[l]);
            assert_eq!((2.0 * x - 1.0).0[l], 2.0 * a[l] - 1.0);
            assert_eq!((-x).0[l], -a[l]);
            assert_eq!(y.sqrt().0[1], 2.0);
        }
        assert_eq!(x.sum(), (1.5 - 2.0) + (3.25 + 1e-3));
        let d = dot(&[x, y, x], &[y, y, F4::splat(1.0)]);
        assert_eq!(d.0[2], -3.25 + 1.0 + 3.25);
    }
}
