//! Derived random streams.
//!
//! Every random draw in babble comes from a ChaCha stream whose seed is derived
//! from the pipeline seed and a *path* of labels: `(seed, "goal-babbling", goal 17, trial 3)`.
//! Deriving by path, instead of drawing sub-seeds from a parent generator, is what
//! makes results independent of the order in which work is scheduled: a trial's
//! stream is the same whether it runs first, last, or on another thread, and adding
//! a stage never shifts another stage's numbers.

use rand::SeedableRng;
pub use rand_chacha::ChaCha12Rng as StreamRng;

/// One element of a stream path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Label<'a> {
    Name(&'a str),
    Index(u64),
}

impl<'a> From<&'a str> for Label<'a> {
    fn from(s: &'a str) -> Self {
        Label::Name(s)
    }
}

impl From<u64> for Label<'_> {
    fn from(i: u64) -> Self {
        Label::Index(i)
    }
}

impl From<usize> for Label<'_> {
    fn from(i: usize) -> Self {
        Label::Index(i as u64)
    }
}

impl From<u32> for Label<'_> {
    fn from(i: u32) -> Self {
        Label::Index(u64::from(i))
    }
}

/// SplitMix64 finaliser: a bijective, well-mixing 64-bit permutation.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn absorb(state: u64, word: u64) -> u64 {
    mix(state ^ mix(word))
}

/// The 64-bit seed of the stream at `path` below `seed`.
///
/// Names and indices are tagged before mixing so `Name("1")` and `Index(1)`
/// never collide, and names are length-prefixed so `["ab","c"]` differs from `["a","bc"]`.
pub fn derive(seed: u64, path: &[Label<'_>]) -> u64 {
    let mut state = mix(seed);
    for label in path {
        match *label {
            Label::Index(i) => {
                state = absorb(state, 0x1D);
                state = absorb(state, i);
            }
            Label::Name(name) => {
                state = absorb(state, 0x5E);
                state = absorb(state, name.len() as u64);
                for chunk in name.as_bytes().chunks(8) {
                    let mut word = [0u8; 8];
                    word[..chunk.len()].copy_from_slice(chunk);
                    state = absorb(state, u64::from_le_bytes(word));
                }
            }
        }
    }
    state
}

/// A ChaCha12 stream for `path` below `seed`.
pub fn stream(seed: u64, path: &[Label<'_>]) -> StreamRng {
    let derived = derive(seed, path);
    let mut key = [0u8; 32];
    for (i, chunk) in key.chunks_mut(8).enumerate() {
        chunk.copy_from_slice(&mix(derived.wrapping_add(i as u64)).to_le_bytes());
    }
    StreamRng::from_seed(key)
}

/// Where a stream stands, as text a saved state can carry (ChaCha key as 64 hex
/// digits, stream, word position as a decimal u128), so a restored stream draws on
/// exactly where the saved one stopped.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Position {
    pub seed: String,
    pub stream: u64,
    pub word_pos: String,
}

/// `rng`'s [`Position`].
pub fn position(rng: &StreamRng) -> Position {
    Position {
        seed: rng.get_seed().iter().map(|b| format!("{b:02x}")).collect(),
        stream: rng.get_stream(),
        word_pos: rng.get_word_pos().to_string(),
    }
}

/// The stream at `position`; None when its key is not 64 hex digits or its word
/// position not a number.
pub fn resume(position: &Position) -> Option<StreamRng> {
    let hex = &position.seed;
    if hex.len() != 64 || !hex.is_ascii() {
        return None;
    }
    let mut key = [0u8; 32];
    for (i, b) in key.iter_mut().enumerate() {
        *b = u8::from_str_radix(&hex[2 * i..2 * i + 2], 16).ok()?;
    }
    let mut rng = StreamRng::from_seed(key);
    rng.set_stream(position.stream);
    rng.set_word_pos(position.word_pos.parse().ok()?);
    Some(rng)
}

/// Convenience macro: `stream!(seed, "goal-space", 3u64)`.
#[macro_export]
macro_rules! stream {
    ($seed:expr $(, $label:expr)* $(,)?) => {
        $crate::stream($seed, &[$($crate::Label::from($label)),*])
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn a_resumed_stream_draws_on_where_the_saved_one_stopped() {
        let mut a = stream!(3, "sim", "noise");
        a.next_u64();
        let at = position(&a);
        let mut b = resume(&at).unwrap();
        assert_eq!((a.next_u64(), a.next_u64()), (b.next_u64(), b.next_u64()));
        assert!(resume(&Position { seed: "zz".repeat(32), ..at.clone() }).is_none());
        assert!(resume(&Position { word_pos: "x".into(), ..at }).is_none());
    }

    #[test]
    fn same_path_same_stream() {
        let mut a = stream!(7, "goal-babbling", 3u64);
        let mut b = stream!(7, "goal-babbling", 3u64);
        let xa: Vec<u64> = (0..8).map(|_| a.next_u64()).collect();
        let xb: Vec<u64> = (0..8).map(|_| b.next_u64()).collect();
        assert_eq!(xa, xb);
    }

    #[test]
    fn labels_are_tagged_and_length_prefixed() {
        assert_ne!(derive(1, &["1".into()]), derive(1, &[1u64.into()]));
        assert_ne!(derive(1, &["ab".into(), "c".into()]), derive(1, &["a".into(), "bc".into()]));
        assert_ne!(derive(1, &[]), derive(2, &[]));
        assert_ne!(derive(1, &["x".into()]), derive(1, &[]));
    }

    proptest::proptest! {
        #[test]
        fn distinct_indices_give_distinct_seeds(seed: u64, i: u64, j: u64) {
            proptest::prop_assume!(i != j);
            proptest::prop_assert_ne!(derive(seed, &["s".into(), i.into()]), derive(seed, &["s".into(), j.into()]));
        }
    }
}
