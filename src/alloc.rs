//! Large working buffers of the pipeline.
//!
//! A fresh buffer of tens of megabytes costs, natively, one page fault per 4 KiB page when it is
//! first written (measured: about a third of a 7.2M-sample denoise). On Linux, buffers of at
//! least [`HUGE_MIN`] bytes are advised to use transparent huge pages (`MADV_HUGEPAGE`, which
//! systems with THP in `madvise` mode honour): one fault per 2 MiB. The advice changes no
//! value; where it is not honoured the buffer is an ordinary one.

/// Buffers at least this large (in bytes) get the huge-page advice.
const HUGE_MIN: usize = 4 << 20;

/// `n` zeros, as `vec![0.0; n]`, advised to use huge pages when large (see the module docs).
pub(crate) fn zeroed(n: usize) -> Vec<f64> {
    let v = vec![0.0f64; n];
    advise_huge_pages(&v);
    v
}

/// A buffer for `n` values that the caller fills completely: [`Vec::spare_capacity_mut`]
/// of an empty vector of capacity `n` (no pass to zero it), with the huge-page advice.
pub(crate) fn for_filling(n: usize) -> Vec<f64> {
    let v: Vec<f64> = Vec::with_capacity(n);
    #[cfg(target_os = "linux")]
    {
        // The advice needs the address range only, not initialised values.
        let bytes = n * std::mem::size_of::<f64>();
        advise_range(v.as_ptr() as usize, bytes);
    }
    v
}

#[cfg(target_os = "linux")]
fn advise_huge_pages(v: &[f64]) {
    advise_range(v.as_ptr() as usize, std::mem::size_of_val(v));
}

#[cfg(target_os = "linux")]
fn advise_range(start: usize, bytes: usize) {
    if bytes < HUGE_MIN {
        return;
    }
    // madvise needs a page-aligned start: advise the whole pages inside the buffer.
    const PAGE: usize = 4096;
    let first = start.div_ceil(PAGE) * PAGE;
    let end = (start + bytes) / PAGE * PAGE;
    if end > first {
        // SAFETY: [first, end) lies inside a live allocation of the caller's; MADV_HUGEPAGE only
        // changes how the kernel backs those pages, never their contents or validity. A
        // failure (EINVAL without THP support) leaves the buffer as it was, so it is ignored.
        unsafe {
            libc::madvise(first as *mut libc::c_void, end - first, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise_huge_pages(_v: &[f64]) {
    let _ = HUGE_MIN;
}

#[cfg(test)]
mod tests {
    #[test]
    fn zeroed_buffers_are_zero_whatever_their_size() {
        for n in [0, 1, 1000, (4 << 20) / 8 + 3, 3 << 20] {
            let v = super::zeroed(n);
            assert_eq!(v.len(), n);
            assert!(v.iter().all(|&x| x == 0.0));
        }
    }
}
