//! The legend of a result (its named subexpressions) as the JSON of the kinds whose results
//! carry one.

use crate::print::latex::LegendEntry;

/// The abbreviations of a legend as a JSON object: each name and its SymPy definition, in the
/// legend's order.
pub(crate) fn abbreviations<S: serde::Serializer>(
    entries: &[LegendEntry],
    s: S,
) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let mut map = s.serialize_map(Some(entries.len()))?;
    for e in entries {
        map.serialize_entry(&e.name, &e.sympy)?;
    }
    map.end()
}
