//! `--out RESULT.g2o`: the solved estimate written into a copy of the input.
//!
//! Nothing is lost: the copy keeps the input's comments, unknown lines,
//! spacing and dialect, with only the vertex lines' numbers changed
//! ([`g2o::rewrite_vertices`]). It is written to a temporary file beside the
//! target and renamed over it, so a crash mid-write leaves the old file or
//! the new one, never half of one. Naming the input itself is refused
//! unless `--force` says so: the original estimate would be gone.
//!
//! A `.json` target is written anew in the JSON graph format
//! ([`json::write_json`]), and so is a g2o target from a JSON input
//! ([`g2o::write_g2o`]): a JSON graph has no comments or spacing to keep.

use std::fs::{self, File};
use std::io::{BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

use springs_scenes::g2o::{self, Conversion, PoseGraphFile};
use springs_scenes::json;
use springs_solver::Values;

use crate::args::{Args, UsageError};
use crate::Failure;

/// Refuses `--out` naming the input (the same file, through any path or
/// link) unless `--force` is given. Run before solving, so a refusal costs
/// nothing.
pub fn check_target(args: &Args, input: &str) -> Result<(), Failure> {
    let Some(out) = args.option("out") else {
        return Ok(());
    };
    if same_file(Path::new(input), Path::new(out)) && !args.switch("force") {
        return Err(Failure::Usage(UsageError(format!(
            "--out {out} is the input file; its initial estimate would be overwritten. \
             Write elsewhere, or add --force"
        ))));
    }
    Ok(())
}

/// Writes `values` (the solve of `file`, read from `input`) into a copy of
/// `input` at `out`, through a temporary file and a rename.
pub fn write_result(
    out: &str,
    input: &str,
    file: &PoseGraphFile,
    conversion: &Conversion,
    values: &Values,
) -> Result<(), Failure> {
    let fail = |e: &dyn std::fmt::Display| Failure::Input(format!("{out}: {e}"));
    let solved = g2o::write_back(file, conversion, values).map_err(|e| fail(&e))?;
    let anew = json::is_json_path(out) || json::is_json_path(input);
    let original = if anew {
        None
    } else {
        Some(File::open(input).map_err(|e| Failure::Input(format!("{input}: {e}")))?)
    };
    let temp = temporary_beside(Path::new(out));
    let written = (|| -> Result<(), Failure> {
        let target = File::create(&temp).map_err(|e| fail(&e))?;
        let mut writer = BufWriter::new(target);
        match original {
            Some(original) => g2o::rewrite_vertices(BufReader::new(original), &solved, &mut writer)
                .map_err(|e| fail(&e))?,
            None if json::is_json_path(out) => writer
                .write_all(json::write_json(&solved).as_bytes())
                .map_err(|e| fail(&e))?,
            None => writer
                .write_all(g2o::write_g2o(&solved).as_bytes())
                .map_err(|e| fail(&e))?,
        }
        let target = writer
            .into_inner()
            .map_err(|e| fail(&e.error().to_string()))?;
        target.sync_all().map_err(|e| fail(&e))?;
        fs::rename(&temp, out).map_err(|e| fail(&e))
    })();
    if written.is_err() {
        let _ = fs::remove_file(&temp);
    }
    written
}

/// `DIR/.NAME.springs-PID.tmp`: in the target's directory, so the rename
/// stays on one file system and is atomic.
fn temporary_beside(out: &Path) -> PathBuf {
    let name = out
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let temp = format!(".{name}.springs-{}.tmp", std::process::id());
    match out.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir.join(temp),
        _ => PathBuf::from(temp),
    }
}

/// Whether two paths name one file: the same device and inode on Unix
/// (hard and symbolic links included), the same canonical path elsewhere.
/// A target that does not exist yet is never the input.
fn same_file(a: &Path, b: &Path) -> bool {
    let (Ok(ma), Ok(mb)) = (fs::metadata(a), fs::metadata(b)) else {
        return false;
    };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        ma.dev() == mb.dev() && ma.ino() == mb.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (ma, mb);
        matches!((fs::canonicalize(a), fs::canonicalize(b)), (Ok(x), Ok(y)) if x == y)
    }
}
