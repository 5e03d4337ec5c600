//! Small numerical tools the shaper designs use: a damped Gauss-Newton
//! solver and Gaussian elimination.

/// Solves `f(x) = 0` from `x` by damped minimum-norm Gauss-Newton steps
/// (Levenberg–Marquardt), `dx = -J^T (J J^T + lambda I)^-1 f`, with a
/// central-difference Jacobian: for as many or more unknowns than equations,
/// and rows that are nearly dependent (a symmetric design's vibration is
/// nearly real). Returns the last `x`; the caller checks `f`.
pub(super) fn gauss_newton(f: &impl Fn(&[f64]) -> Vec<f64>, mut x: Vec<f64>) -> Vec<f64> {
    let m = x.len();
    let cost = |x: &[f64]| f(x).iter().map(|v| v * v).sum::<f64>();
    let mut lambda = 1e-6;
    for _ in 0..200 {
        let fx = f(&x);
        if fx.iter().all(|v| v.abs() < 1e-15) {
            break;
        }
        let k = fx.len();
        let mut jac = vec![vec![0.; m]; k];
        for j in 0..m {
            let h = 1e-7 * x[j].abs().max(1e-3);
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[j] += h;
            xm[j] -= h;
            let (fp, fm) = (f(&xp), f(&xm));
            for i in 0..k {
                jac[i][j] = (fp[i] - fm[i]) / (2. * h);
            }
        }
        let jjt: Vec<Vec<f64>> = (0..k)
            .map(|i| {
                (0..k)
                    .map(|l| (0..m).map(|j| jac[i][j] * jac[l][j]).sum())
                    .collect()
            })
            .collect();
        let base = cost(&x);
        let mut improved = false;
        for _ in 0..30 {
            let mut a = jjt.clone();
            for (i, row) in a.iter_mut().enumerate() {
                row[i] += lambda * (1. + jjt[i][i]);
            }
            if let Some(y) = solve_linear(a, fx.iter().map(|v| -v).collect()) {
                let trial: Vec<f64> = (0..m)
                    .map(|j| x[j] + (0..k).map(|i| jac[i][j] * y[i]).sum::<f64>())
                    .collect();
                if trial.iter().all(|v| v.is_finite()) && cost(&trial) < base {
                    x = trial;
                    lambda = (lambda / 10.).max(1e-15);
                    improved = true;
                    break;
                }
            }
            lambda *= 10.;
        }
        if !improved {
            break;
        }
    }
    x
}

/// Solves `a x = b` by Gaussian elimination with partial pivoting; `None`
/// for a singular matrix.
fn solve_linear(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for col in 0..n {
        let p = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[p][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, p);
        b.swap(col, p);
        let pivot = a[col].clone();
        for row in col + 1..n {
            let f = a[row][col] / pivot[col];
            for (x, p) in a[row][col..].iter_mut().zip(&pivot[col..]) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = vec![0.; n];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    Some(x)
}
