//! Writing a file so that readers see either the old file or the complete new one, never a
//! truncated or half-written one (figure exports: `snapshot --out`, later the plots).
//!
//! The bytes go to a temporary file beside the target (same directory, hence same file
//! system, so the final rename is atomic), which is flushed and `fsync`ed, then renamed over
//! the target; the directory is synced so that the rename survives a crash. If anything fails
//! before the rename, or the [`AtomicFile`] is dropped without [`AtomicFile::commit`], the
//! temporary file is removed and the target is untouched.
//!
//! Every temporary file not yet renamed or removed is listed ([`remove_pending`]): the command
//! line's Ctrl-C (and SIGTERM, SIGHUP) handler removes them before the process ends, so an
//! interrupted command leaves neither a partial file nor its temporary file.
//!
//! Limits, by design: the new file gets fresh permissions (the old file's mode is not copied);
//! a symbolic link at the target is replaced by the file, not followed; a process killed by a
//! signal it cannot handle (SIGKILL) between creating and renaming leaves its hidden temporary
//! file (`.NAME.PID-N.tmp`) behind.

use std::fs::{File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard, PoisonError};

/// Distinguishes the temporary files of one process.
static NEXT_TEMP: AtomicU64 = AtomicU64::new(0);

/// The temporary files of this process not yet renamed over their targets nor removed.
/// Held while a temporary file is renamed, so that [`remove_pending`] sees each either
/// before its rename (and removes it) or after (and leaves the complete target).
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// The list of pending temporary files (a panic elsewhere while it was held leaves a list
/// that is still right: every change to it is one push or one removal).
fn pending() -> MutexGuard<'static, Vec<PathBuf>> {
    PENDING.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Drops `temp` from the pending list.
fn forget(list: &mut Vec<PathBuf>, temp: &Path) {
    list.retain(|p| p != temp);
}

/// Removes every pending temporary file of this process (those of [`AtomicFile`]s neither
/// committed nor dropped yet), and returns the list's lock: whoever ends the process on an
/// interrupt holds it until the end, so that no file is created or renamed after this.
/// Returns how many files were removed with the guard.
pub fn remove_pending() -> (usize, MutexGuard<'static, Vec<PathBuf>>) {
    remove_pending_where(|_| true)
}

/// [`remove_pending`] for the temporary files that `which` selects (the tests' own).
fn remove_pending_where(
    which: impl Fn(&Path) -> bool,
) -> (usize, MutexGuard<'static, Vec<PathBuf>>) {
    let mut list = pending();
    let mut removed = 0;
    list.retain(|temp| {
        if !which(temp) {
            return true;
        }
        if std::fs::remove_file(temp).is_ok() {
            removed += 1;
        }
        false
    });
    (removed, list)
}

/// Tries of fresh temporary names before giving up (another process would have to hold them).
const TEMP_NAME_TRIES: u32 = 16;

/// A file being written beside its target, which it replaces on [`commit`](Self::commit).
#[derive(Debug)]
pub struct AtomicFile {
    target: PathBuf,
    temp: PathBuf,
    /// `None` once committed (the temporary file then no longer exists under its name).
    writer: Option<BufWriter<File>>,
}

impl AtomicFile {
    /// Creates the temporary file beside `target`. Fails (touching nothing) when the
    /// directory does not exist or cannot be written, or `target` has no file name.
    pub fn create(target: &Path) -> io::Result<Self> {
        let name = target
            .file_name()
            .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "the path names no file"))?;
        let dir = parent_dir(target);
        let mut last_error = None;
        for _ in 0..TEMP_NAME_TRIES {
            let n = NEXT_TEMP.fetch_add(1, Ordering::Relaxed);
            let mut temp_name = std::ffi::OsString::from(".");
            temp_name.push(name);
            temp_name.push(format!(".{}-{n}.tmp", std::process::id()));
            let temp = dir.join(temp_name);
            // `create_new`: never open (and so never clobber) a file that is already there.
            // Listed as pending from before it exists until it is renamed or removed.
            let mut list = pending();
            match OpenOptions::new().write(true).create_new(true).open(&temp) {
                Ok(file) => {
                    list.push(temp.clone());
                    return Ok(Self {
                        target: target.to_path_buf(),
                        temp,
                        writer: Some(BufWriter::new(file)),
                    });
                }
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => last_error = Some(e),
                Err(e) => return Err(e),
            }
        }
        Err(last_error
            .unwrap_or_else(|| io::Error::other("no free temporary file name beside the target")))
    }

    /// The temporary file's path (hidden, beside the target).
    pub fn temp_path(&self) -> &Path {
        &self.temp
    }

    /// Flushes and syncs the temporary file, renames it over the target and syncs the
    /// directory. On an error before the rename, the temporary file is removed and the
    /// target is as it was.
    pub fn commit(mut self) -> io::Result<()> {
        let Some(writer) = self.writer.take() else {
            return Err(io::Error::other("the file was already committed"));
        };
        let result = finish(writer).and_then(|()| {
            let mut list = pending();
            if !list.contains(&self.temp) {
                // Removed by `remove_pending` (the process is being interrupted).
                return Err(io::Error::new(
                    io::ErrorKind::Interrupted,
                    "interrupted: the temporary file was removed",
                ));
            }
            let renamed = std::fs::rename(&self.temp, &self.target);
            if renamed.is_ok() {
                forget(&mut list, &self.temp);
            }
            renamed
        });
        if let Err(e) = result {
            // `remove_temp` reports its own failure inside the returned error.
            return Err(self.remove_temp(e));
        }
        sync_dir(parent_dir(&self.target))
    }

    /// Removes the temporary file after `cause`; returns `cause`, with the removal's own
    /// failure added to its message if the file could not be removed.
    fn remove_temp(&self, cause: io::Error) -> io::Error {
        let mut list = pending();
        if !list.contains(&self.temp) {
            // Already removed (an interrupt).
            return cause;
        }
        forget(&mut list, &self.temp);
        match std::fs::remove_file(&self.temp) {
            Ok(()) => cause,
            Err(e) => io::Error::new(
                cause.kind(),
                format!(
                    "{cause}; the temporary file {} could not be removed either ({e})",
                    self.temp.display()
                ),
            ),
        }
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match &mut self.writer {
            Some(w) => w.write(buf),
            None => Err(io::Error::other("the file was already committed")),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.writer {
            Some(w) => w.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for AtomicFile {
    /// Abandoned (an error on the way, or a panic): the temporary file goes.
    fn drop(&mut self) {
        if let Some(writer) = self.writer.take() {
            drop(writer);
            // Nothing can be returned from `drop`; the error that made the caller abandon the
            // file is the one it reports, and a leftover hidden file is all that can remain.
            let mut list = pending();
            if list.contains(&self.temp) {
                forget(&mut list, &self.temp);
                let _ = std::fs::remove_file(&self.temp);
            }
        }
    }
}

/// Writes `bytes` to `target` atomically (see the module documentation).
pub fn write_atomically(target: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut file = AtomicFile::create(target)?;
    file.write_all(bytes)?;
    file.commit()
}

/// The directory `path` is in (`.` for a bare file name).
fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    }
}

fn finish(writer: BufWriter<File>) -> io::Result<()> {
    let file = writer
        .into_inner()
        .map_err(io::IntoInnerError::into_error)?;
    file.sync_all()
}

/// Syncs the directory entry (the rename) to disk; a no-op where directories cannot be opened.
fn sync_dir(dir: &Path) -> io::Result<()> {
    #[cfg(unix)]
    {
        File::open(dir)?.sync_all()
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("gyrorotor-atomic-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn entries(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn commit_replaces_the_target_and_leaves_no_temporary_file() {
        let dir = scratch("commit");
        let target = dir.join("figure.png");
        std::fs::write(&target, b"old").unwrap();
        write_atomically(&target, b"new contents").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"new contents");
        assert_eq!(entries(&dir), ["figure.png"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn an_abandoned_file_leaves_the_target_untouched() {
        let dir = scratch("abandon");
        let target = dir.join("figure.png");
        std::fs::write(&target, b"old").unwrap();
        let mut file = AtomicFile::create(&target).unwrap();
        file.write_all(b"half a fig").unwrap();
        let temp = file.temp_path().to_path_buf();
        assert!(temp.exists(), "written beside the target");
        assert_eq!(temp.parent(), target.parent());
        drop(file);
        assert_eq!(std::fs::read(&target).unwrap(), b"old");
        assert_eq!(entries(&dir), ["figure.png"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failed_rename_removes_the_temporary_file() {
        // A directory where the file should go: the rename fails after all bytes are written.
        let dir = scratch("rename");
        let target = dir.join("figure.png");
        std::fs::create_dir(&target).unwrap();
        std::fs::write(target.join("inside"), b"kept").unwrap();
        let err = write_atomically(&target, b"new").unwrap_err();
        assert!(!err.to_string().is_empty());
        assert_eq!(entries(&dir), ["figure.png"]);
        assert_eq!(std::fs::read(target.join("inside")).unwrap(), b"kept");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn pending_temporary_files_are_removed_on_an_interrupt() {
        // What the Ctrl-C handler does: every file being written loses its temporary file,
        // a committed one is kept, and a commit after the interrupt writes nothing.
        let dir = scratch("interrupt");
        let done = dir.join("done.csv");
        write_atomically(&done, b"complete").unwrap();
        let mut a = AtomicFile::create(&dir.join("a.csv")).unwrap();
        a.write_all(b"half").unwrap();
        let b = AtomicFile::create(&dir.join("b.svg")).unwrap();
        assert_eq!(
            entries(&dir).len(),
            3,
            "two temporary files beside done.csv"
        );
        // Only this test's files: the other tests of this process run beside it.
        let (removed, guard) = remove_pending_where(|p| p.starts_with(&dir));
        drop(guard);
        assert_eq!(removed, 2);
        assert_eq!(entries(&dir), ["done.csv"]);
        let err = a.commit().unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::Interrupted);
        drop(b);
        assert_eq!(entries(&dir), ["done.csv"]);
        assert_eq!(std::fs::read(&done).unwrap(), b"complete");
        assert!(!pending().iter().any(|p| p.starts_with(&dir)));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_missing_directory_fails_before_writing_anything() {
        let dir = scratch("missing");
        let target = dir.join("no-such-dir").join("figure.png");
        let err = AtomicFile::create(&target).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::NotFound);
        assert!(entries(&dir).is_empty());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
