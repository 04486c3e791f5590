//! Simulated annealing over any [`State`](crate::states::State).

use std::time::Instant;

use springs_scenes::rng::Rng;

use crate::score::{loss, misses};
use crate::states::State;
use crate::Incidence;

/// Simulated annealing on [`loss`] from `start`: T falls from `hot` to
/// hot/200 geometrically; back to the best every 50 000 steps.
pub fn anneal<S: State>(
    start: S,
    budget: usize,
    hot: f64,
    rng: &mut Rng,
    allowed: Option<&Incidence>,
) -> (S, f64) {
    let started = Instant::now();
    let mut here = start;
    let mut here_loss = loss(&here.incidence(allowed));
    let (mut best, mut best_loss) = (here.clone(), here_loss);
    println!("start loss {here_loss:.3}");
    for step in 0..budget {
        if best_loss == 0.0 {
            break;
        }
        let temperature = hot * (0.005f64).powf(step as f64 / budget as f64);
        if step % 50_000 == 0 {
            (here, here_loss) = (best.clone(), best_loss);
        }
        let next = here.propose(rng, allowed);
        let l = loss(&next.incidence(allowed));
        if l <= here_loss || rng.uniform() < (-(l - here_loss) / temperature).exp() {
            (here, here_loss) = (next, l);
            if l < best_loss {
                (best, best_loss) = (here.clone(), l);
                let off: Vec<String> = misses(&best.incidence(allowed))
                    .into_iter()
                    .map(|(n, m)| format!("{n} ({m:.1})"))
                    .collect();
                println!("  {step:>8}: {l:.3}; {}", off.join(", "));
            }
        }
    }
    println!(
        "best loss {best_loss:.3} after {:.1} s",
        started.elapsed().as_secs_f64()
    );
    (best, best_loss)
}
