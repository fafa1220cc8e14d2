//! Minimal-energy and weighted planning (33)-(40): the paper's §V-C figures, the generated
//! J against numerical quadrature, and the energy and weighted optima against a dense scan,
//! on random missions (moving starts included).

mod common;
#[path = "common/missions.rs"]
mod missions;
use common::{dense_violation, is_expected_refusal, Rng};
use missions::random_mission;
use planner::{
    evaluate_at, plan, plan_min_time, unconstrained_energy_optimum, Degrees, EnergyIndex, Mission,
    Objective, Plan, ThrustConstraints,
};

/// J = int_0^tf sum_i T_i(t)^2 dt (34) by composite 8-point Gauss-Legendre (planner-gen's rule
/// on [0, 1]) over `n` pieces (exact for the degree-10 integrand up to rounding), from the
/// thrusts (23) of the flat outputs' derivatives.
fn quadrature(p: &Plan, n: usize) -> f64 {
    let gl = planner_gen::quadrature::gauss_legendre(8);
    let h = p.tf / n as f64;
    let f = |t: f64| p.thrust(t).iter().map(|x| x * x).sum::<f64>();
    let mut acc = 0.0;
    for k in 0..n {
        let start = k as f64 * h;
        for &(x, w) in &gl {
            acc += w * f(start + h * x);
        }
    }
    acc * h
}

#[test]
fn section_v_c_unconstrained_optimum() {
    let m = Mission::table_i(Degrees::D5_9);
    let o = unconstrained_energy_optimum(&m).unwrap();
    assert!((o.tf - 5.9637).abs() < 1e-4, "{}", o.tf);
    assert!((o.energy - 10.2393).abs() < 1e-4, "{}", o.energy);
    // Faster than the minimal time: a rotor exceeds its bound, and the message says which.
    let v = o.violation.expect("infeasible");
    assert!(v.excess > 0.0);
    let text = o.to_string();
    assert!(
        text.contains("rotor") && text.contains("exceeded"),
        "{text}"
    );
}

#[test]
fn section_v_c_energy_at_the_papers_7_39() {
    let j = EnergyIndex::new(&Mission::table_i(Degrees::D5_9)).unwrap();
    assert!((j.at(7.39) - 11.3833).abs() < 1e-4, "{}", j.at(7.39));
}

#[test]
fn section_v_c_constrained_minimal_energy_is_the_minimal_time() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.margin = 0.2;
    let t = plan_min_time(&m).unwrap();
    m.objective = Objective::Energy;
    let e = plan(&m).unwrap();
    assert!((e.tf - 7.7872).abs() < 1e-4, "{}", e.tf);
    assert!((e.tf - t.tf).abs() < 1e-12 * t.tf);
    let j = EnergyIndex::new(&m).unwrap();
    assert_eq!(e.energy, j.at(e.tf));
}

#[test]
fn generated_energy_equals_quadrature() {
    let mut r = Rng(0x1234_5678_9abc_def1);
    let mut worst: f64 = 0.0;
    let mut moving = 0;
    for k in 0..1200 {
        let m = random_mission(&mut r, k);
        moving += (m.start.x[1] != 0.0) as usize;
        let tf = r.range(0.5, 40.0);
        let p = evaluate_at(&m, tf);
        let p = match p {
            Ok(p) => p,
            Err(e) => {
                assert!(is_expected_refusal(&e), "mission {k}: {e}");
                continue;
            }
        };
        let j = EnergyIndex::new(&m).unwrap().at(p.tf);
        // The plan's J (quadrature of its thrusts) is the generated primitive's to rounding.
        assert!(
            (p.energy - j).abs() <= 1e-12 * j,
            "mission {k}: plan J {} generated J {j}",
            p.energy
        );
        let quad = quadrature(&p, 16);
        let rel = (j - quad).abs() / quad;
        worst = worst.max(rel);
        assert!(rel < 1e-10, "mission {k} tf {tf}: J {j} quadrature {quad}");
    }
    eprintln!("worst relative J error {worst:e}, {moving} moving starts");
    assert!(moving > 500);
}

/// Objective of (39)/(40) at `tf`.
fn objective(j: &EnergyIndex, alpha: f64, tf: f64) -> f64 {
    alpha * tf + (1.0 - alpha) * j.at(tf)
}

fn feasible(m: &Mission, c: &ThrustConstraints, tf: f64) -> bool {
    let e = c.extrema_at(tf);
    (0..4).all(|i| {
        let (lo, hi) = m.limits.thrust_bounds(i);
        e[i].min >= lo && e[i].max <= hi
    })
}

#[test]
fn energy_and_weighted_optima_equal_a_dense_scan() {
    let mut r = Rng(0x0bad_cafe_f00d_d00d);
    let (mut planned, mut interior, mut weighted) = (0, 0, 0);
    for k in 0..1000 {
        let mut m = random_mission(&mut r, k);
        m.horizon = r.range(10.0, 60.0);
        let alpha = if k % 3 == 0 { 0.0 } else { r.range(0.0, 1.0) };
        m.objective = if alpha == 0.0 {
            Objective::Energy
        } else {
            weighted += 1;
            Objective::Weighted(alpha)
        };
        let p = match plan(&m) {
            Ok(p) => p,
            Err(e) => {
                assert!(is_expected_refusal(&e), "mission {k}: {e}");
                continue;
            }
        };
        planned += 1;
        let v = dense_violation(&p, 3000);
        assert!(v <= 1e-10, "mission {k}: violated by {v:e} at {}", p.tf);
        let j = EnergyIndex::new(&m).unwrap();
        assert_eq!(p.energy, j.at(p.tf));
        let c = ThrustConstraints::new(&m).unwrap();
        let fp = objective(&j, alpha, p.tf);
        // Dense scan of t_f in (0, horizon], log-spaced, refined around its best point.
        let n = 3000;
        let t0 = 0.05f64;
        let ratio = (m.horizon / t0).powf(1.0 / n as f64);
        let mut best = (f64::INFINITY, 0.0);
        let mut t = t0;
        for _ in 0..=n {
            if feasible(&m, &c, t) {
                let f = objective(&j, alpha, t);
                if f < best.0 {
                    best = (f, t);
                }
            }
            t = (t * ratio).min(m.horizon);
        }
        assert!(
            best.0.is_finite(),
            "mission {k}: the scan found nothing feasible"
        );
        // Never worse than a scanned feasible point.
        assert!(
            fp <= best.0 + 1e-10 * best.0.abs(),
            "mission {k}: planned {fp} at {} > scanned {} at {}",
            p.tf,
            best.0,
            best.1
        );
        // And the scan, refined twice around its best point, reaches it.
        let (mut a, mut b) = (best.1 / ratio, (best.1 * ratio).min(m.horizon));
        for _ in 0..2 {
            let step = (b - a) / 1000.0;
            for i in 0..=1000 {
                let t = a + step * i as f64;
                if feasible(&m, &c, t) {
                    let f = objective(&j, alpha, t);
                    if f < best.0 {
                        best = (f, t);
                    }
                }
            }
            a = (best.1 - step).max(0.05);
            b = (best.1 + step).min(m.horizon);
        }
        assert!(
            best.0 - fp <= 1e-6 * fp.abs(),
            "mission {k}: planned {fp} at {}, refined scan {} at {}",
            p.tf,
            best.0,
            best.1
        );
        let tmin = plan_min_time(&m).unwrap().tf;
        if p.tf > tmin * (1.0 + 1e-9) {
            interior += 1;
        }
    }
    eprintln!("planned {planned} ({weighted} weighted), {interior} slower than the minimal time");
    assert!(planned >= 700 && interior >= 40, "{planned} {interior}");
}
