//! The quasi-static posture: a local minimum of the arm's potential energy
//!
//!   E(θ) = U_gravity(θ) + U_passive(θ) − Σ_i L_i·W_i(P_i, ε_i(θ)),
//!
//! found by damped Newton (Levenberg–Marquardt shift on the exact Hessian, Armijo
//! backtracking on E) warm-started from the current posture. Warm starting is
//! physics, not only speed: where E has several minima the arm stays in the one
//! it is in, so the plant is path dependent like the real arm.

use nalgebra::{Cholesky, Vector3};

use crate::sim::muscle::{Muscle, Tondu};
use crate::sim::skeleton::{Angles, JointMatrix, N_JOINTS, Skeleton};

pub struct Statics {
    pub skeleton: Skeleton,
    pub muscles: Vec<Muscle>,
    tondu: Vec<Tondu>,
}

/// The solver's answer.
#[derive(Debug, Clone)]
pub struct Equilibrium {
    pub theta: Angles,
    /// Diagonal of the energy Hessian at `theta`: the joints' effective stiffness (N·m/rad).
    pub stiffness: Angles,
    pub iterations: u32,
    pub converged: bool,
}

/// Residual torque (N·m) at which the posture counts as balanced: 1e-8 of the
/// torques at play, far below what friction (≈ 1 N·m) or the camera could tell.
const GRAD_TOL: f64 = 1e-7;
const MAX_ITER: u32 = 60;

impl Statics {
    pub fn new(skeleton: Skeleton, muscles: Vec<Muscle>) -> Self {
        let tondu = muscles.iter().map(Tondu::of).collect();
        Statics { skeleton, muscles, tondu }
    }

    /// Energy (J) at `theta` under effective pressures `p` (MPa).
    pub fn energy(&self, theta: &Angles, p: &[f64]) -> f64 {
        self.energy_loaded(theta, p, &Vector3::zeros())
    }

    /// Energy with a constant force `load` (N) pulling on the hand marker: its
    /// potential −load·x(θ) added.
    pub fn energy_loaded(&self, theta: &Angles, p: &[f64], load: &Vector3<f64>) -> f64 {
        let pose = self.skeleton.pose(theta);
        let (eg, _) = self.skeleton.gravity(&pose, None);
        let (ep, _, _) = self.skeleton.passive(theta);
        let mut em = 0.0;
        for (i, m) in self.muscles.iter().enumerate() {
            em -= m.length * self.tondu[i].work(p[i], m.contraction(theta));
        }
        eg + ep + em - load.dot(&pose.marker)
    }

    /// Energy, gradient and Hessian.
    pub fn derivatives(&self, theta: &Angles, p: &[f64]) -> (f64, Angles, JointMatrix) {
        self.derivatives_loaded(theta, p, &Vector3::zeros())
    }

    /// [`Self::derivatives`] with a force `load` (N) on the hand marker. The marker
    /// turns with every joint, so as for gravity ∂x/∂θ_j = a_j × (x − o_j) and
    /// ∂²x/∂θ_i∂θ_j = a_i × (a_j × (x − o_j)) for i ≤ j.
    pub fn derivatives_loaded(&self, theta: &Angles, p: &[f64], load: &Vector3<f64>) -> (f64, Angles, JointMatrix) {
        let pose = self.skeleton.pose(theta);
        let mut h = JointMatrix::zeros();
        let (eg, gg) = self.skeleton.gravity(&pose, Some(&mut h));
        let (ep, gp, hp) = self.skeleton.passive(theta);
        let mut e = eg + ep;
        let mut g = gg + gp;
        for j in 0..N_JOINTS {
            h[(j, j)] += hp[j];
        }
        if *load != Vector3::zeros() {
            e -= load.dot(&pose.marker);
            for j in 0..N_JOINTS {
                let lever = pose.axis[j].cross(&(pose.marker - pose.origin[j]));
                g[j] -= load.dot(&lever);
                for i in 0..=j {
                    let value = -load.dot(&pose.axis[i].cross(&lever));
                    h[(i, j)] += value;
                    if i != j {
                        h[(j, i)] += value;
                    }
                }
            }
        }
        for (i, m) in self.muscles.iter().enumerate() {
            let eps = m.contraction(theta);
            let t = &self.tondu[i];
            let (f, df) = t.force(p[i], eps);
            if f == 0.0 && df == 0.0 {
                continue;
            }
            e -= m.length * t.work(p[i], eps);
            let w = -df / m.length;
            for a in 0..N_JOINTS {
                let ra = m.moment[a];
                if ra == 0.0 {
                    continue;
                }
                g[a] -= f * ra;
                for b in 0..N_JOINTS {
                    h[(a, b)] += w * ra * m.moment[b];
                }
            }
        }
        (e, g, h)
    }

    /// Damped Newton from `start`.
    pub fn solve(&self, start: &Angles, p: &[f64]) -> Equilibrium {
        self.solve_loaded(start, p, &Vector3::zeros())
    }

    /// [`Self::solve`] with a constant force `load` (N) on the hand marker: how far the
    /// hand gives under a push, which is what its stiffness predicts (`stiffness.rs`).
    pub fn solve_loaded(&self, start: &Angles, p: &[f64], load: &Vector3<f64>) -> Equilibrium {
        let mut theta = *start;
        let mut mu = 0.0f64;
        let mut iterations = 0;
        let (mut e, mut g, mut h) = self.derivatives_loaded(&theta, p, load);
        let mut converged = g.amax() < GRAD_TOL;
        while !converged && iterations < MAX_ITER {
            iterations += 1;
            let step = loop {
                let mut shifted = h;
                for j in 0..N_JOINTS {
                    shifted[(j, j)] += mu;
                }
                match Cholesky::new(shifted) {
                    Some(chol) => break -chol.solve(&g),
                    None => mu = (mu * 4.0).max(1e-3 * h.diagonal().amax().max(1e-6)),
                }
            };
            let slope = g.dot(&step);
            let mut alpha = 1.0;
            let mut accepted = false;
            for _ in 0..30 {
                let trial = theta + alpha * step;
                let et = self.energy_loaded(&trial, p, load);
                if et <= e + 1e-4 * alpha * slope {
                    theta = trial;
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted && g.amax() < 1e-4 {
                // Close to the minimum the energy change drops below its rounding
                // error; judge the full Newton step by the residual torque instead.
                let trial = theta + step;
                let (et, gt, ht) = self.derivatives_loaded(&trial, p, load);
                if gt.amax() < g.amax() {
                    theta = trial;
                    (e, g, h) = (et, gt, ht);
                    converged = g.amax() < GRAD_TOL;
                    continue;
                }
            }
            if !accepted {
                // No descent along this direction: lean further towards gradient descent.
                mu = (mu * 10.0).max(1e-2 * h.diagonal().amax().max(1e-6));
                continue;
            }
            mu *= 0.25;
            if mu < 1e-12 {
                mu = 0.0;
            }
            (e, g, h) = self.derivatives_loaded(&theta, p, load);
            converged = g.amax() < GRAD_TOL || (alpha * step).amax() < 1e-13;
        }
        Equilibrium { theta, stiffness: h.diagonal(), iterations, converged }
    }

    pub fn marker(&self, theta: &Angles) -> Vector3<f64> {
        self.skeleton.pose(theta).marker
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::preset::{paper_muscles, paper_skeleton};

    #[test]
    fn muscle_hessian_matches_finite_differences() {
        let s = Statics::new(paper_skeleton(), paper_muscles());
        let p: Vec<f64> = (0..24).map(|i| 0.05 + 0.013 * i as f64).collect();
        let th = Angles::from_fn(|i, _| 0.05 * i as f64 - 0.1);
        // With and without a push on the hand (the stiffness test's load).
        for load in [Vector3::zeros(), Vector3::new(3.0, -2.0, 5.0)] {
            let (_, g, h) = s.derivatives_loaded(&th, &p, &load);
            let eps = 1e-6;
            for i in 0..N_JOINTS {
                let mut a = th;
                a[i] += eps;
                let mut b = th;
                b[i] -= eps;
                let fd = (s.energy_loaded(&a, &p, &load) - s.energy_loaded(&b, &p, &load)) / (2.0 * eps);
                assert!((fd - g[i]).abs() < 1e-5 * fd.abs().max(1.0), "grad {i}: {fd} vs {}", g[i]);
                let (_, ga, _) = s.derivatives_loaded(&a, &p, &load);
                let (_, gb, _) = s.derivatives_loaded(&b, &p, &load);
                for j in 0..N_JOINTS {
                    let fd = (ga[j] - gb[j]) / (2.0 * eps);
                    assert!((fd - h[(i, j)]).abs() < 1e-4 * fd.abs().max(1.0), "hess {i},{j}: {fd} vs {}", h[(i, j)]);
                }
            }
        }
    }

    #[test]
    fn solution_is_a_torque_balance() {
        let s = Statics::new(paper_skeleton(), paper_muscles());
        let p = vec![0.2; 24];
        let eq = s.solve(&Angles::zeros(), &p);
        assert!(eq.converged, "did not converge in {} iterations", eq.iterations);
        let (_, g, h) = s.derivatives(&eq.theta, &p);
        assert!(g.amax() < 1e-8);
        // A minimum, not a saddle: the Hessian is positive definite there.
        assert!(Cholesky::new(h).is_some());
    }
}
