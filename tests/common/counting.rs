//! A counting global allocator for the tests that measure heap use: a test binary installs it
//! with `#[global_allocator] static A: Counting = Counting;` and reads the counters around what
//! it measures.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicIsize, AtomicUsize, Ordering};

pub struct Counting;

/// Bytes live now, all threads.
pub static LIVE: AtomicIsize = AtomicIsize::new(0);
/// Allocations (and reallocations) so far, all threads.
pub static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
/// Bytes asked for by those allocations, all threads.
pub static BYTES: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Allocations made by this thread: tests in one binary run in parallel.
    static THREAD_ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// Allocations this thread has made so far.
pub fn thread_allocations() -> usize {
    THREAD_ALLOCATIONS.with(Cell::get)
}

fn count(bytes: usize) {
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    BYTES.fetch_add(bytes, Ordering::Relaxed);
    THREAD_ALLOCATIONS.with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        LIVE.fetch_add(l.size() as isize, Ordering::Relaxed);
        count(l.size());
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size() as isize, Ordering::Relaxed);
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        LIVE.fetch_add(new as isize - l.size() as isize, Ordering::Relaxed);
        count(new);
        unsafe { System.realloc(p, l, new) }
    }
}
