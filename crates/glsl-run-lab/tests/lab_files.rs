//! `LAB.toml` as a careless or hostile teacher might write it: every path stays inside the lab
//! folder, every `.shader_test` has probes, every number is finite and in range; each broken lab
//! is refused with the key or file named.

use glsl_run_lab::Lab;
use std::path::{Path, PathBuf};

fn sample() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../labs/blinn-phong")
}

/// A copy of the sample lab (without submissions) in a temporary folder.
fn copy_lab(dir: &Path) -> PathBuf {
    let lab = dir.join("lab");
    for sub in ["reference", "scenes", "tests"] {
        std::fs::create_dir_all(lab.join(sub)).expect("mkdir");
        for e in std::fs::read_dir(sample().join(sub)).expect("ls").flatten() {
            std::fs::copy(e.path(), lab.join(sub).join(e.file_name())).expect("copy");
        }
    }
    std::fs::copy(sample().join("lab.toml"), lab.join("lab.toml")).expect("copy");
    lab
}

fn edited(lab: &Path, from: &str, to: &str) {
    let p = lab.join("lab.toml");
    let text = std::fs::read_to_string(&p).expect("read");
    assert!(text.contains(from), "lab.toml has no `{from}`");
    std::fs::write(&p, text.replacen(from, to, 1)).expect("write");
}

#[test]
fn the_sample_lab_loads() {
    let lab = Lab::load(&sample().join("lab.toml")).expect("the sample lab");
    assert_eq!(lab.scenes.len(), 3);
    assert_eq!(lab.max_points(), 5.0);
    assert_eq!(lab.shader_tests[0].probes, 2);
}

#[test]
fn broken_labs_are_refused_with_the_reason() {
    let cases: &[(&str, &str, &str, &str)] = &[
        ("absolute test path", "shader_tests = [\"tests/head-on.shader_test\"]", "shader_tests = [\"/etc/shadow\"]", "outside the lab folder"),
        ("test path climbing out", "shader_tests = [\"tests/head-on.shader_test\"]", "shader_tests = [\"../../../Cargo.toml\"]", "outside the lab folder"),
        ("test without probes", "shader_tests = [\"tests/head-on.shader_test\"]", "shader_tests = [\"tests/no-probes.shader_test\"]", "no `probe` command"),
        ("test of garbage", "shader_tests = [\"tests/head-on.shader_test\"]", "shader_tests = [\"tests/garbage.shader_test\"]", "no `probe` command"),
        ("scene outside", "file = \"scenes/front-light.toml\"", "file = \"/etc/passwd\"", "outside the lab folder"),
        ("reference outside", "reference = \"reference/blinn-phong\"", "reference = \"../../../tmp/blinn-phong\"", "outside the lab folder"),
        ("infinite points", "points = 2.0", "points = inf", "points must be a number from 0 to 1000"),
        ("negative points", "points = 2.0", "points = -1.0", "points must be a number from 0 to 1000"),
        ("weight, the old name, of nan", "points = 2.0", "weight = nan", "points must be a number from 0 to 1000"),
        ("mean of nan", "mean = 1.0", "mean = nan", "`mean` must be a number from 0 to 255"),
        ("mean of inf", "mean = 1.0", "mean = inf", "`mean` must be a number from 0 to 255"),
        ("zero credit before full credit", "zero_mean = 10.0", "zero_mean = 0.5", "`zero_mean` must be a number from `mean`"),
        ("zero window", "size = [256, 256]", "size = [0, 256]", "`lab.size` must be 1 to 4096"),
        ("huge window", "size = [256, 256]", "size = [100000, 256]", "`lab.size` must be 1 to 4096"),
        (
            "a folder in a file name",
            "files = [\"blinn-phong.vert\", \"blinn-phong.frag\"]",
            "files = [\"x/blinn-phong.vert\", \"blinn-phong.frag\"]",
            "plain file name",
        ),
        ("no vertex shader", "files = [\"blinn-phong.vert\", \"blinn-phong.frag\"]", "files = [\"a.frag\", \"blinn-phong.frag\"]", "exactly one vertex shader"),
        ("an unknown key", "[lab]", "[lab]\nsecret = 1", "unknown field `secret`"),
    ];
    for (what, from, to, want) in cases {
        let d = tempfile::tempdir().expect("tempdir");
        let lab = copy_lab(d.path());
        std::fs::write(lab.join("tests/no-probes.shader_test"), "[require]\nGLSL >= 1.30\n[test]\nclear\n").expect("write");
        std::fs::write(lab.join("tests/garbage.shader_test"), "\u{0}\u{1}binary\nprobe\n").expect("write");
        edited(&lab, from, to);
        match Lab::load(&lab.join("lab.toml")) {
            Ok(_) => panic!("{what}: the lab loaded"),
            Err(e) => assert!(e.to_string().contains(want), "{what}: {e}"),
        }
    }
}

#[test]
fn a_symbolic_link_out_of_the_lab_is_refused() {
    let d = tempfile::tempdir().expect("tempdir");
    let lab = copy_lab(d.path());
    std::fs::write(d.path().join("outside.shader_test"), std::fs::read_to_string(lab.join("tests/head-on.shader_test")).expect("read")).expect("write");
    std::os::unix::fs::symlink(d.path().join("outside.shader_test"), lab.join("tests/linked.shader_test")).expect("symlink");
    edited(&lab, "shader_tests = [\"tests/head-on.shader_test\"]", "shader_tests = [\"tests/linked.shader_test\"]");
    let e = Lab::load(&lab.join("lab.toml")).expect_err("a link out of the lab");
    assert!(e.to_string().contains("leads outside the lab folder"), "{e}");
    // A scene that reads a texture outside the lab.
    let d = tempfile::tempdir().expect("tempdir");
    let lab = copy_lab(d.path());
    let scene = lab.join("scenes/front-light.toml");
    let text = std::fs::read_to_string(&scene).expect("scene");
    std::fs::write(&scene, format!("{text}\n[[texture]]\nunit = 0\nkind = \"png\"\npath = \"../../../../etc/passwd\"\n")).expect("write");
    let e = Lab::load(&lab.join("lab.toml")).expect_err("a texture outside the lab");
    assert!(e.to_string().contains("outside the lab folder"), "{e}");
}

#[test]
fn tests_may_carry_points() {
    let d = tempfile::tempdir().expect("tempdir");
    let lab = copy_lab(d.path());
    edited(&lab, "shader_tests = [\"tests/head-on.shader_test\"]", "shader_tests = [{ file = \"tests/head-on.shader_test\", points = 3 }]");
    let l = Lab::load(&lab.join("lab.toml")).expect("lab");
    assert_eq!(l.shader_tests[0].points, 3.0);
    assert_eq!(l.max_points(), 7.0);
}

#[test]
fn a_course_conventions_file_serves_every_scene() {
    let d = tempfile::tempdir().expect("tempdir");
    let lab = copy_lab(d.path());
    let names = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/programs/conventions/attributes-avertexposition.names.toml");
    std::fs::copy(names, lab.join("course.toml")).expect("copy");
    edited(&lab, "size = [256, 256]", "size = [256, 256]\nconventions = \"course.toml\"");
    let l = Lab::load(&lab.join("lab.toml")).expect("lab");
    for s in &l.scenes {
        assert!(s.scene.conventions_loaded.iter().any(|f| f.name == "webgl-lessons"), "{}", s.name);
    }
    // Confined to the lab like every other path, and read at load time.
    edited(&lab, "conventions = \"course.toml\"", "conventions = \"../../../etc/passwd\"");
    let e = Lab::load(&lab.join("lab.toml")).expect_err("outside");
    assert!(e.to_string().contains("outside the lab folder"), "{e}");
    edited(&lab, "conventions = \"../../../etc/passwd\"", "conventions = \"scenes/front-light.toml\"");
    let e = Lab::load(&lab.join("lab.toml")).expect_err("not a conventions file");
    assert!(e.to_string().contains("lab.conventions"), "{e}");
}
