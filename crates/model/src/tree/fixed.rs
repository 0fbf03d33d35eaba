//! The fixed-size numeric route: N coordinates and A actuators known at compile time
//! (`SVector<f64, N>`, no heap on any evaluation), for the hot path of simulations.

use nalgebra::{SMatrix, SVector, Vector2};

use super::coefficients::{Coefficients, PhiActuator};
use super::{ModelError, Site, kernel};
use crate::fast;
use crate::spec::RobotSpec;

/// The general model of a robot with N links and A actuators, fixed at compile time.
///
/// The same algorithm and the same loops ([module docs](super)) as the dynamic [`super::Model`],
/// on arrays: sin/cos of the N angles in lock-step ([`fast::sin_cos`]) and a square-root-free
/// Cholesky solve on arrays ([`fast::ldlt_solve`]), because nalgebra's general Cholesky costs
/// more at this size than the whole rest of a forward-dynamics evaluation. It covers the
/// quantities a simulation evaluates in its inner loop; [`super::Model`] has the rest (C,
/// ∂G/∂q, angular momentum, floating base).
///
/// ```
/// use model::spec::RobotSpec;
/// use model::tree::FixedModel;
/// use model::{Convention, Params, Vector5};
///
/// let spec = RobotSpec::five_link(&Params::default(), Convention::Printed);
/// let model = FixedModel::<5>::new(&spec)?;          // A = N = 5 actuators by default
/// let q = Vector5::from_element(1.5);
/// let ddq = model.forward_dynamics(&q, &Vector5::zeros(), &Vector5::zeros())?;
/// # let _ = ddq;
/// # Ok::<(), model::tree::ModelError>(())
/// ```
#[derive(Clone, Debug)]
pub struct FixedModel<const N: usize, const A: usize = N> {
    sigma: [f64; N],
    offset: [f64; N],
    parent: [Option<usize>; N],
    ar: [[f64; N]; N],
    ai: [[f64; N]; N],
    gbr: [f64; N],
    gbi: [f64; N],
    actuators: [PhiActuator; A],
    s: SMatrix<f64, N, N>,
    d: SMatrix<f64, N, A>,
    k: Coefficients,
}

fn square<const N: usize>(flat: &[f64]) -> [[f64; N]; N] {
    std::array::from_fn(|j| std::array::from_fn(|k| flat[j * N + k]))
}

/// sin φ, cos φ and φ̇ of one state.
struct State<const N: usize> {
    s: [f64; N],
    c: [f64; N],
    dphi: [f64; N],
}

impl<const N: usize, const A: usize> FixedModel<N, A> {
    /// Validates the spec as [`super::Model::new`] does, and checks that it has N links
    /// ([`ModelError::WrongDof`]) and A actuators ([`ModelError::WrongActuatorCount`]).
    pub fn new(spec: &RobotSpec) -> Result<FixedModel<N, A>, ModelError> {
        if spec.dof() != N {
            return Err(ModelError::WrongDof {
                expected: N,
                got: spec.dof(),
            });
        }
        if spec.actuators.len() != A {
            return Err(ModelError::WrongActuatorCount {
                expected: A,
                got: spec.actuators.len(),
            });
        }
        let k = Coefficients::new(spec)?;
        let s = SMatrix::<f64, N, N>::from_column_slice(k.angle_jacobian().as_slice());
        let d_phi = SMatrix::<f64, N, A>::from_column_slice(k.phi_torque_map().as_slice());
        let d = s.transpose() * d_phi;
        Ok(FixedModel {
            sigma: std::array::from_fn(|i| k.angles.sigma[i]),
            offset: std::array::from_fn(|i| k.angles.offset[i]),
            parent: std::array::from_fn(|i| k.angles.parent[i]),
            ar: square(&k.ar),
            ai: square(&k.ai),
            gbr: std::array::from_fn(|i| k.gbr[i]),
            gbi: std::array::from_fn(|i| k.gbi[i]),
            actuators: std::array::from_fn(|a| k.actuators[a]),
            s,
            d,
            k,
        })
    }

    #[inline(always)]
    fn state(&self, q: &SVector<f64, N>, dq: &SVector<f64, N>) -> State<N> {
        let mut phi = [0.0; N];
        kernel::link_angles(
            &self.sigma,
            &self.offset,
            &self.parent,
            q.as_slice(),
            &mut phi,
        );
        let mut dphi = [0.0; N];
        kernel::link_rates(&self.sigma, &self.parent, dq.as_slice(), &mut dphi);
        let (s, c) = fast::sin_cos(&phi);
        State { s, c, dphi }
    }

    /// The lower triangle of M_φ and bias_φ (with or without gravity).
    #[inline(always)]
    fn phi_terms(&self, st: &State<N>, gravity: bool) -> ([[f64; N]; N], [f64; N]) {
        let w: [f64; N] = std::array::from_fn(|k| st.dphi[k] * st.dphi[k]);
        let mut m = [[0.0; N]; N];
        let mut bias = [0.0; N];
        let zero = [0.0; N];
        let (gbr, gbi) = if gravity {
            (&self.gbr, &self.gbi)
        } else {
            (&zero, &zero)
        };
        kernel::mass_and_bias(
            N,
            self.ar.as_flattened(),
            self.ai.as_flattened(),
            gbr,
            gbi,
            &st.s,
            &st.c,
            &w,
            m.as_flattened_mut(),
            &mut bias,
        );
        (m, bias)
    }

    fn to_coordinates(&self, mut v: [f64; N]) -> SVector<f64, N> {
        kernel::to_coordinates(&self.sigma, &self.parent, &mut v);
        SVector::from(v)
    }

    fn symmetric(lower: &[[f64; N]; N]) -> SMatrix<f64, N, N> {
        SMatrix::from_fn(|j, k| if k <= j { lower[j][k] } else { lower[k][j] })
    }

    /// The world direction angles φ = S q + φ₀.
    pub fn link_angles(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        let mut phi = [0.0; N];
        kernel::link_angles(
            &self.sigma,
            &self.offset,
            &self.parent,
            q.as_slice(),
            &mut phi,
        );
        SVector::from(phi)
    }

    /// M(q) = Sᵀ M_φ S.
    pub fn mass_matrix(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        let st = self.state(q, &SVector::zeros());
        let (m, _) = self.phi_terms(&st, false);
        self.s.transpose() * Self::symmetric(&m) * self.s
    }

    /// H(q, q̇) = C(q, q̇) q̇.
    pub fn coriolis(&self, q: &SVector<f64, N>, dq: &SVector<f64, N>) -> SVector<f64, N> {
        let (_, h) = self.phi_terms(&self.state(q, dq), false);
        self.to_coordinates(h)
    }

    /// G(q) = ∂V/∂q.
    pub fn gravity(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        let st = self.state(q, &SVector::zeros());
        self.to_coordinates(std::array::from_fn(|j| {
            self.gbr[j] * st.c[j] - self.gbi[j] * st.s[j]
        }))
    }

    /// M, H and G at once: `(M, H, G)`.
    pub fn terms(
        &self,
        q: &SVector<f64, N>,
        dq: &SVector<f64, N>,
    ) -> (SMatrix<f64, N, N>, SVector<f64, N>, SVector<f64, N>) {
        let st = self.state(q, dq);
        let (m, h) = self.phi_terms(&st, false);
        let g = std::array::from_fn(|j| self.gbr[j] * st.c[j] - self.gbi[j] * st.s[j]);
        (
            self.s.transpose() * Self::symmetric(&m) * self.s,
            self.to_coordinates(h),
            self.to_coordinates(g),
        )
    }

    /// D (N × A): Q = D u by virtual work.
    pub fn torque_map(&self) -> &SMatrix<f64, N, A> {
        &self.d
    }

    /// S = ∂φ/∂q.
    pub fn angle_jacobian(&self) -> &SMatrix<f64, N, N> {
        &self.s
    }

    /// Kinetic energy T = ½ φ̇ᵀ M_φ φ̇.
    pub fn kinetic_energy(&self, q: &SVector<f64, N>, dq: &SVector<f64, N>) -> f64 {
        let st = self.state(q, dq);
        let (m, _) = self.phi_terms(&st, false);
        let dphi = SVector::from(st.dphi);
        0.5 * dphi.dot(&(Self::symmetric(&m) * dphi))
    }

    /// Potential energy V = Σ_j g Im(B_j e^{iφ_j}).
    pub fn potential_energy(&self, q: &SVector<f64, N>) -> f64 {
        let st = self.state(q, &SVector::zeros());
        (0..N)
            .map(|j| self.gbr[j] * st.s[j] + self.gbi[j] * st.c[j])
            .sum()
    }

    /// Forward dynamics: φ̈ = M_φ⁻¹ (D_φ u − h_φ − g_φ) by L D Lᵀ on arrays, q̈ = S⁻¹ φ̈.
    #[inline]
    pub fn forward_dynamics(
        &self,
        q: &SVector<f64, N>,
        dq: &SVector<f64, N>,
        u: &SVector<f64, A>,
    ) -> Result<SVector<f64, N>, ModelError> {
        let st = self.state(q, dq);
        let (m, bias) = self.phi_terms(&st, true);
        let mut rhs = bias.map(|b| -b);
        for (act, &ua) in self.actuators.iter().zip(u.iter()) {
            if let Some(j) = act.second {
                rhs[j] += act.sigma * ua;
            }
            if let Some(j) = act.first {
                rhs[j] -= act.sigma * ua;
            }
        }
        let ddphi = fast::ldlt_solve(m, rhs).ok_or_else(|| ModelError::NotPositiveDefinite {
            q: q.as_slice().to_vec(),
        })?;
        let mut ddq = [0.0; N];
        kernel::coordinate_rates(&self.sigma, &self.parent, &ddphi, &mut ddq);
        if ddq.iter().all(|x| x.is_finite()) {
            Ok(SVector::from(ddq))
        } else {
            Err(ModelError::NonFinite { ddq: ddq.to_vec() })
        }
    }

    /// Inverse dynamics: the generalised forces τ = M q̈ + H + G.
    pub fn inverse_dynamics(
        &self,
        q: &SVector<f64, N>,
        dq: &SVector<f64, N>,
        ddq: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        let st = self.state(q, dq);
        let (m, bias) = self.phi_terms(&st, true);
        let ddphi = self.s * ddq;
        let f = Self::symmetric(&m) * ddphi;
        self.to_coordinates(std::array::from_fn(|j| f[j] + bias[j]))
    }

    /// Position, velocity and J̇q̇ of a site at (q, q̇), from one evaluation of the kernel.
    fn site_motion(
        &self,
        site: Site,
        q: &SVector<f64, N>,
        dq: &SVector<f64, N>,
    ) -> Result<[Vector2<f64>; 3], ModelError> {
        let w = self.k.lever(site)?;
        let st = self.state(q, dq);
        let (p, v, a) = kernel::site_motion(w, &st.s, &st.c, &st.dphi);
        Ok([Vector2::from(p), Vector2::from(v), Vector2::from(a)])
    }

    /// Position of a site.
    pub fn position(&self, site: Site, q: &SVector<f64, N>) -> Result<Vector2<f64>, ModelError> {
        Ok(self.site_motion(site, q, &SVector::zeros())?[0])
    }

    /// Positions of several sites at q from one evaluation of the angles' sines and cosines
    /// (what a simulation's guard reads at every step): the same values as [`Self::position`]
    /// site by site, in the order of `sites`.
    pub fn positions<'a>(
        &'a self,
        sites: &'a [Site],
        q: &SVector<f64, N>,
    ) -> impl Iterator<Item = Result<Vector2<f64>, ModelError>> + 'a {
        let st = self.state(q, &SVector::zeros());
        sites.iter().map(move |&site| {
            let w = self.k.lever(site)?;
            Ok(Vector2::from(
                kernel::site_motion(w, &st.s, &st.c, &st.dphi).0,
            ))
        })
    }

    /// Velocity of a site, J q̇.
    pub fn velocity(
        &self,
        site: Site,
        q: &SVector<f64, N>,
        dq: &SVector<f64, N>,
    ) -> Result<Vector2<f64>, ModelError> {
        Ok(self.site_motion(site, q, dq)?[1])
    }

    /// J̇q̇ of a site.
    pub fn jacobian_rate_times_velocity(
        &self,
        site: Site,
        q: &SVector<f64, N>,
        dq: &SVector<f64, N>,
    ) -> Result<Vector2<f64>, ModelError> {
        Ok(self.site_motion(site, q, dq)?[2])
    }

    /// The site's Jacobian ∂p/∂q (2 × N).
    pub fn jacobian(
        &self,
        site: Site,
        q: &SVector<f64, N>,
    ) -> Result<SMatrix<f64, 2, N>, ModelError> {
        let w = self.k.lever(site)?;
        let st = self.state(q, &SVector::zeros());
        let j_phi = SMatrix::<f64, 2, N>::from_fn(|r, j| {
            kernel::site_jacobian_column(w, &st.s, &st.c, j)[r]
        });
        Ok(j_phi * self.s)
    }
}
