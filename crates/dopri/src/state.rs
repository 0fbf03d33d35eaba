//! The state vectors the integrator works on.
//!
//! The integrator only needs a contiguous `&[f64]` view of a state and a way to make a
//! zeroed state of the same length. Work arrays are created once per integration by
//! [`State::zeros_like`]; a step itself never allocates, so for the fixed-size types
//! (`[f64; N]`, nalgebra's `SVector<f64, N>`) an integration allocates only the output it
//! is asked to store.

use nalgebra::{DVector, SVector};

/// A state vector of `f64` components: the `y` of `y' = f(t, y)`.
///
/// Implemented for `[f64; N]`, `nalgebra::SVector<f64, N>`, `nalgebra::DVector<f64>` and
/// `Vec<f64>`. Implement it for your own type by exposing its components as a contiguous
/// slice.
pub trait State: Clone {
    /// Number of components.
    fn len(&self) -> usize;
    /// `true` when the state has no components.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The components as a slice.
    fn as_slice(&self) -> &[f64];
    /// The components as a mutable slice.
    fn as_mut_slice(&mut self) -> &mut [f64];
    /// A state of the same length with every component zero.
    fn zeros_like(&self) -> Self;
}

impl<const N: usize> State for [f64; N] {
    #[inline(always)]
    fn len(&self) -> usize {
        N
    }
    #[inline(always)]
    fn as_slice(&self) -> &[f64] {
        self
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
    #[inline(always)]
    fn zeros_like(&self) -> Self {
        [0.0; N]
    }
}

impl<const N: usize> State for SVector<f64, N> {
    #[inline(always)]
    fn len(&self) -> usize {
        N
    }
    #[inline(always)]
    fn as_slice(&self) -> &[f64] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        nalgebra::Matrix::as_mut_slice(self)
    }
    #[inline(always)]
    fn zeros_like(&self) -> Self {
        SVector::<f64, N>::zeros()
    }
}

impl State for DVector<f64> {
    #[inline]
    fn len(&self) -> usize {
        self.nrows()
    }
    #[inline]
    fn as_slice(&self) -> &[f64] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        nalgebra::Matrix::as_mut_slice(self)
    }
    #[inline]
    fn zeros_like(&self) -> Self {
        DVector::zeros(self.nrows())
    }
}

impl State for Vec<f64> {
    #[inline]
    fn len(&self) -> usize {
        Vec::len(self)
    }
    #[inline]
    fn as_slice(&self) -> &[f64] {
        self
    }
    #[inline]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
    #[inline]
    fn zeros_like(&self) -> Self {
        vec![0.0; Vec::len(self)]
    }
}
