//! The points and vectors of a frames-3d page: each mapping written out, the notes' answers
//! as the derivation compared them (a slip gets a remark), and vectors in components.

use crate::algebra::expr::Expr;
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

/// The blocks of a mapped point: the product, the result, its track and the notes' answer.
pub(crate) fn point_blocks(it: &Item, mp: &MappedPoint, blocks: &mut Vec<Block>, lg: &Legend) {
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
