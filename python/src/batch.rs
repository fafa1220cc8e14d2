//! `quadplan.plan_many`: a batch planned on worker threads without the GIL, in input order.

use std::sync::Mutex;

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

/// Missions a worker takes at a time: small enough to balance slow and fast missions, large
/// enough that the shared counter costs nothing.
const CHUNK: usize = 64;

/// Plan every `Slot::Mission` in place on `threads` threads (the caller's among them).
fn plan_slots(slots: &mut [Slot], threads: usize) {
    let threads = threads.clamp(1, slots.len().div_ceil(CHUNK).max(1));
    let queue = Mutex::new(slots.chunks_mut(CHUNK));
    let work = || loop {
        let next = match queue.lock() {
            Ok(mut q) => q.next(),
            Err(poisoned) => poisoned.into_inner().next(),
        };
        let Some(chunk) = next else { break };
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
    };
    std::thread::scope(|s| {
        for _ in 1..threads {
            s.spawn(work);
        }
        work();
    });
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
/// The missions are read (dicts decoded) with the GIL held, then planned without it.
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
    let mut slots: Vec<Slot> = match missions.len() {
        Ok(n) => Vec::with_capacity(n),
        Err(_) => Vec::new(),
    };
    for item in missions.try_iter()? {
        slots.push(match mission_of(&item?) {
            Ok(m) => Slot::Mission(m),
            Err(f) => Slot::Failed(f),
        });
    }
    py.detach(|| plan_slots(&mut slots, threads));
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
