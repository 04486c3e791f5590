//! The measurements behind w15.1's robustness setup (`springs_scenes::outliers`
//! says what they decided): Geman–McClure(1)'s RMSE for each choice of
//! guarded factors and each start, lie by lie; then, in the chosen setup,
//! every back end from dead reckoning and from the bad start against its
//! clean map, and exercise 5's answers.
//!
//! ```text
//! cargo run --release -p springs-scenes --example robustness
//! ```

use springs_scenes::apartment::{apartment, initial_estimate, Start, DEFAULT_SEED};
use springs_scenes::chapter::smooth;
use springs_scenes::outliers::{inject_false_closure, FalseClosure};
use springs_scenes::robustness::exercise_5;
use springs_scenes::scene::{FactorKind, Scene};
use springs_solver::optimizer::{graduated_non_convexity, GncConfig};
use springs_solver::Kernel;

const LIES: [f64; 7] = [0.0, 0.5, 1.0, 1.5, 1.6, 3.0, 5.0];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let base = apartment(DEFAULT_SEED);
    let l2_clean = base.trajectory_rmse(&smooth(&base, &base.initial)?.values)?;
    println!("clean least squares: {l2_clean:.3} m");
    println!();
    println!("Geman–McClure(1) RMSE (m) by guarded factors and start; lies {LIES:?} m");
    use FactorKind::*;
    let scopes: [(&str, &[FactorKind]); 3] = [
        ("loop closures", &[LoopClosure, FalseLoopClosure]),
        (
            "closures + sightings",
            &[LoopClosure, FalseLoopClosure, Sighting],
        ),
        (
            "every factor",
            &[
                Prior,
                Odometry,
                LoopClosure,
                FalseLoopClosure,
                Sighting,
                Other,
            ],
        ),
    ];
    let starts = [
        ("dead reckoning", Start::DeadReckoning),
        (
            "turns +25 %",
            Start::BadOdometry {
                extra_turn_bias: 0.25,
            },
        ),
        (
            "turns +75 %",
            Start::BadOdometry {
                extra_turn_bias: 0.75,
            },
        ),
        ("relocalized", Start::Relocalized),
    ];
    let gm = Kernel::geman_mcclure(1.0)?;
    for (scope, kinds) in scopes {
        for (name, start) in starts {
            let mut row = format!("{scope:<22} {name:<16}");
            for lie in LIES {
                let s = lied(&base, lie, gm, kinds)?;
                let y = smooth(&s, &initial_estimate(&s, start)?)?.values;
                row += &format!(" {:>6.3}", s.trajectory_rmse(&y)?);
            }
            println!("{row}");
        }
    }

    println!();
    println!("every factor guarded; RMSE (m) from dead reckoning / from the relocalized start; clean = no false closure");
    let every = scopes[2].1;
    let kernels = [
        ("L2", Kernel::L2),
        ("Huber(1)", Kernel::huber(1.0)?),
        ("Cauchy(1)", Kernel::cauchy(1.0)?),
        ("GM(1)", gm),
        ("DCS(1)", Kernel::dcs(1.0)?),
    ];
    for (name, kernel) in kernels {
        let mut clean = base.clone();
        clean.set_kernel(kernel);
        let c = clean.trajectory_rmse(&smooth(&clean, &clean.initial)?.values)?;
        let mut row = format!("{name:<10} clean {c:.3} |");
        for lie in LIES {
            let s = lied(&base, lie, kernel, every)?;
            let a = s.trajectory_rmse(&smooth(&s, &s.initial)?.values)?;
            let b =
                s.trajectory_rmse(&smooth(&s, &initial_estimate(&s, Start::Relocalized)?)?.values)?;
            row += &format!(" {a:.3}/{b:.3}");
        }
        println!("{row}");
    }
    let mut row = "GNC-GM(1)  ".to_string();
    let mut clean = base.clone();
    clean.set_kernel(gm);
    let c = graduated_non_convexity(clean.graph(), clean.initial.clone(), &GncConfig::default())?;
    row += &format!("clean {:.3} |", clean.trajectory_rmse(&c.values)?);
    for lie in LIES {
        let s = lied(&base, lie, gm, every)?;
        let a = graduated_non_convexity(s.graph(), s.initial.clone(), &GncConfig::default())?;
        let bad = initial_estimate(&s, Start::Relocalized)?;
        let b = graduated_non_convexity(s.graph(), bad, &GncConfig::default())?;
        row += &format!(
            " {:.3}/{:.3}",
            s.trajectory_rmse(&a.values)?,
            s.trajectory_rmse(&b.values)?
        );
    }
    println!("{row}");
    println!();
    println!("exercise 5: {}", exercise_5(DEFAULT_SEED)?);
    Ok(())
}

/// The Apartment with the false closure lying `lie` m and `kernel` on `kinds`.
fn lied(
    base: &Scene,
    lie: f64,
    kernel: Kernel,
    kinds: &[FactorKind],
) -> Result<Scene, Box<dyn std::error::Error>> {
    let mut s = base.clone();
    inject_false_closure(
        &mut s,
        &FalseClosure {
            error: lie,
            ..FalseClosure::default()
        },
    )?;
    s.set_kernel_on(kinds, kernel);
    Ok(s)
}
