//! A rayon thread pool whose worker threads have exited when it is dropped.
//!
//! rayon's `ThreadPool` only signals its threads to stop on drop; they wind down later. A
//! library loaded and unloaded many times in one process (an FMU under a co-simulation master)
//! would pile up threads, so this pool spawns its workers itself and joins them on drop.

use std::thread::JoinHandle;

pub struct WorkerPool {
    pool: Option<rayon::ThreadPool>,
    workers: Vec<JoinHandle<()>>,
}

impl WorkerPool {
    /// `threads` workers; 0 uses every core (rayon's default).
    pub fn new(threads: usize) -> Result<Self, rayon::ThreadPoolBuildError> {
        let mut workers = Vec::new();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .spawn_handler(|worker| {
                let name = format!("slosh-worker-{}", worker.index());
                workers.push(std::thread::Builder::new().name(name).spawn(|| worker.run())?);
                Ok(())
            })
            .build()?;
        Ok(Self { pool: Some(pool), workers })
    }

    /// Runs `op` with this pool as the current rayon pool.
    pub fn install<R: Send>(&self, op: impl FnOnce() -> R + Send) -> R {
        self.pool.as_ref().expect("the pool lives until drop").install(op)
    }
}

impl Drop for WorkerPool {
    fn drop(&mut self) {
        // Dropping the rayon pool tells the workers to finish; joining waits until they have.
        drop(self.pool.take());
        for worker in self.workers.drain(..) {
            // A worker that panicked has exited all the same, which is all that matters here.
            let _ = worker.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn process_threads() -> usize {
        let status = std::fs::read_to_string("/proc/self/status").unwrap();
        status.lines().find_map(|l| l.strip_prefix("Threads:")).unwrap().trim().parse().unwrap()
    }

    #[test]
    fn dropping_the_pool_joins_its_threads() {
        let before = process_threads();
        for _ in 0..5 {
            let pool = WorkerPool::new(3).unwrap();
            assert_eq!(pool.install(rayon::current_num_threads), 3);
            drop(pool);
        }
        // Other tests of this binary may run threads concurrently; ours alone would add 15.
        assert!(process_threads() < before + 3);
    }
}
