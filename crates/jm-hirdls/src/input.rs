//! Reading a text input (a configuration, a job file, a scan table) with a
//! size cap checked before the text is held in memory.
//!
//! A TOML parser takes several bytes of memory per byte of input before it
//! can check anything, and a scan table's entries and motion take more
//! again: an input far larger than any real one would exhaust memory
//! instead of being refused. [`read_text`] refuses a file whose length is
//! above the cap at once, and reads at most the cap plus one byte from a
//! file or stream, so a pipe or standard input is bounded too; the buffer
//! grows fallibly. The command line and the Python package read their
//! inputs through it.

use std::io::Read;
use std::path::Path;

/// The largest configuration (`LIMITS.toml`) or job file read: 4 MiB,
/// some thousand times any real one (a configuration is about 1 KiB, a job
/// of six axes a few).
///
/// ```
/// assert_eq!(jm_hirdls::MAX_CONFIG_BYTES, 4 * 1024 * 1024);
/// ```
pub const MAX_CONFIG_BYTES: u64 = 4 << 20;

/// The largest scan table (CSV) read: 16 MiB, half a million entries of
/// 30 characters (a HIRDLS table has hundreds). Its entries and motion take
/// up to about 20 bytes of memory per byte of text.
///
/// ```
/// assert_eq!(jm_hirdls::MAX_TABLE_BYTES, 16 * 1024 * 1024);
/// ```
pub const MAX_TABLE_BYTES: u64 = 16 << 20;

/// Why a text input was not read; its message starts with the input's
/// name.
///
/// ```
/// let e = jm_hirdls::read_text("/no/such/file.toml", 100).unwrap_err();
/// assert!(e.to_string().starts_with("/no/such/file.toml: "));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ReadError {
    /// The file could not be opened or read.
    #[error("{name}: {source}")]
    Io {
        /// The path (or `stdin`).
        name: String,
        /// The system's error.
        source: std::io::Error,
    },
    /// The input is longer than the cap.
    #[error("{name}: larger than {}, the limit for this input; refused unread", size(*.limit))]
    TooLarge {
        /// The path (or `stdin`).
        name: String,
        /// The cap, in bytes.
        limit: u64,
    },
    /// The input is not UTF-8 text.
    #[error("{name}: not UTF-8 text (byte {offset})")]
    NotUtf8 {
        /// The path (or `stdin`).
        name: String,
        /// The offset of the first byte that is not.
        offset: usize,
    },
    /// The memory for the text could not be had.
    #[error("{name}: the text does not fit in memory")]
    OutOfMemory {
        /// The path (or `stdin`).
        name: String,
    },
}

/// A byte count as people write it: `4 MiB`, `1000 bytes`.
fn size(bytes: u64) -> String {
    if bytes >= 1 << 20 && bytes.is_multiple_of(1 << 20) {
        format!("{} MiB", bytes >> 20)
    } else if bytes >= 1 << 10 && bytes.is_multiple_of(1 << 10) {
        format!("{} KiB", bytes >> 10)
    } else {
        format!("{bytes} bytes")
    }
}

/// Reads the file at `path` as UTF-8 text of at most `limit` bytes
/// ([`MAX_CONFIG_BYTES`], [`MAX_TABLE_BYTES`]): a file longer than that is
/// [`ReadError::TooLarge`] before any of it is read; a file that grows while
/// it is read, or a device or pipe, is read no further than `limit + 1`
/// bytes. Errors name `path`.
///
/// ```
/// let path = std::env::temp_dir().join(format!("jm-read-text-{}.toml", std::process::id()));
/// std::fs::write(&path, "x = 1\n")?;
/// assert_eq!(jm_hirdls::read_text(&path, 6)?, "x = 1\n");
/// let e = jm_hirdls::read_text(&path, 5).unwrap_err();
/// assert!(e.to_string().ends_with(": larger than 5 bytes, the limit for this input; refused unread"));
/// # std::fs::remove_file(&path)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn read_text(path: impl AsRef<Path>, limit: u64) -> Result<String, ReadError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let io = |source| ReadError::Io {
        name: name.clone(),
        source,
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let len = file.metadata().map_err(io)?.len();
    if len > limit {
        return Err(ReadError::TooLarge { name, limit });
    }
    read_bounded(file, &name, limit)
}

/// Reads `input` to its end as UTF-8 text of at most `limit` bytes, taking
/// no more than `limit + 1` bytes from it (standard input, a pipe); errors
/// name `name`.
///
/// ```
/// use jm_hirdls::{read_bounded, ReadError};
/// assert_eq!(read_bounded(&b"dt,az"[..], "stdin", 5).unwrap(), "dt,az");
/// let e = read_bounded(&b"dt,az,el"[..], "stdin", 5).unwrap_err();
/// assert!(matches!(e, ReadError::TooLarge { limit: 5, .. }));
/// let e = read_bounded(&b"dt\xff"[..], "stdin", 5).unwrap_err();
/// assert_eq!(e.to_string(), "stdin: not UTF-8 text (byte 2)");
/// ```
pub fn read_bounded(input: impl Read, name: &str, limit: u64) -> Result<String, ReadError> {
    let mut input = input.take(limit.saturating_add(1));
    let mut text: Vec<u8> = Vec::new();
    let mut chunk = [0u8; 1 << 16];
    loop {
        let n = match input.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(source) => {
                return Err(ReadError::Io {
                    name: name.to_string(),
                    source,
                })
            }
        };
        if text.len() as u64 + n as u64 > limit {
            return Err(ReadError::TooLarge {
                name: name.to_string(),
                limit,
            });
        }
        text.try_reserve(n).map_err(|_| ReadError::OutOfMemory {
            name: name.to_string(),
        })?;
        text.extend_from_slice(&chunk[..n]);
    }
    String::from_utf8(text).map_err(|e| ReadError::NotUtf8 {
        name: name.to_string(),
        offset: e.utf8_error().valid_up_to(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A reader that yields `n` bytes of `x`, one chunk at a time, and
    /// counts what it gave.
    struct Endless<'a> {
        given: &'a mut u64,
    }

    impl Read for Endless<'_> {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            buf.fill(b'x');
            *self.given += buf.len() as u64;
            Ok(buf.len())
        }
    }

    /// An endless stream is refused after the cap plus one byte, never
    /// read further.
    #[test]
    fn an_endless_stream_is_read_no_further_than_the_cap() {
        let mut given = 0;
        let e = read_bounded(Endless { given: &mut given }, "stdin", 100_000).unwrap_err();
        assert_eq!(
            e.to_string(),
            "stdin: larger than 100000 bytes, the limit for this input; refused unread"
        );
        assert_eq!(given, 100_001);
        let mut given = 0;
        let e = read_bounded(Endless { given: &mut given }, "-", MAX_CONFIG_BYTES).unwrap_err();
        assert!(
            e.to_string().contains("larger than 4 MiB, the limit"),
            "{e}"
        );
        assert_eq!(given, MAX_CONFIG_BYTES + 1);
    }

    #[test]
    fn sizes_read_as_written() {
        assert_eq!(size(MAX_TABLE_BYTES), "16 MiB");
        assert_eq!(size(2048), "2 KiB");
        assert_eq!(size(1000), "1000 bytes");
    }

    /// A file above the cap is refused on its length alone (a sparse file of
    /// 1 GiB takes no time to refuse); one at the cap is read whole.
    #[test]
    fn a_file_is_refused_on_its_length() {
        let dir = std::env::temp_dir().join(format!("jm-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let big = dir.join("big.toml");
        let f = std::fs::File::create(&big).unwrap();
        f.set_len(1 << 30).unwrap();
        let e = read_text(&big, MAX_CONFIG_BYTES).unwrap_err();
        assert!(
            matches!(
                e,
                ReadError::TooLarge {
                    limit: MAX_CONFIG_BYTES,
                    ..
                }
            ),
            "{e}"
        );
        assert_eq!(
            e.to_string(),
            format!(
                "{}: larger than 4 MiB, the limit for this input; refused unread",
                big.display()
            )
        );
        let at = dir.join("at.csv");
        std::fs::write(&at, "a".repeat(1000)).unwrap();
        assert_eq!(read_text(&at, 1000).unwrap().len(), 1000);
        assert!(matches!(
            read_text(&at, 999),
            Err(ReadError::TooLarge { .. })
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
