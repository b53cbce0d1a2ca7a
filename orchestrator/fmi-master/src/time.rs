//! Exact time: periods as reduced fractions of a second, time as integer ticks of a common
//! base, and the binary64 values handed to FMUs.
//!
//! A period such as 1/30 s has no binary64 representation, and adding `1.0 / 30.0` to itself
//! 300 times does not give 10.0. So the master never accumulates floating-point time: every
//! period is a [`Rational`] `p/q`, the master's clock counts ticks of `1/Q` s where `Q` is
//! the least common multiple of all denominators ([`Timebase`]), and a time is converted to
//! binary64 only when an FMU is called, as
//!
//! ```text
//! t(n) = (S + n) as f64 / Q as f64        S = start time in ticks, n = ticks since start
//! h    = p as f64 / q as f64              the component's period
//! ```
//!
//! Both operands are integers below 2^53, so they are exact in binary64 and the one IEEE
//! division rounds the exact rational correctly: the k-th communication point of a 1/30 s
//! component is the binary64 number nearest to k/30, whatever `Q` is, and its step size is
//! the number nearest to 1/30: exactly what an FMU computing `k / 30.0` or `1.0 / 30.0`
//! itself gets. The master checks the 2^53 bound when it builds a schedule.

use std::fmt;

/// Largest integer below which every integer is exact in binary64.
pub const EXACT_F64_INT: u64 = 1 << 53;

/// A non-negative rational number `num/den` in lowest terms, `den > 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Rational {
    num: u64,
    den: u64,
}

/// Why a text is not an exact time or a set of times has no usable common base.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TimeError {
    /// Not a number, decimal or fraction.
    #[error("{text:?} is not a time: {reason} (write e.g. \"1/30\", \"0.001\" or \"1e-3\")")]
    Syntax {
        /// The text.
        text: String,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// Below zero.
    #[error("{text:?} is negative; times and periods must be >= 0")]
    Negative {
        /// The text.
        text: String,
    },
    /// Not representable as a fraction of two u64.
    #[error("{text:?} needs more than 64 bits for its numerator or denominator")]
    TooPrecise {
        /// The text.
        text: String,
    },
    /// `n/0`.
    #[error("{text:?} divides by zero")]
    ZeroDenominator {
        /// The text.
        text: String,
    },
    /// A long decimal period that is no fraction with a small denominator rounded: binary
    /// noise such as `0.0333333333333334`, not a period anyone meant.
    #[error(
        "{text:?} is not the correctly rounded value of a fraction with a denominator up to \
         {max}, and taken exactly it needs a time base of {den} ticks per second; write the \
         period as a fraction (e.g. \"1/30\") or as the rounded decimal of one \
         (\"0.0333333333333333\")",
        max = PERIOD_MAX_DENOMINATOR
    )]
    NotAFraction {
        /// The text.
        text: String,
        /// The exact decimal's denominator.
        den: u64,
    },
    /// The periods' common base would not be counted exactly in binary64.
    #[error(
        "the common time base of {what} has {ticks_per_second} ticks per second, more than \
         2^53: the periods' denominators have too large a least common multiple"
    )]
    BaseTooFine {
        /// What the base is for.
        what: String,
        /// Its ticks per second.
        ticks_per_second: u128,
    },
    /// The run is too long to count its ticks exactly in binary64.
    #[error(
        "{seconds} s is {ticks} ticks of 1/{ticks_per_second} s, more than 2^53, which binary64 \
         cannot count exactly; shorten the run or use periods with smaller denominators"
    )]
    TooLong {
        /// The time (s).
        seconds: String,
        /// It in ticks.
        ticks: u128,
        /// The base.
        ticks_per_second: u64,
    },
}

impl Rational {
    /// 0 s.
    pub const ZERO: Rational = Rational { num: 0, den: 1 };

    /// `num/den` reduced; `None` if `den` is 0.
    pub fn new(num: u64, den: u64) -> Option<Rational> {
        if den == 0 {
            return None;
        }
        let g = gcd(num, den);
        Some(Rational {
            num: num / g,
            den: den / g,
        })
    }

    /// `n` seconds.
    pub fn integer(n: u64) -> Rational {
        Rational { num: n, den: 1 }
    }

    /// The numerator, reduced.
    pub fn num(self) -> u64 {
        self.num
    }

    /// The denominator, reduced (>= 1).
    pub fn den(self) -> u64 {
        self.den
    }

    /// Whether it is 0.
    pub fn is_zero(self) -> bool {
        self.num == 0
    }

    /// The binary64 number nearest to this value when numerator and denominator are below
    /// 2^53 (then both are exact and the division rounds once).
    pub fn to_f64(self) -> f64 {
        self.num as f64 / self.den as f64
    }

    /// Parses `"1/30"`, `"0.001"`, `"1e-3"`, `"2.5E+1"`, `"3"`, or a fraction of two such
    /// decimals (`"0.5/3"`), exactly. Surrounding whitespace is ignored.
    pub fn parse(text: &str) -> Result<Rational, TimeError> {
        let trimmed = text.trim();
        let (a, b) = match trimmed.split_once('/') {
            Some((a, b)) => (a.trim(), Some(b.trim())),
            None => (trimmed, None),
        };
        let (an, ad) = parse_decimal(a, text)?;
        let (num, den) = match b {
            None => (an, ad),
            Some(b) => {
                let (bn, bd) = parse_decimal(b, text)?;
                if bn == 0 {
                    return Err(TimeError::ZeroDenominator {
                        text: text.to_string(),
                    });
                }
                // (an/ad) / (bn/bd) = an*bd / (ad*bn)
                let num = an.checked_mul(bd);
                let den = ad.checked_mul(bn);
                match (num, den) {
                    (Some(n), Some(d)) => (n, d),
                    _ => {
                        return Err(TimeError::TooPrecise {
                            text: text.to_string(),
                        })
                    }
                }
            }
        };
        let g = gcd_u128(num, den);
        let (num, den) = (num / g, den / g);
        match (u64::try_from(num), u64::try_from(den)) {
            (Ok(num), Ok(den)) => Ok(Rational { num, den }),
            _ => Err(TimeError::TooPrecise {
                text: text.to_string(),
            }),
        }
    }

    /// The exact value a binary64 number was written as: its shortest round-trip decimal
    /// (`0.001_f64` → 1/1000, not the binary fraction 0.001000000000000000020816...). This is
    /// how a TOML float like `period = 0.001` keeps the meaning its author gave it.
    pub fn from_f64_decimal(x: f64) -> Result<Rational, TimeError> {
        if !x.is_finite() {
            return Err(TimeError::Syntax {
                text: format!("{x}"),
                reason: "not a finite number",
            });
        }
        // `{:e}` is Rust's shortest round-trip representation in scientific notation.
        Rational::parse(&format!("{x:e}"))
    }

    /// A period as written by a tool that has only decimals (libcosim's `osp:StepSizeHint`,
    /// a DefaultExperiment stepSize): `"0.0333333333333333"` is 1/30 rounded to 16 places, and
    /// taken exactly it would need a time base of 10^16 ticks per second. When the exact
    /// decimal has a denominator above [`PERIOD_MAX_DENOMINATOR`], has at least
    /// [`PERIOD_MIN_DIGITS`] significant digits, and one fraction with a denominator up to
    /// that bound rounds to it (the simplest, if several do), that fraction is the period and
    /// the second value says so in words. With that many digits and no such fraction, the
    /// text is refused ([`TimeError::NotAFraction`]); shorter decimals are exact, unchanged.
    pub fn parse_period(text: &str) -> Result<(Rational, Option<String>), TimeError> {
        let exact = Rational::parse(text)?;
        let trimmed = text.trim();
        if exact.den <= PERIOD_MAX_DENOMINATOR || trimmed.contains('/') {
            return Ok((exact, None));
        }
        let Some((digits, places, n)) = decimal_places(trimmed) else {
            return Ok((exact, None));
        };
        if digits < PERIOD_MIN_DIGITS || n == 0 {
            return Ok((exact, None));
        }
        let refused = || TimeError::NotAFraction {
            text: trimmed.to_string(),
            den: exact.den,
        };
        // The decimal is n / 10^places; every value within half a unit of its last place
        // rounds to it: [(10n - 5) / 10^(places+1), (10n + 5) / 10^(places+1)].
        let scale = u32::try_from(places + 1)
            .ok()
            .and_then(|e| 10u128.checked_pow(e));
        let ten_n = n.checked_mul(10).filter(|t| t.checked_add(5).is_some());
        let (Some(scale), Some(ten_n)) = (scale, ten_n) else {
            return Err(refused());
        };
        let (p, q) = simplest_between(ten_n - 5, scale, ten_n + 5, scale);
        match (u64::try_from(p), u64::try_from(q)) {
            (Ok(p), Ok(q)) if q <= PERIOD_MAX_DENOMINATOR && p > 0 => {
                let r = Rational::new(p, q).unwrap_or(exact);
                Ok((
                    r,
                    Some(format!(
                        "{trimmed:?} read as {r} s, the fraction with a denominator up to {} \
                         that it is the rounded value of",
                        PERIOD_MAX_DENOMINATOR
                    )),
                ))
            }
            _ => Err(refused()),
        }
    }

    /// `self * k`, `None` on overflow of the numerator.
    pub fn checked_mul_int(self, k: u64) -> Option<Rational> {
        let g = gcd(k, self.den);
        let num = self.num.checked_mul(k / g)?;
        Some(Rational {
            num,
            den: self.den / g,
        })
    }
}

impl fmt::Display for Rational {
    /// `"1/30"`, `"3"`, or a terminating decimal such as `"0.001"` when the denominator is a
    /// power of ten.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den == 1 {
            return write!(f, "{}", self.num);
        }
        // A denominator 2^a 5^b gives a terminating decimal with max(a, b) digits.
        let (mut twos, mut fives, mut d) = (0u32, 0u32, self.den);
        while d.is_multiple_of(2) {
            d /= 2;
            twos += 1;
        }
        while d.is_multiple_of(5) {
            d /= 5;
            fives += 1;
        }
        let digits = twos.max(fives);
        let scale = 10u128.checked_pow(digits);
        match scale {
            Some(scale) if d == 1 => {
                let num = u128::from(self.num) * (scale / u128::from(self.den));
                write!(
                    f,
                    "{}.{:0width$}",
                    num / scale,
                    num % scale,
                    width = digits as usize
                )
            }
            _ => write!(f, "{}/{}", self.num, self.den),
        }
    }
}

impl serde::Serialize for Rational {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.to_string())
    }
}

/// Parses a non-negative decimal `digits[.digits][e[+-]digits]` into `num/den` (unreduced).
fn parse_decimal(s: &str, whole: &str) -> Result<(u128, u128), TimeError> {
    let syntax = |reason| TimeError::Syntax {
        text: whole.to_string(),
        reason,
    };
    let too_precise = || TimeError::TooPrecise {
        text: whole.to_string(),
    };
    let s = s.strip_prefix('+').unwrap_or(s);
    if s.starts_with('-') {
        return Err(TimeError::Negative {
            text: whole.to_string(),
        });
    }
    if s.is_empty() {
        return Err(syntax("a number is missing"));
    }
    let (mantissa, exponent) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], Some(&s[i + 1..])),
        None => (s, None),
    };
    let (int_part, frac_part) = match mantissa.split_once('.') {
        Some((i, f)) => (i, f),
        None => (mantissa, ""),
    };
    if int_part.is_empty() && frac_part.is_empty() {
        return Err(syntax("a number has no digits"));
    }
    if !int_part
        .bytes()
        .chain(frac_part.bytes())
        .all(|b| b.is_ascii_digit())
    {
        return Err(syntax("unexpected character"));
    }
    let mut num: u128 = 0;
    for b in int_part.bytes().chain(frac_part.bytes()) {
        num = num
            .checked_mul(10)
            .and_then(|n| n.checked_add(u128::from(b - b'0')))
            .ok_or_else(too_precise)?;
    }
    let mut exp10: i64 = -(frac_part.len() as i64);
    if let Some(e) = exponent {
        let (negative, digits) = match e.strip_prefix('-') {
            Some(d) => (true, d),
            None => (false, e.strip_prefix('+').unwrap_or(e)),
        };
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(syntax("malformed exponent"));
        }
        let value: i64 = digits.parse().map_err(|_| too_precise())?;
        exp10 += if negative { -value } else { value };
    }
    if num == 0 {
        return Ok((0, 1));
    }
    let pow = |e: i64| -> Result<u128, TimeError> {
        u32::try_from(e)
            .ok()
            .and_then(|e| 10u128.checked_pow(e))
            .ok_or_else(too_precise)
    };
    if exp10 >= 0 {
        Ok((num.checked_mul(pow(exp10)?).ok_or_else(too_precise)?, 1))
    } else {
        // Strip trailing zeros first so "1000e-6" does not need 10^6 in the denominator.
        let mut e = -exp10;
        while e > 0 && num.is_multiple_of(10) {
            num /= 10;
            e -= 1;
        }
        Ok((num, pow(e)?))
    }
}

/// The largest denominator [`Rational::parse_period`] recovers from a rounded decimal.
pub const PERIOD_MAX_DENOMINATOR: u64 = 1_000_000;

/// Significant digits a decimal needs before [`Rational::parse_period`] treats it as a
/// rounded fraction: a period such as `0.0000125` is meant exactly as written.
pub const PERIOD_MIN_DIGITS: usize = 12;

/// (significant digits, digits after the point, all digits as one integer) of a plain
/// decimal such as `0.0333`; `None` for anything else (exponents, fractions, overflow).
fn decimal_places(text: &str) -> Option<(usize, usize, u128)> {
    let (int_part, frac) = text.split_once('.')?;
    if !int_part
        .bytes()
        .chain(frac.bytes())
        .all(|b| b.is_ascii_digit())
    {
        return None;
    }
    let all = format!("{int_part}{frac}");
    let digits = all.trim_start_matches('0');
    let n = if digits.is_empty() {
        0
    } else {
        digits.parse::<u128>().ok()?
    };
    Some((digits.len(), frac.len(), n))
}

/// The fraction with the smallest denominator in the closed interval `[a/b, c/d]`
/// (`0 < a/b <= c/d`), by continued fractions.
fn simplest_between(a: u128, b: u128, c: u128, d: u128) -> (u128, u128) {
    let n = a / b;
    if a.is_multiple_of(b) {
        return (n, 1);
    }
    // An integer in (a/b, c/d]?
    if (n + 1) * d <= c {
        return (n + 1, 1);
    }
    // Both ends in (n, n + 1): x = n + 1/y with y in [d/(c - n d), b/(a - n b)].
    let (p, q) = simplest_between(d, c - n * d, b, a - n * b);
    (n * p + q, p)
}

fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.max(1)
}

fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.max(1)
}

/// The master's clock: ticks of `1 / ticks_per_second` seconds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Timebase {
    ticks_per_second: u64,
}

impl Timebase {
    /// The coarsest base in which every one of `times` is a whole number of ticks: the least
    /// common multiple of their denominators. `what` names them for the error message.
    pub fn common(times: &[Rational], what: &str) -> Result<Timebase, TimeError> {
        let mut q: u128 = 1;
        for r in times {
            let d = u128::from(r.den);
            q = q / gcd_u128(q, d) * d;
            if q >= u128::from(EXACT_F64_INT) {
                return Err(TimeError::BaseTooFine {
                    what: what.to_string(),
                    ticks_per_second: q,
                });
            }
        }
        // q < 2^53 was checked above.
        Ok(Timebase {
            ticks_per_second: q as u64,
        })
    }

    /// Ticks per second of this base.
    pub fn ticks_per_second(self) -> u64 {
        self.ticks_per_second
    }

    /// `r` in ticks of this base, exact; the error names `r` as seconds when it is not a
    /// whole number of ticks below 2^53.
    pub fn ticks(self, r: Rational) -> Result<u64, TimeError> {
        let q = u128::from(self.ticks_per_second);
        let scaled = u128::from(r.num) * q;
        let too_long = |ticks| TimeError::TooLong {
            seconds: r.to_string(),
            ticks,
            ticks_per_second: self.ticks_per_second,
        };
        if scaled % u128::from(r.den) != 0 {
            // Only reachable when `r` was not among the times the base was built from.
            return Err(TimeError::Syntax {
                text: r.to_string(),
                reason: "not a whole number of ticks of the time base",
            });
        }
        let ticks = scaled / u128::from(r.den);
        if ticks >= u128::from(EXACT_F64_INT) {
            return Err(too_long(ticks));
        }
        Ok(ticks as u64)
    }

    /// Seconds as the binary64 number nearest to `ticks / ticks_per_second`; exact rounding
    /// holds for `ticks < 2^53`, which [`Timebase::ticks`] and the schedule guarantee.
    pub fn seconds(self, ticks: u64) -> f64 {
        ticks as f64 / self.ticks_per_second as f64
    }

    /// `ticks` as an exact rational number of seconds.
    pub fn rational(self, ticks: u64) -> Rational {
        Rational::new(ticks, self.ticks_per_second).unwrap_or(Rational::ZERO)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rounded_decimal_period_is_read_as_its_small_fraction() {
        let (p, note) = Rational::parse_period("0.0333333333333333").expect("parses");
        assert_eq!(p, Rational::new(1, 30).expect("1/30"));
        assert!(note.expect("a note").contains("1/30"));
        let (p, _) = Rational::parse_period("0.333333333333333").expect("parses");
        assert_eq!(p, Rational::new(1, 3).expect("1/3"));
        let (p, _) = Rational::parse_period("0.00699300699300699").expect("parses");
        assert_eq!(p, Rational::new(1, 143).expect("1/143"));
        // Exact ones stay exact, with no note.
        assert_eq!(
            Rational::parse_period("0.001").expect("parses"),
            (r("1/1000"), None)
        );
        assert_eq!(
            Rational::parse_period("1/30").expect("parses"),
            (r("1/30"), None)
        );
        assert_eq!(
            Rational::parse_period("0.0000125").expect("parses"),
            (r("0.0000125"), None)
        );
        // Too few digits to be a rounded repeating decimal: exact, even with a large denominator.
        assert_eq!(
            Rational::parse_period("0.0010001").expect("parses"),
            (r("0.0010001"), None)
        );
        // Many digits but no fraction with a denominator up to 10^6 rounds to it: refused.
        let e = Rational::parse_period("0.0333333333333334").expect_err("refused");
        assert!(matches!(e, TimeError::NotAFraction { .. }), "{e}");
        assert!(e.to_string().contains("\"1/30\""), "{e}");
    }

    fn r(s: &str) -> Rational {
        Rational::parse(s).unwrap()
    }

    #[test]
    fn parses_fractions_decimals_and_exponents_exactly() {
        assert_eq!(r("1/30"), Rational::new(1, 30).unwrap());
        assert_eq!(r("0.001"), Rational::new(1, 1000).unwrap());
        assert_eq!(r("1e-3"), Rational::new(1, 1000).unwrap());
        assert_eq!(r("1E-3"), Rational::new(1, 1000).unwrap());
        assert_eq!(r(" 2.5E+1 "), Rational::integer(25));
        assert_eq!(r("3"), Rational::integer(3));
        assert_eq!(r("10/300"), Rational::new(1, 30).unwrap());
        assert_eq!(r("0.5/3"), Rational::new(1, 6).unwrap());
        assert_eq!(r(".5"), Rational::new(1, 2).unwrap());
        assert_eq!(r("5."), Rational::integer(5));
        assert_eq!(r("1000e-6"), Rational::new(1, 1000).unwrap());
        assert_eq!(r("0"), Rational::ZERO);
        assert_eq!(r("0e-400"), Rational::ZERO);
    }

    #[test]
    fn rejects_what_is_not_an_exact_time() {
        for bad in [
            "", "abc", "1/", "/3", "1e", "1e+", "1.2.3", "0x10", "1/3/4", "--1",
        ] {
            assert!(Rational::parse(bad).is_err(), "{bad:?} accepted");
        }
        assert!(matches!(
            Rational::parse("-0.1"),
            Err(TimeError::Negative { .. })
        ));
        assert!(matches!(
            Rational::parse("1/0"),
            Err(TimeError::ZeroDenominator { .. })
        ));
        assert!(matches!(
            Rational::parse("1e-40"),
            Err(TimeError::TooPrecise { .. })
        ));
        let e = Rational::parse("1//3").unwrap_err().to_string();
        assert!(e.contains("\"1//3\""), "{e}");
    }

    #[test]
    fn floats_keep_their_decimal_meaning() {
        assert_eq!(
            Rational::from_f64_decimal(0.001).unwrap(),
            Rational::new(1, 1000).unwrap()
        );
        assert_eq!(
            Rational::from_f64_decimal(10.0).unwrap(),
            Rational::integer(10)
        );
        assert_eq!(
            Rational::from_f64_decimal(0.0333).unwrap(),
            Rational::new(333, 10000).unwrap()
        );
        assert!(Rational::from_f64_decimal(f64::NAN).is_err());
        assert!(Rational::from_f64_decimal(-1.0).is_err());
    }

    #[test]
    fn display_round_trips() {
        for s in ["1/30", "0.001", "3", "2.5", "7/3", "0.125"] {
            assert_eq!(r(s).to_string(), s);
            assert_eq!(r(&r(s).to_string()), r(s));
        }
    }

    #[test]
    fn common_base_is_the_lcm_of_denominators() {
        let base = Timebase::common(&[r("1/30"), r("0.001"), r("0.005")], "test").unwrap();
        assert_eq!(base.ticks_per_second(), 3000);
        assert_eq!(base.ticks(r("1/30")).unwrap(), 100);
        assert_eq!(base.ticks(r("0.001")).unwrap(), 3);
        assert_eq!(base.ticks(r("10")).unwrap(), 30_000);
    }

    #[test]
    fn too_fine_a_base_is_refused_with_a_reason() {
        // Products of distinct primes grow past 2^53 quickly.
        let primes = [
            "1/1000003",
            "1/1000033",
            "1/1000037",
            "1/1000039",
            "1/1000081",
        ];
        let times: Vec<Rational> = primes.iter().map(|s| r(s)).collect();
        let e = Timebase::common(&times, "the periods").unwrap_err();
        assert!(e.to_string().contains("the periods"), "{e}");
    }

    #[test]
    fn seconds_are_the_correctly_rounded_quotients() {
        let base = Timebase::common(&[r("1/30"), r("1/1000")], "test").unwrap();
        for k in 0..=300u64 {
            let t = base.seconds(base.ticks(r("1/30")).unwrap() * k);
            assert_eq!(t.to_bits(), (k as f64 / 30.0).to_bits(), "k = {k}");
        }
        for k in 0..=10_000u64 {
            let t = base.seconds(base.ticks(r("1/1000")).unwrap() * k);
            assert_eq!(t.to_bits(), (k as f64 / 1000.0).to_bits(), "k = {k}");
        }
        assert_eq!(r("1/30").to_f64().to_bits(), (1.0f64 / 30.0).to_bits());
        assert_eq!(r("0.001").to_f64().to_bits(), 0.001f64.to_bits());
    }

    #[test]
    fn scaling_by_an_integer_is_exact() {
        assert_eq!(r("1/30").checked_mul_int(300), Some(Rational::integer(10)));
        assert_eq!(r("1/3").checked_mul_int(2), Some(r("2/3")));
    }
}
