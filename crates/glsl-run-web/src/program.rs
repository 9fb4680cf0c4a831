//! A program from the page's two editors, translated by `glsl-run-front`, and the answer in the
//! form the page shows (JSON): WGSL per stage, the reflection, and every diagnostic with the
//! editor (file name), line and column it belongs to.

use glsl_run_front::{Failed, SourceFile, Stage, Translation, render_json, render_text, translate};
use serde::Serialize;

/// The two editors' contents, each with the file name diagnostics call it by.
#[derive(Clone, Debug)]
pub struct ProgramText {
    pub vertex_name: String,
    pub vertex: String,
    pub fragment_name: String,
    pub fragment: String,
}

impl ProgramText {
    pub fn files(&self) -> Vec<SourceFile> {
        vec![SourceFile::new(self.vertex_name.clone(), self.vertex.clone()), SourceFile::new(self.fragment_name.clone(), self.fragment.clone())]
    }
}

/// What the page shows of a translation.
#[derive(Clone, Debug, Serialize)]
pub struct TranslateReport {
    pub ok: bool,
    /// `render_json`'s diagnostics: severity, message, file, line, column, labels, notes.
    pub diagnostics: serde_json::Value,
    /// The same diagnostics as the CLI prints them.
    pub text: String,
    pub vertex_wgsl: Option<String>,
    pub fragment_wgsl: Option<String>,
    pub reflection: Option<serde_json::Value>,
}

/// Translates the program; the translation (when there is one) and the report the page shows.
pub fn translate_program(program: &ProgramText) -> (Option<Translation>, TranslateReport) {
    let files = program.files();
    match translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]) {
        Ok(t) => {
            let wgsl = |stage: Stage| t.stages.iter().find(|s| s.stage == stage).map(|s| s.wgsl.clone());
            let report = TranslateReport {
                ok: true,
                diagnostics: render_json(&t.warnings, &files),
                text: render_text(&t.warnings, &files),
                vertex_wgsl: wgsl(Stage::Vertex),
                fragment_wgsl: wgsl(Stage::Fragment),
                reflection: serde_json::to_value(&t.reflection).ok(),
            };
            (Some(t), report)
        }
        Err(Failed { diagnostics, .. }) => {
            let report = TranslateReport {
                ok: false,
                diagnostics: render_json(&diagnostics, &files),
                text: render_text(&diagnostics, &files),
                vertex_wgsl: None,
                fragment_wgsl: None,
                reflection: None,
            };
            (None, report)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn program(fragment: &str) -> ProgramText {
        ProgramText {
            vertex_name: "t.vert".into(),
            vertex: "#version 330 core\nin vec4 VertexPosition;\nvoid main() { gl_Position = VertexPosition; }\n".into(),
            fragment_name: "t.frag".into(),
            fragment: fragment.into(),
        }
    }

    #[test]
    fn a_good_program_gives_wgsl_for_both_stages_and_its_reflection() {
        let (t, r) = translate_program(&program("#version 330 core\nuniform vec4 Color;\nout vec4 FragColor;\nvoid main() { FragColor = Color; }\n"));
        assert!(t.is_some() && r.ok);
        assert!(r.vertex_wgsl.as_deref().is_some_and(|w| w.contains("@vertex")));
        assert!(r.fragment_wgsl.as_deref().is_some_and(|w| w.contains("@fragment")));
        assert!(r.reflection.as_ref().is_some_and(|j| j.to_string().contains("\"Color\"")));
    }

    #[test]
    fn an_error_is_reported_at_its_file_line_and_column() {
        let (t, r) = translate_program(&program("#version 330 core\nout vec4 FragColor;\nvoid main() {\n    FragColor = vec4(1.0) + oops;\n}\n"));
        assert!(t.is_none() && !r.ok);
        let first = &r.diagnostics[0];
        assert_eq!(first["file"], "t.frag");
        assert_eq!(first["line"], 4);
        assert_eq!(first["column"], 29);
        assert_eq!(first["severity"], "error");
        assert!(r.text.contains("t.frag:4:29"), "{}", r.text);
    }
}
