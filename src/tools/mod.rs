//! Layer 5, the tools built on the public API: the memo's [`demo`], the
//! plant [`sim`]ulator, the HIRDLS scan tables ([`hirdls`]), the
//! identification of resonant modes from a measurement ([`identify`]) and, for the
//! command line, [`json`] output. They use the layers below and never each
//! other's internals, except that HIRDLS writes through `json`.

pub mod demo;
pub mod hirdls;
pub mod identify;
#[cfg(feature = "cli")]
pub mod json;
pub mod sim;
