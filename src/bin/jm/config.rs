//! The `LIMITS.toml` format of `jm scan`.
//!
//! ```toml
//! [initial]            # the state before entry 1; each value defaults to 0
//! az = 0.0
//! el = -20000.0
//! [az]                 # and [el]: every key below but `spring` is required
//! min = -50000.0
//! max = 50000.0
//! rate_max = 20000.0
//! accel_max = 200000.0
//! inertia = 2e-9
//! torque_constant = 0.05
//! resistance = 10.0
//! spring = 0.0         # optional, default 0
//! neutral = 0.0
//! safe = 0.0
//! safing_accel = 100000.0
//! emergency_accel = 150000.0
//! ```
//! Instead of `safing_accel` and `emergency_accel`, an axis may give its
//! drives, and alpha_x and alpha_E are derived from them as the HIRDLS memo
//! does (`jm::hirdls::Motor`; `examples/drives.toml`):
//! ```toml
//! motor = { torque = 0.0025, drives = 2, working = 1 }  # working defaults to drives
//! ```
//! An unknown key or a missing required key is an error naming it, with
//! its line.

use jm::hirdls::{CheckedConfig, Config};

/// Parses and checks a configuration; the error is one line. The TOML maps
/// straight onto `jm::hirdls::Config` (its serde derive, feature "cli"),
/// which refuses unknown keys and names missing ones.
pub fn parse(path: &str, text: &str) -> Result<CheckedConfig, String> {
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let c: Config = toml::from_str(text).map_err(|e| toml_error(path, text, &e))?;
    c.check().map_err(|e| {
        let key = e.location.trim_start_matches("config ");
        format!("{path}: `{key}` {}", e.reason)
    })
}

/// A TOML error as one line: `PATH: line N: message` (the line of the
/// table or key it is about, when the parser knows it).
pub fn toml_error(path: &str, text: &str, e: &toml::de::Error) -> String {
    let msg = short_quotes(&e.message().replace('\n', " "));
    match e.span() {
        Some(span) => {
            let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
            format!("{path}: line {line}: {}", msg.trim())
        }
        None => format!("{path}: {}", msg.trim()),
    }
}

/// A parser's message with each `quoted` piece of the input (a key, a
/// value) cut to at most 80 characters (`jm::text::shorten`).
pub fn short_quotes(msg: &str) -> String {
    msg.split('`')
        .enumerate()
        .map(|(i, part)| {
            if i % 2 == 1 {
                jm::text::shorten(part)
            } else {
                part.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("`")
}
