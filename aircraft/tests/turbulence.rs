//! The Dryden gusts against the model they are drawn from (MIL-F-8785C, `aircraft::turbulence`):
//! two hours of moderate turbulence at 1000 m and 170 m/s (about Mach 0.5), sampled at the
//! flight's 1 ms, their spectra estimated by Welch's method (32.8 s Hann segments, half
//! overlapping) and averaged over octave bands from 0.1 to 6.4 Hz. Each band's estimate is
//! held to the model's spectrum averaged over the same bins within 15 %: the estimate of a band
//! of n bins from about 440 half-overlapping segments has a relative spread near 1/√(220·n),
//! under 4 % for the narrowest band here (3 bins); and each component's variance to its σ² within 10 % (the slowest, u,
//! has a correlation time L/V of 3.1 s: a spread of √(2·3.1/7200) ≈ 3 %).

use aircraft::turbulence::{Dryden, DrydenParams, Intensity, TurbulenceConfig};

const DT: f64 = 0.001;
const V: f64 = 170.0;
const H: f64 = 1000.0;
const SPAN: f64 = 10.0;

/// In-place radix-2 FFT of (re, im) pairs; the length a power of two.
fn fft(x: &mut [(f64, f64)]) {
    let n = x.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            x.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let angle = -2.0 * std::f64::consts::PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (s, c) = (angle * k as f64).sin_cos();
                let (a, b) = (x[start + k], x[start + k + len / 2]);
                let t = (b.0 * c - b.1 * s, b.0 * s + b.1 * c);
                x[start + k] = (a.0 + t.0, a.1 + t.1);
                x[start + k + len / 2] = (a.0 - t.0, a.1 - t.1);
            }
        }
        len <<= 1;
    }
}

/// Welch's one-sided spectrum over ω, per rad/s, at the bins k·2π/(N·dt).
fn welch(signal: &[f64], n: usize) -> Vec<f64> {
    let window: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let mut sum = vec![0.0; n / 2];
    let mut segments = 0;
    let mut start = 0;
    while start + n <= signal.len() {
        let mut x: Vec<(f64, f64)> = (0..n)
            .map(|i| (signal[start + i] * window[i], 0.0))
            .collect();
        fft(&mut x);
        for (k, s) in sum.iter_mut().enumerate() {
            *s += x[k].0 * x[k].0 + x[k].1 * x[k].1;
        }
        segments += 1;
        start += n / 2;
    }
    // per Hz: 2·dt·|X|²/Σw²; per rad/s: divided by 2π
    let scale = 2.0 * DT / power / segments as f64 / (2.0 * std::f64::consts::PI);
    sum.iter().map(|s| s * scale).collect()
}

#[test]
fn the_gusts_have_the_dryden_spectra() {
    let config = TurbulenceConfig {
        intensity: Intensity::Moderate,
        seed: 20261221,
    };
    let mut d = Dryden::new(config);
    let k = DrydenParams::at(config.intensity, H);
    // the lags' own memory, then two hours
    for _ in 0..(60.0 / DT) as usize {
        d.step(DT, V, H, SPAN);
    }
    let n = (7200.0 / DT) as usize;
    let mut series: Vec<Vec<f64>> = (0..4).map(|_| Vec::with_capacity(n)).collect();
    for _ in 0..n {
        let g = d.step(DT, V, H, SPAN);
        let v = g.velocity_body_m_s;
        for (s, x) in series.iter_mut().zip([v.x, v.y, v.z, g.roll_rate_rad_s]) {
            s.push(x);
        }
    }
    let names = ["u", "v", "w", "p"];
    // the variance of p is the integral of its spectrum
    let sigma2_p = {
        let t = 4.0 * SPAN / (std::f64::consts::PI * V);
        k.spectra(V, SPAN, 0.0)[3] * std::f64::consts::PI / (2.0 * t)
    };
    let variances = [
        k.sigma_u_m_s.powi(2),
        k.sigma_v_m_s.powi(2),
        k.sigma_w_m_s.powi(2),
        sigma2_p,
    ];
    let segment = 1 << 15;
    let bin_rad_s = 2.0 * std::f64::consts::PI / (segment as f64 * DT);
    for (c, s) in series.iter().enumerate() {
        let var = s.iter().map(|x| x * x).sum::<f64>() / s.len() as f64;
        assert!(
            (var / variances[c] - 1.0).abs() < 0.10,
            "{}: variance {var}, the model's {}",
            names[c],
            variances[c]
        );
        let psd = welch(s, segment);
        let mut f = 0.1;
        while f < 6.4 {
            let (lo, hi) = (f, 2.0 * f);
            let bins: Vec<usize> = (1..psd.len())
                .filter(|&b| {
                    let hz = b as f64 * bin_rad_s / (2.0 * std::f64::consts::PI);
                    hz >= lo && hz < hi
                })
                .collect();
            let measured = bins.iter().map(|&b| psd[b]).sum::<f64>() / bins.len() as f64;
            let model = bins
                .iter()
                .map(|&b| k.spectra(V, SPAN, b as f64 * bin_rad_s)[c])
                .sum::<f64>()
                / bins.len() as f64;
            assert!(
                (measured / model - 1.0).abs() < 0.15,
                "{}: {lo}–{hi} Hz: {measured:e} against the model's {model:e}",
                names[c]
            );
            f *= 2.0;
        }
    }
}

/// MIL-F-8785C's intensities: at 1000 m (3281 ft) moderate turbulence has σ = 10.37 ft/s
/// (Fig. 7's 10⁻³ curve between 9.6 ft/s at 1750 ft and 10.6 at 3750 ft) and L = 1750 ft; at
/// 100 m (328 ft) σ_w = 0.1·W₂₀ = 3 kt and L_w = h; severe above light everywhere.
#[test]
fn intensities_and_scales_follow_the_specification() {
    let high = DrydenParams::at(Intensity::Moderate, 1000.0);
    let expected = (9.6 + (1000.0 / 0.3048 - 1750.0) / 2000.0) * 0.3048;
    assert!((high.sigma_w_m_s - expected).abs() < 1e-9, "{high:?}");
    assert!((high.l_u_m - 533.4).abs() < 1e-9);
    let low = DrydenParams::at(Intensity::Moderate, 100.0);
    assert!(
        (low.sigma_w_m_s - 0.1 * 30.0 * 0.514_444).abs() < 1e-9,
        "{low:?}"
    );
    assert!((low.l_w_m - 100.0).abs() < 1e-9);
    assert!(low.sigma_u_m_s > low.sigma_w_m_s && low.l_u_m > low.l_w_m);
    for h in [50.0, 300.0, 450.0, 600.0, 3000.0, 6000.0] {
        let [l, m, s] = [Intensity::Light, Intensity::Moderate, Intensity::Severe]
            .map(|i| DrydenParams::at(i, h).sigma_w_m_s);
        assert!(l < m && m < s, "{h} m: {l} {m} {s}");
    }
}

/// A seed fixes the gusts bit for bit; another seed gives others.
#[test]
fn a_seed_fixes_the_gusts() {
    let run = |seed| {
        let mut d = Dryden::new(TurbulenceConfig {
            intensity: Intensity::Severe,
            seed,
        });
        (0..10_000)
            .map(|_| d.step(DT, V, H, SPAN))
            .collect::<Vec<_>>()
    };
    assert_eq!(run(7), run(7));
    assert_ne!(run(7), run(8));
}
