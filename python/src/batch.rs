//! `quadplan.plan_many`: a batch planned on worker threads without the GIL, in input order.

use std::sync::{mpsc, Mutex};

use pyo3::prelude::*;
use pyo3::types::PyList;
use quadplan::mission_file::MissionRoute;
use quadplan::trajectory::Trajectory;

use crate::errors::Failure;
use crate::mission::mission_of;
use crate::plan::PyPlan;

/// One entry of a batch: its mission, then its answer (in place: no boxing, one allocation
/// for the whole batch).
#[allow(clippy::large_enum_variant)]
enum Slot {
    Mission(MissionRoute),
    Planned(Trajectory),
    Failed(Failure),
    /// While a mission is being planned.
    Taken,
}

/// Missions a worker takes at a time: small enough to balance slow and fast missions (and
/// to start planning early), large enough that the channels cost nothing.
const CHUNK: usize = 64;

/// Plan every `Slot::Mission` of `chunk` in place.
fn plan_chunk(chunk: &mut [Slot]) {
    for slot in chunk {
        if !matches!(slot, Slot::Mission(_)) {
            continue;
        }
        if let Slot::Mission(route) = std::mem::replace(slot, Slot::Taken) {
            *slot = match Trajectory::plan(route) {
                Ok(t) => Slot::Planned(t),
                Err(e) => Slot::Failed(e.into()),
            };
        }
    }
}

/// Chunks of a batch: numbered, to be put back in order.
type Job = (usize, Vec<Slot>);

/// Take chunks from `jobs` until it is closed and empty, plan them, hand them to `done`.
fn work(jobs: &Mutex<mpsc::Receiver<Job>>, done: &mpsc::Sender<Job>) {
    loop {
        let job = match jobs.lock() {
            Ok(rx) => rx.recv(),
            Err(poisoned) => poisoned.into_inner().recv(),
        };
        let Ok((i, mut chunk)) = job else { break };
        plan_chunk(&mut chunk);
        if done.send((i, chunk)).is_err() {
            break;
        }
    }
}

/// Read `missions` chunk by chunk with the GIL held, while `threads - 1` workers plan the
/// chunks already read; then release the GIL and plan along. Returns the slots in input
/// order, or the error of the iteration itself.
fn read_and_plan(
    py: Python<'_>,
    missions: &Bound<'_, PyAny>,
    threads: usize,
) -> PyResult<Vec<Slot>> {
    let (job_tx, job_rx) = mpsc::channel::<Job>();
    let (done_tx, done_rx) = mpsc::channel::<Job>();
    let jobs = Mutex::new(job_rx);
    let mut read_error = None;
    let mut chunks = 0;
    std::thread::scope(|s| {
        let workers: Vec<_> = (1..threads)
            .map(|_| {
                let done = done_tx.clone();
                let jobs = &jobs;
                s.spawn(move || work(jobs, &done))
            })
            .collect();
        let mut chunk = Vec::with_capacity(CHUNK);
        let mut send = |chunk: Vec<Slot>| {
            // The receiver lives until the scope ends: sending cannot fail.
            let _ = job_tx.send((chunks, chunk));
            chunks += 1;
        };
        match missions.try_iter() {
            Ok(iter) => {
                for item in iter {
                    match item {
                        Ok(item) => chunk.push(match mission_of(&item) {
                            Ok(m) => Slot::Mission(m),
                            Err(f) => Slot::Failed(f),
                        }),
                        Err(e) => {
                            read_error = Some(e);
                            break;
                        }
                    }
                    if chunk.len() == CHUNK {
                        send(std::mem::replace(&mut chunk, Vec::with_capacity(CHUNK)));
                    }
                }
            }
            Err(e) => read_error = Some(e),
        }
        if !chunk.is_empty() {
            send(chunk);
        }
        drop(job_tx);
        // Without the GIL: plan along until every chunk is taken, then wait for the workers.
        py.detach(|| {
            work(&jobs, &done_tx);
            for w in workers {
                let _ = w.join();
            }
        });
    });
    drop(done_tx);
    if let Some(e) = read_error {
        return Err(e);
    }
    let mut ordered: Vec<Option<Vec<Slot>>> = (0..chunks).map(|_| None).collect();
    for (i, chunk) in done_rx.try_iter() {
        ordered[i] = Some(chunk);
    }
    Ok(ordered.into_iter().flatten().flatten().collect())
}

/// plan_many(missions, threads=None) -> list[Plan | Error]
///
/// Plan every mission of `missions` (any iterable of dicts or Missions) on `threads` worker
/// threads (default: every core) with the GIL released. Returns a list in input order
/// holding a Plan, or for a mission that fails the InputError / NoPlanError it would have
/// raised, as an object (not raised): one bad mission never stops a batch::
///
///     results = quadplan.plan_many(missions)
///     plans = [r for r in results if isinstance(r, quadplan.Plan)]
///     errors = [r for r in results if isinstance(r, quadplan.Error)]
///
/// The missions are read (dicts decoded) with the GIL held, and planned without it by
/// worker threads meanwhile, in chunks.
#[pyfunction]
#[pyo3(signature = (missions, threads = None))]
pub fn plan_many<'py>(
    py: Python<'py>,
    missions: &Bound<'py, PyAny>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyList>> {
    let threads = match threads {
        Some(0) => {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "threads must be at least 1 (or None for every core)",
            ))
        }
        Some(t) => t,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let slots = read_and_plan(py, missions, threads)?;
    let out = PyList::empty(py);
    for slot in slots {
        match slot {
            Slot::Planned(p) => out.append(Bound::new(py, PyPlan { inner: p })?)?,
            Slot::Failed(f) => out.append(f.to_object(py)?)?,
            // plan_slots answers every mission.
            Slot::Mission(_) | Slot::Taken => out.append(py.None())?,
        }
    }
    Ok(out)
}
