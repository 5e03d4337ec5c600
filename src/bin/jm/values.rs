//! The values the command line's options take from a fixed set, as clap
//! knows them, so that `--help` lists them and the shell completions offer
//! them (not file names): the profiles, the shapers' names, the pages of
//! `jm man`.

use clap::builder::{PossibleValue, StringValueParser, TypedValueParser};
use clap::ValueEnum;

/// A profile, as `--profile` takes it: its name in any case, with or
/// without the `jm` prefix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ProfileArg {
    #[value(name = "TylerA", alias = "jmTylerA")]
    TylerA,
    #[value(name = "TylerB", alias = "jmTylerB")]
    TylerB,
    #[value(name = "TylerC", alias = "jmTylerC")]
    TylerC,
    #[value(name = "SvH3", alias = "jmSvH3")]
    SvH3,
    #[value(name = "SvH4", alias = "jmSvH4")]
    SvH4,
    #[value(name = "TylerAC", alias = "jmTylerAC")]
    TylerAC,
}

impl From<ProfileArg> for jm::Profile {
    fn from(p: ProfileArg) -> jm::Profile {
        match p {
            ProfileArg::TylerA => jm::Profile::TylerA,
            ProfileArg::TylerB => jm::Profile::TylerB,
            ProfileArg::TylerC => jm::Profile::TylerC,
            ProfileArg::SvH3 => jm::Profile::SvH3,
            ProfileArg::SvH4 => jm::Profile::SvH4,
            ProfileArg::TylerAC => jm::Profile::TylerAC,
        }
    }
}

/// How the axes share their time, as `--sync` takes it (the library's
/// [`jm::Sync`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, ValueEnum)]
pub enum SyncArg {
    /// Every axis at the slowest axis's T (the memo's, the default).
    #[default]
    Time,
    /// Every axis on one straight line in joint space where the ends allow it (else as time).
    Phase,
    /// Each axis at its own fastest time, holding its end state after it.
    None,
}

impl From<SyncArg> for jm::Sync {
    fn from(s: SyncArg) -> jm::Sync {
        match s {
            SyncArg::Time => jm::Sync::Time,
            SyncArg::Phase => jm::Sync::Phase,
            SyncArg::None => jm::Sync::None,
        }
    }
}

/// Any text, with a set of words the completions offer for it (an option
/// that takes a list of them, `zv,none` or `zv+zvd`, is checked by the
/// command, not by clap).
#[derive(Clone)]
pub struct Words(pub &'static [&'static str]);

impl TypedValueParser for Words {
    type Value = String;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<String, clap::Error> {
        StringValueParser::new().parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(self.0.iter().map(|w| PossibleValue::new(*w))))
    }
}

/// The shapers' names (as `jm::shaper::Design` parses them) and `none`.
pub const SHAPERS: Words = Words(&[
    "zv",
    "zvd",
    "zvdd",
    "mzv",
    "ei",
    "2hump_ei",
    "3hump_ei",
    "posicast",
    "posicast_quarter",
    "posicast_double",
    "none",
]);

/// The pages of `jm man`, each in the one-word form it takes (as a
/// shell completes one word): the subcommands, and `scan`'s as
/// `scan-check` (jm-scan-check(1)).
pub const PAGES: Words = Words(&[
    "demo",
    "calc",
    "online",
    "simulate",
    "plot",
    "figures",
    "shapers",
    "scan",
    "scan-check",
    "scan-sample",
    "scan-safe",
    "scan-estop",
    "completions",
    "man",
]);

#[cfg(test)]
mod tests {
    use super::*;

    /// The pages offered are exactly the pages there are, each named as
    /// `jm man --out` names its file, without `jm-` and `.1`.
    #[test]
    fn the_pages_are_the_manuals() {
        let tree = crate::man_tree();
        let names: Vec<String> = crate::man_pages(&tree)[1..]
            .iter()
            .map(|p| {
                p.get_display_name()
                    .unwrap()
                    .trim_start_matches("jm-")
                    .to_string()
            })
            .collect();
        assert_eq!(names, PAGES.0);
    }

    /// Every profile is a value, under its own name; and every shaper.
    #[test]
    fn the_values_are_the_librarys() {
        for p in jm::Profile::ALL {
            let v = ProfileArg::from_str(p.name(), false).unwrap();
            assert_eq!(jm::Profile::from(v), p);
            let v = ProfileArg::from_str(&format!("jm{}", p.name()).to_lowercase(), true);
            assert_eq!(v.map(jm::Profile::from), Ok(p));
        }
        assert_eq!(ProfileArg::value_variants().len(), jm::Profile::ALL.len());
        let names: Vec<&str> = jm::shaper::Design::ALL.iter().map(|d| d.name()).collect();
        assert_eq!(names, SHAPERS.0[..SHAPERS.0.len() - 1]);
    }

    /// `--sync`'s values are the library's modes under the names its JSON
    /// gives them (the job files' `sync`), time the default of both.
    #[test]
    fn the_sync_values_are_the_librarys() {
        for v in SyncArg::value_variants() {
            let name = v.to_possible_value().unwrap().get_name().to_string();
            let s = jm::Sync::from(*v);
            assert_eq!(serde_json::to_value(s).unwrap(), name.as_str());
        }
        assert_eq!(SyncArg::value_variants().len(), 3);
        assert_eq!(jm::Sync::from(SyncArg::default()), jm::Sync::default());
    }
}
