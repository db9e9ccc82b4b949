//! Errors of the model crate.

/// A number as a user would write it in a message: the shortest form that reads back to the same
/// value, in exponent form for very large or very small magnitudes, so that no message echoes 300
/// digits of `1e308`.
///
/// ```
/// assert_eq!(benthic_model::show(0.25), "0.25");
/// assert_eq!(benthic_model::show(1e308), "1e308");
/// assert_eq!(benthic_model::show(-3e-7), "-3e-7");
/// ```
pub fn show(x: f64) -> String {
    if !x.is_finite() || x == 0.0 || (1e-4..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A measured number for a message: rounded to `digits` significant digits, then written as
/// [`show`] writes it, so that neither `0.036363636363636` nor 300 digits of `1e308` end up in a
/// message.
///
/// ```
/// assert_eq!(benthic_model::show_significant(0.036363636363636, 6), "0.0363636");
/// assert_eq!(benthic_model::show_significant(1e308, 6), "1e308");
/// ```
pub fn show_significant(x: f64, digits: usize) -> String {
    // Through the decimal form: the nearest float to the rounded decimal, which `show` writes
    // back without the noise a scaling by powers of ten leaves (or its overflow past 1e308).
    // Rounding up past `f64::MAX` (to infinity) keeps the number as it is.
    let rounded = format!("{:.*e}", digits.saturating_sub(1), x)
        .parse::<f64>()
        .ok()
        .filter(|r| r.is_finite() || !x.is_finite())
        .unwrap_or(x);
    show(rounded)
}

fn show_ref(x: &f64) -> String {
    show(*x)
}

/// What can go wrong when building or running the model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A parameter is non-finite or out of range.
    #[error("invalid {name} = {}: expected {allowed}", show_ref(.value))]
    InvalidParameter {
        /// The parameter's name as the user writes it.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
}

impl ModelError {
    /// An [`ModelError::InvalidParameter`].
    pub fn invalid(name: &'static str, value: f64, allowed: &str) -> Self {
        ModelError::InvalidParameter {
            name,
            value,
            allowed: allowed.to_string(),
        }
    }
}
