//! What grading gives: a status per item (scene or `.shader_test`) and per submission, credit
//! from 0 to 1 turned into points, and the rule that turns a picture's difference into credit.

use crate::lab::{Lab, Thresholds};

/// A verdict. `pass`/`partial`/`fail` are for graded work; the others say why a submission
/// (or one item of it) could not be graded, each for one cause.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Full credit.
    Pass,
    /// Some credit: the picture is close to the reference, or some probes passed.
    Partial,
    /// No credit: the picture is far from the reference, holds NaN or ∞, or no probe passed.
    Fail,
    /// A shader does not compile (diagnostics at the student's line:column).
    CompileError,
    /// It compiles but does not draw on a scene (a wgpu or driver error).
    RenderError,
    /// A file the lab needs is not in the submission (or more than one file could be it).
    MissingFiles,
    /// A file (or the submission) is a symbolic link: never followed.
    RefusedSymlink,
    /// A folder where the lab needs a file.
    RefusedFolder,
    /// A named pipe.
    RefusedFifo,
    /// A socket.
    RefusedSocket,
    /// A block or character device.
    RefusedDevice,
    /// The submission is a file that is not a `.zip`.
    RefusedFile,
    /// A file or `.zip` over its size limit.
    RefusedTooLarge,
    /// A `.zip` that is unreadable, encrypted, or has an entry with an unsafe path.
    RefusedZip,
    /// The submission could not be read (permissions, I/O).
    Unreadable,
    /// The worker ran past the wall-clock limit (an endless loop?).
    Timeout,
    /// The worker ran past its memory limit.
    OutOfMemory,
    /// The worker ended without a result (a driver crash).
    Crash,
}

impl Status {
    pub const ALL: [Status; 18] = [
        Status::Pass,
        Status::Partial,
        Status::Fail,
        Status::CompileError,
        Status::RenderError,
        Status::MissingFiles,
        Status::RefusedSymlink,
        Status::RefusedFolder,
        Status::RefusedFifo,
        Status::RefusedSocket,
        Status::RefusedDevice,
        Status::RefusedFile,
        Status::RefusedTooLarge,
        Status::RefusedZip,
        Status::Unreadable,
        Status::Timeout,
        Status::OutOfMemory,
        Status::Crash,
    ];

    /// The word in reports (`compile-error`).
    pub fn word(self) -> &'static str {
        match self {
            Status::Pass => "pass",
            Status::Partial => "partial",
            Status::Fail => "fail",
            Status::CompileError => "compile-error",
            Status::RenderError => "render-error",
            Status::MissingFiles => "missing-files",
            Status::RefusedSymlink => "refused-symlink",
            Status::RefusedFolder => "refused-folder",
            Status::RefusedFifo => "refused-fifo",
            Status::RefusedSocket => "refused-socket",
            Status::RefusedDevice => "refused-device",
            Status::RefusedFile => "refused-file",
            Status::RefusedTooLarge => "refused-too-large",
            Status::RefusedZip => "refused-zip",
            Status::Unreadable => "unreadable",
            Status::Timeout => "timeout",
            Status::OutOfMemory => "out-of-memory",
            Status::Crash => "crash",
        }
    }

    /// Whether it is a verdict on graded work (as opposed to work that could not be graded).
    pub fn is_graded(self) -> bool {
        matches!(self, Status::Pass | Status::Partial | Status::Fail)
    }

    /// The status for a credit from 0 to 1.
    pub fn for_credit(credit: f64) -> Status {
        if credit >= 1.0 {
            Status::Pass
        } else if credit > 0.0 {
            Status::Partial
        } else {
            Status::Fail
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.word())
    }
}

/// 1 at or below `full`, 0 at or above `zero`, linear between (a step when they are equal).
fn ramp(value: f64, full: f64, zero: f64) -> f64 {
    if value <= full {
        1.0
    } else if value >= zero {
        0.0
    } else {
        (zero - value) / (zero - full)
    }
}

/// A picture's credit: the lower of the mean-difference and neighbourhood-difference credits;
/// none when a pixel wrote a NaN or an infinity.
pub fn picture_credit(t: &Thresholds, mean: f64, max_neighbourhood: u8, nonfinite_pixels: usize) -> f64 {
    if nonfinite_pixels > 0 || !mean.is_finite() {
        return 0.0;
    }
    let a = ramp(mean, t.mean, t.zero_mean);
    let b = ramp(f64::from(max_neighbourhood), f64::from(t.max_neighbourhood), f64::from(t.zero_max_neighbourhood));
    a.min(b)
}

/// What an item is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ItemKind {
    Scene,
    ShaderTest,
}

/// How one item (a scene or a `.shader_test`) of one submission went.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct ItemResult {
    /// The scene's name, or the `.shader_test` file's.
    pub name: String,
    pub kind: ItemKind,
    pub status: Status,
    /// 0 to 1.
    pub credit: f64,
    pub points: f64,
    pub max_points: f64,
    pub mean: Option<f64>,
    pub max_neighbourhood: Option<u8>,
    pub nonfinite_pixels: Option<usize>,
    /// (probes passed, probes in the file), for a `.shader_test`.
    pub probes: Option<(usize, usize)>,
    pub message: String,
    /// The submission's picture, the difference heat map and the NaN/∞ mask, relative to the
    /// report folder.
    pub image: Option<String>,
    pub diff: Option<String>,
    pub mask: Option<String>,
    /// The region of the largest difference: x, y, width, height in pixels from the top-left.
    pub error_box: Option<[u32; 4]>,
}

/// One submission, graded.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct SubmissionResult {
    /// Unique in a run (`s0003`): names its pictures and its feedback page.
    pub id: String,
    /// The student's name as shown (see `submission::display_name`).
    pub student: String,
    /// `pass`/`partial`/`fail` from the items when graded, else why it could not be.
    pub status: Status,
    pub points: f64,
    pub max_points: f64,
    /// `points / max_points`, 0 to 1.
    pub score: f64,
    pub items: Vec<ItemResult>,
    /// Files found under another name or in a folder (`blinn-phong.frag ← Lab3/Blinn-Phong.frag`).
    pub matched: Vec<String>,
    /// Compiler diagnostics with source lines (the first few, then a count).
    pub diagnostics: Option<String>,
    /// The site where a NaN or an infinity started in the most pixels, when one did where its
    /// value reaches an output (`blinn-phong.frag:31:22: pow(NdotH, Shininess) — 812 pixels, ...`).
    #[serde(default)]
    pub nonfinite_site: Option<String>,
    /// Where a NaN or an infinity may come from, when a picture held one
    /// (`blinn-phong.frag:31:22: pow — pow(x, y) is undefined for x < 0, ...`).
    pub suspects: Vec<String>,
    /// Seconds per step inside the worker.
    pub timings: Vec<(String, f64)>,
    /// The worker's peak resident memory.
    pub peak_memory_mib: Option<f64>,
}

impl SubmissionResult {
    /// A submission that could not be graded: every item gets `status` and no credit.
    pub fn whole(lab: &Lab, id: &str, student: &str, status: Status, message: &str, diagnostics: Option<String>) -> SubmissionResult {
        let scenes = lab.scenes.iter().map(|s| (s.name.clone(), ItemKind::Scene, s.points));
        let tests = lab.shader_tests.iter().map(|t| (t.name.clone(), ItemKind::ShaderTest, t.points));
        let items = scenes
            .chain(tests)
            .map(|(name, kind, max_points)| ItemResult {
                name,
                kind,
                status,
                credit: 0.0,
                points: 0.0,
                max_points,
                mean: None,
                max_neighbourhood: None,
                nonfinite_pixels: None,
                probes: None,
                message: message.into(),
                image: None,
                diff: None,
                mask: None,
                error_box: None,
            })
            .collect();
        SubmissionResult {
            id: id.into(),
            student: student.into(),
            status,
            points: 0.0,
            max_points: lab.max_points(),
            score: 0.0,
            items,
            matched: Vec::new(),
            diagnostics,
            nonfinite_site: None,
            suspects: Vec::new(),
            timings: Vec::new(),
            peak_memory_mib: None,
        }
    }

    /// Points, score and status from the items (for graded work).
    pub(crate) fn total(&mut self) {
        self.points = self.items.iter().map(|i| i.points).sum();
        self.max_points = self.items.iter().map(|i| i.max_points).sum();
        self.score = if self.max_points > 0.0 { self.points / self.max_points } else { 0.0 };
        // An item the worker's memory limit stopped was not graded: the TA must see that first.
        self.status = if self.items.iter().any(|i| i.status == Status::OutOfMemory) {
            Status::OutOfMemory
        } else if self.items.iter().all(|i| i.status == Status::Pass) {
            Status::Pass
        } else if self.points > 0.0 {
            Status::Partial
        } else {
            // No credit: the first item's cause (a render error stays one).
            self.items.iter().map(|i| i.status).find(|s| !s.is_graded()).unwrap_or(Status::Fail)
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn credit_falls_linearly_between_the_thresholds() {
        let t = Thresholds { mean: 1.0, max_neighbourhood: 16, zero_mean: 9.0, zero_max_neighbourhood: 144 };
        assert_eq!(picture_credit(&t, 0.5, 10, 0), 1.0);
        assert_eq!(picture_credit(&t, 1.0, 16, 0), 1.0);
        assert!((picture_credit(&t, 5.0, 16, 0) - 0.5).abs() < 1e-12);
        assert!((picture_credit(&t, 1.0, 80, 0) - 0.5).abs() < 1e-12);
        // The lower of the two.
        assert!((picture_credit(&t, 7.0, 80, 0) - 0.25).abs() < 1e-12);
        assert_eq!(picture_credit(&t, 9.0, 10, 0), 0.0);
        assert_eq!(picture_credit(&t, 0.0, 0, 3), 0.0);
        assert_eq!(picture_credit(&t, f64::NAN, 0, 0), 0.0);
        // Equal thresholds: all or nothing.
        let step = Thresholds { mean: 1.0, max_neighbourhood: 16, zero_mean: 1.0, zero_max_neighbourhood: 16 };
        assert_eq!(picture_credit(&step, 1.0, 16, 0), 1.0);
        assert_eq!(picture_credit(&step, 1.01, 16, 0), 0.0);
        assert_eq!(Status::for_credit(0.5), Status::Partial);
        assert_eq!(Status::for_credit(0.0), Status::Fail);
        for s in Status::ALL {
            assert_eq!(serde_json::to_value(s).ok().and_then(|v| v.as_str().map(str::to_string)).as_deref(), Some(s.word()));
        }
    }
}
