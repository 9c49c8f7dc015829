//! Box bounds as pycma handles them by default (`BoundTransform` with
//! `BoxConstraintsLinQuadTransformation`): CMA-ES searches an unbounded genotype;
//! each coordinate is mapped to the box by a transformation that is the identity in
//! the interior, quadratic within a margin of each bound, and periodic (mirrored)
//! beyond, so every asked point is feasible and the map is smooth at the bounds.
//! Margins: a_l = min((u − l)/2, max(1, |l|)/20), a_u = min((u − l)/2, max(1, |u|)/20).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoxTransform {
    lower: Vec<f64>,
    upper: Vec<f64>,
    al: Vec<f64>,
    au: Vec<f64>,
}

impl BoxTransform {
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Self {
        let al = lower.iter().zip(&upper).map(|(l, u)| ((u - l) / 2.0).min(l.abs().max(1.0) / 20.0)).collect();
        let au = lower.iter().zip(&upper).map(|(l, u)| ((u - l) / 2.0).min(u.abs().max(1.0) / 20.0)).collect();
        BoxTransform { lower, upper, al, au }
    }

    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// Genotype → feasible phenotype.
    pub fn transform(&self, x: &[f64]) -> Vec<f64> {
        x.iter().enumerate().map(|(i, &v)| self.transform_i(v, i)).collect()
    }

    fn transform_i(&self, x: f64, i: usize) -> f64 {
        let (lb, ub, al, au) = (self.lower[i], self.upper[i], self.al[i], self.au[i]);
        let x = self.shift_or_mirror(x, i);
        if x < lb + al {
            lb + (x - (lb - al)).powi(2) / (4.0 * al)
        } else if x < ub - au {
            x
        } else {
            ub - (x - (ub + au)).powi(2) / (4.0 * au)
        }
    }

    /// Phenotype → genotype, for the start point (the identity in the interior).
    pub fn inverse(&self, y: &[f64]) -> Vec<f64> {
        y.iter()
            .enumerate()
            .map(|(i, &v)| {
                let (lb, ub, al, au) = (self.lower[i], self.upper[i], self.al[i], self.au[i]);
                let v = v.clamp(lb, ub);
                if v < lb + al {
                    (lb - al) + 2.0 * (al * (v - lb)).sqrt()
                } else if v < ub - au {
                    v
                } else {
                    (ub + au) - 2.0 * (au * (ub - v)).sqrt()
                }
            })
            .collect()
    }

    /// Bring x into [lb − al, ub + au], where the transformation is defined.
    fn shift_or_mirror(&self, mut x: f64, i: usize) -> f64 {
        let (lb, ub, al, au) = (self.lower[i], self.upper[i], self.al[i], self.au[i]);
        if x < lb - 2.0 * al - (ub - lb) / 2.0 || x > ub + 2.0 * au + (ub - lb) / 2.0 {
            let r = 2.0 * (ub - lb + al + au);
            let s = lb - 2.0 * al - (ub - lb) / 2.0;
            x -= r * ((x - s) / r).floor();
        }
        if x > ub + au {
            x -= 2.0 * (x - ub - au);
        }
        if x < lb - al {
            x += 2.0 * (lb - al - x);
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn identity_inside_quadratic_at_the_edges() {
        let t = BoxTransform::new(vec![0.0], vec![0.4]);
        assert_eq!(t.transform(&[0.2]), vec![0.2]);
        // At the bound the quadratic piece meets the bound smoothly: lb + al²/(4 al) = lb + al/4.
        assert!((t.transform(&[0.0])[0] - 0.05 / 4.0).abs() < 1e-15);
        assert!(t.transform(&[-0.05])[0].abs() < 1e-15);
        assert!((t.transform(&[0.45])[0] - 0.4).abs() < 1e-15);
        for y in [0.0, 0.01, 0.2, 0.39, 0.4] {
            assert!((t.transform(&t.inverse(&[y]))[0] - y).abs() < 1e-15, "{y}");
        }
    }

    proptest! {
        #[test]
        fn every_genotype_maps_into_the_box(x in -1e6f64..1e6) {
            let t = BoxTransform::new(vec![0.0], vec![0.4]);
            let y = t.transform(&[x])[0];
            prop_assert!((0.0..=0.4).contains(&y), "{x} -> {y}");
        }
    }
}

/// One search coordinate in the unit interval, mapped to a range of a parameter, on a
/// log axis for a scale (a factor of 2 either way is as far). For searching parameters
/// of different units with one σ0 and the box [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    pub range: [f64; 2],
    pub log: bool,
}

impl Axis {
    /// The parameter at `u` (clamped to [0, 1]).
    pub fn from_unit(&self, u: f64) -> f64 {
        let (u, [lo, hi]) = (u.clamp(0.0, 1.0), self.range);
        if self.log { (lo.ln() + u * (hi.ln() - lo.ln())).exp() } else { lo + u * (hi - lo) }
    }

    /// Where `v` lies on the axis (outside [0, 1] when outside the range).
    pub fn to_unit(&self, v: f64) -> f64 {
        let [lo, hi] = self.range;
        if self.log { (v.ln() - lo.ln()) / (hi.ln() - lo.ln()) } else { (v - lo) / (hi - lo) }
    }
}

#[cfg(test)]
mod axis_tests {
    use super::Axis;

    #[test]
    fn an_axis_maps_its_ends_and_round_trips() {
        for axis in [Axis { range: [0.5, 2.0], log: true }, Axis { range: [0.0, 6.0], log: false }] {
            assert!((axis.from_unit(0.0) - axis.range[0]).abs() < 1e-12);
            assert!((axis.from_unit(1.0) - axis.range[1]).abs() < 1e-12);
            assert!((axis.to_unit(axis.from_unit(0.3)) - 0.3).abs() < 1e-12);
        }
        assert!(
            (Axis { range: [0.5, 2.0], log: true }.from_unit(0.5) - 1.0).abs() < 1e-12,
            "log: the midpoint is the geometric mean"
        );
    }
}
