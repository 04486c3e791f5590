//! Every number the chapter cites, beside ours.
//!
//! ```text
//! cargo run --release -p springs-scenes --example calibrate
//! ```
//!
//! `ratio` is ours / chapter; `✓` marks an exact match or a calibrated one
//! within ±25 %, `!` one that cannot match (the note says why).

use springs_scenes::chapter::chapter_numbers;

fn main() {
    let numbers = match chapter_numbers() {
        Ok(n) => n,
        Err(e) => {
            eprintln!("calibrate: {e}");
            std::process::exit(1);
        }
    };
    println!("{:<46} {:>12} {:>12} {:>8}", "number", "chapter", "ours", "ratio");
    for n in &numbers {
        let ratio = n.ratio().map_or("—".to_string(), |r| format!("{r:.3}"));
        let mark = if n.note.is_some() {
            "!"
        } else if n.agrees() {
            "✓"
        } else {
            "✗"
        };
        println!(
            "{:<46} {:>12} {:>12} {:>8} {mark}{}",
            n.name,
            fmt(n.chapter),
            fmt(n.ours),
            ratio,
            if n.exact { " exact" } else { "" }
        );
    }
    for n in numbers.iter().filter(|n| n.note.is_some()) {
        println!("! {}: {}", n.name, n.note.unwrap_or_default());
    }
}

fn fmt(v: f64) -> String {
    if v != 0.0 && (v.abs() < 0.01 || v.abs() >= 1e5) {
        format!("{v:.3e}")
    } else {
        format!("{v:.4}")
    }
}
