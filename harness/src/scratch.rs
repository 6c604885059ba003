//! Scratch folders: every one a process makes lies under one folder of its own in the system's
//! temporary directory, `vsdeha-scratch-<pid>-<ns>`, whose `.lock` the process holds locked
//! until it ends. A test binary's flights cached for all its tests (a `static`) outlive every
//! destructor, so the folders cannot all be removed by the process that made them; instead the
//! first scratch folder a process makes removes every such folder whose lock is free: its
//! process has ended. A run of the test suite writes about a gigabyte of flights and packaged
//! FMUs, which would otherwise add up run by run. A folder is only renamed to its final name
//! once its lock is held, so a process starting beside the sweep is never taken for ended.

use std::fs::File;
use std::io;
use std::path::{Component, Path, PathBuf};
use std::sync::OnceLock;

const PREFIX: &str = "vsdeha-scratch-";
const STARTING: &str = "vsdeha-scratch-starting-";
/// a folder a sweep has taken (renamed under its lock): whatever of it is left goes
const REMOVING: &str = "vsdeha-scratch-removing-";
const LOCK: &str = ".lock";

/// This process's folder and the lock that says it is in use.
struct Root {
    path: PathBuf,
    _lock: File,
}

/// This process's folder of scratch folders, made (and the ended ones removed) on first use; a
/// failure to make it stays the answer for the process.
fn root() -> io::Result<&'static Path> {
    static ROOT: OnceLock<Result<Root, (io::ErrorKind, String)>> = OnceLock::new();
    match ROOT
        .get_or_init(|| make_root(&std::env::temp_dir()).map_err(|e| (e.kind(), e.to_string())))
    {
        Ok(r) => Ok(&r.path),
        Err((kind, text)) => Err(io::Error::new(*kind, text.clone())),
    }
}

/// `e`, naming the path it is about.
fn named(e: io::Error, p: &Path) -> io::Error {
    io::Error::new(e.kind(), format!("{}: {e}", p.display()))
}

fn make_root(tmp: &Path) -> io::Result<Root> {
    remove_ended_in(tmp);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let stamp = format!("{}-{nanos}", std::process::id());
    let starting = tmp.join(format!("{STARTING}{stamp}"));
    std::fs::create_dir_all(&starting).map_err(|e| named(e, &starting))?;
    let lock_path = starting.join(LOCK);
    let path = tmp.join(format!("{PREFIX}{stamp}"));
    let locked = File::create(&lock_path)
        .and_then(|lock| lock.lock().map(|()| lock))
        .map_err(|e| named(e, &lock_path))
        .and_then(|lock| {
            std::fs::rename(&starting, &path)
                .map(|()| lock)
                .map_err(|e| named(e, &path))
        });
    match locked {
        Ok(lock) => Ok(Root { path, _lock: lock }),
        Err(e) => {
            let _ = std::fs::remove_dir_all(&starting);
            Err(e)
        }
    }
}

/// Removes the folders `vsdeha-scratch-…` in `dir` whose `.lock` no process holds: each is
/// first renamed to `vsdeha-scratch-removing-…` under its lock (one sweep wins the rename), so
/// a removal cut short leaves no lockless folder behind, and what such a removal left goes too.
/// A folder without a lock is not judged (a process only names its folder so once it holds the
/// lock), nor is one still starting.
fn remove_ended_in(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(name) = name.to_str() else {
            continue;
        };
        if !e.path().is_dir() || !name.starts_with(PREFIX) || name.starts_with(STARTING) {
            continue;
        }
        if name.starts_with(REMOVING) {
            let _ = std::fs::remove_dir_all(e.path());
            continue;
        }
        let Ok(lock) = File::open(e.path().join(LOCK)) else {
            continue;
        };
        if lock.try_lock().is_ok() {
            let taken = dir.join(format!("{REMOVING}{}", &name[PREFIX.len()..]));
            let renamed = std::fs::rename(e.path(), &taken).is_ok();
            drop(lock);
            if renamed {
                let _ = std::fs::remove_dir_all(&taken);
            }
        }
    }
}

/// `root/name`, a relative path of plain names (no `..`, nothing absolute: a scratch folder
/// never reaches outside the process's own).
fn inside(name: &str) -> io::Result<PathBuf> {
    let relative = Path::new(name);
    if name.is_empty()
        || !relative
            .components()
            .all(|c| matches!(c, Component::Normal(_)))
    {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("a scratch name is a relative path of plain names, not '{name}'"),
        ));
    }
    Ok(root()?.join(relative))
}

/// An empty folder `name` of this process's own (emptied if it was there), created; a name
/// with `/` makes nested folders. An error names the folder.
pub fn folder(name: &str) -> io::Result<PathBuf> {
    let d = inside(name)?;
    match std::fs::remove_dir_all(&d) {
        Err(e) if e.kind() != io::ErrorKind::NotFound => return Err(named(e, &d)),
        _ => {}
    }
    std::fs::create_dir_all(&d).map_err(|e| named(e, &d))?;
    Ok(d)
}

/// A path `name` in this process's folder, for a file or a folder the caller makes; the folder
/// it lies in exists.
pub fn path(name: &str) -> io::Result<PathBuf> {
    let p = inside(name)?;
    if let Some(parent) = p.parent() {
        std::fs::create_dir_all(parent).map_err(|e| named(e, parent))?;
    }
    Ok(p)
}

/// A scratch folder removed when dropped, on an error's early return too.
pub struct Scratch(PathBuf);

impl Scratch {
    pub fn new(name: &str) -> io::Result<Scratch> {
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

    /// A folder whose lock is free goes, and so does what a removal left; one whose lock is
    /// held stays, as does this process's own, one still starting, one without a lock and a
    /// file that only looks alike.
    #[test]
    fn the_folders_of_ended_processes_are_removed() {
        let dir = folder("sweep").unwrap();
        let names = [
            "vsdeha-scratch-11-1",
            "vsdeha-scratch-12-1",
            "vsdeha-scratch-starting-13-1",
            "vsdeha-scratch-14-1",
            "vsdeha-scratch-15-1",
            "vsdeha-scratch-removing-16-1",
        ];
        for name in &names[..4] {
            std::fs::create_dir_all(dir.join(name).join("flight")).unwrap();
        }
        for name in &names[..3] {
            File::create(dir.join(name).join(LOCK)).unwrap();
        }
        std::fs::write(dir.join(names[4]), "a file").unwrap();
        std::fs::create_dir_all(dir.join(names[5]).join("flight")).unwrap();
        let held = File::open(dir.join(names[1]).join(LOCK)).unwrap();
        held.lock().unwrap();
        remove_ended_in(&dir);
        let left: Vec<bool> = names.iter().map(|n| dir.join(n).exists()).collect();
        assert_eq!(left, [false, true, true, true, true, false]);
        assert!(!dir.join("vsdeha-scratch-removing-11-1").exists());
        drop(held);
        remove_ended_in(&dir);
        assert!(!dir.join(names[1]).exists());
        std::fs::remove_dir_all(&dir).unwrap();

        // this process's own folder is held: a sweep leaves it
        let own = root().unwrap();
        remove_ended_in(own.parent().unwrap());
        assert!(own.join(LOCK).is_file());

        let s = Scratch::new("dropped").unwrap();
        let p = s.path().to_path_buf();
        assert!(p.is_dir());
        drop(s);
        assert!(!p.exists());
    }

    #[test]
    fn a_name_reaching_outside_is_refused() {
        for name in ["", "/tmp/x", "../x", "a/../../x", "."] {
            let e = folder(name).unwrap_err();
            assert_eq!(e.kind(), io::ErrorKind::InvalidInput, "{name}");
            assert!(path(name).is_err(), "{name}");
        }
        assert!(folder("a/b").unwrap().ends_with("a/b"));
    }
}
