//! Files that lie about their lengths, through the real binary under a memory limit:
//! `babble log info` and `babble ingest` must refuse each with a message naming what
//! lies and where, in well under a second, never reserving what the file claims.

use crate::common;

use std::path::Path;
use std::process::Command;
use std::time::Duration;

/// Run the babble binary with `args` under `ulimit -v 1000000` (KiB), as a lab PC with
/// little memory or a sanitizer would; returns (exit code or -signal, output, peak RSS
/// in MB, wall time). Python's `resource` sets the limit and reads the child's peak RSS.
fn limited(args: &[&str]) -> (i32, String, f64, Duration) {
    let script = "import resource, subprocess, sys, time\n\
                  lim = 1000000 * 1024\n\
                  t = time.monotonic()\n\
                  p = subprocess.run(sys.argv[1:], capture_output=True, text=True,\n\
                      preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_AS, (lim, lim)))\n\
                  dt = time.monotonic() - t\n\
                  rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024\n\
                  print(p.returncode, rss, dt)\n\
                  print(p.stdout + p.stderr)\n";
    let out = Command::new("python3")
        .arg("-c")
        .arg(script)
        .arg(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .current_dir(common::root())
        .output()
        .expect("python3");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let (first, rest) = text.split_once('\n').unwrap();
    let f: Vec<&str> = first.split_whitespace().collect();
    (f[0].parse().unwrap(), rest.to_string(), f[1].parse().unwrap(), Duration::from_secs_f64(f[2].parse().unwrap()))
}

#[test]
fn files_that_claim_gigabytes_are_refused_quickly_in_little_memory() {
    let dir = tempfile::tempdir().unwrap();
    for (what, bytes) in babble_log::synth::lying_mcaps(60_000) {
        let path = dir.path().join(format!("{}.mcap", what.replace(' ', "-")));
        std::fs::write(&path, &bytes).unwrap();
        let file = path.to_str().unwrap();
        let out = dir.path().join(format!("ingest-{}", what.replace(' ', "-")));
        for args in [vec!["log", "info", file], vec!["ingest", file, "--out", out.to_str().unwrap()]] {
            let (code, text, rss_mb, wall) = limited(&args);
            let says = |s: &str| text.contains(s);
            println!(
                "{what} · babble {} · {rss_mb:.0} MB · {:.0} ms\n    {}",
                args[0],
                wall.as_secs_f64() * 1e3,
                text.trim()
            );
            assert!(code >= 0, "{what}: babble {args:?} was killed by signal {}:\n{text}", -code);
            assert!(!says("memory allocation") && !says("panicked"), "{what}: {args:?}\n{text}");
            assert!(
                says("claims 3271557130 bytes") || says("exceeds limit") || says("exceeds space in record"),
                "{what}: babble {args:?} does not say what lies:\n{text}"
            );
            assert!(
                says(file) || says(Path::new(file).file_name().unwrap().to_str().unwrap()),
                "{what}: names the file\n{text}"
            );
            assert!(says("near byte"), "{what}: names the offset\n{text}");
            assert!(rss_mb < 100.0, "{what}: babble {args:?} peaked at {rss_mb:.0} MB");
            assert!(wall < Duration::from_secs(1), "{what}: babble {args:?} took {wall:?}");
        }
    }
}

/// Issue 41: every file babble reads has a ceiling. Endless devices, a pipe nobody
/// writes, a 50 MB file, a 900 KB line the parser would echo, binary bytes and a huge
/// `--set`, as a pipeline, a preset, a statistics file, a study's plan and a stage
/// record: each ends within a second, non-zero, with an error under 64 KB.
#[test]
fn endless_huge_and_binary_inputs_end_within_a_second_with_a_short_error() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let path = |name: &str| d.join(name).to_str().unwrap().to_string();
    std::fs::write(d.join("fifty.toml"), format!("seed = {}\n", "7".repeat(50 << 20))).unwrap();
    std::fs::write(d.join("line.toml"), format!("[stages.goal-space]\nx = \"{}\n", "a".repeat(900 << 10))).unwrap();
    std::fs::write(d.join("binary.toml"), (0..=255u8).cycle().take(200_000).collect::<Vec<u8>>()).unwrap();
    assert!(Command::new("mkfifo").arg(d.join("fifo.toml")).status().unwrap().success());
    // A study whose plan, and a run whose stage record, are endless devices.
    std::fs::create_dir_all(d.join("study")).unwrap();
    std::fs::write(d.join("study/.babble-run"), b"").unwrap();
    std::os::unix::fs::symlink("/dev/zero", d.join("study/plan.json")).unwrap();
    std::fs::create_dir_all(d.join("run/goal-space")).unwrap();
    std::fs::write(d.join("run/.babble-run"), b"").unwrap();
    std::os::unix::fs::symlink("/dev/zero", d.join("run/goal-space/stage.json")).unwrap();
    let out = path("out");
    // Past the 64 KiB a --set may be, within what one argument may be (128 KiB).
    let long_set = format!("seed={}", "9".repeat(100 << 10));
    let cases: Vec<Vec<String>> = vec![
        vec!["run".into(), "/dev/zero".into(), "--out".into(), out.clone()],
        vec!["run".into(), "/dev/urandom".into(), "--out".into(), out.clone()],
        vec!["run".into(), path("fifo.toml"), "--out".into(), out.clone()],
        vec!["run".into(), path("fifty.toml"), "--out".into(), out.clone()],
        vec!["run".into(), path("line.toml"), "--out".into(), out.clone()],
        vec!["run".into(), path("binary.toml"), "--out".into(), out.clone()],
        vec![
            "run".into(),
            "pipelines/paper.toml".into(),
            "--set".into(),
            "arm.preset=file:/dev/zero".into(),
            "--out".into(),
            out.clone(),
        ],
        vec![
            "run".into(),
            "pipelines/paper.toml".into(),
            "--set".into(),
            format!("arm.preset=file:{}", path("fifo.toml")),
            "--out".into(),
            out.clone(),
        ],
        vec!["run".into(), "pipelines/paper.toml".into(), "--set".into(), long_set, "--out".into(), out.clone()],
        vec!["calibrate".into(), "--statistics".into(), "/dev/zero".into(), "--out".into(), path("twin.toml")],
        vec!["study".into(), "--collect".into(), path("study")],
        vec!["report".into(), path("run")],
    ];
    for args in &cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let started = std::time::Instant::now();
        let o = common::babble(&args);
        let took = started.elapsed();
        let shown: Vec<&str> = args.iter().map(|a| if a.len() > 80 { "<long>" } else { a }).collect();
        assert!(!o.ok, "{shown:?} succeeded");
        assert!(took < Duration::from_secs(1), "{shown:?} took {took:?}");
        assert!(o.stderr.len() < 64 << 10, "{shown:?}: an error of {} bytes", o.stderr.len());
        assert!(o.stderr.contains("error") && !o.stderr.contains("panicked"), "{shown:?}: {}", o.stderr);
    }
}
