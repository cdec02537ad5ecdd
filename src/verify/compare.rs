//! The comparison of a printed result with a value computed independently in floating point,
//! matrix by matrix (the lesson's numeric check).

use nalgebra::DMatrix;

/// The largest relative difference between the printed result (evaluated) and the numeric
/// value, entry by entry: relative to the entry, with a floor of a thousandth of the largest
/// magnitude the evaluation met, so that an entry that cancels to zero (x·x²/x² − x) is held to
/// the rounding of its terms; NaN counts as a failure.
pub(crate) fn matrix_difference(
    printed: &DMatrix<f64>,
    numeric: &DMatrix<f64>,
    peak: f64,
) -> (f64, usize, usize) {
    let scale = numeric.iter().fold(peak, |m, x| m.max(x.abs()));
    let mut worst = (0.0, 0, 0);
    for i in 0..numeric.nrows() {
        for j in 0..numeric.ncols() {
            let (e, n) = (printed[(i, j)], numeric[(i, j)]);
            let d = (e - n).abs() / n.abs().max(1e-3 * scale).max(f64::MIN_POSITIVE);
            let d = if d.is_nan() { f64::INFINITY } else { d };
            if d > worst.0 {
                worst = (d, i, j);
            }
        }
    }
    worst
}
