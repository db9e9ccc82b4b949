//! Every size limit follows from the memory it implies: settings inside the documented ranges run
//! within a stated budget, measured by a counting allocator, and the agent's memory estimate (on
//! which `validate()` refuses networks past 2 GB) is an upper bound of what it allocates.

use benthic_tasks::iterate::{IterateSettings, MAX_STEPS};
use benthic_tasks::orbit_diagram::OrbitDiagramSettings;
use benthic_tasks::simulate::{SimulateSettings, MAX_SAMPLES};
use proptest::prelude::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// The system allocator, counting the bytes live and their peak.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded to the system allocator unchanged; only counters are added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Tests measure one at a time.
static SERIAL: Mutex<()> = Mutex::new(());

/// The peak of live bytes above the start while `f` runs.
fn peak_of<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let base = LIVE.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let out = f();
    (out, PEAK.load(Ordering::Relaxed).saturating_sub(base))
}

const MB: usize = 1 << 20;

#[test]
fn the_largest_iteration_and_simulation_fit_their_budgets() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    // One step record is 11 f64 plus an index: about 100 bytes.
    let s = IterateSettings {
        steps: MAX_STEPS,
        ..IterateSettings::default()
    };
    let (r, peak) = peak_of(|| benthic_tasks::iterate::run(&s).unwrap());
    assert_eq!(r.steps.len(), MAX_STEPS);
    assert!(
        peak < 200 * MB,
        "iterate at its maximum took {} MB",
        peak / MB
    );
    // A simulation holds about 200 bytes a sample (the samples and the gait series); measured at a
    // tenth of MAX_SAMPLES, its budget of 1 kB a sample bounds the largest at 2 GB.
    let s = SimulateSettings {
        steps: 10_000,
        samples_per_step: MAX_SAMPLES / 100_000,
        ..SimulateSettings::default()
    };
    let (r, peak) = peak_of(|| benthic_tasks::simulate::run(&s).unwrap());
    let n = r.samples.len();
    assert!(n >= MAX_SAMPLES / 10);
    assert!(
        peak < 1024 * n + 16 * MB,
        "simulate took {} bytes a sample",
        peak / n
    );
}

#[test]
fn the_agents_memory_estimate_bounds_what_it_allocates() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut c = benthic_tasks::train::TrainSettings::default();
    c.agent.hidden = vec![1200, 900];
    c.agent.buffer_size = 200_000;
    c.validate().unwrap();
    let estimate = c.agent.memory_bytes(4, 4) as usize;
    let (t, peak) = peak_of(|| benthic_rl::train::Trainer::new(c.clone()).unwrap());
    drop(t);
    assert!(
        peak <= estimate,
        "the agent allocated {} MB, above its estimate of {} MB",
        peak / MB,
        estimate / MB
    );
    // Past the budget the settings are refused before anything is allocated.
    c.agent.hidden = vec![100_000, 100_000];
    let (e, peak) = peak_of(|| c.validate().unwrap_err());
    assert!(e.to_string().contains("GB"), "{e}");
    assert!(peak < MB);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// Any orbit diagram that validates keeps its points within columns x samples x 8 bytes (plus
    /// a fixed overhead), so the documented MAX_POINTS bounds its memory.
    #[test]
    fn orbit_diagrams_in_range_stay_within_their_points(
        columns in 2usize..200,
        samples in 16usize..1000,
        transient in 0usize..300,
    ) {
        let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
        let s = OrbitDiagramSettings {
            columns,
            samples,
            transient,
            max_period: 4,
            ..OrbitDiagramSettings::default()
        };
        prop_assume!(s.validate().is_ok());
        let (r, peak) = peak_of(|| benthic_tasks::orbit_diagram::run(&s));
        prop_assert!(r.is_ok());
        let budget = 16 * columns * samples + 64 * MB;
        prop_assert!(peak <= budget, "{} x {}: {} MB over {} MB", columns, samples, peak / MB, budget / MB);
    }

    /// Any simulation that validates stays within about 1 kB a sample plus a fixed overhead.
    #[test]
    fn simulations_in_range_stay_within_their_samples(
        steps in 1usize..400,
        samples_per_step in 1usize..100,
        gamma in 0.0f64..2.0,
        v0 in 0.0f64..4.0,
    ) {
        let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
        let s = SimulateSettings { steps, samples_per_step, gamma, v0, ..SimulateSettings::default() };
        prop_assume!(s.validate().is_ok());
        let (r, peak) = peak_of(|| benthic_tasks::simulate::run(&s));
        prop_assert!(r.is_ok());
        let budget = 1024 * steps * samples_per_step + 16 * MB;
        prop_assert!(peak <= budget, "{} x {}: {} MB over {} MB", steps, samples_per_step, peak / MB, budget / MB);
    }
}
