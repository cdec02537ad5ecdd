//! The points and vectors of a frames-3d page: each mapping written out, the notes' answers
//! as the derivation compared them (a slip gets a remark), and vectors in components.

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::kinds::hand;
use crate::kinds::frames_3d::derive::MappedPoint;
use crate::kinds::frames_3d::input::Item;
use crate::print::latex::Legend;
use crate::solution::Block;
use crate::solution::present::{approx_point, column as column_tex, point, tex};
use crate::solution::words::{Msg, Words};

/// A vector as components: 33\hat{i} + 15\hat{j} + 20\hat{k}.
pub(crate) fn ijk(v: &[Expr], lg: &Legend) -> String {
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

/// The rows x, y, z of `m` times `column`, by hand, as `aligned` lines named `{}^{to}P_x` …;
/// `None` unless every number is a number.
pub(crate) fn by_hand(
    m: &Matrix<Expr>,
    column: &[Expr],
    result: &[Expr],
    to: u8,
    name: &str,
    lg: &Legend,
) -> Option<String> {
    let names: Vec<String> = ["x", "y", "z"]
        .iter()
        .map(|c| format!("{{}}^{{{to}}}{name}_{{{c}}}"))
        .collect();
    rows_by_hand(m, column, result, &names, lg)
}

/// The rows x, y, z of `m` times `column`, by hand, named `names`.
fn rows_by_hand(
    m: &Matrix<Expr>,
    column: &[Expr],
    result: &[Expr],
    names: &[String],
    lg: &Legend,
) -> Option<String> {
    if !hand::numeric(m.entries()) || !hand::numeric(column) {
        return None;
    }
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    hand::product_lines(m, column, result, &names, lg)
}

/// The blocks of a mapped point: the product and its rows by hand, the result, its track
/// (each motion by hand too) and the notes' answer. `m` is the matrix that maps it, `motions`
/// the motions' matrices.
pub(crate) fn point_blocks(
    it: &Item,
    mp: &MappedPoint,
    m: &Matrix<Expr>,
    motions: &[Matrix<Expr>],
    blocks: &mut Vec<Block>,
    lg: &Legend,
) {
    let result = &mp.mapped.coords;
    let (to, from) = if it.given_in == 2 { (1, 2) } else { (2, 1) };
    let name = &it.name;
    let mut given: Vec<Expr> = it.coords.to_vec();
    given.push(Expr::int(1));
    let mut res: Vec<Expr> = result.clone();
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
    if let Some(lines) = by_hand(m, &given, &res, to, name, lg) {
        blocks.push(Block::Text(Words::new(Msg::HandRowsFrame)));
        blocks.push(Block::Math(lines));
    }
    let mut answer = point(result, lg);
    if let Some(a) = approx_point(result) {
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
            .map(|(k, s)| format!("$H_{{{}}}: {}$", k + 1, point(&s.coords, lg)))
            .collect();
        blocks.push(Block::Text(
            Words::new(Msg::FrPointStages).with("stages", list.join(", ")),
        ));
        // Each motion by hand, on the point as the motion before left it.
        let mut at = given.clone();
        for (k, (s, h)) in mp.stages.iter().zip(motions).enumerate() {
            let mut after = s.coords.clone();
            after.push(Expr::int(1));
            let names: Vec<String> = ["x", "y", "z"].iter().map(|c| c.to_string()).collect();
            let Some(lines) = rows_by_hand(h, &at, &after, &names, lg) else {
                break;
            };
            blocks.push(Block::Text(
                Words::new(Msg::HandMotion).with("k", (k + 1).to_string()),
            ));
            blocks.push(Block::Math(lines));
            at = after;
        }
    }
    if let Some(w) = &it.notes_w
        && w.expand().ok() != Expr::int(1).expand().ok()
    {
        blocks.push(Block::Text(
            Words::new(Msg::FrRemarkW).with("w", tex(w, lg)),
        ));
    }
    if let (Some(notes), Some(agree)) = (&it.notes, &mp.notes) {
        if agree.iter().all(|a| *a) {
            blocks.push(Block::Text(
                Words::new(Msg::FrNotesAgree).with("notes", point(notes, lg)),
            ));
        } else {
            for (k, ((a, b), ok)) in notes.iter().zip(result).zip(agree).enumerate() {
                if !ok {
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
