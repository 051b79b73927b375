//! Work shared out among the cores (native only; the web build runs the same work on one
//! core): consecutive chunks of a slice, one scoped thread each, results in order.

/// The number of threads worth starting: the cores available, at least 1.
pub fn available_threads() -> usize {
    std::thread::available_parallelism()
        .map(std::num::NonZeroUsize::get)
        .unwrap_or(1)
}

/// Applies `f` to consecutive chunks of `items` (at most `chunk_len` each, at least 1), one
/// scoped thread per chunk, and returns the results in the chunks' order: `Err` with the
/// panic's payload where that thread panicked, for the caller to decide what that means.
pub fn map_chunks<T: Sync, R: Send>(
    items: &[T],
    chunk_len: usize,
    f: impl Fn(&[T]) -> R + Sync,
) -> Vec<std::thread::Result<R>> {
    let f = &f;
    std::thread::scope(|scope| {
        let handles: Vec<_> = items
            .chunks(chunk_len.max(1))
            .map(|part| scope.spawn(move || f(part)))
            .collect();
        handles.into_iter().map(|h| h.join()).collect()
    })
}
