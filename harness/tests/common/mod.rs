//! What the `vsdeha` command's tests share: the repository, a scratch folder, and the program
//! run from the repository's root as the README's commands run it.

use std::path::PathBuf;
use std::process::{Command, Output};

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[allow(dead_code)] // every test binary compiles this module; not every one uses each helper
pub fn resources() -> PathBuf {
    repo().join("resources")
}

/// An empty folder of this test process's own, `<what>-<name>` among its scratch folders.
pub fn scratch(what: &str, name: &str) -> PathBuf {
    vsdeha_harness::scratch::folder(&format!("{what}-{name}")).expect("a scratch folder")
}

/// The program with `args`, from the repository's root, no backtrace asked for.
pub fn vsdeha(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_vsdeha"))
        .current_dir(repo())
        .args(args)
        .env_remove("RUST_BACKTRACE")
        .output()
        .expect("vsdeha runs")
}

/// The program with `args` and then `engine` (where its cases run), which must succeed.
#[allow(dead_code)] // every test binary compiles this module; not every one uses each helper
pub fn succeeds_on(args: &[&str], engine: &[&str]) {
    let all: Vec<&str> = args.iter().chain(engine).copied().collect();
    let o = vsdeha(&all);
    assert!(
        o.status.success(),
        "{engine:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}
