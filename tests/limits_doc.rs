//! docs/limits.md stays true: its table is what `examples/jerk_vs_ruckig`
//! prints (one module computes both), and each claim its prose makes about
//! the numbers holds. The numbers a claim quotes are computed here and
//! must appear in the page as written (whitespace aside), so a change in
//! the results that the prose does not follow fails here.

#[path = "../examples/jerk_vs_ruckig/compare.rs"]
mod compare;

use compare::{Row, A_MAX, DT, J_MAX, MODES, PROFILES, RUCKIG, V_MAX};
use jm::search::SearchRule;
use jm::{Generator, Profile};
use std::f64::consts::PI;
use std::sync::OnceLock;

fn rows() -> &'static [Row] {
    static ROWS: OnceLock<Vec<Row>> = OnceLock::new();
    ROWS.get_or_init(compare::rows)
}

/// The page, its lines joined by single spaces (prose wraps anywhere).
fn page() -> &'static str {
    static PAGE: OnceLock<String> = OnceLock::new();
    PAGE.get_or_init(|| {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/limits.md"))
            .unwrap();
        text.split_whitespace().collect::<Vec<_>>().join(" ")
    })
}

/// The page states `claim` (whitespace aside).
fn states(claim: &str) {
    let claim = claim.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        page().contains(&claim),
        "docs/limits.md does not say: {claim}"
    );
}

/// `x` to two significant digits, as the prose writes a factor (4.0, 38, 760).
fn sig2(x: f64) -> String {
    let digits = x.abs().log10().floor() as i32;
    if digits >= 1 {
        let unit = 10f64.powi(digits - 1);
        format!("{}", (x / unit).round() * unit)
    } else {
        format!("{:.*}", (1 - digits) as usize, x)
    }
}

/// The rows of one generator, in the table's order of moves.
fn of(generator: &str) -> Vec<&'static Row> {
    rows().iter().filter(|r| r.generator == generator).collect()
}

/// The row of `generator` for move `case`.
fn row(generator: &str, case: &str) -> &'static Row {
    rows()
        .iter()
        .find(|r| r.generator == generator && r.case == case)
        .unwrap()
}

/// The jerk factor J_p and mean acceleration a_m of one of `PROFILES`.
fn factors(profile: Profile) -> (f64, f64) {
    (profile.jerk_factor(), profile.mean_accel(A_MAX, 0.))
}

#[test]
fn the_page_shows_the_examples_table() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/limits.md")).unwrap();
    let table = compare::table(rows());
    assert!(
        text.contains(&format!("\n\n{table}\n")),
        "docs/limits.md's table is not the example's; it prints:\n{table}"
    );
    states("cargo run --release --example jerk_vs_ruckig");
}

/// The page's setup is the module's.
#[test]
fn the_setup_is_the_computations() {
    states(&format!(
        "v_max = {V_MAX}, a_max = {A_MAX} and j_max = {J_MAX}, at dt = {DT} s"
    ));
    states(&format!(
        "periods {} s and {} s, both with ζ = {}",
        MODES[0].0, MODES[1].0, MODES[0].1
    ));
    assert_eq!(MODES[0].1, MODES[1].1);
    // The J_p the page lists are the profiles'.
    for (formula, p) in [
        ("2π", Profile::TylerB),
        ("√3π²/2", Profile::SvH3),
        ("2√3π", Profile::SvH4),
    ] {
        states(&format!("`{formula}` = {:.3}", p.jerk_factor()));
    }
    for (p, v) in [
        (Profile::TylerB, 2. * PI),
        (Profile::TylerC, 2. * PI),
        (Profile::SvH3, 3f64.sqrt() * PI * PI / 2.),
        (Profile::SvH4, 2. * 3f64.sqrt() * PI),
    ] {
        assert!((p.jerk_factor() - v).abs() < 1e-12, "{p:?}");
    }
}

/// ruckig is faster on every move; on the steps, by the page's ranges.
#[test]
fn ruckig_is_faster_on_every_move() {
    assert!(rows()
        .iter()
        .filter(|r| r.generator != RUCKIG)
        .all(|r| r.vs_ruckig > 1.));
    let ranges: Vec<String> = PROFILES
        .iter()
        .map(|(name, _)| {
            let steps: Vec<f64> = of(name)
                .iter()
                .filter(|r| r.step)
                .map(|r| (r.vs_ruckig - 1.) * 100.)
                .collect();
            let lo = steps.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = steps.iter().copied().fold(0., f64::max);
            format!("{lo:.1}% to {hi:.1}% ({})", &name[3..])
        })
        .collect();
    states(&format!(
        "On the steps jm takes {}, {} and {} longer",
        ranges[0], ranges[1], ranges[2]
    ));
}

/// Where the jerk alone binds both (steps of 0.1 and 1), the ratio is
/// `(2 J_p)^(1/3)/2`, to the rounding of each time up to a multiple of dt.
#[test]
fn jerk_bound_steps_take_the_closed_form_ratio() {
    let mut quoted = Vec::new();
    for (name, profile) in PROFILES {
        let (jp, _) = factors(profile);
        let ratio = (2. * jp).cbrt() / 2.;
        quoted.push(format!("{ratio:.3}"));
        for (case, dp) in [("step 0.1", 0.1), ("step 1", 1.)] {
            // jm: 2 (J_p dp / j_max)^(1/3), up to the next multiple of dt.
            let t_jm = 2. * (jp * dp / J_MAX).cbrt();
            let r = row(name, case);
            assert_eq!(
                (r.duration / DT).round(),
                (t_jm / DT).ceil(),
                "{name} {case}"
            );
            // ruckig: four phases of jerk ±j_max, 4 (dp / (2 j_max))^(1/3),
            // reaching neither a_max nor v_max.
            let tau = (dp / (2. * J_MAX)).cbrt();
            assert!(J_MAX * tau < A_MAX && J_MAX * tau * tau < V_MAX);
            let t_r = row(RUCKIG, case).duration;
            assert!(
                t_r >= 4. * tau - 1e-9 && t_r < 4. * tau + DT,
                "{case} {t_r}"
            );
            let (lo, hi) = (t_jm / (4. * tau + DT), (t_jm + DT) / (4. * tau));
            assert!(lo <= r.vs_ruckig && r.vs_ruckig <= hi, "{name} {case}");
            assert!(lo <= ratio && ratio <= hi);
        }
    }
    states(&format!(
        "{}, {} and {} for TylerB, SvH3 and SvH4",
        quoted[0], quoted[1], quoted[2]
    ));
}

/// On the steps that reach v_max, jm's extra time is the same number of
/// seconds whatever the length: `v_max/a_m - (v_max/a_max + a_max/j_max)`,
/// the difference of the time each loses ramping to v_max and back.
#[test]
fn long_steps_lose_a_fixed_time() {
    let mut quoted = Vec::new();
    for (name, profile) in PROFILES {
        let (_, am) = factors(profile);
        let extra = V_MAX / am - (V_MAX / A_MAX + A_MAX / J_MAX);
        quoted.push(format!("{extra:.2} s"));
        for case in ["step 10", "step 30"] {
            let got = row(name, case).duration - row(RUCKIG, case).duration;
            assert!(
                (got - extra).abs() <= 2. * DT,
                "{name} {case}: {got} against {extra}"
            );
        }
    }
    states(&format!(
        "{}, {} and {} for TylerB, SvH3 and SvH4",
        quoted[0], quoted[1], quoted[2]
    ));
    let long = |name: &str| format!("{:.1}%", (row(name, "step 30").vs_ruckig - 1.) * 100.);
    states(&format!(
        "on the 30-unit step only {}, {} and {}",
        long("jm TylerB"),
        long("jm SvH3"),
        long("jm SvH4")
    ));
}

/// Each command keeps j_max. ruckig reaches it on every move; jm on every
/// move but the steps that reach v_max, whose regions a_m bounds, and
/// whose jerk is `a_m² J_p / v_max` there (to the stretch to a whole
/// multiple of dt).
#[test]
fn peak_jerks() {
    for r in rows() {
        assert!(r.peak_jerk <= J_MAX * (1. + 1e-12), "{r:?}");
    }
    for r in of(RUCKIG) {
        assert!(r.peak_jerk >= J_MAX * (1. - 1e-9), "{r:?}");
    }
    let mut quoted = Vec::new();
    for (name, profile) in PROFILES {
        let (jp, am) = factors(profile);
        let below = am * am * jp / V_MAX;
        quoted.push(format!("{below:.4}"));
        for r in of(name) {
            if r.case == "step 10" || r.case == "step 30" {
                assert!((r.peak_jerk - below).abs() < 1e-3 * below, "{r:?}");
                assert!(below < J_MAX * 0.95);
            } else {
                assert!(r.peak_jerk >= J_MAX * (1. - 1e-12), "{r:?}");
            }
        }
    }
    states(&format!(
        "{}, {} and {} for TylerB, SvH3 and SvH4",
        quoted[0], quoted[1], quoted[2]
    ));
}

/// On the shorter period every jm profile leaves less than ruckig on every
/// move, the smoother the less, by at least the page's factors.
#[test]
fn on_the_short_period_every_profile_leaves_less() {
    let n = of(RUCKIG).len();
    let mut least = [f64::INFINITY; 3];
    for m in 0..n {
        let ruckig = of(RUCKIG)[m].residual[1];
        let jm: Vec<f64> = PROFILES
            .iter()
            .map(|(name, _)| of(name)[m].residual[1])
            .collect();
        assert!(
            jm[2] < jm[1] && jm[1] < jm[0] && jm[0] < ruckig,
            "{}",
            of(RUCKIG)[m].case
        );
        for (l, x) in least.iter_mut().zip(&jm) {
            *l = l.min(ruckig / x);
        }
    }
    states(&format!(
        "at least {}× (TylerB), {}× (SvH3) and {}× (SvH4) less than ruckig",
        sig2(least[0]),
        sig2(least[1]),
        sig2(least[2])
    ));
}

/// On the 1 s period SvH4 leaves less than ruckig on every move, by the
/// page's range of factors; TylerB leaves more on the page's steps.
#[test]
fn on_the_long_period_svh4_leaves_less_and_tylerb_not_always() {
    let ratios: Vec<f64> = of(RUCKIG)
        .iter()
        .zip(of("jm SvH4"))
        .map(|(r, s)| r.residual[0] / s.residual[0])
        .collect();
    assert!(ratios.iter().all(|&x| x > 1.), "{ratios:?}");
    let lo = ratios.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ratios.iter().copied().fold(0., f64::max);
    states(&format!(
        "SvH4 leaves less than ruckig on every move, by {}× to {}×",
        sig2(lo),
        sig2(hi)
    ));
    let more: Vec<&str> = of(RUCKIG)
        .iter()
        .zip(of("jm TylerB"))
        .filter(|(r, b)| b.residual[0] > r.residual[0])
        .map(|(r, _)| r.case)
        .collect();
    assert_eq!(more, ["step 3", "step 10", "step 30"]);
    for case in ["step 10", "step 30"] {
        let more = row("jm TylerB", case).residual[0] / row(RUCKIG, case).residual[0];
        assert!(more < 1.03, "{case}: {more}");
    }
    states("by 2% on the steps of 10 and 30");
    let step3 = row("jm TylerB", "step 3").residual[0] / row(RUCKIG, "step 3").residual[0];
    states(&format!("by {}× on the step of 3", sig2(step3)));
}

/// The table's fit at dt is not what the residuals measure: sampling each
/// command from its exact motion four times finer changes none by more
/// than 0.1%.
#[test]
fn the_residuals_are_the_commands_not_the_fit() {
    let fine = compare::rows_sampled(4);
    for (a, b) in rows().iter().zip(&fine) {
        assert_eq!(
            (a.case, a.generator, a.duration),
            (b.case, b.generator, b.duration)
        );
        for (x, y) in a.residual.iter().zip(&b.residual) {
            assert!(
                (x - y).abs() <= 1e-3 * x,
                "{} {}: {x} against {y}",
                a.case,
                a.generator
            );
        }
    }
    states("changes no residual by more than 0.1%");
}

/// The move between velocities is not rest to rest: the memo's search
/// finds its time, which is the shortest feasible multiple of dt here.
#[test]
fn the_velocity_move_is_the_searchs_shortest() {
    let c = compare::cases()
        .into_iter()
        .find(|c| c.name.contains(" v "))
        .unwrap();
    for (name, profile) in PROFILES {
        let g = Generator::new(profile, DT).axes(c.axes.clone());
        let t = g.fastest_time().unwrap();
        let shortest = g
            .clone()
            .search_rule(SearchRule::Shortest)
            .fastest_time()
            .unwrap();
        assert_eq!(t, shortest, "{name}");
        assert!(g.trial(t).unwrap() && !g.trial(t - DT).unwrap(), "{name}");
        assert_eq!(t, row(name, c.name).duration);
    }
}

/// The move between velocities and the 3-DoF move, as the page quotes
/// them: the first's extra time per profile, the second's time its
/// 10-unit axis's (every generator stretches the shorter axes).
#[test]
fn the_other_moves() {
    let name = compare::cases()[5].name;
    assert!(name.contains(" v "));
    let extra: Vec<String> = PROFILES
        .iter()
        .map(|(p, _)| format!("{:.1}%", (row(p, name).vs_ruckig - 1.) * 100.))
        .collect();
    states(&format!(
        "on the move between velocities {}, {} and {}",
        extra[0], extra[1], extra[2]
    ));
    let three = compare::cases()[6].name;
    assert!(three.starts_with("3-DoF 10,"));
    for g in [RUCKIG, "jm TylerB", "jm SvH3", "jm SvH4"] {
        assert_eq!(row(g, three).duration, row(g, "step 10").duration, "{g}");
    }
}

/// The page's account of the 1 s mode: the slowest axes' regions last
/// the page's range of seconds; SvH4's smallest margins are on the page's
/// moves; jm's 3-DoF residual is its 1-unit axis's; ruckig's step of 3
/// leaves 20× less than any other of its moves.
#[test]
fn the_long_period_in_detail() {
    let (mut lo, mut hi) = (f64::INFINITY, 0f64);
    for (_, profile) in PROFILES {
        for c in compare::cases() {
            let h = Generator::new(profile, DT)
                .axes(c.axes.clone())
                .fastest()
                .unwrap()
                .header();
            for t in [h.t1, h.t3] {
                lo = lo.min(t);
                hi = hi.max(t);
            }
        }
    }
    states(&format!(
        "the slowest axes' regions last {lo:.1} to {hi:.1} s"
    ));
    let small: Vec<&str> = of(RUCKIG)
        .iter()
        .zip(of("jm SvH4"))
        .filter(|(r, s)| r.residual[0] / s.residual[0] < 2.)
        .map(|(r, _)| r.case)
        .collect();
    assert_eq!(small, ["step 0.1", "step 3", "3-DoF 10, -1, 3"]);
    let worst = small
        .iter()
        .map(|c| row(RUCKIG, c).residual[0] / row("jm SvH4", c).residual[0])
        .fold(0., f64::max);
    states(&format!(
        "only by 1.2× to {}× on the step of 0.1, the step of 3 and the 3-DoF move",
        sig2(worst)
    ));
    let c = &compare::cases()[6];
    let plant = jm::sim::Plant::from_period(MODES[0].0, MODES[0].1).unwrap();
    for (name, profile) in PROFILES {
        let t = Generator::new(profile, DT)
            .axes(c.axes.clone())
            .fastest()
            .unwrap();
        let r: Vec<f64> = (0..3)
            .map(|i| {
                jm::sim::Response::of(&t, i, plant)
                    .unwrap()
                    .amplitude_at_end()
            })
            .collect();
        assert!(r[1] > r[0] && r[1] > r[2], "{name} {r:?}");
        assert_eq!(c.axes[1].pf - c.axes[1].p0, -1.);
        assert_eq!(r[1], row(name, c.name).residual[0]);
    }
    let step3 = row(RUCKIG, "step 3").residual[0];
    assert!(of(RUCKIG)
        .iter()
        .filter(|r| r.case != "step 3")
        .all(|r| r.residual[0] > 20. * step3));
    states("ruckig's step of 3 leaves 20× less than any other of its moves");
}
