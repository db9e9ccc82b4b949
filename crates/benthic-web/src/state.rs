//! The page's state, read from and written to its URL query, and translated to task settings.
//! Values are checked by the tasks' own `validate()`; this module only parses the text.

use benthic_model::map::ImpactRule;
use benthic_model::stance::SweepModel;
use benthic_tasks::map::MapSettings;
use serde::{Deserialize, Serialize};

/// Which starts the walker animation shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Start {
    /// From rest (`v0 = 0`).
    Rest,
    /// From the flying start `v0`.
    Flying,
    /// Both at once, side by side (the bistability).
    Both,
}

/// Everything the sliders and toggles set; its serde form is the URL query.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PageState {
    /// Placement angle alpha0 (rad).
    pub alpha0: f64,
    /// Nondimensional torque gamma.
    pub gamma: f64,
    /// Nondimensional drag kappa.
    pub kappa: f64,
    /// Impact rule (`magnitude` or `signed`).
    pub impact: ImpactRule,
    /// Swept-angle model under drag (`consistent` or `velocity-only`).
    pub sweep: SweepModel,
    /// The flying start's initial speed.
    pub v0: f64,
    /// Which starts the walker shows.
    pub start: Start,
}

impl Default for PageState {
    fn default() -> Self {
        let map = MapSettings::default();
        PageState {
            alpha0: map.alpha0,
            gamma: 0.1,
            kappa: map.kappa,
            impact: map.impact,
            sweep: map.sweep,
            // The flying start of docs/model.md section 6.
            v0: 2.4,
            start: Start::Both,
        }
    }
}

/// The query keys, in URL order.
pub const KEYS: [&str; 7] = ["alpha0", "gamma", "kappa", "impact", "sweep", "v0", "start"];

impl PageState {
    /// The state of a URL query (`alpha0=2.25&gamma=0.1`, with or without the `?`); missing keys
    /// keep their defaults. A bad parameter gets one line naming it and what is allowed.
    pub fn from_query(query: &str) -> Result<Self, String> {
        let mut obj = serde_json::Map::new();
        for pair in query.trim_start_matches('?').split('&') {
            if pair.is_empty() {
                continue;
            }
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            if !KEYS.contains(&key) {
                return Err(format!(
                    "unknown URL parameter '{}': expected one of {}",
                    shown(key),
                    KEYS.join(", ")
                ));
            }
            if obj.contains_key(key) {
                return Err(format!("URL parameter {key} is given twice"));
            }
            let v = match key {
                "impact" | "sweep" | "start" => serde_json::Value::from(value),
                _ => {
                    let x: f64 = value.parse().map_err(|_| {
                        format!(
                            "invalid {key} = '{}' in the URL: expected a number",
                            shown(value)
                        )
                    })?;
                    // `f64::from_str` takes "inf" and "NaN" too.
                    serde_json::Number::from_f64(x)
                        .map(serde_json::Value::Number)
                        .ok_or_else(|| {
                            format!("invalid {key} = {x} in the URL: expected a finite number")
                        })?
                }
            };
            obj.insert(key.to_string(), v);
        }
        let state: PageState = serde_json::from_value(serde_json::Value::Object(obj.clone()))
            .map_err(|e| {
                let key = KEYS
                    .iter()
                    .find(|k| matches!(**k, "impact" | "sweep" | "start") && obj.contains_key(**k));
                let allowed = |k: &str| match k {
                    "impact" => "magnitude or signed",
                    "sweep" => "consistent or velocity-only",
                    _ => "rest, flying or both",
                };
                match key {
                    Some(k) if e.to_string().contains("variant") => format!(
                        "invalid {k} = '{}' in the URL: expected {}",
                        shown(obj[*k].as_str().unwrap_or("")),
                        allowed(k)
                    ),
                    _ => format!("invalid URL parameter: {e}"),
                }
            })?;
        state.validate()?;
        Ok(state)
    }

    /// The URL query of the state.
    pub fn to_query(&self) -> String {
        format!(
            "alpha0={}&gamma={}&kappa={}&impact={}&sweep={}&v0={}&start={}",
            self.alpha0,
            self.gamma,
            self.kappa,
            word(&self.impact),
            word(&self.sweep),
            self.v0,
            word(&self.start)
        )
    }

    /// The map settings of the tasks.
    pub fn map(&self) -> MapSettings {
        MapSettings {
            alpha0: self.alpha0,
            kappa: self.kappa,
            sweep: self.sweep,
            impact: self.impact,
        }
    }

    /// The iteration from `v0` the tasks run (validated by them).
    pub fn iterate(&self, v0: f64, steps: usize) -> benthic_tasks::iterate::IterateSettings {
        benthic_tasks::iterate::IterateSettings {
            map: self.map(),
            gamma: self.gamma,
            v0,
            steps,
        }
    }

    /// Checks the values with the tasks' validation (one line naming the value).
    pub fn validate(&self) -> Result<(), String> {
        self.iterate(self.v0, 1)
            .validate()
            .map(|_| ())
            .map_err(|e| e.to_string())
    }
}

/// A value quoted in a message, shortened and without control characters.
fn shown(s: &str) -> String {
    let clean: String = s.chars().filter(|c| !c.is_control()).take(40).collect();
    if s.chars().count() > 40 {
        format!("{clean}...")
    } else {
        clean
    }
}

/// The serde name of a unit enum value.
fn word<T: Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_query_round_trips() {
        let s = PageState::from_query(
            "?alpha0=2.1&gamma=0.3&kappa=0.05&impact=signed&sweep=velocity-only&v0=2&start=rest",
        )
        .unwrap();
        assert_eq!(s.alpha0, 2.1);
        assert_eq!(s.impact, ImpactRule::Signed);
        assert_eq!(s.sweep, SweepModel::VelocityOnly);
        assert_eq!(s.start, Start::Rest);
        assert_eq!(PageState::from_query(&s.to_query()).unwrap(), s);
        assert_eq!(PageState::from_query("").unwrap(), PageState::default());
    }

    #[test]
    fn bad_parameters_get_one_line_naming_them() {
        let e = |q: &str| PageState::from_query(q).unwrap_err();
        assert!(
            e("alpha0=abc").contains("invalid alpha0 = 'abc'"),
            "{}",
            e("alpha0=abc")
        );
        assert!(e("alpha0=5").contains("alpha0"), "{}", e("alpha0=5"));
        assert!(e("gamma=-1").contains("gamma"), "{}", e("gamma=-1"));
        assert!(e("gamma=inf").contains("gamma"), "{}", e("gamma=inf"));
        assert!(e("kappa=NaN").contains("kappa"), "{}", e("kappa=NaN"));
        assert!(
            e("impact=hard").contains("magnitude or signed"),
            "{}",
            e("impact=hard")
        );
        assert!(e("colour=red").contains("unknown URL parameter 'colour'"));
        assert!(e("gamma=0.1&gamma=0.2").contains("twice"));
        for q in ["alpha0=abc", "impact=hard", "colour=red", "gamma=inf"] {
            assert!(!e(q).contains('\n'));
        }
    }
}
