//! What the smoother figure shows: plain data, filled by the figure's model
//! (`SmootherFigure`, `FileSolve`) from a solved scene or file. Nothing here knows about factor graphs; a
//! spring is two endpoints, a kind, a whitened residual and a name.

use crate::canvas::Theme;

/// A planar pose: position in metres, heading in radians counter-clockwise
/// from +x.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    pub position: [f64; 2],
    pub heading: f64,
}

impl Pose {
    pub fn new(x: f64, y: f64, heading: f64) -> Pose {
        Pose {
            position: [x, y],
            heading,
        }
    }
}

/// Which kind of factor a spring stands for. Decides how it is drawn and,
/// when two springs are equally near the cursor, which one a hover names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SpringKind {
    /// A prior on one pose: drawn as a ring at `from` (`to` is ignored).
    Prior,
    /// Pose → next pose, from the wheels.
    Odometry,
    /// Pose → landmark, a range–bearing observation.
    Sighting,
    /// Pose → earlier pose, a recognised place.
    LoopClosure,
    /// A loop closure known to be wrong (the injected outlier): dashed,
    /// haloed and labelled.
    FalseClosure,
}

/// One factor, drawn as a spring between its two endpoints.
#[derive(Clone, Debug, PartialEq)]
pub struct Spring {
    /// World position of the first variable it touches (metres).
    pub from: [f64; 2],
    /// World position of the second variable it touches (metres).
    pub to: [f64; 2],
    pub kind: SpringKind,
    /// Whitened residual norm `e = ‖r̃‖`, in σ. Colours the spring.
    pub e: f64,
    /// Robust-kernel weight `w = ρ′(e)/e` in `[0, 1]` (1 under plain least
    /// squares). A down-weighted spring is drawn faded: present, ignored.
    pub weight: f64,
    /// The factor's name for hovers and callouts, e.g.
    /// `"loop closure $x$₁₁–$x$₀"`: text between `$` signs is set in math
    /// italics (the page can hand the same string to KaTeX's auto-render).
    pub label: String,
}

impl Spring {
    /// A spring with weight 1.
    pub fn new(from: [f64; 2], to: [f64; 2], kind: SpringKind, e: f64, label: &str) -> Spring {
        Spring {
            from,
            to,
            kind,
            e,
            weight: 1.0,
            label: label.to_string(),
        }
    }
}

/// One Levenberg–Marquardt trial: the cost `J` at the trial point, and
/// whether the step was kept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trial {
    pub cost: f64,
    pub accepted: bool,
}

/// Which parts of the figure are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layers {
    /// The floor plan's walls.
    pub walls: bool,
    pub truth: bool,
    pub dead_reckoning: bool,
    /// Pose–landmark springs (many, thin).
    pub sightings: bool,
    /// k-sigma covariance ellipses.
    pub ellipses: bool,
    /// The J-per-trial inset.
    pub inset: bool,
    pub legend: bool,
}

impl Default for Layers {
    fn default() -> Self {
        Layers {
            walls: true,
            truth: true,
            dead_reckoning: true,
            sightings: true,
            ellipses: false,
            inset: true,
            legend: true,
        }
    }
}

/// The whole state of the w15.1 figure.
///
/// Positions are world metres (x east, y north). Lists may be empty; any
/// non-finite number is skipped where it would be drawn, never a panic.
#[derive(Clone, Debug, PartialEq)]
pub struct SmootherView {
    /// Floor-plan walls as segments `[a, b]`, drawn as a quiet backdrop.
    pub walls: Vec<[[f64; 2]; 2]>,
    /// Ground-truth poses, drawn faint.
    pub truth: Vec<Pose>,
    /// Poses chained from odometry alone.
    pub dead_reckoning: Vec<Pose>,
    /// The current estimate, drawn with pose glyphs.
    pub estimate: Vec<Pose>,
    pub landmarks_truth: Vec<[f64; 2]>,
    /// The current landmark estimates.
    pub landmarks: Vec<[f64; 2]>,
    /// Every factor, indexed as the page indexes them: [`hit_test`] returns
    /// an index into this list.
    ///
    /// [`hit_test`]: super::hit_test
    pub springs: Vec<Spring>,
    /// 2×2 position covariance (m², **world frame**) per estimated pose,
    /// parallel to `estimate`; `None` or a missing entry draws no ellipse.
    /// A pose marginal from the solver is in the body frame (right
    /// perturbation): rotate it with [`body_to_world`] first.
    ///
    /// [`body_to_world`]: crate::canvas::body_to_world
    pub pose_covariances: Vec<Option<[[f64; 2]; 2]>>,
    /// 2×2 covariance per estimated landmark, parallel to `landmarks`.
    pub landmark_covariances: Vec<Option<[[f64; 2]; 2]>>,
    /// k of the k-sigma ellipses.
    pub ellipse_sigma: f64,
    /// J before the first trial (plotted at trial 0), if known.
    pub initial_cost: Option<f64>,
    /// Every LM trial so far, accepted or rejected, in order.
    pub trials: Vec<Trial>,
    pub layers: Layers,
    /// The spring under the cursor, drawn highlighted and named.
    pub hovered: Option<usize>,
    /// World bounds to show, `[min, max]`. Pin them (e.g. to the scene's
    /// bounds) so the view does not move while the estimate does; `None`
    /// fits everything drawn.
    pub world: Option<[[f64; 2]; 2]>,
    /// The palette it is drawn in.
    pub theme: Theme,
}

impl Default for SmootherView {
    fn default() -> Self {
        SmootherView {
            walls: Vec::new(),
            truth: Vec::new(),
            dead_reckoning: Vec::new(),
            estimate: Vec::new(),
            landmarks_truth: Vec::new(),
            landmarks: Vec::new(),
            springs: Vec::new(),
            pose_covariances: Vec::new(),
            landmark_covariances: Vec::new(),
            ellipse_sigma: 2.0,
            initial_cost: None,
            trials: Vec::new(),
            layers: Layers::default(),
            hovered: None,
            world: None,
            theme: Theme::Light,
        }
    }
}

impl SmootherView {
    /// Index of the spring with the largest finite residual, if any.
    pub fn worst_spring(&self) -> Option<usize> {
        self.springs
            .iter()
            .enumerate()
            .filter(|(_, s)| s.e.is_finite() && drawable(s))
            .fold(None, |best: Option<(usize, f64)>, (i, s)| match best {
                Some((_, e)) if e >= s.e.abs() => best,
                _ => Some((i, s.e.abs())),
            })
            .map(|(i, _)| i)
    }
}

/// Whether a spring has the finite endpoints it needs to be drawn.
pub(crate) fn drawable(s: &Spring) -> bool {
    let finite = |p: [f64; 2]| p[0].is_finite() && p[1].is_finite();
    finite(s.from) && (s.kind == SpringKind::Prior || finite(s.to))
}

/// `e` with math markup for the figure: `"$e$ = 35$σ$"` (the DOM's
/// spelling is [`crate::format::sigma`]).
pub(crate) fn sigma_markup(e: f64) -> String {
    format!("$e$ = {}$σ$", crate::format::sigma_number(e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sigma_markup_is_the_dom_spelling_in_math() {
        assert_eq!(sigma_markup(35.2), "$e$ = 35$σ$");
        assert_eq!(sigma_markup(f64::NAN), "$e$ = ∞$σ$");
    }

    #[test]
    fn worst_spring_skips_non_finite() {
        let mut v = SmootherView::default();
        assert_eq!(v.worst_spring(), None);
        let k = SpringKind::Odometry;
        v.springs
            .push(Spring::new([0.0, 0.0], [1.0, 0.0], k, 2.0, "a"));
        v.springs
            .push(Spring::new([0.0, 0.0], [1.0, 0.0], k, f64::NAN, "b"));
        v.springs
            .push(Spring::new([0.0, 0.0], [f64::NAN, 0.0], k, 90.0, "c"));
        v.springs
            .push(Spring::new([0.0, 0.0], [1.0, 0.0], k, -7.0, "d"));
        assert_eq!(v.worst_spring(), Some(3));
    }
}
