//! The kind's summary: per goal and over all, what Algorithm 1 reached.

use babble_model::dist2;
use babble_schemas::summaries;

use crate::algorithm::{Params, mean_variance};
use crate::stage::GoalRun;

pub(crate) fn summarise(runs: &[GoalRun], p: &Params, home: Option<[f64; 3]>) -> summaries::CmaBabbling {
    let mut per_goal = Vec::new();
    let (mut reached, mut trials, mut wider) = (0, 0, 0);
    for r in runs {
        let qcma: Vec<&[f64]> = r
            .trials
            .iter()
            .flat_map(|t| t.evaluations.iter().filter(|e| e.collected).map(|e| e.q_cmd.as_slice()))
            .collect();
        let qx: Vec<&[f64]> = r.local.iter().map(|s| s.q.as_slice()).collect();
        let (v_cma, v_x) = (mean_variance(&qcma), mean_variance(&qx));
        if let (Some(a), Some(b)) = (v_cma, v_x)
            && a > b
        {
            wider += 1;
        }
        let goal_reached = r.trials.iter().filter(|t| t.reached).count();
        reached += goal_reached;
        trials += r.trials.len();
        per_goal.push(summaries::CmaGoal {
            goal: r.id,
            position: r.x,
            role: r.role.to_string(),
            home_distance_m: home.map(|h| dist2(h, r.x).sqrt()),
            local_samples: r.local.len(),
            q_cma: qcma.len(),
            trials_reached: goal_reached,
            variance_local: v_x,
            variance_cma: v_cma,
            evaluations: r.trials.iter().map(|t| t.evaluations.len()).sum::<usize>(),
        });
    }
    let capped = runs.iter().flat_map(|r| &r.trials).filter(|t| t.stop == "max_trial_robot_s").count();
    let rose = |t: &&crate::algorithm::Trial| t.generations.iter().any(|g| g.sigma > t.sigma0);
    let all_trials = || runs.iter().flat_map(|r| &r.trials);
    let searches: Vec<f64> = all_trials()
        .filter(|t| t.evaluations.len() >= 2)
        .map(|t| t.evaluations[t.evaluations.len() - 1].t - t.evaluations[0].t)
        .collect();
    let median = (!searches.is_empty()).then(|| babble_model::errors::median(&searches));
    let mut summary = summaries::CmaBabbling {
        goals: runs.len(),
        trials,
        trials_reached_f_target: reached,
        trials_ended_by_robot_time_cap: capped,
        f_target: p.f_target,
        goals_with_wider_variance: wider,
        per_goal,
        trials_sigma_rose: all_trials().filter(rose).count(),
        trials_reached_sigma_rose: all_trials().filter(|t| t.reached).filter(rose).count(),
        trial_search_robot_s: median,
        flags: Vec::new(),
    };
    summary.flags =
        babble_schemas::verdict::says(babble_schemas::verdict::flags(None, None, None, Some(&summary), &[]));
    summary
}
