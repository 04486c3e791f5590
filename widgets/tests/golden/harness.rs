//! Exact-pixel golden PNGs.
//!
//! `check("smoother/small_loop_dpr1", &pixmap)` compares the pixmap with
//! `tests/images/smoother/small_loop_dpr1.png`, pixel for pixel, as straight
//! RGBA. `SPRINGS_BLESS=1 cargo test -p springs-widgets --test golden`
//! rewrites every golden instead. On a mismatch the actual image and a diff
//! (differing pixels red on a faded copy of the golden) are written to
//! `target/golden-failures/`, and the error names how many pixels differ.

use std::path::{Path, PathBuf};

use springs_widgets::to_straight_rgba;
use tiny_skia::Pixmap;

fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn golden_path(name: &str) -> PathBuf {
    manifest_dir()
        .join("tests/images")
        .join(format!("{name}.png"))
}

fn failures_dir() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| manifest_dir().join("../target"));
    target.join("golden-failures")
}

fn blessing() -> bool {
    std::env::var("SPRINGS_BLESS").is_ok_and(|v| v == "1")
}

/// Straight RGBA, width, height of a PNG file, decoded as stored.
fn read_png(path: &Path) -> Result<(Vec<u8>, u32, u32), String> {
    let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut decoder = png::Decoder::new(std::io::BufReader::new(file));
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| "image too large".to_string())?;
    let mut buf = vec![0; size];
    let info = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
    buf.truncate(info.buffer_size());
    let rgba = match info.color_type {
        png::ColorType::Rgba => buf,
        png::ColorType::Rgb => buf
            .chunks_exact(3)
            .flat_map(|c| [c[0], c[1], c[2], 255])
            .collect(),
        other => return Err(format!("unexpected colour type {other:?}")),
    };
    Ok((rgba, info.width, info.height))
}

fn write_png(path: &Path, rgba: &[u8], w: u32, h: u32) {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).expect("create output folder");
    }
    let file = std::fs::File::create(path).expect("create PNG");
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w, h);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::High);
    let mut writer = enc.write_header().expect("PNG header");
    writer.write_image_data(rgba).expect("PNG data");
}

/// Differing pixels in red (brighter for larger differences) over a faded
/// grey copy of the golden.
fn diff_image(expected: &[u8], actual: &[u8]) -> Vec<u8> {
    expected
        .chunks_exact(4)
        .zip(actual.chunks_exact(4))
        .flat_map(|(e, a)| {
            let d = e
                .iter()
                .zip(a)
                .map(|(x, y)| x.abs_diff(*y))
                .max()
                .unwrap_or(0);
            if d == 0 {
                let l = (u16::from(e[0]) + u16::from(e[1]) + u16::from(e[2])) / 3;
                let faded = (255 - (255 - l) / 4) as u8;
                [faded, faded, faded, 255]
            } else {
                [128u8.saturating_add(d / 2).max(160), 0, 0, 255]
            }
        })
        .collect()
}

/// Every golden's name (`figure/name`, no extension) under `tests/images/`.
pub fn golden_names() -> Vec<String> {
    let root = manifest_dir().join("tests/images");
    let mut names = Vec::new();
    let figures = std::fs::read_dir(&root).unwrap_or_else(|e| panic!("{}: {e}", root.display()));
    for figure in figures.flatten() {
        let Ok(files) = std::fs::read_dir(figure.path()) else {
            continue;
        };
        for file in files.flatten() {
            let path = file.path();
            if path.extension().is_some_and(|x| x == "png") {
                if let Some(stem) = path.file_stem() {
                    let dir = figure.file_name();
                    names.push(format!(
                        "{}/{}",
                        dir.to_string_lossy(),
                        stem.to_string_lossy()
                    ));
                }
            }
        }
    }
    names
}

/// Compares `pixmap` with the golden `name` (or rewrites it when blessing);
/// the error says how they differ and where the evidence was written.
pub fn check(name: &str, pixmap: &Pixmap) -> Result<(), String> {
    let actual = to_straight_rgba(pixmap);
    let (w, h) = (pixmap.width(), pixmap.height());
    let golden = golden_path(name);
    if blessing() {
        write_png(&golden, &actual, w, h);
        return Ok(());
    }
    let out = failures_dir().join(name);
    let (expected, ew, eh) = match read_png(&golden) {
        Ok(x) => x,
        Err(e) => {
            write_png(&out.with_extension("png"), &actual, w, h);
            return Err(format!(
                "{name}: no readable golden ({e}); SPRINGS_BLESS=1 writes one"
            ));
        }
    };
    if (ew, eh) != (w, h) {
        write_png(&out.with_extension("png"), &actual, w, h);
        return Err(format!("{name}: golden is {ew}×{eh}, rendered {w}×{h}"));
    }
    let differing = expected
        .chunks_exact(4)
        .zip(actual.chunks_exact(4))
        .filter(|(e, a)| e != a)
        .count();
    if differing > 0 {
        let actual_path = out.with_extension("png");
        let diff_path = failures_dir().join(format!("{name}.diff.png"));
        write_png(&actual_path, &actual, w, h);
        write_png(&diff_path, &diff_image(&expected, &actual), w, h);
        return Err(format!(
            "{name}: {differing} of {} pixels differ from {}; actual: {}, diff: {}",
            w * h,
            golden.display(),
            actual_path.display(),
            diff_path.display()
        ));
    }
    Ok(())
}
