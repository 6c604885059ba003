//! International Standard Atmosphere, troposphere (below 11 km; ADMIRE's envelope ends at 6 km).

/// Temperature K, pressure Pa, density kg/m³, speed of sound m/s at geometric altitude h (m).
#[derive(Debug, Clone, Copy)]
pub struct Air {
    pub temperature_k: f64,
    pub pressure_pa: f64,
    pub density_kg_m3: f64,
    pub speed_of_sound_m_s: f64,
}

pub fn isa(altitude_m: f64) -> Air {
    const T0: f64 = 288.15;
    const P0: f64 = 101_325.0;
    const L: f64 = 0.0065;
    const R: f64 = 287.052_87;
    const GAMMA: f64 = 1.4;
    let h = altitude_m.clamp(-500.0, 11_000.0);
    let t = T0 - L * h;
    let p = P0 * (t / T0).powf(crate::G / (L * R));
    Air {
        temperature_k: t,
        pressure_pa: p,
        density_kg_m3: p / (R * t),
        speed_of_sound_m_s: (GAMMA * R * t).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn sea_level_and_1000_m() {
        let a = super::isa(0.0);
        assert!((a.density_kg_m3 - 1.225).abs() < 1e-3);
        let b = super::isa(1000.0);
        assert!((b.density_kg_m3 - 1.1117).abs() < 1e-3);
        assert!((b.speed_of_sound_m_s - 336.43).abs() < 0.05);
        // SPEC §7: dynamic pressure at M 0.5, 1000 m ≈ 15.7 kPa
        let q = 0.5 * b.density_kg_m3 * (0.5 * b.speed_of_sound_m_s).powi(2);
        assert!((q - 15.7e3).abs() < 0.1e3, "{q}");
    }
}
