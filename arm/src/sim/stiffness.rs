//! The settled arm's stiffness: how hard the hand resists a push.
//!
//! At a posture θ* where the arm is at rest under pressures p, the joint stiffness is
//! the Hessian of its potential energy, H = ∂²E/∂θ² (N·m/rad): the muscles' part is
//! Σ_i (−∂F_i/∂ε) r_i r_iᵀ / L_i, each muscle's force–length slope through its moment
//! arms, beside gravity's and the joints' springs. A small force f on the hand then
//! moves it by δx = C f with the compliance C = J H⁻¹ Jᵀ (J = ∂x/∂θ, 3 × 10), so the
//! endpoint stiffness is K = C⁻¹ (N/m). With ten joints and a three-dimensional hand,
//! K is the stiffness felt at the hand when every joint gives as it must, which is
//! what "a relaxed versus a stiffened arm at the same point" (the paper's Fig. 10)
//! differs in. A PAM's slope grows with its pressure, so co-contraction stiffens.
//!
//! The known answer is the simulator's own: push the hand with a small force, solve the
//! equilibrium again ([`Statics::solve_loaded`]) and compare how far it moved.

use nalgebra::{Cholesky, Matrix3, SMatrix, SymmetricEigen};

use crate::sim::equilibrium::Statics;
use crate::sim::skeleton::{Angles, JointMatrix, N_JOINTS};

/// The hand's Jacobian: metres per radian of each joint.
pub type HandJacobian = SMatrix<f64, 3, N_JOINTS>;

#[derive(Debug, Clone, PartialEq)]
pub struct Stiffness {
    /// ∂²E/∂θ² at the posture (N·m/rad).
    pub joint: JointMatrix,
    /// The hand's stiffness K = (J H⁻¹ Jᵀ)⁻¹ (N/m), symmetric.
    pub endpoint: Matrix3<f64>,
}

impl Stiffness {
    /// K's principal stiffnesses (N/m), smallest first: the softest and stiffest
    /// directions of the hand.
    pub fn principal(&self) -> [f64; 3] {
        let mut v: Vec<f64> = SymmetricEigen::new(self.endpoint).eigenvalues.iter().copied().collect();
        v.sort_by(f64::total_cmp);
        [v[0], v[1], v[2]]
    }

    /// One number for the hand: the geometric mean of the principal stiffnesses,
    /// det(K)^(1/3) (N/m), which does not depend on the axes the hand is seen in.
    pub fn endpoint_mean(&self) -> f64 {
        self.endpoint.determinant().max(0.0).cbrt()
    }

    /// The mean of the joint stiffness's diagonal (N·m/rad).
    pub fn joint_mean(&self) -> f64 {
        self.joint.diagonal().mean()
    }
}

impl Statics {
    /// ∂x/∂θ of the hand marker at `theta`: column j is a_j × (x − o_j).
    pub fn hand_jacobian(&self, theta: &Angles) -> HandJacobian {
        let pose = self.skeleton.pose(theta);
        HandJacobian::from_fn(|r, j| pose.axis[j].cross(&(pose.marker - pose.origin[j]))[r])
    }

    /// The stiffness of the arm at rest at `theta` under pressures `p` (MPa). `None`
    /// where `theta` is not a stable rest (H is not positive definite) or the hand
    /// cannot be moved in some direction (C is singular).
    pub fn stiffness(&self, theta: &Angles, p: &[f64]) -> Option<Stiffness> {
        let (_, _, joint) = self.derivatives(theta, p);
        let chol = Cholesky::new(joint)?;
        let j = self.hand_jacobian(theta);
        let compliance = j * chol.solve(&j.transpose());
        let endpoint = compliance.try_inverse()?;
        // Symmetric up to rounding; make it exactly so for the eigenvalues.
        let endpoint = 0.5 * (endpoint + endpoint.transpose());
        Some(Stiffness { joint, endpoint })
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector3;

    use super::*;
    use crate::sim::preset::{paper_home, paper_muscles, paper_skeleton};

    fn statics() -> Statics {
        Statics::new(paper_skeleton(), paper_muscles())
    }

    fn rest(s: &Statics, p: &[f64]) -> Angles {
        let eq = s.solve(&Angles::zeros(), p);
        assert!(eq.converged, "no rest in {} iterations", eq.iterations);
        eq.theta
    }

    #[test]
    fn the_hand_jacobian_is_the_markers_derivative() {
        let s = statics();
        let th = Angles::from_fn(|i, _| 0.3 - 0.05 * i as f64);
        let j = s.hand_jacobian(&th);
        let eps = 1e-6;
        for k in 0..N_JOINTS {
            let (mut a, mut b) = (th, th);
            a[k] += eps;
            b[k] -= eps;
            let fd = (s.marker(&a) - s.marker(&b)) / (2.0 * eps);
            assert!((fd - j.column(k)).amax() < 1e-8, "joint {k}: {fd} vs {}", j.column(k));
        }
    }

    /// The known answer: push the settled hand with ±0.05 N along each axis, solve the
    /// equilibrium again, and the hand moves by what the compliance C = K⁻¹ says.
    #[test]
    fn the_hand_gives_under_a_push_as_its_stiffness_says() {
        let s = statics();
        for p in [paper_home().to_vec(), (0..24).map(|i| 0.05 + 0.013 * i as f64).collect::<Vec<_>>()] {
            let th = rest(&s, &p);
            let k = s.stiffness(&th, &p).expect("a stable rest");
            let c = k.endpoint.try_inverse().unwrap();
            let push = 0.05;
            for axis in 0..3 {
                let mut f = Vector3::zeros();
                f[axis] = push;
                let plus = s.solve_loaded(&th, &p, &f);
                let minus = s.solve_loaded(&th, &p, &(-f));
                assert!(plus.converged && minus.converged);
                let moved = (s.marker(&plus.theta) - s.marker(&minus.theta)) / (2.0 * push);
                let predicted = c.column(axis);
                let rel = (moved - predicted).norm() / predicted.norm();
                assert!(rel < 1e-3, "axis {axis}: moved {moved} per N, the stiffness says {predicted} ({rel:.1e})");
            }
            let principal = k.principal();
            assert!(principal[0] > 0.0 && principal[0] <= principal[2]);
            assert!((principal.iter().product::<f64>().cbrt() - k.endpoint_mean()).abs() < 1e-9 * k.endpoint_mean());
        }
    }

    /// A PAM's force–length slope grows with its pressure: the same arm co-contracted
    /// harder is stiffer at the hand.
    #[test]
    fn co_contraction_stiffens_the_hand() {
        let s = statics();
        let soft = vec![0.1; 24];
        let hard = vec![0.3; 24];
        let ks = s.stiffness(&rest(&s, &soft), &soft).unwrap();
        let kh = s.stiffness(&rest(&s, &hard), &hard).unwrap();
        assert!(kh.endpoint_mean() > 1.1 * ks.endpoint_mean(), "{} vs {}", kh.endpoint_mean(), ks.endpoint_mean());
        assert!(kh.joint_mean() > ks.joint_mean());
    }

    #[test]
    fn no_stiffness_where_the_arm_is_not_at_a_stable_rest() {
        // The paper arm's joint springs hold every posture; without them, slack
        // muscles and the arm held where gravity tips it over: wherever H is not
        // positive definite there is no stiffness to give.
        let mut skeleton = paper_skeleton();
        for joint in &mut skeleton.joints {
            joint.stiffness = 0.0;
        }
        let s = Statics::new(skeleton, paper_muscles());
        let p = vec![0.0; 24];
        let tipping: Vec<Angles> = (0..200)
            .map(|k| Angles::from_fn(|i, _| (((k * 7 + i * 13) % 29) as f64 / 29.0 - 0.5) * 3.0))
            .filter(|th| Cholesky::new(s.derivatives(th, &p).2).is_none())
            .collect();
        assert!(!tipping.is_empty(), "no posture tips over");
        assert!(tipping.iter().all(|th| s.stiffness(th, &p).is_none()));
    }
}
