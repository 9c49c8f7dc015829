//! Issue 45: the hand's stiffness at every posture drawn from the mixtures (stage
//! `stiffness`). On a stored run every forwarded draw has its row, the CMA-ES pair that
//! reaches one point with the most different stiffness is marked as the summary says
//! and drawn as Fig. 10, `--from stiffness` recomputes the table bit for bit, and a
//! model babble does not have is refused by name before anything runs. (The known
//! answer, the model pushed at the hand, is `arm/src/sim/stiffness.rs`'s unit test; an
//! arm without a PAM model is `tests/any_arm.rs`.)

use crate::common::{babble, run_json, stage, table_hashes, tiny_paper};

use babble_schemas::gmm::{REACHES, reaches};
use babble_schemas::read_table;
use babble_schemas::stiffness::{POSTURES, postures};

#[test]
fn every_draw_has_its_hand_stiffness_and_the_pair_is_the_summarys() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let run = run_json("pipelines/paper.toml", &out, &tiny_paper());
    let summary = &stage(&run, "stiffness")["summary"];
    assert_eq!(summary["model"], "paper", "{summary}");

    let (r, _) = read_table(&out.join("gmm-evaluate/reaches.parquet"), &REACHES).unwrap();
    let (s, _) = read_table(&out.join("stiffness/postures.parquet"), &POSTURES).unwrap();
    assert_eq!(s.rows(), r.rows());
    assert_eq!(summary["postures"], r.rows());
    let (stable, endpoint, pair) =
        (s.get(postures::STABLE).unwrap(), s.get(postures::ENDPOINT).unwrap(), s.get(postures::PAIR).unwrap());
    let (lo, hi) = (s.get(postures::ENDPOINT_MIN).unwrap(), s.get(postures::ENDPOINT_MAX).unwrap());
    for i in 0..s.rows() {
        if stable[i] {
            assert!(lo[i] > 0.0 && lo[i] <= endpoint[i] && endpoint[i] <= hi[i], "row {i}");
        }
    }

    // The pair of each goal: one relaxed and one stiff CMA-ES draw, as the summary
    // says, whose reached hands are within `apart_m` (0.01 m) of each other.
    let (goal, dataset, sample) =
        (s.get(postures::GOAL).unwrap(), s.get(postures::DATASET).unwrap(), s.get(postures::SAMPLE).unwrap());
    let hands = r.points(reaches::X, reaches::Y, reaches::Z).unwrap();
    let mut pairs = 0;
    for g in summary["per_goal"].as_array().unwrap() {
        let Some(p) = g.get("pair").filter(|p| !p.is_null()) else { continue };
        pairs += 1;
        let id = g["goal"].as_u64().unwrap() as u32;
        let marked =
            |mark: &str| -> Vec<usize> { (0..s.rows()).filter(|&i| goal[i] == id && pair[i] == mark).collect() };
        let (relaxed, stiff) = (marked("relaxed"), marked("stiff"));
        assert_eq!((relaxed.len(), stiff.len()), (1, 1), "goal {id}");
        let (a, b) = (relaxed[0], stiff[0]);
        assert!(dataset[a] == "cma" && dataset[b] == "cma");
        assert_eq!(sample[a] as u64, p["relaxed"].as_u64().unwrap());
        assert_eq!(endpoint[b], p["stiff_n_per_m"].as_f64().unwrap());
        assert!(endpoint[a] <= endpoint[b]);
        let apart = (0..3).map(|k| (hands[a][k] - hands[b][k]).powi(2)).sum::<f64>().sqrt();
        assert!(apart <= 0.01, "goal {id}: the pair's hands are {apart} m apart");
    }
    assert!(pairs > 0, "no goal has a pair: {summary}");
    assert!(out.join("figures/stiffness.png").exists() && out.join("figures/stiffness.svg").exists());

    // Offline and deterministic: recomputed from the stored tables, the same bytes.
    let before = table_hashes(&out);
    let again = run_json("pipelines/paper.toml", &out, &[&tiny_paper()[..], &["--from", "stiffness"]].concat());
    assert_eq!(stage(&again, "stiffness")["status"], "ran");
    assert_eq!(table_hashes(&out)["stiffness/postures.parquet"], before["stiffness/postures.parquet"]);

    // A model babble does not have is named when the pipeline loads.
    let out_s = dir.path().join("bad").display().to_string();
    let o = babble(&["run", "pipelines/paper.toml", "--out", &out_s, "--set", "stiffness.model=\"nonesuch\""]);
    assert!(!o.ok);
    assert!(o.stderr.contains("model") && o.stderr.contains("nonesuch"), "{}", o.stderr);
}
