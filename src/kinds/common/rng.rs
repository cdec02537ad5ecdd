//! The question streams of a practice set, drawn from the crate's one generator
//! ([`crate::algebra::random`]): the same seed gives the same questions on every machine and in
//! every version of the dependencies.

pub(crate) use crate::algebra::random::Random as Rng;

impl Rng {
    /// The generator of question `index` of a set with `seed`: each question has its own
    /// stream, so a question does not change when another one is added before it.
    pub(crate) fn for_question(seed: u64, index: u64) -> Rng {
        let mut r = Rng::new(seed);
        let base = r.next_u64();
        Rng::new(base ^ index.wrapping_mul(0xA076_1D64_78BD_642F))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_stay_in_range_and_reach_every_value() {
        let mut r = Rng::for_question(7, 3);
        let mut seen = [false; 5];
        for _ in 0..200 {
            let x = r.below(5);
            seen[x] = true;
        }
        assert!(seen.iter().all(|s| *s));
    }

    #[test]
    fn questions_have_their_own_streams() {
        let a = Rng::for_question(1, 0).next_u64();
        let b = Rng::for_question(1, 1).next_u64();
        let c = Rng::for_question(2, 0).next_u64();
        assert_ne!(a, b);
        assert_ne!(a, c);
        assert_eq!(a, Rng::for_question(1, 0).next_u64());
    }
}
