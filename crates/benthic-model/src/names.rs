//! One spelling per enum value, shared by serde, [`std::fmt::Display`], [`std::str::FromStr`] and the
//! command lines, so that adding a variant is one edit.
//!
//! [`named_enum!`](crate::named_enum) declares an enum of unit variants, each with its name, and
//! generates `ALL` (every value, in declaration order), `NAMES`, `name()`, `Display` and `FromStr`.
//! The names must equal the enum's serde names (its `rename_all`); the crates' tests check that.

/// A string that names no value of an enum.
///
/// ```
/// use benthic_model::map::ImpactRule;
/// let e = "foo".parse::<ImpactRule>().unwrap_err();
/// assert_eq!(e.to_string(), r#"invalid impact rule "foo": expected one of magnitude, signed"#);
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("invalid {what} {value:?}: expected one of {}", .allowed.join(", "))]
pub struct ParseNameError {
    /// What was being parsed ("impact rule").
    pub what: &'static str,
    /// The string given.
    pub value: String,
    /// Every accepted name.
    pub allowed: &'static [&'static str],
}

/// Declares an enum of unit variants with one name each (`Variant = "name"`) and generates
/// `ALL`, `NAMES`, `name()`, [`std::fmt::Display`] and [`std::str::FromStr`] (whose error is a
/// [`ParseNameError`]) from that single list.
///
/// ```
/// benthic_model::named_enum! {
///     /// A colour.
///     #[derive(Debug, Clone, Copy, PartialEq, Eq)]
///     pub enum Colour: "colour" {
///         /// Red.
///         Red = "red",
///         /// Dark blue.
///         DarkBlue = "dark-blue",
///     }
/// }
/// assert_eq!(Colour::ALL, &[Colour::Red, Colour::DarkBlue]);
/// assert_eq!(Colour::DarkBlue.to_string(), "dark-blue");
/// assert_eq!("red".parse::<Colour>(), Ok(Colour::Red));
/// ```
#[macro_export]
macro_rules! named_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident : $what:literal {
            $( $(#[$vmeta:meta])* $variant:ident = $text:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        $vis enum $name {
            $( $(#[$vmeta])* $variant ),+
        }

        impl $name {
            /// Every value, in declaration order.
            pub const ALL: &'static [Self] = &[$($name::$variant),+];
            /// The name of every value, in the order of `ALL`.
            pub const NAMES: &'static [&'static str] = &[$($text),+];

            /// The value's name: its serde name, `Display` and `FromStr` spelling.
            pub const fn name(self) -> &'static str {
                match self {
                    $($name::$variant => $text),+
                }
            }
        }

        impl ::std::fmt::Display for $name {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.pad(self.name())
            }
        }

        impl ::std::str::FromStr for $name {
            type Err = $crate::names::ParseNameError;
            fn from_str(s: &str) -> ::std::result::Result<Self, Self::Err> {
                $(
                    if s == $text {
                        return Ok($name::$variant);
                    }
                )+
                Err($crate::names::ParseNameError {
                    what: $what,
                    value: s.to_string(),
                    allowed: Self::NAMES,
                })
            }
        }
    };
}

/// Test helper: every value of a [`named_enum!`](crate::named_enum) round-trips through `Display`
/// and `FromStr`, its name is its serde name, and a bad name is refused with the one-line message.
#[doc(hidden)]
#[macro_export]
macro_rules! assert_names_round_trip {
    ($ty:ty, $what:literal) => {{
        use ::serde::de::{value::StrDeserializer, Deserialize};
        let all: &[$ty] = <$ty>::ALL;
        assert_eq!(all.len(), <$ty>::NAMES.len());
        for (&v, &n) in all.iter().zip(<$ty>::NAMES) {
            assert_eq!(v.to_string(), n);
            assert_eq!(v.name(), n);
            assert_eq!(n.parse::<$ty>(), Ok(v));
            let de = StrDeserializer::<::serde::de::value::Error>::new(n);
            assert_eq!(<$ty>::deserialize(de), Ok(v), "serde name of {n}");
        }
        let e = "no such".parse::<$ty>().unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "invalid {} \"no such\": expected one of {}",
                $what,
                <$ty>::NAMES.join(", ")
            )
        );
        assert!(!e.to_string().contains('\n'));
    }};
}
