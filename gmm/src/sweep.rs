//! The model-selection sweep: P = 1..P_max, n_init restarts each, every (P, init)
//! an independent task with its own derived random stream, so the result is the same
//! however the tasks are scheduled (rayon's pool, 1 or many threads). Under the
//! variational method there is one P, P_max, whose prior prunes what the data do not
//! need: one selection per data set, the same tasks and streams otherwise.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::em::{Fit, GmmError, fit};
use crate::params::{GmmParams, Method};
use crate::variational::fit_variational;

/// One data set to fit: `n` rows of `d` values, row-major.
pub struct Dataset<'a> {
    pub key: u64,
    pub x: &'a [f64],
    pub n: usize,
    pub d: usize,
}

/// The outcome for one P of one data set: the best of its restarts, or why none exists.
pub struct Selection {
    pub components: usize,
    pub fit: Result<Fit, GmmError>,
}

/// Fit P = 1..=`components_max` to every data set (the variational method: P_max
/// only), all (data set, P, init) tasks in parallel. Returns, per data set, one
/// [`Selection`] per P.
pub fn sweep(datasets: &[Dataset<'_>], params: &GmmParams, seed: u64) -> Vec<Vec<Selection>> {
    let (p_max, inits) = (params.components_max(), params.n_init());
    let variational = params.method() == Method::Variational;
    let p_min = if variational { p_max } else { 1 };
    let one = params.one_restart();
    let tasks: Vec<(usize, usize, usize)> = (0..datasets.len())
        .flat_map(|s| (p_min..=p_max).flat_map(move |p| (0..inits).map(move |i| (s, p, i))))
        .collect();
    let run = |(s, p, i): (usize, usize, usize)| {
        let ds = &datasets[s];
        if variational {
            // The truncation is an upper bound, not a choice: a set with fewer samples
            // than P_max has at most as many components as samples (scikit-learn
            // refuses it; EM would fit it with P ≤ N).
            let k = if ds.n == 0 { p } else { p.min(ds.n) };
            let mut rng = babble_seeds::stream!(seed, "gmm-variational", ds.key, p as u64, i as u64);
            return fit_variational(ds.x, ds.n, ds.d, k, &one, &mut rng);
        }
        let mut rng = babble_seeds::stream!(seed, "gmm", ds.key, p as u64, i as u64);
        fit(ds.x, ds.n, ds.d, p, &one, &mut rng)
    };
    // Largest first (cost ∝ P·N), each worker taking the next task when it is free:
    // splitting the task list in halves, as a parallel iterator does, can leave one
    // thread finishing the biggest fits alone. Who runs a task never changes its result.
    let mut order: Vec<usize> = (0..tasks.len()).collect();
    order.sort_by_key(|&t| std::cmp::Reverse(tasks[t].1 * datasets[tasks[t].0].n));
    let next = AtomicUsize::new(0);
    let slots: Vec<OnceLock<Result<Fit, GmmError>>> = tasks.iter().map(|_| OnceLock::new()).collect();
    rayon::scope(|scope| {
        for _ in 0..rayon::current_num_threads().min(tasks.len()) {
            scope.spawn(|_| {
                while let Some(&t) = order.get(next.fetch_add(1, Ordering::Relaxed)) {
                    // Each slot is set once, by the one worker that drew its index.
                    let _ = slots[t].set(run(tasks[t]));
                }
            });
        }
    });
    let results = slots.into_iter().map(|slot| slot.into_inner().expect("every task ran"));
    let mut out: Vec<Vec<Selection>> = (0..datasets.len()).map(|_| Vec::new()).collect();
    let mut it = tasks.into_iter().zip(results);
    for (s, per) in out.iter_mut().enumerate() {
        for p in p_min..=p_max {
            // Keep the restart with the best lower bound; the first error if all failed.
            let mut best: Option<Result<Fit, GmmError>> = None;
            for _ in 0..inits {
                let ((ts, tp, _), r) = it.next().expect("one result per task");
                debug_assert_eq!((ts, tp), (s, p));
                best = Some(match (best, r) {
                    (None, r) => r,
                    (Some(Ok(b)), Ok(f)) => Ok(if f.lower_bound > b.lower_bound { f } else { b }),
                    (Some(Ok(b)), Err(_)) => Ok(b),
                    (Some(Err(_)), Ok(f)) => Ok(f),
                    (Some(Err(e)), Err(_)) => Err(e),
                });
            }
            let fit = best.expect("n_init ≥ 1");
            let components = fit.as_ref().map_or(p, |f| f.gmm.components());
            per.push(Selection { components, fit });
        }
    }
    out
}

/// One data set (`n` rows of `d` values) fitted with P = `components_min..=components_max`:
/// the selections and the index of the lowest BIC among them.
pub fn fit_range(x: &[f64], n: usize, d: usize, params: &GmmParams, seed: u64) -> (Vec<Selection>, Option<usize>) {
    let lo = params.components_min();
    let all = sweep(&[Dataset { key: 0, x, n, d }], params, seed);
    let selections: Vec<Selection> =
        all.into_iter().next().expect("one data set").into_iter().filter(|s| s.components >= lo).collect();
    let best = chosen(&selections, n);
    (selections, best)
}

/// The components a selection reports: its P under EM; under the variational method
/// the ones its prior did not prune ([`Fit::effective_components`]).
pub fn reported_components(selection: &Selection, method: Method) -> usize {
    match (&selection.fit, method) {
        (Ok(f), Method::Variational) => f.effective_components(),
        _ => selection.components,
    }
}

/// Index of the lowest-BIC selection, if any fit succeeded.
pub fn chosen(selections: &[Selection], n: usize) -> Option<usize> {
    selections
        .iter()
        .enumerate()
        .filter_map(|(i, s)| s.fit.as_ref().ok().map(|f| (i, f.bic(n))))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::EmSettings;

    #[test]
    fn the_same_under_any_thread_count() {
        let mut rng = babble_seeds::stream!(9, "sweep-test");
        let x: Vec<f64> = (0..300 * 6)
            .map(|i| rand::RngExt::random_range(&mut rng, 0.0..0.4) + if i % 12 < 6 { 0.0 } else { 0.1 })
            .collect();
        let data = [Dataset { key: 1, x: &x, n: 300, d: 6 }];
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            let params = EmSettings { components_max: 4, n_init: 2, ..EmSettings::default() }.check().unwrap();
            pool.install(|| sweep(&data, &params, 5))
        };
        let (a, b) = (run(1), run(3));
        for (sa, sb) in a[0].iter().zip(&b[0]) {
            assert_eq!(sa.fit, sb.fit);
        }
        assert!(chosen(&a[0], 300).is_some());
    }

    #[test]
    fn a_variational_sweep_is_one_fit_per_data_set_and_thread_independent() {
        let mut rng = babble_seeds::stream!(10, "sweep-test");
        let x: Vec<f64> = (0..200 * 3).map(|_| rand::RngExt::random_range(&mut rng, 0.0..0.4)).collect();
        let data = [
            Dataset { key: 1, x: &x, n: 200, d: 3 },
            Dataset { key: 2, x: &x[..300], n: 100, d: 3 },
            Dataset { key: 3, x: &x[..9], n: 3, d: 3 },
        ];
        let params = EmSettings { components_max: 5, n_init: 2, method: Method::Variational, ..EmSettings::default() }
            .check()
            .unwrap();
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| sweep(&data, &params, 5))
        };
        let (a, b) = (run(1), run(2));
        for ((sa, sb), want) in a.iter().zip(&b).zip([5, 5, 3]) {
            assert_eq!(sa.len(), 1);
            assert_eq!(sa[0].components, want, "a set of 3 samples has at most 3 components");
            assert_eq!(sa[0].fit.as_ref().unwrap().gmm.components(), want);
            assert_eq!(sa[0].fit, sb[0].fit);
            assert_eq!(chosen(sa, 200), Some(0));
        }
    }
}
