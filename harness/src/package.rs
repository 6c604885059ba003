//! `vsdeha package`: builds every actuator FMU of the family (`vsdeha.fmu`, `ideal.fmu`, …)
//! from the one release cdylib, each with its model description, the resources it reads, and a
//! short HTML page of its variables.

use clap::Args;
use std::io::Write;
use std::path::{Path, PathBuf};
use vsdeha::fmi::model::{FmuModel, ModelKind};
use vsdeha::fmi::model_description::model_description;

#[derive(Args)]
pub struct PackageArgs {
    /// output directory
    #[arg(long, default_value = "out/fmu")]
    pub out: PathBuf,
    /// the cdylib to package (default: next to this executable, built with it)
    #[arg(long)]
    pub library: Option<PathBuf>,
}

/// The cdylib next to the running executable (`target/<profile>/libvsdeha.so`), built first.
///
/// Cargo builds a dependency's `cdylib` only when that crate itself is built, not when the
/// harness that depends on it is; so, run from a checkout, this asks cargo for it (a no-op when
/// it is up to date), with the same profile and target directory as the running executable,
/// once per process.
pub fn default_library() -> Result<PathBuf, String> {
    // once per process: the roll-turn resolves every actuator, the sweep its SHA again
    static BUILT: std::sync::OnceLock<Result<PathBuf, String>> = std::sync::OnceLock::new();
    BUILT.get_or_init(build_default_library).clone()
}

/// Where cargo puts the FMU's cdylib for the program `exe`: its profile directory (a test
/// executable lives one level down, in target/<profile>/deps).
pub fn library_beside(exe: &Path) -> PathBuf {
    let dir = exe.parent().unwrap_or(Path::new("."));
    let dir = if dir.file_name().is_some_and(|n| n == "deps") {
        dir.parent().unwrap_or(dir)
    } else {
        dir
    };
    dir.join(format!(
        "{}vsdeha{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ))
}

fn build_default_library() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let lib = library_beside(&exe);
    let dir = lib.parent().ok_or("executable has no directory")?;
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("Cargo.toml");
    if manifest.is_file() {
        let profile = dir
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("release");
        let target_dir = dir
            .parent()
            .ok_or("executable is not in a target directory")?;
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = std::process::Command::new(cargo);
        cmd.args([
            "build",
            "--quiet",
            "-p",
            "vsdeha-fmu",
            "--lib",
            "--manifest-path",
        ])
        .arg(&manifest)
        .arg("--target-dir")
        .arg(target_dir);
        match profile {
            "release" => {
                cmd.arg("--release");
            }
            "debug" => {}
            other => {
                cmd.args(["--profile", other]);
            }
        }
        eprintln!("building the FMU library (cargo build -p vsdeha-fmu --lib, profile {profile})");
        let status = cmd
            .status()
            .map_err(|e| format!("cannot run cargo to build the FMU library: {e}"))?;
        if !status.success() {
            return Err("building the FMU library failed (see cargo's messages above)".into());
        }
    }
    if lib.is_file() {
        Ok(lib)
    } else {
        Err(format!(
            "{} not found: build it with `cargo build --release -p vsdeha-fmu`, or pass --library",
            lib.display()
        ))
    }
}

fn platform_dir() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("windows", _) => "win64",
        ("macos", _) => "darwin64",
        _ => "linux64",
    }
}

pub fn documentation_html(model: &dyn FmuModel) -> String {
    let info = model.info();
    let mut rows = String::new();
    for v in model.variables() {
        let (causality, t) = (v.causality.as_str(), v.var_type.as_str());
        let start = v.start.map(|s| format!("{s}")).unwrap_or_default();
        rows.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{causality}</td><td>{t}</td><td>{}</td><td>{start}</td><td>{}</td></tr>\n",
            v.name,
            v.value_reference,
            v.unit.unwrap_or(""),
            v.description
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title></head><body>\n<h1>{name}</h1>\n<p>{desc}</p>\n\
         <p>FMI 2.0 co-simulation. All quantities in SI units; display units in the model description. \
         Communication steps of any length are divided into internal steps of <code>internal_step</code>.</p>\n\
         <table border=\"1\" cellpadding=\"3\"><tr><th>name</th><th>value reference</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n</body></html>\n",
        name = info.model_name,
        desc = info.description
    )
}

/// An instance of the model made from the repository's resources (for its model description,
/// whose start values come from the model's configuration file there).
pub fn model_from(kind: &ModelKind, resources: &Path) -> Result<Box<dyn FmuModel>, String> {
    (kind.instantiate)(resources).map_err(|e| format!("{}: {e}", kind.identifier))
}

/// The actuator kind of this identifier, or an error listing them.
pub fn kind(identifier: &str) -> Result<&'static ModelKind, String> {
    vsdeha::fmi::model_by_identifier(identifier).ok_or_else(|| {
        format!(
            "no FMU named '{identifier}' (this project packages {})",
            identifiers().join(", ")
        )
    })
}

/// Every FMU identifier the project packages.
pub fn identifiers() -> Vec<&'static str> {
    vsdeha::fmi::MODELS.iter().map(|m| m.identifier).collect()
}

/// Writes `out/<identifier>.fmu` for the model `kind` with the library `lib`; returns its path.
fn write_fmu(
    kind: &ModelKind,
    resources: &Path,
    out: &Path,
    lib_bytes: &[u8],
) -> Result<PathBuf, String> {
    let id = kind.identifier;
    let model = model_from(kind, resources)?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let path = out.join(format!("{id}.fmu"));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<(), String> {
        zip.start_file(name, opts).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())
    };
    add(
        "modelDescription.xml",
        model_description(model.as_ref()).as_bytes(),
    )?;
    add(
        &format!(
            "binaries/{}/{id}{}",
            platform_dir(),
            std::env::consts::DLL_SUFFIX
        ),
        lib_bytes,
    )?;
    add(
        "documentation/index.html",
        documentation_html(model.as_ref()).as_bytes(),
    )?;
    for rel in kind.resources {
        let src = resources.join(rel);
        let bytes = std::fs::read(&src).map_err(|e| format!("{}: {e}", src.display()))?;
        add(&format!("resources/{rel}"), &bytes)?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}

fn library_bytes(library: Option<&Path>) -> Result<Vec<u8>, String> {
    let lib = match library {
        Some(l) => l.to_owned(),
        None => default_library()?,
    };
    std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))
}

/// Writes `out/<identifier>.fmu` for the named model; returns its path.
pub fn package(
    identifier: &str,
    resources: &Path,
    out: &Path,
    library: Option<&Path>,
) -> Result<PathBuf, String> {
    let kind = kind(identifier)?;
    write_fmu(kind, resources, out, &library_bytes(library)?)
}

/// Writes every FMU of the family into `out`; returns their paths.
pub fn package_all(
    resources: &Path,
    out: &Path,
    library: Option<&Path>,
) -> Result<Vec<PathBuf>, String> {
    let lib = library_bytes(library)?;
    vsdeha::fmi::MODELS
        .iter()
        .map(|k| write_fmu(k, resources, out, &lib))
        .collect()
}

pub fn run(resources: &Path, a: PackageArgs) -> Result<(), String> {
    for path in package_all(resources, &a.out, a.library.as_deref())? {
        println!("wrote {}", path.display());
    }
    Ok(())
}
