use crate::*;
use proptest::prelude::*;

fn opts(seed: u64, ftarget: f64) -> Options {
    Options { stop: StopOptions { ftarget: Some(ftarget), ..StopOptions::default() }, seed, ..Options::default() }
}

#[test]
fn solves_the_benchmark_functions() {
    for (name, n) in
        [("sphere", 10), ("elli", 10), ("rosen", 10), ("sphere", 24), ("cigar", 10), ("tablet", 10), ("diffpow", 10)]
    {
        let f = functions::by_name(name).unwrap();
        let es = minimize(f, &vec![0.1; n], 0.1, opts(1, 1e-8)).unwrap();
        println!("{name} n={n}: {} evaluations, f = {:.2e}, stop {:?}", es.evaluations(), es.best().1, es.stop());
        assert_eq!(es.stop(), Some(StopReason::Ftarget), "{name} n={n}");
    }
}

#[test]
fn a_restored_state_continues_bit_identically() {
    let f = functions::elli;
    let mut a = Cmaes::new(&[0.1; 8], 0.1, opts(3, 1e-10)).unwrap();
    for _ in 0..25 {
        let xs = a.ask();
        a.tell(&xs.iter().map(|x| f(x)).collect::<Vec<_>>()).unwrap();
    }
    let mut b = Cmaes::from_json(&a.to_json()).unwrap();
    assert_eq!(a, b);
    // Also mid-generation: stored after ask, the same candidates come back.
    let xs = a.ask();
    let mut c = Cmaes::from_json(&a.to_json()).unwrap();
    assert_eq!(c.ask(), xs);
    for _ in 0..40 {
        let xa = a.ask();
        let xb = b.ask();
        assert_eq!(xa, xb);
        let fs: Vec<f64> = xa.iter().map(|x| f(x)).collect();
        a.tell(&fs).unwrap();
        b.tell(&fs).unwrap();
    }
    assert_eq!(a.to_json(), b.to_json());
}

#[test]
fn the_same_seed_gives_the_same_run_and_another_seed_another() {
    let run = |seed| minimize(functions::rosen, &[0.1; 6], 0.1, opts(seed, 1e-8)).unwrap();
    assert_eq!(run(4).to_json(), run(4).to_json());
    assert_ne!(run(4).evaluations(), 0);
    assert_ne!(run(4).to_json(), run(5).to_json());
}

#[test]
fn bad_inputs_are_errors() {
    assert_eq!(Cmaes::new(&[], 0.1, Options::default()).unwrap_err(), CmaesError::EmptyStart);
    assert!(matches!(Cmaes::new(&[0.0], 0.0, Options::default()), Err(CmaesError::BadSigma(_))));
    assert!(matches!(Cmaes::new(&[f64::NAN], 0.1, Options::default()), Err(CmaesError::BadStart { .. })));
    let mut es = Cmaes::new(&[0.0; 3], 0.1, Options::default()).unwrap();
    assert_eq!(es.tell(&[1.0]).unwrap_err(), CmaesError::NothingAsked);
    let xs = es.ask();
    assert!(matches!(es.tell(&[1.0]), Err(CmaesError::WrongCount { .. })));
    let mut fs = vec![1.0; xs.len()];
    fs[2] = f64::NAN;
    assert!(matches!(es.tell(&fs).unwrap_err(), CmaesError::NanFitness { index: 2, .. }));
    fs[2] = f64::INFINITY;
    assert!(matches!(es.tell(&fs).unwrap_err(), CmaesError::NanFitness { index: 2, .. }));
    let bounds = Some((vec![0.0; 3], vec![f64::INFINITY; 3]));
    assert!(matches!(
        Cmaes::new(&[0.0; 3], 0.1, Options { bounds, ..Options::default() }),
        Err(CmaesError::BadBounds(0))
    ));
}

#[test]
fn a_fresh_or_just_asked_state_round_trips() {
    let mut es = Cmaes::new(&[0.1; 4], 0.1, Options::default()).unwrap();
    assert_eq!(Cmaes::from_json(&es.to_json()).unwrap(), es);
    es.ask();
    assert_eq!(Cmaes::from_json(&es.to_json()).unwrap(), es);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn asked_points_never_leave_the_bounds(seed in 0u64..1000, x0 in proptest::collection::vec(-0.5f64..0.9, 24), sigma in 0.01f64..2.0) {
        let bounds = (vec![0.0; 24], vec![0.4; 24]);
        let mut es = Cmaes::new(&x0, sigma, Options { bounds: Some(bounds), seed, ..Options::default() }).unwrap();
        for _ in 0..15 {
            let xs = es.ask();
            for x in &xs {
                prop_assert!(x.iter().all(|v| (0.0..=0.4).contains(v)));
            }
            // Push towards a corner outside the box, so the mean leaves it.
            let fs: Vec<f64> = xs.iter().map(|x| x.iter().map(|v| (v - 0.6).powi(2)).sum()).collect();
            es.tell(&fs).unwrap();
        }
    }
}
