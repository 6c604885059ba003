//! fmpy, the reference Python importer, on every packaged FMU: `fmpy validate` finds no
//! problem, and simulate_fmu with deflection steps and a hinge-moment profile runs to the end
//! with the deflection following the command. The Python side is tests/fmpy/check_fmu.py.

use std::path::PathBuf;
use std::process::Command;

fn python() -> PathBuf {
    if let Ok(p) = std::env::var("VSDEHA_PYTHON") {
        return PathBuf::from(p);
    }
    let venv = vsdeha_tests::resources()
        .join("..")
        .join(".venv/bin/python");
    assert!(
        venv.is_file(),
        "no Python with fmpy: run `bash .ci/run` (the README's test command) to create .venv"
    );
    venv
}

#[test]
fn fmpy_validates_and_simulates_every_fmu() {
    let script = vsdeha_tests::resources()
        .join("..")
        .join("tests/fmpy/check_fmu.py");
    for (id, fmu) in vsdeha_tests::packaged_fmus() {
        let out = Command::new(python())
            .arg(&script)
            .arg(&fmu)
            .output()
            .expect("python runs");
        let text = format!(
            "{}\n{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(out.status.success(), "fmpy check of {id} failed:\n{text}");
        assert!(text.contains("fmpy validate: no problems"), "{id}: {text}");
    }
}
