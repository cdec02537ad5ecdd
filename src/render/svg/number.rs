//! Numbers as SVG writes them, bounded: the grammar the sanitiser checks a figure's numbers
//! against and the print's translator reads them with.

/// The largest size of any number in a figure (a coordinate, a length): beyond it a number is
/// a mistake or an attack on the print's arithmetic.
pub const MAX_NUMBER: f64 = 1e6;

/// A number as SVG writes it (`-1.5`, `.5`, `2e3`): finite and at most [`MAX_NUMBER`].
pub fn number(s: &str) -> Option<f64> {
    let b = s.as_bytes();
    let mut i = 0;
    if matches!(b.first(), Some(b'+' | b'-')) {
        i += 1;
    }
    let int = b[i..].iter().take_while(|c| c.is_ascii_digit()).count();
    i += int;
    let mut frac = 0;
    if b.get(i) == Some(&b'.') {
        i += 1;
        frac = b[i..].iter().take_while(|c| c.is_ascii_digit()).count();
        i += frac;
    }
    if int + frac == 0 {
        return None;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        let exp = b[i..].iter().take_while(|c| c.is_ascii_digit()).count();
        if exp == 0 {
            return None;
        }
        i += exp;
    }
    if i != b.len() {
        return None;
    }
    s.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite() && v.abs() <= MAX_NUMBER)
}
