//! The budget of one input file: a limit on the work (or the output) that the whole file may
//! cost, summed over its parts, where every other limit is one expression's. A command opens a
//! budget for the file it reads ([`with`]); the loops whose cost grows with the input charge it
//! before they do the work ([`charge`]: the pairs of terms a product multiplies, the terms a
//! numeric check evaluates), so that a file of many parts, each within its own limits, is
//! refused where the budget runs out, at the part that spends its last unit, instead of running
//! for minutes. Outside a budget nothing is charged (the problem files and the book's pages
//! keep their own limits).
//!
//! The current budget is the thread's, like the read-back mode of the parser: the products are
//! deep below the commands (matrices, powers, sines of sums), and a budget passed by hand
//! through every one of them would change every signature of the algebra for one counter.

use std::cell::Cell;

/// The work budget of a lesson, in units of a pair of terms multiplied (about a microsecond):
/// 20 times what the largest bundled lesson spends (the DH conventions page, about 100,000;
/// the formula sheet's 65 statements about 50,000), half of what one product may multiply on
/// its own ([`MAX_PAIRS`]), and a few seconds of work at most.
///
/// [`MAX_PAIRS`]: crate::algebra::poly::MAX_PAIRS
pub(crate) const LESSON_WORK: u64 = 2_000_000;

/// The work budget of an answer to grade (all its entries together): about 600 times what
/// the bundled answers spend (the SCARA's and the PUMA 560's ⁰T₄ written out, at most about
/// 300), and a fifth of a second of work.
pub(crate) const ANSWER_WORK: u64 = 200_000;

/// The units a term costs where it is compacted (and its compact form read back and written):
/// a product's pair of terms is one.
pub(crate) const COMPACT_TERM: u64 = 8;

/// The units a node costs where it is evaluated exactly at one sample
/// ([`crate::algebra::expr::Expr::eval_cost`]).
pub(crate) const EVAL_NODE: u64 = 2;

/// A budget that ran out: what it allows, and what the refused charge would have reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Spent {
    pub(crate) limit: u64,
    pub(crate) reached: u64,
}

impl std::fmt::Display for Spent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the file's work budget of {} term operations is spent (this part would bring it to {})",
            self.limit, self.reached
        )
    }
}

/// A budget: `limit` units, of which `spent` are used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Budget {
    limit: u64,
    spent: u64,
}

impl Budget {
    pub(crate) fn new(limit: u64) -> Budget {
        Budget { limit, spent: 0 }
    }

    /// Takes `units` from the budget, or refuses (spending nothing) when they do not fit.
    pub(crate) fn charge(&mut self, units: u64) -> Result<(), Spent> {
        let reached = self.spent.saturating_add(units);
        if reached > self.limit {
            return Err(Spent {
                limit: self.limit,
                reached,
            });
        }
        self.spent = reached;
        Ok(())
    }

    pub(crate) fn spent(&self) -> u64 {
        self.spent
    }
}

thread_local! {
    static CURRENT: Cell<Option<Budget>> = const { Cell::new(None) };
}

/// Puts back the budget a scope replaced, also when the work panics.
struct Restore(Option<Budget>);

impl Drop for Restore {
    fn drop(&mut self) {
        let inner = CURRENT.with(|c| c.replace(self.0.take()));
        // Work done in a nested budget is work of the outer one too.
        if let (Some(inner), Some(mut outer)) = (inner, CURRENT.with(Cell::get)) {
            outer.spent = outer.spent.saturating_add(inner.spent);
            CURRENT.with(|c| c.set(Some(outer)));
        }
    }
}

/// Runs `f` with `budget` as this thread's current budget; gives its result and the units it
/// spent.
pub(crate) fn with<T>(budget: Budget, f: impl FnOnce() -> T) -> (T, u64) {
    let restore = Restore(CURRENT.with(|c| c.replace(Some(budget))));
    let out = f();
    let spent = CURRENT.with(Cell::get).map_or(0, |b| b.spent());
    drop(restore);
    (out, spent)
}

/// Whether `units` would fit in the current budget, spending nothing: the check of a loop
/// that knows a bound on its work before it starts.
pub(crate) fn fits(units: u64) -> Result<(), Spent> {
    match CURRENT.with(Cell::get) {
        Some(mut b) => b.charge(units),
        None => Ok(()),
    }
}

/// Charges `units` to the current budget (nothing outside one).
pub(crate) fn charge(units: u64) -> Result<(), Spent> {
    CURRENT.with(|c| match c.get() {
        None => Ok(()),
        Some(mut b) => {
            let r = b.charge(units);
            c.set(Some(b));
            r
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_budget_refuses_the_charge_that_does_not_fit() {
        let mut b = Budget::new(10);
        assert_eq!(b.charge(6), Ok(()));
        assert_eq!(
            b.charge(5),
            Err(Spent {
                limit: 10,
                reached: 11
            })
        );
        // A refused charge spends nothing; what fits still does.
        assert_eq!(b.charge(4), Ok(()));
        assert_eq!(b.spent(), 10);
        assert!(b.charge(u64::MAX).is_err());
    }

    #[test]
    fn the_current_budget_is_scoped() {
        assert_eq!(charge(u64::MAX), Ok(()), "free outside a budget");
        let (r, spent) = with(Budget::new(100), || {
            charge(60)?;
            let ((), inner) = with(Budget::new(50), || charge(30).unwrap());
            assert_eq!(inner, 30);
            // The nested work counts in the outer budget: 90 of 100.
            charge(20)
        });
        assert!(r.is_err());
        assert_eq!(spent, 90);
        let ((), spent) = with(Budget::new(10), || {
            assert!(fits(11).is_err());
            assert!(fits(10).is_ok());
        });
        assert_eq!(spent, 0, "a check spends nothing");
        assert_eq!(charge(u64::MAX), Ok(()), "the budget ends with its scope");
    }

    #[test]
    fn a_panic_ends_the_budget() {
        let r = std::panic::catch_unwind(|| with(Budget::new(1), || panic!("work failed")));
        assert!(r.is_err());
        assert_eq!(charge(u64::MAX), Ok(()));
    }
}
