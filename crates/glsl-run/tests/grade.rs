//! `glsl-run grade` and `glsl-run lab check` as a teaching assistant meets them on uploads:
//! the sample lab's submissions (honest, wrong and hostile) with their verdicts, refusals of
//! links, pipes, huge files and unsafe archives, the report folder replaced as a whole under a
//! lock, verified reference pictures, partial credit, the CSV, Gradescope's format, feedback
//! pages, and the limits on arguments.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A folder for Mesa's runtime files (it complains when XDG_RUNTIME_DIR is unset).
fn xdg() -> PathBuf {
    let d = root().join("target").join("xdg");
    let _ = std::fs::create_dir_all(&d);
    d
}

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_glsl-run"));
    c.current_dir(root()).env("XDG_RUNTIME_DIR", xdg());
    c
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run glsl-run")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

fn json(p: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Each submission's status and points, by student.
fn verdicts(results: &serde_json::Value) -> Vec<(String, String, f64)> {
    results["submissions"]
        .as_array()
        .expect("submissions")
        .iter()
        .map(|s| (s["student"].as_str().unwrap_or("").to_string(), s["status"].as_str().unwrap_or("").to_string(), s["points"].as_f64().unwrap_or(-1.0)))
        .collect()
}

fn verdict_of<'a>(v: &'a [(String, String, f64)], student: &str) -> &'a (String, String, f64) {
    v.iter().find(|x| x.0 == student).unwrap_or_else(|| panic!("no {student} in {v:?}"))
}

const SECRET: &str = "GLSL_RUN_GRADER_SECRET_7c1e";

#[test]
fn the_sample_lab_gives_each_submission_its_verdict() {
    let d = tempfile::tempdir().expect("tempdir");
    let report = d.path().join("report");
    // The limit is generous: the other tests load the two cores meanwhile, and only the endless
    // loop should reach it. The grader's environment holds a secret that must not leak.
    let o = bin()
        .args(["grade", "labs/blinn-phong/lab.toml", "labs/blinn-phong/submissions", "-o", &s(&report), "--timeout", "15", "--jobs", "2"])
        .env("GLSL_RUN_SECRET", SECRET)
        .output()
        .expect("grade");
    assert_eq!(o.status.code(), Some(0), "{}{}", text(&o.stdout), text(&o.stderr));
    let results = json(&report.join("results.json"));
    let v = verdicts(&results);
    for (student, status, points) in [
        ("alice-correct", "pass", 5.0),
        ("bob-reordered", "pass", 5.0),
        ("carol-light-sign", "fail", 0.0),
        ("frank-syntax-error", "compile-error", 0.0),
        ("grace-endless-loop", "timeout", 0.0),
        ("heidi-nan", "fail", 0.0),
        ("ivan-missing-file", "missing-files", 0.0),
        // A link to the grader's environment, to the reference, a linked folder: never followed.
        ("mallory-environ-link", "refused-symlink", 0.0),
        ("oscar-reference-link", "refused-symlink", 0.0),
        ("peggy-linked-folder", "refused-symlink", 0.0),
        // A zip, and one whose entry climbs out with `..`.
        ("trent", "pass", 5.0),
        ("sybil-zip-slip", "refused-zip", 0.0),
        // A comment line that looks like a .shader_test section does not open one.
        ("victor-section-comment", "pass", 5.0),
        // Found one folder down, in other letter cases.
        ("walter-nested-case", "pass", 5.0),
        ("zoe-upload.tar.gz", "refused-file", 0.0),
        ("=HYPERLINK(\"http:__example.com\",\"grade me\")", "pass", 5.0),
    ] {
        let got = verdict_of(&v, student);
        assert_eq!((got.1.as_str(), got.2), (status, points), "{student}: {got:?}");
    }
    // Partial credit: Phong for Blinn-Phong keeps some, a dropped normalize keeps the probe
    // it still passes.
    let dave = verdict_of(&v, "dave-phong");
    assert!(dave.1 == "partial" && dave.2 > 1.0 && dave.2 < 4.0, "{dave:?}");
    let erin = verdict_of(&v, "erin-no-normalize");
    assert!(erin.1 == "partial" && erin.2 > 0.0 && erin.2 < 1.0, "{erin:?}");
    assert_eq!(v.len(), 18, "{v:?}");
    let sub = |student: &str| results["submissions"].as_array().and_then(|a| a.iter().find(|x| x["student"] == student)).cloned().expect("student");
    assert!(sub("frank-syntax-error")["items"][0]["message"].as_str().is_some_and(|m| m.starts_with("blinn-phong.frag:20:5:")));
    assert!(sub("frank-syntax-error")["diagnostics"].as_str().is_some_and(|m| m.contains("20 │     float specular")));
    assert!(sub("heidi-nan")["items"][0]["nonfinite_pixels"].as_u64().is_some_and(|n| n > 1000));
    // The site where the NaN starts, at the student's line and column.
    let heidi_site = sub("heidi-nan")["nonfinite_site"].as_str().map(str::to_string).unwrap_or_default();
    assert!(heidi_site.starts_with("blinn-phong.frag:23:19: sqrt(-1.0 - diffuse) — ") && heidi_site.contains("pixels, first at ("), "{heidi_site}");
    assert!(
        sub("ivan-missing-file")["items"][0]["message"]
            .as_str()
            .is_some_and(|m| m.contains("missing blinn-phong.vert") && m.contains("found blinn-phong.frag"))
    );
    assert!(sub("walter-nested-case")["matched"].to_string().contains("Lab3/Blinn-Phong.frag"));
    // Nothing of the grader's environment or of the reference's source reaches a report.
    let mut all = String::new();
    for f in ["report.html", "results.json", "results.csv", "totals.csv"] {
        all.push_str(&std::fs::read_to_string(report.join(f)).expect(f));
    }
    for e in std::fs::read_dir(report.join("feedback")).expect("feedback").flatten() {
        all.push_str(&std::fs::read_to_string(e.path()).expect("page"));
    }
    assert!(!all.contains(SECRET), "the grader's environment reached a report");
    assert!(!all.contains("XDG_RUNTIME_DIR="), "the grader's environment reached a report");
    // CSV: one row per student and item, formula names neutralised, a totals file per student.
    let mut rows = csv::Reader::from_path(report.join("results.csv")).expect("results.csv");
    let rows: Vec<csv::StringRecord> = rows.records().map(|r| r.expect("row")).collect();
    assert_eq!(rows.len(), 18 * 4);
    assert!(rows.iter().any(|r| &r[1] == "'=HYPERLINK(\"http:__example.com\",\"grade me\")"), "formula not neutralised");
    assert!(rows.iter().all(|r| !r[1].starts_with(['=', '+', '-', '@'])));
    let dave_rows: Vec<&csv::StringRecord> = rows.iter().filter(|r| &r[1] == "dave-phong").collect();
    let item_points: f64 = dave_rows.iter().map(|r| r[6].parse::<f64>().expect("points")).sum();
    assert!((item_points - dave.2).abs() < 0.01, "item points {item_points} vs total {}", dave.2);
    let totals = std::fs::read_to_string(report.join("totals.csv")).expect("totals.csv");
    assert_eq!(totals.lines().count(), 19, "{totals}");
    // The HTML shows only pictures that exist.
    let html = std::fs::read_to_string(report.join("report.html")).expect("report.html");
    // (The template engine writes `/` in attributes as `&#x2f;`.)
    for src in html.split("src=\"").skip(1).filter_map(|s| s.split('"').next()).filter(|s| !s.starts_with("data:")) {
        let src = src.replace("&#x2f;", "/");
        assert!(report.join(&src).is_file(), "report.html shows {src}, which is missing");
    }
    // Feedback pages: one per student, only their own data, pictures inside.
    let id = |student: &str| sub(student)["id"].as_str().expect("id").to_string();
    let page =
        |student: &str| std::fs::read_to_string(report.join("feedback").join(format!("{}.html", id(student)))).expect("feedback page").replace("&#x2f;", "/");
    let dave_page = page("dave-phong");
    assert!(dave_page.contains("dave-phong") && !dave_page.contains("alice-correct") && !dave_page.contains("carol-light-sign"));
    assert!(dave_page.contains("data:image/png;base64,") && dave_page.contains("class=\"box\""));
    let heidi_page = page("heidi-nan");
    assert!(
        heidi_page.contains("Where the NaN or infinity starts") && heidi_page.contains("sqrt(-1.0 - diffuse)") && heidi_page.contains("NaN (red)"),
        "{heidi_page}"
    );
    // The page as a person sees it: headless Chromium's screenshot shows the pictures.
    let shot = d.path().join("report-screenshot.png");
    let c = Command::new("chromium")
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--no-first-run", "--window-size=1200,2000"])
        .arg(format!("--screenshot={}", shot.display()))
        .arg(format!("file://{}", std::fs::canonicalize(report.join("report.html")).expect("path").display()))
        .output()
        .expect("headless Chromium (apt-get install chromium) renders the report");
    assert!(shot.is_file(), "no screenshot: {}", text(&c.stderr));
    let img = glsl_run_image::Image::read_png(&shot).expect("screenshot");
    // The first student's front-light sphere (reference and submission): lit red-orange pixels.
    let sphere = img.data.chunks_exact(4).filter(|p| p[0] > 150 && p[1] > 40 && p[1] < 130 && p[2] < 110).count();
    assert!(sphere > 20_000, "the screenshot shows {sphere} sphere pixels: the pictures do not show");
    // The terminal summary: one line per student, names as shown.
    let out = text(&o.stdout);
    assert!(out.contains("walter-nested-case") && out.contains("18 submissions"), "{out}");
}

/// A copy of the sample lab with one scene at 64×64 and its test, in `dir`.
fn small_lab(dir: &Path, scenes: &[&str]) -> PathBuf {
    let lab = dir.join("lab");
    for sub in ["reference", "scenes", "tests"] {
        std::fs::create_dir_all(lab.join(sub)).expect("mkdir");
        for e in std::fs::read_dir(root().join("labs/blinn-phong").join(sub)).expect("ls").flatten() {
            std::fs::copy(e.path(), lab.join(sub).join(e.file_name())).expect("copy");
        }
    }
    let mut toml = String::from(
        "[lab]\nname = \"small\"\nreference = \"reference/blinn-phong\"\nfiles = [\"blinn-phong.vert\", \"blinn-phong.frag\"]\nsize = [64, 64]\nshader_tests = [\"tests/head-on.shader_test\"]\n\n",
    );
    for sc in scenes {
        toml.push_str(&format!("[[scene]]\nfile = \"scenes/{sc}.toml\"\n\n"));
    }
    std::fs::write(lab.join("lab.toml"), toml).expect("lab.toml");
    lab.join("lab.toml")
}

/// A submission folder holding the sample's correct program.
fn correct(at: &Path) {
    std::fs::create_dir_all(at).expect("mkdir");
    for f in ["blinn-phong.vert", "blinn-phong.frag"] {
        std::fs::copy(root().join("labs/blinn-phong/submissions/alice-correct").join(f), at.join(f)).expect("copy");
    }
}

#[test]
fn hostile_uploads_each_get_their_own_status() {
    use std::os::unix::ffi::OsStrExt;
    let d = tempfile::tempdir().expect("tempdir");
    let lab = small_lab(d.path(), &["front-light"]);
    let subs = d.path().join("subs");
    correct(&subs.join("ann"));
    // A named pipe where the fragment shader should be: refused at once, never opened to wait.
    correct(&subs.join("fifo"));
    std::fs::remove_file(subs.join("fifo/blinn-phong.frag")).expect("rm");
    assert!(Command::new("mkfifo").arg(subs.join("fifo/blinn-phong.frag")).status().expect("mkfifo").success());
    // A folder where a file should be.
    correct(&subs.join("folder"));
    std::fs::remove_file(subs.join("folder/blinn-phong.frag")).expect("rm");
    std::fs::create_dir(subs.join("folder/blinn-phong.frag")).expect("mkdir");
    // 200 MB of nothing: refused from its size, never read.
    correct(&subs.join("huge"));
    std::fs::File::create(subs.join("huge/blinn-phong.frag")).expect("create").set_len(200 << 20).expect("set_len");
    // Two candidates one folder down.
    for sub in ["a", "b"] {
        correct(&subs.join("twice").join(sub));
    }
    // A local array of 10⁸ floats: a compile error at its line, in milliseconds.
    correct(&subs.join("local-array"));
    let frag = std::fs::read_to_string(subs.join("local-array/blinn-phong.frag")).expect("read");
    std::fs::write(subs.join("local-array/blinn-phong.frag"), frag.replacen("void main() {", "void main() {\n    float a[100000000];\n    a[1] = 0.0;", 1))
        .expect("write");
    // Three hundred stray characters: the first diagnostics and a count.
    correct(&subs.join("noisy"));
    std::fs::write(subs.join("noisy/blinn-phong.frag"), format!("#version 330 core\n{}\nvoid main() {{}}\n", "$ ".repeat(300))).expect("write");
    // A zip whose entry inflates to 20 MB of zeros.
    let bomb = std::fs::File::create(subs.join("bomb.zip")).expect("zip");
    let mut z = zip::ZipWriter::new(bomb);
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    z.start_file("blinn-phong.vert", opts).expect("entry");
    std::io::Write::write_all(&mut z, &std::fs::read(subs.join("ann/blinn-phong.vert")).expect("read")).expect("write");
    z.start_file("blinn-phong.frag", opts).expect("entry");
    std::io::Write::write_all(&mut z, &vec![b' '; 20 << 20]).expect("write");
    z.finish().expect("finish");
    // Names: bytes that are not UTF-8 (two that lossy conversion would merge), an escape
    // sequence for the terminal; a hidden folder and the report folder inside are no students.
    correct(&subs.join(std::ffi::OsStr::from_bytes(b"caf\xe9")));
    correct(&subs.join(std::ffi::OsStr::from_bytes(b"caf\xe8")));
    correct(&subs.join("evil\u{1b}[2Jname"));
    correct(&subs.join(".git"));
    let report = subs.join("report");
    let o = bin().args(["grade", &s(&lab), &s(&subs), "-o", &s(&report), "--timeout", "30", "--jobs", "2"]).output().expect("grade");
    assert_eq!(o.status.code(), Some(0), "{}{}", text(&o.stdout), text(&o.stderr));
    let stdout = text(&o.stdout);
    assert!(!stdout.contains('\u{1b}'), "an escape sequence reached the terminal: {stdout:?}");
    let results = json(&report.join("results.json"));
    let v = verdicts(&results);
    for (student, status) in [
        ("ann", "pass"),
        ("fifo", "refused-fifo"),
        ("folder", "refused-folder"),
        ("huge", "refused-too-large"),
        ("twice", "missing-files"),
        ("local-array", "compile-error"),
        ("noisy", "compile-error"),
        ("bomb", "refused-too-large"),
        ("caf\\xe9", "pass"),
        ("caf\\xe8", "pass"),
        ("evil\\u{1b}[2Jname", "pass"),
    ] {
        assert_eq!(verdict_of(&v, student).1, status, "{student}: {v:?}");
    }
    assert_eq!(v.len(), 11, "hidden folders and the report are not students: {v:?}");
    let sub = |student: &str| results["submissions"].as_array().and_then(|a| a.iter().find(|x| x["student"] == student)).cloned().expect("student");
    assert!(sub("twice")["items"][0]["message"].as_str().is_some_and(|m| m.contains("more than one file")), "{}", sub("twice"));
    let noisy = sub("noisy")["diagnostics"].as_str().unwrap_or("").to_string();
    assert!(noisy.contains("more diagnostics") && noisy.len() < 20_000, "{noisy}");
    let local = sub("local-array");
    assert!(local["items"][0]["message"].as_str().is_some_and(|m| m.contains("too large")), "{local}");
    // Ids are unique, whatever the names.
    let mut ids: Vec<String> = results["submissions"].as_array().expect("list").iter().map(|x| x["id"].as_str().unwrap_or("").to_string()).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), 11);
    // A second run with the report inside the submissions folder: still not a student.
    let o = bin().args(["grade", &s(&lab), &s(&subs), "-o", &s(&report), "--timeout", "30"]).output().expect("grade");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(verdicts(&json(&report.join("results.json"))).len(), 11);
}

#[test]
fn the_report_folder_is_replaced_as_a_whole_under_a_lock() {
    let d = tempfile::tempdir().expect("tempdir");
    let lab = small_lab(d.path(), &["front-light", "side-light"]);
    let subs = d.path().join("subs");
    correct(&subs.join("ann"));
    let report = d.path().join("report");
    let grade = |extra: &[&str]| bin().args(["grade", &s(&lab), &s(&subs), "-o", &s(&report)]).args(extra).output().expect("grade");
    let first = grade(&[]);
    assert_eq!(first.status.code(), Some(0), "{}", text(&first.stderr));
    let before = std::fs::read(report.join("results.json")).expect("results");
    // A second run while the first holds the lock: refused before grading, the report kept.
    let lock = std::fs::File::options().write(true).open(d.path().join(".report.lock")).expect("lock file");
    lock.lock().expect("lock");
    let locked = grade(&[]);
    assert_eq!(locked.status.code(), Some(2), "{}", text(&locked.stderr));
    assert!(text(&locked.stderr).contains("another `glsl-run grade` is writing"), "{}", text(&locked.stderr));
    lock.unlock().expect("unlock");
    assert_eq!(std::fs::read(report.join("results.json")).expect("results"), before);
    // The reference pictures are reused while they match their manifest ...
    let again = grade(&[]);
    assert!(!text(&again.stderr).contains("rendering the reference pictures again"), "{}", text(&again.stderr));
    // ... and rendered again when damaged or swapped, with the same grades.
    let images = report.join("images");
    let full = std::fs::read(images.join("reference-0.png")).expect("png");
    std::fs::write(images.join("reference-0.png"), &full[..full.len() / 2]).expect("truncate");
    let damaged = grade(&[]);
    assert_eq!(damaged.status.code(), Some(0), "{}", text(&damaged.stderr));
    assert!(text(&damaged.stderr).contains("does not match its hash"), "{}", text(&damaged.stderr));
    assert_eq!(verdicts(&json(&report.join("results.json"))), verdicts(&serde_json::from_slice(&before).expect("json")));
    let (a, b) = (images.join("reference-0.png"), images.join("reference-1.png"));
    let (pa, pb) = (std::fs::read(&a).expect("a"), std::fs::read(&b).expect("b"));
    std::fs::write(&a, &pb).expect("swap");
    std::fs::write(&b, &pa).expect("swap");
    let swapped = grade(&[]);
    assert!(text(&swapped.stderr).contains("does not match its hash"), "{}", text(&swapped.stderr));
    assert_eq!(verdict_of(&verdicts(&json(&report.join("results.json"))), "ann").1, "pass");
    // `kill -9` of the grader: its worker dies with it, the previous report stays whole, and
    // the next run clears what the killed one left.
    let endless = subs.join("loop");
    std::fs::create_dir_all(&endless).expect("mkdir");
    for f in ["blinn-phong.vert", "blinn-phong.frag"] {
        std::fs::copy(root().join("labs/blinn-phong/submissions/grace-endless-loop").join(f), endless.join(f)).expect("copy");
    }
    let before = std::fs::read(report.join("results.json")).expect("results");
    let mut child = bin().args(["grade", &s(&lab), &s(&subs), "-o", &s(&report), "--timeout", "60", "--jobs", "2"]).spawn().expect("start");
    let parent = child.id();
    let workers = || -> Vec<u32> {
        std::fs::read_dir("/proc")
            .map(|l| l.flatten().filter_map(|e| e.file_name().to_str()?.parse::<u32>().ok()).collect::<Vec<_>>())
            .unwrap_or_default()
            .into_iter()
            .filter(|pid| {
                std::fs::read(format!("/proc/{pid}/cmdline"))
                    .is_ok_and(|c| String::from_utf8_lossy(&c).contains("grade-worker") && String::from_utf8_lossy(&c).contains(&s(&endless)))
            })
            .collect()
    };
    let start = std::time::Instant::now();
    while workers().is_empty() && start.elapsed().as_secs() < 30 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert!(!workers().is_empty(), "the endless loop's worker never started");
    std::thread::sleep(std::time::Duration::from_millis(500));
    assert!(Command::new("kill").args(["-9", &parent.to_string()]).status().expect("kill").success());
    let _ = child.wait();
    let start = std::time::Instant::now();
    while !workers().is_empty() && start.elapsed().as_secs() < 10 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert!(workers().is_empty(), "the worker outlived the grader that was killed");
    assert_eq!(std::fs::read(report.join("results.json")).expect("results"), before, "the killed run changed the report");
    let leftovers = || std::fs::read_dir(d.path()).expect("ls").flatten().filter(|e| e.file_name().to_string_lossy().starts_with(".report.new-")).count();
    assert_eq!(leftovers(), 1, "the killed run's staging folder");
    std::fs::remove_dir_all(&endless).expect("rm");
    let next = grade(&[]);
    assert_eq!(next.status.code(), Some(0), "{}", text(&next.stderr));
    assert_eq!(leftovers(), 0);
}

#[test]
fn an_unwritable_report_or_bad_arguments_stop_before_grading() {
    let d = tempfile::tempdir().expect("tempdir");
    let lab = small_lab(d.path(), &["front-light"]);
    let subs = d.path().join("subs");
    correct(&subs.join("ann"));
    std::fs::write(d.path().join("a-file"), "not a folder").expect("write");
    let t = std::time::Instant::now();
    let o = run(&["grade", &s(&lab), &s(&subs), "-o", &s(&d.path().join("a-file/report"))]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("cannot write the report"), "{}", text(&o.stderr));
    assert!(t.elapsed().as_secs() < 20);
    let o = run(&["grade", &s(&lab), &s(&subs), "-o", &s(&d.path().join("a-file"))]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    for bad in [
        &["--timeout", "1e20"][..],
        &["--timeout", "inf"],
        &["--timeout", "NaN"],
        &["--timeout", "0"],
        &["--timeout=-1"],
        &["--memory-limit", "1"],
        &["--jobs", "0"],
    ] {
        let o = bin().args(["grade", &s(&lab), &s(&subs), "-o", &s(&d.path().join("r"))]).args(bad).output().expect("grade");
        assert_eq!(o.status.code(), Some(2), "{bad:?}: {}", text(&o.stderr));
        assert!(!text(&o.stderr).contains("panicked"), "{bad:?}: {}", text(&o.stderr));
    }
    let o = run(&["grade", &s(&lab), &s(&subs), "--gradescope", &s(&d.path().join("g.json"))]);
    assert_eq!(o.status.code(), Some(2), "--gradescope needs --single: {}", text(&o.stderr));
    // A broken lab: exit 1, with the key named.
    std::fs::write(&lab, std::fs::read_to_string(&lab).expect("read").replace("size = [64, 64]", "size = [64, 64]\nshader_tests = [\"/etc/shadow\"]"))
        .expect("write");
    let o = run(&["grade", &s(&lab), &s(&subs)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
}

#[test]
fn gradescope_reads_one_submission_graded_alone() {
    let d = tempfile::tempdir().expect("tempdir");
    let lab = small_lab(d.path(), &["front-light", "side-light"]);
    let out = d.path().join("results.json");
    let o = run(&["grade", &s(&lab), "labs/blinn-phong/submissions/alice-correct", "--single", "--gradescope", &s(&out), "-o", &s(&d.path().join("r"))]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let g = json(&out);
    assert_eq!(g["score"], 3.0, "{g}");
    let tests = g["tests"].as_array().expect("tests");
    assert_eq!(tests.len(), 3);
    assert!(
        tests.iter().all(|t| t["max_score"].as_f64() == Some(1.0) && t["score"].as_f64() == Some(1.0) && t["visibility"] == "visible" && t["name"].is_string())
    );
    let o = run(&["grade", &s(&lab), "labs/blinn-phong/submissions/frank-syntax-error", "--single", "--gradescope", &s(&out), "-o", &s(&d.path().join("r"))]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let g = json(&out);
    assert_eq!(g["score"], 0.0);
    assert!(g["output"].as_str().is_some_and(|t| t.contains("20 │     float specular")), "{g}");
    let o = run(&["grade", &s(&lab), "labs/blinn-phong/submissions/trent.zip", "--single", "--gradescope", &s(&out), "-o", &s(&d.path().join("r"))]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(json(&out)["score"], 3.0);
    // The sample autograder script, in a folder laid out as Gradescope's container.
    let ag = d.path().join("autograder");
    std::fs::create_dir_all(ag.join("source")).expect("mkdir");
    for e in std::fs::read_dir(lab.parent().expect("lab folder")).expect("ls").flatten() {
        let to = ag.join("source").join(e.file_name());
        if e.path().is_dir() {
            std::fs::create_dir_all(&to).expect("mkdir");
            for f in std::fs::read_dir(e.path()).expect("ls").flatten() {
                std::fs::copy(f.path(), to.join(f.file_name())).expect("copy");
            }
        } else {
            std::fs::copy(e.path(), &to).expect("copy");
        }
    }
    correct(&ag.join("submission"));
    let o = Command::new(root().join("labs/blinn-phong/gradescope/run_autograder"))
        .env("AUTOGRADER_ROOT", &ag)
        .env("GLSL_RUN", env!("CARGO_BIN_EXE_glsl-run"))
        .env("XDG_RUNTIME_DIR", xdg())
        .output()
        .expect("run_autograder");
    assert!(o.status.success(), "{}{}", text(&o.stdout), text(&o.stderr));
    assert_eq!(json(&ag.join("results/results.json"))["score"], 3.0);
}

#[test]
fn lab_check_tells_which_scenes_catch_which_mistakes() {
    let o = run(&["lab", "check", "labs/blinn-phong/lab.toml", "--format", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let rows = r["rows"].as_array().expect("rows");
    // Some site of each is caught (not every site: a `normalize` of a vector that is already
    // unit changes nothing, and the lab's warnings say which).
    let caught = |m: &str| rows.iter().filter(|x| x["mutation"] == m).any(|x| x["caught_by"].as_array().is_some_and(|c| !c.is_empty()));
    for m in ["abs-for-max", "no-normalize", "phong-for-blinn-phong", "swapped-pow"] {
        assert!(rows.iter().any(|x| x["mutation"] == m), "{m} not tried: {r}");
        assert!(caught(m), "the sample lab does not catch {m}: {r}");
    }
    // A lab lit only from the front cannot tell abs(n·l) from max(n·l, 0): a warning says so.
    let d = tempfile::tempdir().expect("tempdir");
    let lab = small_lab(d.path(), &["front-light"]);
    let o = run(&["lab", "check", &s(&lab)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains("warning: no scene takes credit from `abs(x)` for `max(x, 0.0)`"), "{}{err}", text(&o.stdout));
    assert!(text(&o.stdout).contains("Phong (reflect·view)"), "{}", text(&o.stdout));
}

#[test]
fn a_worker_past_its_memory_limit_is_out_of_memory() {
    // A 4096² lab leaves a worker with 256 MiB too little for its pictures: the worker stops
    // at its limit and the submission says so; the grader goes on.
    let d = tempfile::tempdir().expect("tempdir");
    let lab = small_lab(d.path(), &["front-light"]);
    std::fs::write(&lab, std::fs::read_to_string(&lab).expect("read").replace("size = [64, 64]", "size = [4096, 4096]")).expect("write");
    let subs = d.path().join("subs");
    correct(&subs.join("ann"));
    let o = run(&["grade", &s(&lab), &s(&subs), "-o", &s(&d.path().join("r")), "--memory-limit", "256"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let v = verdicts(&json(&d.path().join("r/results.json")));
    assert_eq!(verdict_of(&v, "ann").1, "out-of-memory", "{v:?}");
}
