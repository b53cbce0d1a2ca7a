//! Thread CPU time for benchmarks on a shared machine: other users' processes
//! take the cores away from the benchmark for whole scheduler slices, which
//! wall-clock timing counts and `CLOCK_THREAD_CPUTIME_ID` does not (cache and
//! memory-bandwidth contention still show).

use std::time::Duration;

#[repr(C)]
struct Timespec {
    tv_sec: i64,
    tv_nsec: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
}

/// `CLOCK_THREAD_CPUTIME_ID` on Linux.
const CLOCK_THREAD_CPUTIME_ID: i32 = 3;

/// CPU time consumed by the calling thread so far.
pub fn thread_cpu() -> Duration {
    let mut ts = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a Linux constant.
    let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
}

/// Times `iters` runs of `routine` on fresh clones of `input` in thread CPU
/// time, cloning outside the timed region in chunks (so memory stays small).
#[allow(dead_code)] // not every bench uses both helpers
pub fn cpu_batched<T: Clone, R>(
    iters: u64,
    input: &T,
    mut routine: impl FnMut(&mut T) -> R,
) -> Duration {
    // Small enough that the clones stay in L1/L2 (a cold clone per step measures the cache).
    const CHUNK: u64 = 16;
    let mut total = Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        let n = left.min(CHUNK);
        let mut batch: Vec<T> = (0..n).map(|_| input.clone()).collect();
        let t0 = thread_cpu();
        for x in batch.iter_mut() {
            std::hint::black_box(routine(x));
        }
        total += thread_cpu() - t0;
        left -= n;
    }
    total
}

/// Times `iters` runs of `routine` in thread CPU time.
#[allow(dead_code)]
pub fn cpu_iter<R>(iters: u64, mut routine: impl FnMut() -> R) -> Duration {
    let t0 = thread_cpu();
    for _ in 0..iters {
        std::hint::black_box(routine());
    }
    thread_cpu() - t0
}
