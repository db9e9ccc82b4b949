//! Small maps that are not the walker, to show (and test) that the continuation is generic.

use crate::orbit::ContinuableMap;
use benthic_model::Scalar;

/// The logistic map `x -> r x (1 - x)`, in the parameter `r`.
///
/// Its fixed point `x* = 1 - 1/r` loses stability at `r = 3`, and the period doublings that
/// follow accumulate at `r = 3.5699...` (Feigenbaum's cascade): a known answer for the
/// continuation and its branch switching.
///
/// ```
/// use benthic_analysis::examples::Logistic;
/// use benthic_analysis::orbit::ContinuableMap;
/// assert_eq!(Logistic.value(0.5, 4.0), 1.0);
/// assert_eq!(Logistic.d_state(0.25, 2.0), 1.0); // r (1 - 2x)
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Logistic;

impl ContinuableMap for Logistic {
    fn eval<S: Scalar>(&self, x: S, r: S) -> S {
        r * x * (S::from(1.0) - x)
    }
}
