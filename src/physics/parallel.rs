//! Work shared out among the cores (natively; the web build runs the same work on one core):
//! consecutive chunks of a slice, one scoped thread each, results in order.

/// The number of threads worth starting: the cores available, at least 1.
#[cfg(not(target_arch = "wasm32"))]
pub fn available_threads() -> usize {
    std::thread::available_parallelism()
        .map(std::num::NonZeroUsize::get)
        .unwrap_or(1)
}

/// `f` of every item, in order: shared out among the cores where there are more than one and
/// at least `min_items` items (below that a thread costs more than it saves), else on this
/// thread (always on the web). A thread panics only on a bug: that panic resurfaces here.
pub fn map_each<T: Sync, R: Send>(
    items: &[T],
    min_items: usize,
    f: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let threads = available_threads();
        if threads > 1 && items.len() >= min_items {
            let per_thread = items.len().div_ceil(threads);
            return map_chunks(items, per_thread, |part| {
                part.iter().map(&f).collect::<Vec<_>>()
            })
            .into_iter()
            .flat_map(|part| match part {
                Ok(part) => part,
                Err(payload) => std::panic::resume_unwind(payload),
            })
            .collect();
        }
    }
    #[cfg(target_arch = "wasm32")]
    let _ = min_items;
    items.iter().map(f).collect()
}

/// Applies `f` to consecutive chunks of `items` (at most `chunk_len` each, at least 1), one
/// scoped thread per chunk, and returns the results in the chunks' order: `Err` with the
/// panic's payload where that thread panicked, for the caller to decide what that means.
#[cfg(not(target_arch = "wasm32"))]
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
