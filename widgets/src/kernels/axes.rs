//! One plot axis: a value range mapped onto a pixel span, linear or in
//! decades, with its ticks and their labels.

/// A value range `[lo, hi]` mapped onto pixels `a → b` (b < a for a y axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct AxisMap {
    lo: f64,
    hi: f64,
    log: bool,
    a: f32,
    b: f32,
}

/// A tick: its value, label (for major ticks) and position.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Tick {
    pub value: f64,
    pub px: f32,
    pub label: Option<String>,
}

impl AxisMap {
    /// Ranges that are not finite, empty, or (log) not positive are
    /// replaced by `[0, 1]` (log: `[1, 10]`).
    pub fn new(lo: f64, hi: f64, log: bool, a: f32, b: f32) -> AxisMap {
        let ok = lo.is_finite() && hi.is_finite() && hi > lo && (!log || lo > 0.0);
        let (lo, hi) = match (ok, log) {
            (true, _) => (lo, hi),
            (false, true) => (1.0, 10.0),
            (false, false) => (0.0, 1.0),
        };
        let clean = |v: f32| if v.is_finite() { v } else { 0.0 };
        AxisMap {
            lo,
            hi,
            log,
            a: clean(a),
            b: clean(b),
        }
    }

    pub fn is_log(&self) -> bool {
        self.log
    }

    fn t(&self, v: f64) -> f64 {
        if self.log {
            (libm::log10(v) - libm::log10(self.lo)) / (libm::log10(self.hi) - libm::log10(self.lo))
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }

    /// Pixel position of `v`; on a log axis `v ≤ 0` maps far past `lo`
    /// (so a clipped curve drops to the axis), NaN stays NaN.
    pub fn px(&self, v: f64) -> f32 {
        if v.is_nan() {
            return f32::NAN;
        }
        let t = if self.log && v <= 0.0 {
            -1e3
        } else {
            self.t(v).clamp(-1e3, 1e3)
        };
        self.a + (self.b - self.a) * t as f32
    }

    /// The value at pixel `px`, clamped to the range.
    pub fn value(&self, px: f32) -> f64 {
        let span = self.b - self.a;
        let t = if span.abs() > 1e-6 {
            f64::from((px - self.a) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        if self.log {
            let (l, h) = (libm::log10(self.lo), libm::log10(self.hi));
            libm::pow(10.0, l + t * (h - l))
        } else {
            self.lo + t * (self.hi - self.lo)
        }
    }

    /// `n` sample values spread evenly in pixels from `lo` to `hi`.
    pub fn samples(&self, n: usize) -> Vec<f64> {
        let n = n.clamp(2, 4096);
        (0..n)
            .map(|i| {
                let t = i as f64 / (n - 1) as f64;
                if self.log {
                    let (l, h) = (libm::log10(self.lo), libm::log10(self.hi));
                    libm::pow(10.0, l + t * (h - l))
                } else {
                    self.lo + t * (self.hi - self.lo)
                }
            })
            .collect()
    }

    /// Major ticks with labels and (log axes) unlabelled minor ticks at
    /// 2…9 × 10ⁿ.
    pub fn ticks(&self) -> Vec<Tick> {
        if self.log {
            self.log_ticks()
        } else {
            // About one labelled tick per 45 px, at least 3.
            let n = (f64::from((self.b - self.a).abs()) / 45.0).clamp(3.0, 12.0);
            self.linear_ticks(n)
        }
    }

    fn linear_ticks(&self, n: f64) -> Vec<Tick> {
        let step = nice_step((self.hi - self.lo) / n);
        let first = libm::ceil(self.lo / step - 1e-9);
        let mut out = Vec::new();
        for i in 0..40 {
            let v = (first + f64::from(i)) * step;
            if v > self.hi + 1e-9 * step {
                break;
            }
            out.push(Tick {
                value: v,
                px: self.px(v),
                label: Some(format_number(v, step)),
            });
        }
        out
    }

    fn log_ticks(&self) -> Vec<Tick> {
        let (l, h) = (libm::log10(self.lo), libm::log10(self.hi));
        let (first, last) = (libm::floor(l + 1e-9) as i32, libm::ceil(h - 1e-9) as i32);
        let decades = (last - first).max(1);
        let every = if decades > 6 { 2 } else { 1 };
        let mut out = Vec::new();
        for k in first..=last {
            let base = libm::pow(10.0, f64::from(k));
            for m in 1..=9 {
                let v = base * f64::from(m);
                if v < self.lo * (1.0 - 1e-9) || v > self.hi * (1.0 + 1e-9) {
                    continue;
                }
                let label = (m == 1 && k.rem_euclid(every) == 0).then(|| decade_label(k));
                out.push(Tick {
                    value: v,
                    px: self.px(v),
                    label,
                });
            }
        }
        out
    }
}

/// 1, 2 or 5 × 10ⁿ, the nearest at or above `raw`.
pub(crate) fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let p = libm::pow(10.0, libm::floor(libm::log10(raw)));
    let m = raw / p;
    let k = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    k * p
}

/// A tick value with as many decimals as its step needs; `−` for minus.
pub(crate) fn format_number(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-libm::floor(libm::log10(step) + 1e-9)).clamp(0.0, 6.0) as usize
    };
    let v = if v.abs() < 1e-12 * step.max(1e-300) {
        0.0
    } else {
        v
    };
    let s = format!("{v:.decimals$}");
    s.replace('-', "−")
}

/// `0.01`, `0.1`, `1`, `10`, `100`, `1000`; beyond that `10⁴`, `10⁻³`.
pub(crate) fn decade_label(k: i32) -> String {
    match k {
        -2 => "0.01".into(),
        -1 => "0.1".into(),
        0 => "1".into(),
        1 => "10".into(),
        2 => "100".into(),
        3 => "1000".into(),
        _ => crate::format::decade(k),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_both_ways() {
        let x = AxisMap::new(0.0, 40.0, false, 10.0, 210.0);
        assert_eq!(x.px(20.0), 110.0);
        assert_eq!(x.value(110.0), 20.0);
        assert_eq!(x.value(-50.0), 0.0);
        let y = AxisMap::new(0.1, 100.0, true, 100.0, 0.0);
        assert!((y.px(10.0) - 100.0 / 3.0).abs() < 1e-4);
        assert!((y.value(0.0) - 100.0).abs() < 1e-9);
        assert!(y.px(0.0) > 1e4, "zero drops far below a log axis");
        let bad = AxisMap::new(f64::NAN, 1.0, true, 0.0, 1.0);
        assert_eq!((bad.value(0.0), bad.value(1.0)), (1.0, 10.0));
    }

    #[test]
    fn ticks_and_labels() {
        let x = AxisMap::new(0.0, 40.0, false, 0.0, 200.0);
        let labels: Vec<String> = x.ticks().into_iter().filter_map(|t| t.label).collect();
        assert_eq!(labels, ["0", "10", "20", "30", "40"]);
        let w = AxisMap::new(1e-7, 1.0, true, 0.0, 200.0);
        let labels: Vec<String> = w.ticks().into_iter().filter_map(|t| t.label).collect();
        assert_eq!(labels, ["10⁻⁶", "10⁻⁴", "0.01", "1"]);
        assert_eq!(format_number(-0.5, 0.5), "−0.5");
        assert_eq!(nice_step(3.3), 5.0);
    }
}
