//! Stage 3: Levenberg–Marquardt on the calibration itself, inside one
//! structure.
//!
//! Which pose sees which reflector is held fixed, so every calibrated row
//! is a smooth function of the continuous parameters (the walls, the
//! route, where each reflector hangs along its wall, the actual σ's) for
//! as long as the sightings stay the same. The random steps of stage 2
//! cannot follow a narrow valley of twenty rows; Gauss–Newton on the
//! rows' log-ratios, with finite-difference derivatives, can.

use springs_scenes::apartment::{simulate, ApartmentConfig, DEFAULT_SEED};
use springs_scenes::chapter::{apartment_numbers, ChapterNumber};
use springs_scenes::outliers::{FalseClosure, KernelScope};

use nalgebra::{DMatrix, DVector};

use crate::claims::w15_1_failures;
use crate::noise::structural;
use crate::params::{params, Kind, Param};
use crate::save;

/// The sightings as (pose, landmark) pairs: what the fit must not change.
fn incidence(c: &ApartmentConfig) -> Option<Vec<(usize, usize)>> {
    let sim = simulate(c, DEFAULT_SEED).ok()?;
    Some(sim.sightings.iter().map(|s| (s.pose, s.landmark)).collect())
}

/// What a run fits, read once from the environment.
struct Options {
    /// `CALIBRATE_ROWS=a,b`: only the rows whose names start so.
    rows: Option<Vec<String>>,
    /// `CALIBRATE_BAND`: a row inside ±band of the chapter's costs nothing
    /// (default 0.02, inside the 3 % every row must meet).
    band: f64,
    /// `CALIBRATE_FIT=noise`: the actual σ's alone.
    noise_only: bool,
    /// `CALIBRATE_CLAIMS=0` lets a step break w15.1's claims (to see what
    /// the rows alone allow).
    claims: bool,
}

impl Options {
    fn from_env() -> Self {
        let var = |name| std::env::var(name).ok();
        Options {
            rows: var("CALIBRATE_ROWS")
                .map(|only| only.split(',').map(|w| w.trim().to_string()).collect()),
            band: var("CALIBRATE_BAND")
                .and_then(|v| v.parse().ok())
                .unwrap_or(0.02),
            noise_only: var("CALIBRATE_FIT").is_some_and(|v| v == "noise"),
            claims: var("CALIBRATE_CLAIMS").is_none_or(|v| v != "0"),
        }
    }

    /// A row the fit pulls on: calibrated, not structural, not one the
    /// chapter contradicts (or one `rows` names).
    fn fits(&self, n: &ChapterNumber) -> bool {
        if let Some(only) = &self.rows {
            return only.iter().any(|w| n.name.starts_with(w.as_str()));
        }
        !(n.exact
            || n.note.is_some()
            || structural(n)
            || n.name == "LM steps"
            || n.name.contains("pose 0"))
    }

    /// Each fitted row's log-ratio past the band (0 inside it), or `None`
    /// when the solve fails or LM does not take the chapter's 7 steps.
    fn residuals(&self, c: &ApartmentConfig) -> Option<(Vec<f64>, Vec<String>)> {
        let rows = apartment_numbers(
            c,
            DEFAULT_SEED,
            &FalseClosure::default(),
            KernelScope::LoopClosures,
        )
        .ok()?;
        let steps = rows.iter().find(|n| n.name == "LM steps")?;
        if steps.ours != steps.chapter {
            return None;
        }
        let t = self.band.ln_1p();
        let mut r = Vec::new();
        let mut names = Vec::new();
        for n in rows.iter().filter(|n| self.fits(n)) {
            let l = n.ratio().filter(|r| *r > 0.0)?.ln();
            r.push(l.signum() * (l.abs() - t).max(0.0));
            names.push(n.name.clone());
        }
        Some((r, names))
    }

    /// The parameters the rows depend on smoothly: not the ones that only
    /// say what is visible (reach, range, field of view, side, aperture).
    fn params(&self) -> Vec<Param> {
        params()
            .into_iter()
            .filter(|p| match p.kind {
                Kind::Geometry | Kind::Place => {
                    !self.noise_only && !matches!(p.name.as_str(), "max_range" | "half_fov")
                }
                Kind::Noise => true,
                Kind::Reach | Kind::Side | Kind::Aperture => false,
            })
            .collect()
    }
}

fn cost(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// `c` moved by `u` (each parameter in units of its step).
fn moved(c: &ApartmentConfig, ps: &[Param], u: &DVector<f64>) -> ApartmentConfig {
    let mut next = c.clone();
    for (p, du) in ps.iter().zip(u.iter()) {
        let v = (p.get)(&next) + du * p.step;
        (p.set)(&mut next, v);
    }
    next
}

/// Stage 3 from `start`: up to `iterations` LM steps over the smooth
/// parameters, keeping every sighting and w15.1's claims.
pub fn fit_stage(start: ApartmentConfig, iterations: usize) -> ApartmentConfig {
    let options = Options::from_env();
    let residuals = |c: &ApartmentConfig| options.residuals(c);
    let ps = options.params();
    let Some(signature) = incidence(&start) else {
        println!("stage 3: the start does not simulate");
        return start;
    };
    let same = |c: &ApartmentConfig| incidence(c).as_ref() == Some(&signature);
    let Some((mut r, names)) = residuals(&start) else {
        println!("stage 3: the start does not take 7 LM steps");
        return start;
    };
    let claims = w15_1_failures(&start, &FalseClosure::default());
    let base = ApartmentConfig::default();
    let mut best = start;
    let mut lambda = 1e-2;
    println!(
        "stage 3 (fit): {} parameters, {} rows, cost {:.6}, claims failing {claims}",
        ps.len(),
        r.len(),
        cost(&r)
    );
    let h = 0.02;
    for it in 1..=iterations {
        // Forward differences, backward where the forward step changes a
        // sighting; a parameter that cannot move either way sits out.
        let mut jac = DMatrix::zeros(r.len(), ps.len());
        for i in 0..ps.len() {
            for s in [h, -h] {
                let mut u = DVector::zeros(ps.len());
                u[i] = s;
                let c = moved(&best, &ps, &u);
                if !same(&c) {
                    continue;
                }
                if let Some((ri, _)) = residuals(&c) {
                    for (k, (a, b)) in ri.iter().zip(&r).enumerate() {
                        jac[(k, i)] = (a - b) / s;
                    }
                    break;
                }
            }
        }
        if it == 1 {
            // Which parameters the rows answer to (0: every step of it,
            // either way, changes a sighting), and how far each can go
            // alone, either way, keeping every sighting.
            for (i, p) in ps.iter().enumerate() {
                let room = |sign: f64| {
                    let mut ok = 0.0;
                    for s in [0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0] {
                        let mut u = DVector::zeros(ps.len());
                        u[i] = sign * s;
                        if !same(&moved(&best, &ps, &u)) {
                            break;
                        }
                        ok = s;
                    }
                    ok * p.step
                };
                println!(
                    "    ‖∂r/∂{}‖ {:.4}, free −{:.4} +{:.4}",
                    p.name,
                    jac.column(i).norm(),
                    room(-1.0),
                    room(1.0)
                );
            }
        }
        let rv = DVector::from_column_slice(&r);
        let g = jac.transpose() * &rv;
        let h_mat = jac.transpose() * &jac;
        let mut improved = false;
        for _ in 0..12 {
            let mut a = h_mat.clone();
            for i in 0..ps.len() {
                a[(i, i)] += lambda * (h_mat[(i, i)] + 1e-6);
            }
            let Some(delta) = a.cholesky().map(|ch| ch.solve(&(-&g))) else {
                lambda *= 10.0;
                continue;
            };
            let c = moved(&best, &ps, &delta);
            let allowed = ps.iter().all(|p| p.allows((p.get)(&c), &base));
            let candidate = (allowed && same(&c))
                .then(|| residuals(&c))
                .flatten()
                .filter(|(rc, _)| cost(rc) < cost(&r));
            match candidate {
                Some((rc, _))
                    if !options.claims
                        || w15_1_failures(&c, &FalseClosure::default()) <= claims =>
                {
                    best = c;
                    r = rc;
                    lambda = (lambda / 3.0).max(1e-6);
                    improved = true;
                    break;
                }
                _ => lambda *= 4.0,
            }
        }
        let outside = r.iter().filter(|x| x.abs() > 0.0).count();
        println!(
            "  {it:>3}: cost {:.6}, {outside} rows outside ±{:.0} %, λ {lambda:.1e}",
            cost(&r),
            100.0 * options.band
        );
        save(&best);
        if !improved || cost(&r) == 0.0 {
            break;
        }
    }
    for (n, x) in names.iter().zip(&r) {
        if *x != 0.0 {
            println!("    {n:<60} {:+.4}", x);
        }
    }
    best
}
