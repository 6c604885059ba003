//! Heat-maps of a pump's selection and efficiency maps (like thesis Figures 4.8 and 6.7), PNG
//! and SVG, flow on x in L/min and pressure on y in bar, with a legend.

use crate::plots::{fonts_ready, png_and_svg, COLORS};
use plotters::prelude::*;
use std::path::Path;
use vsdeha::pump::PumpMaps;

/// Colours of the combinations 1…31 (mask order): the charts' palette, repeating.
const PALETTE: [RGBColor; 8] = COLORS;
const UNSERVED: RGBColor = RGBColor(235, 235, 235);

/// Efficiency colour ramp, light to dark, in bands of 0.1.
fn efficiency_colour(eta: f64) -> RGBColor {
    let x = eta.clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64| (a + (b - a) * x).round() as u8;
    RGBColor(lerp(255.0, 8.0), lerp(245.0, 48.0), lerp(200.0, 107.0))
}

struct Chart<'a> {
    title: &'a str,
    maps: &'a PumpMaps,
    colour: &'a dyn Fn(usize, usize) -> RGBColor,
    legend_title: &'a str,
    legend: Vec<(String, RGBColor)>,
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    c: &Chart,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (plot, legend_area) = root.split_horizontally(760);
    let m = c.maps;
    let lpm = vsdeha::LPM;
    let bar = vsdeha::BAR;
    let dq = m.spec.flow_step_m3_s / lpm;
    let dp = m.spec.pressure_step_pa / bar;
    let q_max = m.flows_m3_s.last().copied().unwrap_or(0.0) / lpm + dq / 2.0;
    let p_max = m.pressures_pa.last().copied().unwrap_or(0.0) / bar + dp / 2.0;
    let mut chart = ChartBuilder::on(&plot)
        .caption(c.title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-dq / 2.0..q_max, -dp / 2.0..p_max)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("flow, L/min")
        .y_desc("pressure, bar")
        .draw()
        .map_err(|e| e.to_string())?;
    let cells = (0..m.pressures_pa.len()).flat_map(|i| {
        (0..m.flows_m3_s.len()).map(move |j| {
            let (q, p) = (m.flows_m3_s[j] / lpm, m.pressures_pa[i] / bar);
            Rectangle::new(
                [(q - dq / 2.0, p - dp / 2.0), (q + dq / 2.0, p + dp / 2.0)],
                (c.colour)(i, j).filled(),
            )
        })
    });
    chart.draw_series(cells).map_err(|e| e.to_string())?;
    legend_area
        .draw(&Text::new(c.legend_title, (10, 16), ("sans-serif", 15)))
        .map_err(|e| e.to_string())?;
    for (k, (label, colour)) in c.legend.iter().enumerate() {
        let y = 40 + 24 * k as i32;
        legend_area
            .draw(&Rectangle::new([(10, y), (28, y + 16)], colour.filled()))
            .map_err(|e| e.to_string())?;
        legend_area
            .draw(&Text::new(label.clone(), (34, y + 2), ("sans-serif", 14)))
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}

/// Draws `chart` as PNG and SVG, its legend closed by the unserved cells' entry.
fn render(stem: &Path, mut chart: Chart, unserved_label: &str) -> Result<(), String> {
    if !fonts_ready() {
        eprintln!("warning: no DejaVu Sans font found, heat-maps skipped");
        return Ok(());
    }
    chart.legend.push((unserved_label.into(), UNSERVED));
    png_and_svg!(stem, (1000, 620), |root| draw(root, &chart))
}

/// The selection map, one colour a combination; `labels[k]` names unit k (bit k).
pub fn selection(
    stem: &Path,
    title: &str,
    maps: &PumpMaps,
    labels: &[String],
) -> Result<(), String> {
    let colour = |i: usize, j: usize| match maps.selection[i][j] {
        0 => WHITE,
        _ if !maps.feasible[i][j] => UNSERVED,
        c => PALETTE[(c as usize - 1) % PALETTE.len()],
    };
    let n = 1usize << labels.len();
    let legend: Vec<(String, RGBColor)> = (1..n)
        .map(|c| {
            let name: Vec<&str> = (0..labels.len())
                .filter(|k| c & (1 << k) != 0)
                .map(|k| labels[k].as_str())
                .collect();
            (
                format!("{c}: {}", name.join(" + ")),
                PALETTE[(c - 1) % PALETTE.len()],
            )
        })
        .collect();
    let chart = Chart {
        title,
        maps,
        colour: &colour,
        legend_title: "combination, cm³/rev",
        legend,
    };
    render(stem, chart, "not served (speed range)")
}

/// The efficiency map in bands of 0.1.
pub fn efficiency(stem: &Path, title: &str, maps: &PumpMaps) -> Result<(), String> {
    let colour = |i: usize, j: usize| {
        if maps.feasible[i][j] {
            efficiency_colour(maps.efficiency[i][j])
        } else {
            UNSERVED
        }
    };
    let legend: Vec<(String, RGBColor)> = (0..10)
        .map(|k| {
            let lo = k as f64 / 10.0;
            (
                format!("{lo:.1}–{:.1}", lo + 0.1),
                efficiency_colour(lo + 0.05),
            )
        })
        .collect();
    let chart = Chart {
        title,
        maps,
        colour: &colour,
        legend_title: "efficiency",
        legend,
    };
    render(stem, chart, "not served")
}
