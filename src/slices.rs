//! Slices of one buffer, for filling it in parallel: each item of a
//! parallel loop writes only its own slice, so the result does not depend
//! on the threads. Imports nothing of the engine.

/// `buf` cut into consecutive slices of the lengths `lens` (in order; their
/// sum must not exceed `buf.len()`).
pub fn split_by_lengths<T>(buf: &mut [T], lens: impl IntoIterator<Item = usize>) -> Vec<&mut [T]> {
    let lens = lens.into_iter();
    let mut out = Vec::with_capacity(lens.size_hint().0);
    let mut rest = buf;
    for len in lens {
        let (here, tail) = std::mem::take(&mut rest).split_at_mut(len);
        out.push(here);
        rest = tail;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slices_tile_the_buffer_in_order() {
        let mut v: Vec<u32> = (0..10).collect();
        let s = split_by_lengths(&mut v, [3, 0, 4, 2]);
        let lens: Vec<usize> = s.iter().map(|x| x.len()).collect();
        assert_eq!(lens, [3, 0, 4, 2]);
        assert_eq!(s[2], [3, 4, 5, 6]);
        assert_eq!(s[3], [7, 8]);
    }
}
