//! Implicit (backward-Euler) assembly of a small hydraulic network.
//!
//! Every node holds a pressure; every restriction between two nodes (or a node and a fixed-
//! pressure boundary such as the pressurised return line) adds its flow to the residual of
//! continuity (eq. 5.9) and its derivative to the Jacobian, as a circuit simulator stamps a
//! conductance. Newton's method on these residuals is stable for any step, which the explicit
//! alternative is not: a 1e-6 m³ pump outlet volume has a time constant of microseconds.

use super::flow::Flow;
use nalgebra::{SMatrix, SVector};

/// Largest number of unknowns (node pressures plus the piston velocity).
pub const MAX_UNKNOWNS: usize = 9;

pub type Vector = SVector<f64, MAX_UNKNOWNS>;
type Matrix = SMatrix<f64, MAX_UNKNOWNS, MAX_UNKNOWNS>;

/// One end of a restriction: an unknown node, or a boundary of fixed pressure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Port {
    Node(usize),
    Boundary,
}

/// Residual vector and Jacobian of one Newton iteration.
pub struct Assembly {
    pub n: usize,
    pub residual: Vector,
    pub jacobian: Matrix,
}

impl Assembly {
    pub fn new(n: usize) -> Self {
        assert!(n <= MAX_UNKNOWNS);
        Assembly {
            n,
            residual: Vector::zeros(),
            jacobian: Matrix::zeros(),
        }
    }

    pub fn clear(&mut self) {
        self.residual.fill(0.0);
        self.jacobian.fill(0.0);
    }

    /// Flow `f` from port `a` to port `b`, `f` a function of p_a − p_b.
    pub fn flow(&mut self, a: Port, b: Port, f: Flow) {
        if let Port::Node(i) = a {
            self.residual[i] += f.q;
            self.jacobian[(i, i)] += f.dq_ddp;
            if let Port::Node(j) = b {
                self.jacobian[(i, j)] -= f.dq_ddp;
            }
        }
        if let Port::Node(j) = b {
            self.residual[j] -= f.q;
            self.jacobian[(j, j)] += f.dq_ddp;
            if let Port::Node(i) = a {
                self.jacobian[(j, i)] -= f.dq_ddp;
            }
        }
    }

    /// A flow source into node `i` that depends on p_i alone (a pump unit).
    pub fn source(&mut self, i: usize, q: f64, dq_dp: f64) {
        self.residual[i] -= q;
        self.jacobian[(i, i)] -= dq_dp;
    }

    /// Compressibility of node `i`: C·(p − p_old)/dt with C = V/β.
    pub fn capacitance(&mut self, i: usize, c: f64, dt: f64, p: f64, p_old: f64) {
        self.residual[i] += c * (p - p_old) / dt;
        self.jacobian[(i, i)] += c / dt;
    }

    /// Newton update with unknowns measured in `unknown_scale` and equations in `eq_scale`, so
    /// that pressures (MPa), flows (1e-4 m³/s) and forces (10 kN) meet as numbers of order one.
    /// Gaussian elimination with partial pivoting on the n×n block only: for seven unknowns this
    /// is a third of the work of a general 9×9 LU, and it runs every step.
    pub fn newton_step_scaled(&self, unknown_scale: &Vector, eq_scale: &Vector) -> Option<Vector> {
        let n = self.n;
        let mut a = [[0.0_f64; MAX_UNKNOWNS]; MAX_UNKNOWNS];
        let mut r = [0.0_f64; MAX_UNKNOWNS];
        for i in 0..n {
            let inv = 1.0 / eq_scale[i];
            for k in 0..n {
                a[i][k] = self.jacobian[(i, k)] * unknown_scale[k] * inv;
            }
            r[i] = -self.residual[i] * inv;
        }
        for col in 0..n {
            let pivot = (col..n).max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))?;
            if a[pivot][col].abs() < 1e-300 || !a[pivot][col].is_finite() {
                return None;
            }
            a.swap(col, pivot);
            r.swap(col, pivot);
            let inv = 1.0 / a[col][col];
            for row in (col + 1)..n {
                let f = a[row][col] * inv;
                if f != 0.0 {
                    for k in col..n {
                        a[row][k] -= f * a[col][k];
                    }
                    r[row] -= f * r[col];
                }
            }
        }
        let mut d = Vector::zeros();
        for i in (0..n).rev() {
            let mut s = r[i];
            for k in (i + 1)..n {
                s -= a[i][k] * d[k];
            }
            d[i] = s / a[i][i];
        }
        for i in 0..n {
            d[i] *= unknown_scale[i];
        }
        if d.iter().all(|v| v.is_finite()) {
            Some(d)
        } else {
            None
        }
    }

    /// Scaled 2-norm of the residual.
    pub fn scaled_norm(&self, eq_scale: &Vector) -> f64 {
        (0..self.n)
            .map(|i| (self.residual[i] / eq_scale[i]).powi(2))
            .sum::<f64>()
            .sqrt()
    }
}

/// Result of a Newton solve.
#[derive(Debug, Clone, Copy)]
pub struct Solution {
    pub y: Vector,
    pub iterations: u32,
    pub converged: bool,
    /// scaled residual norm at the last assembled iterate (for the failure message)
    pub residual_norm: f64,
}

/// Damped Newton: full steps while they reduce the scaled residual, halved otherwise. The
/// orifice law is a square root, on which plain Newton can cycle across the root; halving ends
/// the cycle. `assemble` fills the residual and Jacobian at a trial point; converged when every
/// update is below `tolerance` (in the unknowns' own units).
pub fn solve(
    n: usize,
    y0: Vector,
    unknown_scale: &Vector,
    eq_scale: &Vector,
    tolerance: &Vector,
    max_iterations: u32,
    mut assemble: impl FnMut(&Vector, &mut Assembly),
) -> Solution {
    let mut asm = Assembly::new(n);
    let mut y = y0;
    asm.clear();
    assemble(&y, &mut asm);
    let mut norm = asm.scaled_norm(eq_scale);
    for it in 1..=max_iterations {
        let Some(delta) = asm.newton_step_scaled(unknown_scale, eq_scale) else {
            return Solution {
                y,
                iterations: it,
                converged: false,
                residual_norm: norm,
            };
        };
        // an update already inside the tolerance is accepted as it is: no line search needed
        if (0..n).all(|i| delta[i].abs() <= tolerance[i]) {
            return Solution {
                y: y + delta,
                iterations: it,
                converged: true,
                residual_norm: norm,
            };
        }
        let mut lambda = 1.0;
        let mut trial = y + delta;
        for _ in 0..8 {
            asm.clear();
            assemble(&trial, &mut asm);
            let trial_norm = asm.scaled_norm(eq_scale);
            if trial_norm <= norm || trial_norm < 1e-9 {
                norm = trial_norm;
                break;
            }
            lambda *= 0.5;
            trial = y + delta * lambda;
        }
        if lambda < 1.0 / 128.0 {
            // no descent found: keep the last trial (its assembly is current) and go on
            asm.clear();
            assemble(&trial, &mut asm);
            norm = asm.scaled_norm(eq_scale);
        }
        y = trial;
    }
    Solution {
        y,
        iterations: max_iterations,
        converged: false,
        residual_norm: norm,
    }
}

impl Assembly {
    /// Solves J·Δ = −R for the Newton update; the unused unknowns are pinned by identity rows.
    pub fn newton_step(&self) -> Option<Vector> {
        let mut j = self.jacobian;
        for k in self.n..MAX_UNKNOWNS {
            j[(k, k)] = 1.0;
        }
        j.lu().solve(&(-self.residual))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydraulics::flow::{laminar, turbulent};

    /// A volume charged through an orifice from a 10 MPa boundary settles to 10 MPa, even with
    /// a step a thousand times its time constant (explicit Euler would explode).
    #[test]
    fn backward_euler_is_stable_for_stiff_volume() {
        let (c, k, dt) = (1e-6 / 1.5e9, 2.7e-7, 1e-3);
        let (mut p, p_src) = (0.0_f64, 1.0e7);
        let tol = Vector::from_element(1.0);
        for _ in 0..50 {
            let p_old = p;
            let sol = solve(
                1,
                Vector::from_element(p),
                &Vector::from_element(1e6),
                &Vector::from_element(1e-4),
                &tol,
                40,
                |y, a| {
                    a.capacitance(0, c, dt, y[0], p_old);
                    let f = turbulent(k, p_src - y[0]);
                    // inflow from the boundary depends on p through −dq/dΔp
                    a.source(0, f.q, -f.dq_ddp);
                },
            );
            p = sol.y[0];
        }
        assert!((p - p_src).abs() < 1.0, "{p}");
    }

    #[test]
    fn two_laminar_resistors_divide_pressure() {
        // boundary (implicitly 0 Pa) — R — node0 — R — node1 with a 1e-4 m³/s source into node1
        let mut p = [0.0_f64; 2];
        for _ in 0..3 {
            let mut a = Assembly::new(2);
            a.flow(Port::Node(0), Port::Boundary, laminar(1e-10, p[0]));
            a.flow(Port::Node(1), Port::Node(0), laminar(1e-10, p[1] - p[0]));
            a.source(1, 1e-4, 0.0);
            let d = a.newton_step().unwrap();
            p[0] += d[0];
            p[1] += d[1];
        }
        assert!(
            (p[0] - 1e6).abs() < 1e-3 && (p[1] - 2e6).abs() < 1e-3,
            "{p:?}"
        );
    }
}
