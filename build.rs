//! With feature "capi": generates `jmInclude.h`, `jmShaper.h`, `jmOnline.h`,
//! `jmLimited.h` and `hirdls.h` with cbindgen into `OUT_DIR`, normalised to
//! C89-clean text, with the legacy macros (`PI`, `MAXNAXES`) guarded and
//! every other macro checked to be jm's. The committed copy in `include/`
//! is held to it by the test `ffi::header::committed_headers_are_current`;
//! `JM_UPDATE_HEADERS=1 cargo build --features capi` rewrites the committed
//! copy.

#[cfg(feature = "capi")]
use std::path::{Path, PathBuf};

/// cbindgen's raw C has two things `gcc -std=c89 -pedantic` rejects: a comma
/// after the last enumerator, and `//` comments (after `#endif`, and on the
/// `extern "C"` guard). This turns both into C89.
#[cfg(feature = "capi")]
fn c89(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    let lines: Vec<&str> = raw.lines().collect();
    let mut in_comment = false;
    for (i, line) in lines.iter().enumerate() {
        let next = lines.get(i + 1).map(|l| l.trim_start()).unwrap_or("");
        let mut l = line.to_string();
        // Last enumerator: "  jmSvH4," followed by "};"
        if next.starts_with('}') && l.trim_end().ends_with(',') && !l.trim_start().starts_with("/*")
        {
            l = l.trim_end().trim_end_matches(',').to_string();
        }
        // Inside a block comment `//` is text (a C89 compiler reads it so).
        match l.trim() {
            "/*" => in_comment = true,
            "*/" => in_comment = false,
            _ => {}
        }
        if in_comment {
            out.push_str(l.trim_end());
            out.push('\n');
            continue;
        }
        if let Some(pos) = l.find("//") {
            let (code, comment) = l.split_at(pos);
            l = format!("{}/* {} */", code, comment.trim_start_matches('/').trim());
        }
        out.push_str(l.trim_end());
        out.push('\n');
    }
    out
}

/// cbindgen copies each doc comment whole; the Rust-only parts read as
/// garbage in C. Inside each comment this drops the Rust code blocks
/// (the doctests), turns a Markdown heading `# Safety` into `Safety:`,
/// and an intra-doc link ``[`Foo`]`` (or ``[`Foo`](path)``) into `` `Foo` ``.
#[cfg(feature = "capi")]
fn c_docs(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    let (mut in_comment, mut in_code) = (false, false);
    let mut blank = false;
    for line in raw.lines() {
        let t = line.trim_start();
        if !in_comment && t == "/*" {
            in_comment = true;
        } else if in_comment && t == "*/" {
            in_comment = false;
            in_code = false;
            // No blank line before the end of the comment.
            while out.len() > 1 {
                let start = out[..out.len() - 1].rfind('\n').map_or(0, |p| p + 1);
                if !out[start..].trim().is_empty() {
                    break;
                }
                out.truncate(start);
            }
        } else if in_comment {
            if t.starts_with("```") {
                in_code = !in_code;
                continue;
            }
            if in_code {
                continue;
            }
            let indent = &line[..line.len() - t.len()];
            let text = match t.strip_prefix("# ") {
                Some(h) => format!("{h}:"),
                None => links(t),
            };
            let is_blank = text.is_empty();
            if is_blank && blank {
                continue;
            }
            blank = is_blank;
            out.push_str(indent);
            out.push_str(&text);
            out.push('\n');
            continue;
        }
        blank = false;
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// The macros the legacy header defines under names that are not jm's:
/// each is kept for the memo's callers, beside its namespaced `JM_` twin.
#[cfg(feature = "capi")]
const LEGACY_MACROS: [&str; 2] = ["PI", "MAXNAXES"];

/// Wraps each `#define` of a [`LEGACY_MACROS`] name in `#ifndef NAME` …
/// `#endif`, so that a caller who defined the name before the include
/// keeps its own (no redefinition, no warning). Then checks the header's
/// hygiene: every other macro it defines is namespaced (`JM_`, `jm`,
/// `HIRDLS_`); a new un-namespaced one fails the build.
#[cfg(feature = "capi")]
fn guard_legacy(text: &str, header: &str) -> String {
    let mut out = String::with_capacity(text.len() + 64);
    for line in text.lines() {
        let name = line
            .strip_prefix("#define ")
            .and_then(|rest| rest.split_whitespace().next());
        match name {
            Some(n) if LEGACY_MACROS.contains(&n) => {
                out.push_str(&format!("#ifndef {n}\n{line}\n#endif\n"));
            }
            Some(n) => {
                assert!(
                    ["JM_", "jm", "HIRDLS_"].iter().any(|p| n.starts_with(p)),
                    "{header} defines the macro {n}, outside jm's names (JM_..., jm..., \
                     HIRDLS_...): rename it, or list it in LEGACY_MACROS"
                );
                out.push_str(line);
                out.push('\n');
            }
            None => {
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    out
}

/// ``[`Foo`]`` and ``[`Foo`](path)`` as `` `Foo` ``.
#[cfg(feature = "capi")]
fn links(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while let Some(i) = rest.find("[`") {
        let Some(j) = rest[i + 2..].find("`]") else {
            break;
        };
        out.push_str(&rest[..i]);
        out.push('`');
        out.push_str(&rest[i + 2..i + 2 + j]);
        out.push('`');
        rest = &rest[i + 2 + j + 2..];
        if rest.starts_with('(') {
            if let Some(k) = rest.find(')') {
                rest = &rest[k + 1..];
            }
        }
    }
    out.push_str(rest);
    out
}

#[cfg(feature = "capi")]
fn generate(crate_dir: &Path, config: &str, sources: &[&str], out: &Path) {
    let config = cbindgen::Config::from_file(crate_dir.join(config)).expect("cbindgen config");
    let mut raw = Vec::new();
    let mut builder = cbindgen::Builder::new().with_config(config);
    for s in sources {
        builder = builder.with_src(crate_dir.join(s));
    }
    builder
        .generate()
        .expect("cbindgen could not generate the header")
        .write(&mut raw);
    let text = guard_legacy(
        &c89(&c_docs(
            &String::from_utf8(raw).expect("cbindgen writes UTF-8"),
        )),
        &out.file_name().unwrap().to_string_lossy(),
    );
    std::fs::write(out, text).expect("write header");
}

fn main() {
    // Without the C ABI there is nothing to generate (and no cbindgen).
    #[cfg(feature = "capi")]
    capi();
}

/// The headers. (The shared library's SONAME is a link argument of the
/// `cargo rustc` that builds it: `make`, `tests/c_suite.rs`.)
#[cfg(feature = "capi")]
fn capi() {
    let crate_dir = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    for f in [
        "cbindgen.toml",
        "cbindgen-hirdls.toml",
        "cbindgen-shaper.toml",
        "cbindgen-online.toml",
        "cbindgen-limited.toml",
        "src/ffi/shaper.rs",
        "src/ffi/limited.rs",
        "src/ffi/online.rs",
        "src/ffi/hirdls.rs",
        "src/ffi/mod.rs",
        "src/ffi/types.rs",
        "build.rs",
    ] {
        println!("cargo:rerun-if-changed={f}");
    }
    println!("cargo:rerun-if-env-changed=JM_UPDATE_HEADERS");
    let headers = [
        (
            "jmInclude.h",
            "cbindgen.toml",
            &["src/ffi/mod.rs", "src/ffi/types.rs"][..],
        ),
        (
            "jmShaper.h",
            "cbindgen-shaper.toml",
            &["src/ffi/shaper.rs"][..],
        ),
        (
            "jmOnline.h",
            "cbindgen-online.toml",
            &["src/ffi/online.rs"][..],
        ),
        (
            "jmLimited.h",
            "cbindgen-limited.toml",
            &["src/ffi/limited.rs"][..],
        ),
        // The HIRDLS structs are the C layer's own (converted at the
        // boundary), so the header is that file's alone.
        (
            "hirdls.h",
            "cbindgen-hirdls.toml",
            &["src/ffi/hirdls.rs"][..],
        ),
    ];
    for (name, config, sources) in headers {
        let generated = out_dir.join(name);
        generate(&crate_dir, config, sources, &generated);
        if std::env::var_os("JM_UPDATE_HEADERS").is_some() {
            std::fs::create_dir_all(crate_dir.join("include")).unwrap();
            std::fs::copy(&generated, crate_dir.join("include").join(name)).unwrap();
        }
    }
}
