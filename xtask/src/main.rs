//! xtask: jobs that are not cargo test.
fn main() {}
