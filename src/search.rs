//! The fastest feasible whole multiple of `dt` (memo Steps 11 and 27).
//!
//! This is the memo's binary search, trial for trial: the same sequence of
//! `T = (k + k_trial)*dt`, the same 30-trial limit and the same 2^30 limit.
//! It is shared by the plain generator and Posicast; the feasibility test is a
//! closure, and nothing here builds a table.

use crate::{Error, Family};

/// Searches for the smallest `T = n*dt` for which `feasible(T)` holds.
///
/// `feasible` returns `Ok(true)` for a feasible `T`, `Ok(false)` for an
/// infeasible one (`jmFailed`), and `Err` for anything else, which ends the
/// search with that error. More than 30 trials give the family's
/// `…BigKtotalError`; doubling `k_trial` to 2^30 gives `…KbigFailure`.
///
/// ```
/// use jm::{search::fastest, Family};
/// // Feasible from T = 0.7 on, dt = 0.1.
/// let t = fastest(0.1, Family::Calc, |t| Ok(t >= 0.7 - 1e-9)).unwrap();
/// assert!((t - 0.7).abs() < 1e-12);
/// ```
pub fn fastest(
    dt: f64,
    family: Family,
    mut feasible: impl FnMut(f64) -> Result<bool, Error>,
) -> Result<f64, Error> {
    let mut k_trial: i64 = 1;
    let mut k_first = true;
    let mut k_total = 0;
    let mut k: i64 = 0;
    let mut t_save = f64::NAN;
    while k_trial > 0 {
        let t = (k + k_trial) as f64 * dt;
        let ok = feasible(t)?;
        k_total += 1;
        if k_total > 30 {
            return Err(family.big_k_total());
        }
        if !ok {
            if k_first {
                k_trial *= 2; // first pass: keep doubling until a success
                if k_trial >= 1 << 30 {
                    return Err(family.k_big());
                }
            } else {
                k += k_trial;
                k_trial /= 2;
            }
        } else {
            t_save = t;
            if k_first {
                k += k_trial / 2; // first pass: set up the binary search
                k_trial /= 4;
                k_first = false;
            } else {
                k_trial /= 2;
            }
        }
    }
    // The loop only ends after a success, so t_save is set.
    Ok(t_save)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The trial sequence for an optimum of n steps, computed by hand from the
    /// memo's listing: doubling 1, 2, 4, 8 (8 >= 7 succeeds), then k = 4,
    /// k_trial = 2: T = 6 fails, k = 6, k_trial = 1: T = 7 succeeds, stop.
    #[test]
    fn trial_sequence_matches_the_memo() {
        let mut seen = Vec::new();
        let t = fastest(1.0, Family::Calc, |t| {
            seen.push(t);
            Ok(t >= 7.0)
        })
        .unwrap();
        assert_eq!(t, 7.0);
        assert_eq!(seen, vec![1., 2., 4., 8., 6., 7.]);
    }

    #[test]
    fn finds_every_optimum_up_to_a_thousand() {
        for n in 1..=1000 {
            let t = fastest(1.0, Family::Calc, |t| Ok(t >= n as f64)).unwrap();
            assert_eq!(t, n as f64, "n = {n}");
        }
    }

    #[test]
    fn limits_give_the_family_codes() {
        // 2^15 steps take 16 doublings and 15 halvings: 31 trials, over the limit.
        let big = (1u64 << 15) as f64 + 1.0;
        assert_eq!(
            fastest(1.0, Family::Calc, |t| Ok(t >= big)),
            Err(Error::CBigKtotalError)
        );
        assert_eq!(
            fastest(1.0, Family::Posicast, |t| Ok(t >= big)),
            Err(Error::PBigKtotalError)
        );
        // Never feasible: the doubling reaches 2^30 after 30 trials.
        assert_eq!(
            fastest(1.0, Family::Calc, |_| Ok(false)),
            Err(Error::CKbigFailure)
        );
        assert_eq!(
            fastest(1.0, Family::Posicast, |_| Ok(false)),
            Err(Error::PKbigFailure)
        );
        // Any other error ends the search at once.
        assert_eq!(
            fastest(1.0, Family::Calc, |_| Err(Error::CImpossError)),
            Err(Error::CImpossError)
        );
    }
}
