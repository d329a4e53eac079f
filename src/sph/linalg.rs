//! Closed-form inverse and smallest eigenvalue of the small symmetric matrices SPH needs
//! (2x2 and 3x3), written over the dimension so the solver stays one code path.

use nalgebra::SMatrix;

/// Inverse of a 2x2 or 3x3 matrix, or `None` when |det| falls below `min_det`.
pub fn inverse<const D: usize>(m: &SMatrix<f64, D, D>, min_det: f64) -> Option<SMatrix<f64, D, D>> {
    let mut inv = SMatrix::<f64, D, D>::zeros();
    let det = match D {
        2 => {
            let det = m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)];
            inv[(0, 0)] = m[(1, 1)];
            inv[(0, 1)] = -m[(0, 1)];
            inv[(1, 0)] = -m[(1, 0)];
            inv[(1, 1)] = m[(0, 0)];
            det
        }
        3 => {
            for r in 0..3 {
                for c in 0..3 {
                    let (r1, r2) = ((c + 1) % 3, (c + 2) % 3);
                    let (c1, c2) = ((r + 1) % 3, (r + 2) % 3);
                    inv[(r, c)] = m[(r1, c1)] * m[(r2, c2)] - m[(r1, c2)] * m[(r2, c1)];
                }
            }
            m[(0, 0)] * inv[(0, 0)] + m[(0, 1)] * inv[(1, 0)] + m[(0, 2)] * inv[(2, 0)]
        }
        _ => panic!("inverse is implemented for 2 and 3 dimensions"),
    };
    (det.abs() >= min_det).then(|| inv / det)
}

/// Smallest eigenvalue of a symmetric 2x2 or 3x3 matrix (3x3: trigonometric method,
/// Smith 1961).
pub fn min_eigenvalue_symmetric<const D: usize>(m: &SMatrix<f64, D, D>) -> f64 {
    match D {
        2 => {
            let mean = 0.5 * (m[(0, 0)] + m[(1, 1)]);
            let half_diff = 0.5 * (m[(0, 0)] - m[(1, 1)]);
            mean - (half_diff * half_diff + m[(0, 1)] * m[(0, 1)]).sqrt()
        }
        3 => {
            let p1 = m[(0, 1)].powi(2) + m[(0, 2)].powi(2) + m[(1, 2)].powi(2);
            let q = (m[(0, 0)] + m[(1, 1)] + m[(2, 2)]) / 3.0;
            let p2 = (m[(0, 0)] - q).powi(2) + (m[(1, 1)] - q).powi(2) + (m[(2, 2)] - q).powi(2) + 2.0 * p1;
            let p = (p2 / 6.0).sqrt();
            if p < 1e-300 {
                return q;
            }
            let b = (m - SMatrix::<f64, D, D>::identity() * q) / p;
            let det_b = b[(0, 0)] * (b[(1, 1)] * b[(2, 2)] - b[(1, 2)] * b[(2, 1)])
                - b[(0, 1)] * (b[(1, 0)] * b[(2, 2)] - b[(1, 2)] * b[(2, 0)])
                + b[(0, 2)] * (b[(1, 0)] * b[(2, 1)] - b[(1, 1)] * b[(2, 0)]);
            let phi = (0.5 * det_b).clamp(-1.0, 1.0).acos() / 3.0;
            q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos()
        }
        _ => panic!("min_eigenvalue_symmetric is implemented for 2 and 3 dimensions"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix3};

    #[test]
    fn inverse_matches_nalgebra() {
        let a = Matrix3::new(2.0, 0.3, -0.1, 0.3, 1.5, 0.2, -0.1, 0.2, 0.9);
        assert!((inverse(&a, 1e-12).unwrap() - a.try_inverse().unwrap()).norm() < 1e-12);
        let b = Matrix2::new(1.2, 0.4, 0.4, 0.7);
        assert!((inverse(&b, 1e-12).unwrap() - b.try_inverse().unwrap()).norm() < 1e-12);
        assert!(inverse(&Matrix2::new(1.0, 2.0, 2.0, 4.0), 1e-12).is_none());
    }

    #[test]
    fn min_eigenvalue_matches_nalgebra() {
        let a = Matrix3::new(2.0, 0.3, -0.1, 0.3, 1.5, 0.2, -0.1, 0.2, 0.9);
        let expected = a.symmetric_eigenvalues().min();
        assert!((min_eigenvalue_symmetric(&a) - expected).abs() < 1e-12);
        let b = Matrix2::new(1.2, 0.4, 0.4, 0.7);
        assert!((min_eigenvalue_symmetric(&b) - b.symmetric_eigenvalues().min()).abs() < 1e-12);
        assert_eq!(min_eigenvalue_symmetric(&Matrix3::<f64>::identity()), 1.0);
    }
}
