//! The points and vectors of a frames-3d page: each mapping written out, the notes' answers
//! checked (a slip gets a remark), and vectors in components.

use crate::algebra::expr::Expr;
use crate::print::latex::Legend;
use crate::kinds::frames_3d::input::Item;
use crate::solution::Block;
use crate::solution::present::{approx_point, column as column_tex, point, tex};
use crate::solution::words::{Msg, Words};

/// The notes' value agrees with the exact one to the digits written, or is a slip.
pub(crate) fn agrees(notes: &Expr, exact: &Expr) -> bool {
    if !notes.symbols().is_empty() || !exact.symbols().is_empty() {
        return notes.expand().ok() == exact.expand().ok();
    }
    let digits = match notes {
        Expr::Num(n) => n
            .as_rational()
            .and_then(|q| crate::algebra::angle::short_decimal(&q))
            .map_or(12, |s| s.split('.').nth(1).map_or(0, str::len)),
        _ => 12,
    };
    if digits == 0 {
        // A whole number is an exact claim: 4 against 4.4 is a slip, not a rounding.
        return notes.expand().ok() == exact.expand().ok();
    }
    let tol = 0.5 * 10f64.powi(-(digits as i32)) + 1e-12;
    (notes.eval(&|_| f64::NAN) - exact.eval(&|_| f64::NAN)).abs() <= tol
}

/// A mapped point: its description in the other frame, and its track motion by motion.
pub(crate) struct Mapped {
    pub(crate) item: Item,
    pub(crate) result: [Expr; 3],
    pub(crate) stages: Vec<[Expr; 3]>,
}

/// A vector as components: 33\hat{i} + 15\hat{j} + 20\hat{k}.
pub(crate) fn ijk(v: &[Expr; 3], lg: &Legend) -> String {
    let mut out = String::new();
    for (c, u) in v.iter().zip(["i", "j", "k"]) {
        if c.is_zero() {
            continue;
        }
        let neg = c.looks_negative();
        let a = if neg { c.clone().negate() } else { c.clone() };
        let body = match &a {
            Expr::Num(n) if n.is_one() => String::new(),
            Expr::Add(_) => format!("\\left({}\\right)", tex(&a, lg)),
            _ => tex(&a, lg),
        };
        match (out.is_empty(), neg) {
            (true, true) => out.push('-'),
            (true, false) => {}
            (false, true) => out.push_str(" - "),
            (false, false) => out.push_str(" + "),
        }
        out.push_str(&format!("{body}\\hat{{{u}}}"));
    }
    if out.is_empty() {
        out.push('0');
    }
    format!("${out}$")
}

pub(crate) fn point_blocks(mp: &Mapped, blocks: &mut Vec<Block>, lg: &Legend) {
    let it = &mp.item;
    let (to, from) = if it.given_in == 2 { (1, 2) } else { (2, 1) };
    let name = &it.name;
    let mut given: Vec<Expr> = it.coords.to_vec();
    given.push(Expr::int(1));
    let mut res: Vec<Expr> = mp.result.to_vec();
    res.push(Expr::int(1));
    blocks.push(Block::Text(
        Words::new(if it.given_in == 2 {
            Msg::FrPointTo1
        } else {
            Msg::FrPointTo2
        })
        .with("p", name.as_str())
        .with("given", point(&it.coords, lg)),
    ));
    blocks.push(Block::Math(format!(
        "{{}}^{{{to}}}{name} = {{}}^{{{to}}}T_{{{from}}} \\, {{}}^{{{from}}}{name} = {{}}^{{{to}}}T_{{{from}}} {} = {}",
        column_tex(&given, lg),
        column_tex(&res, lg)
    )));
    let mut answer = point(&mp.result, lg);
    if let Some(a) = approx_point(&mp.result) {
        answer = format!("{answer} {a}");
    }
    blocks.push(Block::Text(
        Words::new(Msg::FrPointResult)
            .with("p", name.as_str())
            .with("frame", to.to_string())
            .with("value", answer),
    ));
    if !mp.stages.is_empty() {
        let list: Vec<String> = mp
            .stages
            .iter()
            .enumerate()
            .map(|(k, s)| format!("$H_{{{}}}: {}$", k + 1, point(s, lg)))
            .collect();
        blocks.push(Block::Text(
            Words::new(Msg::FrPointStages).with("stages", list.join(", ")),
        ));
    }
    if let Some(w) = &it.notes_w
        && w.expand().ok() != Expr::int(1).expand().ok()
    {
        blocks.push(Block::Text(
            Words::new(Msg::FrRemarkW).with("w", tex(w, lg)),
        ));
    }
    if let Some(notes) = &it.notes {
        if notes.iter().zip(&mp.result).all(|(a, b)| agrees(a, b)) {
            blocks.push(Block::Text(
                Words::new(Msg::FrNotesAgree).with("notes", point(notes, lg)),
            ));
        } else {
            for (k, (a, b)) in notes.iter().zip(&mp.result).enumerate() {
                if !agrees(a, b) {
                    let exact = tex(b, lg);
                    let approx = crate::solution::present::approx(b)
                        .map_or(String::new(), |x| format!(" \\approx {x}"));
                    blocks.push(Block::Text(
                        Words::new(Msg::FrRemarkSlip)
                            .with("coord", ["x", "y", "z"][k])
                            .with("notes", tex(a, lg))
                            .with("exact", format!("{exact}{approx}")),
                    ));
                }
            }
        }
    }
}
