//! Gait classification of one episode (the stages of learning in the paper's Fig. 5: a one-legged
//! gait by episode ~4, two-legged by ~200, periodic alternating by ~600).
//!
//! Rules, applied in order to the episode's stances (leg, forward displacement `Delta y`,
//! post-impact speed):
//! 1. **No locomotion**: fewer than `min_steps` stances, or the total forward displacement is below
//!    `min_distance` (leg lengths).
//! 2. **One-legged**: one leg takes at least `one_leg_fraction` of the stances.
//! 3. **Alternating periodic**: the last `tail` stances (at least `min_steps`; the whole episode if
//!    shorter) alternate legs strictly, every one moves forward, and, leg by leg, their forward
//!    displacements and end-of-stance speeds stay within `periodic_tolerance` (relative spread
//!    `(max - min) / mean`) of each other. That is a left-right step pair that repeats: a fixed
//!    point of the two-step map. The two legs may differ (the agent often pushes with one leg and
//!    coasts on the other: an asymmetric period-2 gait); what is required is that each repeats, so
//!    a gait that is still speeding up or slowing down is not yet periodic.
//! 4. Otherwise **two-legged irregular**.

use benthic_model::engine::{Leg, Stance};
use serde::{Deserialize, Serialize};

/// The kinds of gait, in the order learning finds them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GaitKind {
    /// Little or no forward progress.
    NoLocomotion,
    /// Forward progress on (essentially) one leg.
    OneLegged,
    /// Both legs, no regular alternation.
    TwoLeggedIrregular,
    /// Left-right alternation with repeating steps.
    AlternatingPeriodic,
}

impl GaitKind {
    /// All kinds.
    pub const ALL: [GaitKind; 4] = [
        GaitKind::NoLocomotion,
        GaitKind::OneLegged,
        GaitKind::TwoLeggedIrregular,
        GaitKind::AlternatingPeriodic,
    ];
    /// A short name.
    pub fn name(self) -> &'static str {
        match self {
            GaitKind::NoLocomotion => "no-locomotion",
            GaitKind::OneLegged => "one-legged",
            GaitKind::TwoLeggedIrregular => "two-legged-irregular",
            GaitKind::AlternatingPeriodic => "alternating-periodic",
        }
    }
}

/// The thresholds of the rules.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaitRules {
    /// Fewest stances for any locomotion (and for the periodic tail).
    pub min_steps: usize,
    /// Smallest total forward displacement counted as locomotion (L).
    pub min_distance: f64,
    /// Share of stances on one leg above which a gait is one-legged.
    pub one_leg_fraction: f64,
    /// Stances at the end of the episode examined for periodic alternation.
    pub tail: usize,
    /// Largest relative spread of displacement and speed over the tail.
    pub periodic_tolerance: f64,
}

impl Default for GaitRules {
    fn default() -> Self {
        GaitRules {
            min_steps: 4,
            min_distance: 1.0,
            one_leg_fraction: 0.9,
            tail: 10,
            periodic_tolerance: 0.1,
        }
    }
}

/// What the classifier needs of a stance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepSummary {
    /// Leg used.
    pub leg: Leg,
    /// Forward displacement of the stance.
    pub dy: f64,
    /// Speed at the end of the stance.
    pub speed: f64,
}

impl StepSummary {
    /// From an engine stance.
    pub fn of(s: &Stance) -> Self {
        StepSummary {
            leg: s.command.leg,
            dy: s.end.position.y - s.before.position.y,
            speed: s.end.velocity.norm(),
        }
    }
}

fn spread(xs: impl Iterator<Item = f64> + Clone) -> f64 {
    let (mut lo, mut hi, mut sum, mut n) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0.0);
    for x in xs {
        lo = lo.min(x);
        hi = hi.max(x);
        sum += x;
        n += 1.0;
    }
    let mean = sum / n;
    if mean.abs() < 1e-300 {
        f64::INFINITY
    } else {
        (hi - lo) / mean.abs()
    }
}

/// Classifies an episode by the rules of the module documentation.
pub fn classify(steps: &[StepSummary], rules: &GaitRules) -> GaitKind {
    let n = steps.len();
    let distance: f64 = steps.iter().map(|s| s.dy).sum();
    if n < rules.min_steps.max(1) || distance < rules.min_distance {
        return GaitKind::NoLocomotion;
    }
    let rights = steps.iter().filter(|s| s.leg == Leg::Right).count();
    let major = rights.max(n - rights) as f64 / n as f64;
    if major >= rules.one_leg_fraction {
        return GaitKind::OneLegged;
    }
    let tail = &steps[n - rules.tail.max(rules.min_steps).min(n)..];
    let alternates = tail.windows(2).all(|w| w[0].leg != w[1].leg);
    let forward = tail.iter().all(|s| s.dy > 0.0);
    let repeats = |leg: Leg| {
        let own = tail.iter().filter(move |s| s.leg == leg);
        spread(own.clone().map(|s| s.dy)) <= rules.periodic_tolerance
            && spread(own.map(|s| s.speed)) <= rules.periodic_tolerance
    };
    if tail.len() >= rules.min_steps
        && alternates
        && forward
        && repeats(Leg::Left)
        && repeats(Leg::Right)
    {
        GaitKind::AlternatingPeriodic
    } else {
        GaitKind::TwoLeggedIrregular
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Leg::{Left as L, Right as R};

    fn seq(legs: &[Leg], dy: &[f64], speed: &[f64]) -> Vec<StepSummary> {
        legs.iter()
            .enumerate()
            .map(|(i, &leg)| StepSummary {
                leg,
                dy: dy[i % dy.len()],
                speed: speed[i % speed.len()],
            })
            .collect()
    }

    #[test]
    fn hand_made_sequences() {
        let r = GaitRules::default();
        let alt: Vec<Leg> = (0..30).map(|i| Leg::alternating(R, i)).collect();
        // Standing still, or too short.
        assert_eq!(
            classify(&seq(&alt, &[0.01], &[0.1]), &r),
            GaitKind::NoLocomotion
        );
        assert_eq!(
            classify(&seq(&[R, L], &[2.0], &[1.0]), &r),
            GaitKind::NoLocomotion
        );
        // One leg, moving.
        assert_eq!(
            classify(&seq(&[R; 12], &[0.5], &[1.0]), &r),
            GaitKind::OneLegged
        );
        // 29 of 30 on the left is still one-legged (>= 90 %).
        let mut mostly = vec![L; 30];
        mostly[7] = R;
        assert_eq!(
            classify(&seq(&mostly, &[0.5], &[1.0]), &r),
            GaitKind::OneLegged
        );
        // Alternating with steady steps, after an irregular start.
        let mut legs = vec![R, R, L, L, R];
        legs.extend((0..20).map(|i| Leg::alternating(L, i)));
        let mut dy = vec![0.1, 0.3, 0.2, 0.6, 0.9];
        dy.extend(std::iter::repeat_n(1.2, 20));
        assert_eq!(
            classify(&seq(&legs, &dy, &[1.3]), &r),
            GaitKind::AlternatingPeriodic
        );
        // Alternating but with growing steps: not periodic.
        let grow: Vec<f64> = (0..30).map(|i| 0.2 + 0.05 * i as f64).collect();
        assert_eq!(
            classify(&seq(&alt, &grow, &[1.0]), &r),
            GaitKind::TwoLeggedIrregular
        );
        // Steady steps but a double stance in the tail: irregular.
        let mut legs2 = alt.clone();
        legs2[25] = legs2[24];
        assert_eq!(
            classify(&seq(&legs2, &[1.0], &[1.0]), &r),
            GaitKind::TwoLeggedIrregular
        );
        // Period 2: the legs differ by 30 % but each repeats itself (push on one, coast on the
        // other): periodic.
        assert_eq!(
            classify(&seq(&alt, &[1.0, 0.8], &[1.0, 1.3]), &r),
            GaitKind::AlternatingPeriodic
        );
        // One leg's speed still growing (14 % over its five tail steps): not yet.
        let speeds: Vec<f64> = (0..30)
            .map(|i| {
                if i % 2 == 0 {
                    1.0
                } else {
                    1.0 + 0.03 * i as f64
                }
            })
            .collect();
        assert_eq!(
            classify(&seq(&alt, &[1.0], &speeds), &r),
            GaitKind::TwoLeggedIrregular
        );
        // Slower growth (4 % over the tail) is within tolerance.
        let slow: Vec<f64> = (0..30)
            .map(|i| {
                if i % 2 == 0 {
                    1.0
                } else {
                    1.0 + 0.005 * i as f64
                }
            })
            .collect();
        assert_eq!(
            classify(&seq(&alt, &[1.0], &slow), &r),
            GaitKind::AlternatingPeriodic
        );
        // Random legs.
        let rnd = [R, L, L, R, L, R, R, R, L, L, R, L, L, L, R, R];
        assert_eq!(
            classify(&seq(&rnd, &[0.4], &[1.0]), &r),
            GaitKind::TwoLeggedIrregular
        );
        assert!(GaitKind::OneLegged < GaitKind::AlternatingPeriodic);
    }
}
