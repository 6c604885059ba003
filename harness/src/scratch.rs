//! Scratch folders: every one a process makes lies under one folder of its own,
//! `vsdeha-scratch-<pid>` in the system's temporary directory. A test binary's flights cached
//! for all its tests (a `static`) outlive every destructor, so the folders cannot all be removed
//! by the process that made them; instead the first scratch folder a process makes removes the
//! folders of the processes that have ended (on Linux, where `/proc` says which are running): a
//! run of the test suite writes about a gigabyte of flights, which would otherwise add up run by
//! run.

use std::path::{Path, PathBuf};
use std::sync::Once;

const PREFIX: &str = "vsdeha-scratch-";

/// This process's folder of scratch folders.
fn root() -> PathBuf {
    std::env::temp_dir().join(format!("{PREFIX}{}", std::process::id()))
}

/// The folders of ended processes, removed once per process.
fn remove_ended() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let proc = Path::new("/proc");
        if proc.join("self").is_dir() {
            remove_ended_in(&std::env::temp_dir(), |pid| proc.join(pid).exists());
        } // else no way to tell which processes run: every folder is left
    });
}

/// Removes the folders `vsdeha-scratch-<pid>` in `dir` whose process is not `running`.
fn remove_ended_in(dir: &Path, running: impl Fn(&str) -> bool) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(pid) = name.to_str().and_then(|n| n.strip_prefix(PREFIX)) else {
            continue;
        };
        if pid.parse::<u32>().is_ok() && !running(pid) && e.path().is_dir() {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

/// An empty folder `name` of this process's own (emptied if it was there), created; a name
/// with `/` makes nested folders.
pub fn folder(name: &str) -> std::io::Result<PathBuf> {
    remove_ended();
    let d = root().join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d)?;
    Ok(d)
}

/// A path `name` in this process's folder, for a file or a folder the caller makes (the folder
/// it lies in exists).
pub fn path(name: &str) -> std::io::Result<PathBuf> {
    remove_ended();
    std::fs::create_dir_all(root())?;
    Ok(root().join(name))
}

/// A scratch folder removed when dropped, a panicking test's too (it drops while unwinding).
pub struct Scratch(PathBuf);

impl Scratch {
    pub fn new(name: &str) -> std::io::Result<Scratch> {
        folder(name).map(Scratch)
    }

    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The folders of ended processes go, a running one's stay, and so do folders that only
    /// look alike (no pid, or a file); a dropped scratch folder is gone.
    #[test]
    fn the_folders_of_ended_processes_are_removed() {
        let dir = folder("sweep").unwrap();
        let names = [
            "vsdeha-scratch-11",
            "vsdeha-scratch-12",
            "vsdeha-scratch-x",
            "vsdeha-11",
            "vsdeha-scratch-13",
        ];
        for name in &names[..4] {
            std::fs::create_dir_all(dir.join(name).join("flight")).unwrap();
        }
        std::fs::write(dir.join(names[4]), "a file").unwrap();
        remove_ended_in(&dir, |pid| pid == "12");
        let left: Vec<bool> = names.iter().map(|n| dir.join(n).exists()).collect();
        assert_eq!(left, [false, true, true, true, true]);
        std::fs::remove_dir_all(&dir).unwrap();

        let s = Scratch::new("dropped").unwrap();
        let p = s.path().to_path_buf();
        assert!(p.is_dir());
        drop(s);
        assert!(!p.exists());
    }
}
