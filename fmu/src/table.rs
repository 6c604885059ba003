//! Numeric tables read from `resources/` CSV files (units in the header) and interpolation.

use crate::ModelError;
use std::path::Path;

/// Reads a CSV file whose `#` lines are comments and whose first other line is the header.
/// Returns the header and the rows as numbers.
pub fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), ModelError> {
    let text = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
        path: path.to_owned(),
        source,
    })?;
    parse_csv(path, &text)
}

pub fn parse_csv(path: &Path, text: &str) -> Result<(Vec<String>, Vec<Vec<f64>>), ModelError> {
    let mut header: Option<Vec<String>> = None;
    let mut rows = Vec::new();
    for (index, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        match &header {
            None => header = Some(fields.iter().map(|s| s.to_string()).collect()),
            Some(h) => {
                if fields.len() != h.len() {
                    return Err(ModelError::parse(
                        path,
                        format!(
                            "line {}: {} fields, header has {}",
                            index + 1,
                            fields.len(),
                            h.len()
                        ),
                    ));
                }
                let mut row = Vec::with_capacity(fields.len());
                for (col, field) in fields.iter().enumerate() {
                    let value: f64 = field.parse().map_err(|_| {
                        ModelError::parse(
                            path,
                            format!(
                                "line {}, column '{}': '{}' is not a number",
                                index + 1,
                                h[col],
                                field
                            ),
                        )
                    })?;
                    if !value.is_finite() {
                        return Err(ModelError::parse(
                            path,
                            format!(
                                "line {}, column '{}': value is not finite",
                                index + 1,
                                h[col]
                            ),
                        ));
                    }
                    row.push(value);
                }
                rows.push(row);
            }
        }
    }
    let header = header.ok_or_else(|| ModelError::parse(path, "no header line"))?;
    Ok((header, rows))
}

/// Index of the interval of a sorted axis holding `x` and the fraction within it (clamped).
pub fn bracket(axis: &[f64], x: f64) -> (usize, f64) {
    let n = axis.len();
    if n < 2 || x.is_nan() || x <= axis[0] {
        return (0, 0.0);
    }
    if x >= axis[n - 1] {
        return (n - 2, 1.0);
    }
    let i = match axis.binary_search_by(|a| a.partial_cmp(&x).unwrap_or(std::cmp::Ordering::Less)) {
        Ok(i) => i.min(n - 2),
        Err(i) => i - 1,
    };
    (i, (x - axis[i]) / (axis[i + 1] - axis[i]))
}

/// Bilinear table over two sorted axes, clamped at the edges.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Table2 {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// `values[ix][iy]`
    pub values: Vec<Vec<f64>>,
}

impl Table2 {
    pub fn eval(&self, x: f64, y: f64) -> f64 {
        let (i, fx) = bracket(&self.x, x);
        let (j, fy) = bracket(&self.y, y);
        let v = |a: usize, b: usize| self.values[a][b];
        let (i1, j1) = ((i + 1).min(self.x.len() - 1), (j + 1).min(self.y.len() - 1));
        (1.0 - fx) * ((1.0 - fy) * v(i, j) + fy * v(i, j1))
            + fx * ((1.0 - fy) * v(i1, j) + fy * v(i1, j1))
    }

    /// Reads a table whose first column is the row axis and whose other header fields end in
    /// a number after a prefix (e.g. `speed_1800_rpm`): that number is the column axis.
    /// `row_scale` and `col_scale` convert the axes to SI; `value_scale` the values.
    pub fn from_csv(
        path: &Path,
        row_scale: f64,
        col_scale: f64,
        value_scale: f64,
    ) -> Result<Self, ModelError> {
        let (header, rows) = read_csv(path)?;
        let mut cols: Vec<(f64, usize)> = Vec::new();
        for (k, name) in header.iter().enumerate().skip(1) {
            let number = name
                .split('_')
                .find_map(|part| part.parse::<f64>().ok())
                .ok_or_else(|| {
                    ModelError::parse(path, format!("header field '{name}' carries no axis value"))
                })?;
            cols.push((number * col_scale, k));
        }
        cols.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut row_axis: Vec<(f64, &Vec<f64>)> =
            rows.iter().map(|r| (r[0] * row_scale, r)).collect();
        row_axis.sort_by(|a, b| a.0.total_cmp(&b.0));
        // values indexed [col][row] so that x = column axis, y = row axis
        let values = cols
            .iter()
            .map(|&(_, k)| row_axis.iter().map(|(_, r)| r[k] * value_scale).collect())
            .collect();
        Ok(Table2 {
            x: cols.iter().map(|c| c.0).collect(),
            y: row_axis.iter().map(|r| r.0).collect(),
            values,
        })
    }
}

/// Piecewise-linear 1-D table, clamped.
pub fn interp1(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let (i, f) = bracket(xs, x);
    if xs.len() < 2 {
        return ys.first().copied().unwrap_or(0.0);
    }
    ys[i] + f * (ys[i + 1] - ys[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bilinear_hits_nodes_and_midpoints() {
        let t = Table2 {
            x: vec![0.0, 1.0],
            y: vec![0.0, 2.0],
            values: vec![vec![0.0, 2.0], vec![1.0, 3.0]],
        };
        assert_eq!(t.eval(0.0, 0.0), 0.0);
        assert_eq!(t.eval(1.0, 2.0), 3.0);
        assert!((t.eval(0.5, 1.0) - 1.5).abs() < 1e-12);
        assert_eq!(t.eval(5.0, 5.0), 3.0, "clamped outside");
    }

    #[test]
    fn csv_errors_name_line_and_column() {
        let err = parse_csv(Path::new("x.csv"), "a,b\n1,2\n3,zz\n")
            .unwrap_err()
            .to_string();
        assert!(err.contains("line 3") && err.contains("'b'"), "{err}");
    }
}
