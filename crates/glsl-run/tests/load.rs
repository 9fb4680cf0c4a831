//! `glsl-run test --jobs 2 --backend gl` on a machine whose every core is busy gives the verdicts
//! it gives on an idle one, and nothing panics (issue 13).
//!
//! On wgpu's GL backend a thread waiting for the driver holds wgpu-hal's context lock, and a
//! thread that waits more than 6 s for that lock panics. A slow draw (the generated file below:
//! a 2048×2048 window and a 1000-step loop per fragment, several seconds on llvmpipe) running
//! while the other worker goes through the project's `.shader_test` files, with the CPUs taken
//! by busy loops, made that happen in about half the runs before `glsl-run-gpu` serialised GL
//! work. Nothing here is timed: the test compares what was printed.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// One draw that keeps llvmpipe busy for seconds (a large window, a long loop per fragment).
const SLOW_DRAW: &str = "\
[require]
GLSL >= 1.10
SIZE 2048 2048

[vertex shader passthrough]

[fragment shader]
uniform int n;
void main()
{
\tfloat s = 0.0;
\tfor (int i = 0; i < n; i++)
\t\ts += sin(gl_FragCoord.x * 0.001 + float(i));
\tgl_FragColor = vec4(0.0, 1.0, 0.0, 1.0) + vec4(s * 1e-9);
}

[test]
uniform int n 1000
draw rect -1 -1 2 2
probe rgba 10 5 0.0 1.0 0.0 1.0
";

/// Busy loops on every CPU until dropped.
struct BusyCpus {
    stop: Arc<AtomicBool>,
    threads: Vec<std::thread::JoinHandle<()>>,
}

impl BusyCpus {
    fn start() -> BusyCpus {
        let stop = Arc::new(AtomicBool::new(false));
        let cpus = std::thread::available_parallelism().map_or(2, |n| n.get());
        let threads = (0..cpus)
            .map(|_| {
                let stop = stop.clone();
                std::thread::spawn(move || {
                    let mut x: u64 = 1;
                    while !stop.load(Ordering::Relaxed) {
                        x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
                    }
                })
            })
            .collect();
        BusyCpus { stop, threads }
    }
}

impl Drop for BusyCpus {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

fn run_batch(files: &[PathBuf]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_glsl-run"))
        .current_dir(root())
        .args(["test", "--jobs", "2", "--backend", "gl"])
        .args(files)
        .output()
        .expect("run glsl-run")
}

/// The result lines (`PASS file`, `FAIL file: reason`, `SKIP file: reason`) and the summary.
fn verdicts(o: &Output) -> Vec<String> {
    text(&o.stdout)
        .lines()
        .filter(|l| l.starts_with("PASS ") || l.starts_with("FAIL ") || l.starts_with("SKIP ") || l.contains(" passed, "))
        .map(String::from)
        .collect()
}

#[test]
fn a_batch_on_gl_gives_the_same_verdicts_with_every_cpu_busy() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let slow = dir.path().join("slow-draw.shader_test");
    std::fs::write(&slow, SLOW_DRAW).expect("write the slow draw");
    // The slow draw first, so that the other worker runs the project's files while it draws.
    let files = [slow, root().join("tests/shader_tests")];

    let idle = run_batch(&files);
    let loaded = {
        let _busy = BusyCpus::start();
        run_batch(&files)
    };

    for (what, o) in [("idle", &idle), ("loaded", &loaded)] {
        let (out, err) = (text(&o.stdout), text(&o.stderr));
        assert!(matches!(o.status.code(), Some(0 | 1)), "{what} run: exit {:?}\n{err}", o.status.code());
        assert!(!out.contains("internal error") && !err.contains("panicked"), "{what} run:\n{out}\n{err}");
        assert!(out.lines().any(|l| l.starts_with("PASS ") && l.ends_with("slow-draw.shader_test")), "{what} run: the slow draw did not pass\n{out}");
    }
    assert_eq!(verdicts(&idle), verdicts(&loaded), "the loaded run's verdicts differ from the idle run's");
    assert_eq!(idle.status.code(), loaded.status.code());
}
