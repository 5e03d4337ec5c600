//! The C ABI (filled in by the libjm work).
