//! What the annealing walks over: windows of stations per reflector, any
//! set of sightings, or sightings with the first ones pinned.

use springs_scenes::rng::Rng;

use crate::{Incidence, POSES, REFLECTORS, WINDOWS};

/// Up to [`WINDOWS`] windows of stations per reflector, `a > b` empty.
#[derive(Clone, Debug, PartialEq)]
pub struct Windows(pub [[(i32, i32); WINDOWS]; REFLECTORS]);

impl Windows {
    /// The windows covering `seen` (the first and last run of each).
    pub fn around(seen: &Incidence) -> Self {
        let mut w = [[(1, 0); WINDOWS]; REFLECTORS];
        for (j, ts) in seen.iter().enumerate() {
            let mut runs: Vec<(i32, i32)> = Vec::new();
            for &t in ts {
                let t = t as i32;
                match runs.last_mut() {
                    Some(r) if r.1 + 1 == t => r.1 = t,
                    _ => runs.push((t, t)),
                }
            }
            if runs.len() > WINDOWS {
                // Merge the runs with the smallest gaps until two remain.
                while runs.len() > WINDOWS {
                    let k = (0..runs.len() - 1)
                        .min_by_key(|&k| runs[k + 1].0 - runs[k].1)
                        .unwrap_or(0);
                    runs[k].1 = runs[k + 1].1;
                    runs.remove(k + 1);
                }
            }
            for (k, r) in runs.into_iter().enumerate() {
                w[j][k] = r;
            }
        }
        Windows(w)
    }

    /// The incidence: in a window, and (when `allowed`) visible at all.
    fn incidence(&self, allowed: Option<&Incidence>) -> Incidence {
        (0..REFLECTORS)
            .map(|j| {
                (0..POSES)
                    .filter(|&t| {
                        let t32 = t as i32;
                        self.0[j].iter().any(|&(a, b)| a <= t32 && t32 <= b)
                            && allowed.is_none_or(|g| g[j].contains(&t))
                    })
                    .collect()
            })
            .collect()
    }

    /// One random change: an end of a window moved by 1–3 stations, a
    /// window shifted, or an empty one opened at a random station.
    fn propose(&self, rng: &mut Rng) -> Self {
        let mut next = self.clone();
        let pick = |rng: &mut Rng, n: usize| ((rng.uniform() * n as f64) as usize).min(n - 1);
        let j = pick(rng, REFLECTORS);
        let k = pick(rng, WINDOWS);
        let d = 1 + pick(rng, 3) as i32;
        let d = if rng.uniform() < 0.5 { -d } else { d };
        let last = POSES as i32 - 1;
        let (a, b) = &mut next.0[j][k];
        if *a > *b {
            let t = pick(rng, POSES) as i32;
            (*a, *b) = (t, t);
        } else {
            match pick(rng, 3) {
                0 => *a += d,
                1 => *b += d,
                _ => {
                    *a += d;
                    *b += d;
                }
            }
            *a = (*a).clamp(0, last + 1);
            *b = (*b).clamp(-1, last);
        }
        next
    }
}

/// A searched state: it proposes a neighbour and says what it sees.
pub trait State: Clone {
    fn propose(&self, rng: &mut Rng, allowed: Option<&Incidence>) -> Self;
    fn incidence(&self, allowed: Option<&Incidence>) -> Incidence;
}

impl State for Windows {
    fn propose(&self, rng: &mut Rng, _: Option<&Incidence>) -> Self {
        Windows::propose(self, rng)
    }
    fn incidence(&self, allowed: Option<&Incidence>) -> Incidence {
        Windows::incidence(self, allowed)
    }
}

/// Any set of sightings: a step moves one sighting to a station next to
/// another sighting of a (maybe other) reflector, keeping the count.
#[derive(Clone, Debug, PartialEq)]
pub struct Pairs(pub Incidence);

impl State for Pairs {
    fn propose(&self, rng: &mut Rng, allowed: Option<&Incidence>) -> Self {
        let mut next = self.clone();
        let pick = |rng: &mut Rng, n: usize| ((rng.uniform() * n as f64) as usize).min(n - 1);
        let from = pick(rng, REFLECTORS);
        if next.0[from].len() > 2 {
            let k = pick(rng, next.0[from].len());
            next.0[from].remove(k);
        }
        let to = pick(rng, REFLECTORS);
        let seen = &next.0[to];
        let t = if seen.is_empty() || rng.uniform() < 0.1 {
            pick(rng, POSES)
        } else {
            let t = seen[pick(rng, seen.len())] as i64 + if rng.uniform() < 0.5 { -1 } else { 1 };
            t.clamp(0, POSES as i64 - 1) as usize
        };
        let ok = allowed.is_none_or(|g| g[to].contains(&t));
        if ok && !next.0[to].contains(&t) {
            next.0[to].push(t);
            next.0[to].sort_unstable();
        }
        next
    }
    fn incidence(&self, _: Option<&Incidence>) -> Incidence {
        self.0.clone()
    }
}

/// Any set of sightings with every landmark's first sighting pinned: a
/// step moves one later sighting to a station next to another one, so
/// poses-first's and chronological's rows (fixed by the first sightings
/// alone, see the module doc) never change.
#[derive(Clone, Debug, PartialEq)]
pub struct Pinned(pub Incidence);

impl Pinned {
    /// `seen` with reflector j's sightings before `first[j]` dropped and
    /// `first[j]` added; `first` is handed out in the order of `seen`'s own
    /// first sightings, so the reflectors keep their rank.
    pub fn new(seen: &Incidence, first: &[usize]) -> Self {
        let mut by_first: Vec<usize> = (0..REFLECTORS).collect();
        by_first.sort_by_key(|&j| (seen[j].first().copied().unwrap_or(POSES), j));
        let mut sorted = first.to_vec();
        sorted.sort_unstable();
        let mut out = seen.clone();
        for (&j, &f) in by_first.iter().zip(&sorted) {
            out[j].retain(|&t| t > f);
            out[j].insert(0, f);
        }
        Pinned(out)
    }
}

impl State for Pinned {
    fn propose(&self, rng: &mut Rng, _: Option<&Incidence>) -> Self {
        let mut next = self.clone();
        let pick = |rng: &mut Rng, n: usize| ((rng.uniform() * n as f64) as usize).min(n - 1);
        let from = pick(rng, REFLECTORS);
        if next.0[from].len() > 2 {
            let k = 1 + pick(rng, next.0[from].len() - 1);
            next.0[from].remove(k);
        }
        let to = pick(rng, REFLECTORS);
        let seen = &next.0[to];
        let t = if rng.uniform() < 0.1 {
            pick(rng, POSES)
        } else {
            let t = seen[pick(rng, seen.len())] as i64 + if rng.uniform() < 0.5 { -1 } else { 1 };
            t.clamp(0, POSES as i64 - 1) as usize
        };
        if t > seen[0] && !seen.contains(&t) {
            next.0[to].push(t);
            next.0[to].sort_unstable();
        }
        next
    }
    fn incidence(&self, _: Option<&Incidence>) -> Incidence {
        self.0.clone()
    }
}
