//! The page's scene: TOML text from its scene editor (`glsl-run-scene`'s format, parsed by its
//! `Scene::parse`), with the page's settings over it: the orbit the mouse gave the camera and
//! the values of its sliders. Also which sliders a scene offers (`controls`): the light and
//! material values it draws with.
//!
//! A browser page has no files: a scene that names a mesh, a texture or a conventions file is
//! refused here with the reason, before `glsl-run-scene` would try to open it.

use glam::{Quat, Vec3};
use glsl_run_scene::{Scene, SceneError};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// What the scene editor shows for the built-in scene (a lit sphere, one directional light, a
/// checkerboard on unit 0): the CLI's `Scene::default_scene`, which a text with no keys draws.
pub const BUILT_IN_SCENE_TEXT: &str = "# The built-in scene: a lit sphere, one white directional\n\
# light from the upper right front, a checkerboard on texture\n\
# unit 0. Keys change it (README, \"Scenes\"), for example:\n\
#   [mesh]\n\
#   kind = \"torus\"   # uv-sphere cube plane quad torus torus-knot\n\
#   [[light]]\n\
#   kind = \"point\"\n\
#   position = [1.0, 1.5, 2.0]\n";

/// The scene editor's text and the name its errors call it by.
#[derive(Clone, Debug)]
pub struct SceneText<'a> {
    pub name: &'a str,
    pub text: &'a str,
}

/// The page's settings over the scene: the orbit (degrees about the camera's up axis and about
/// its right axis) and slider values by [`Control::path`].
#[derive(Clone, Debug, Default, Deserialize, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    pub orbit: [f32; 2],
    pub values: std::collections::BTreeMap<String, f32>,
}

/// One slider: a number the scene draws with.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Control {
    /// `light.1.color.0`, `material.shininess`, `fog.density`.
    pub path: String,
    /// `light 1 (point) color r`.
    pub label: String,
    pub value: f32,
    pub min: f32,
    pub max: f32,
    pub step: f32,
}

fn invalid(name: &str, message: impl Into<String>) -> SceneError {
    SceneError::Invalid { path: name.to_string(), message: message.into() }
}

/// The scene the page draws: the text parsed as the CLI parses a scene file (a text with no
/// keys is the built-in scene), then `settings` over it.
pub fn scene_from_text(scene: &SceneText<'_>, settings: &Settings) -> Result<Scene, SceneError> {
    let table: toml::Table = toml::from_str(scene.text).map_err(|e| invalid(scene.name, e.to_string().trim_end()))?;
    if table.contains_key("conventions") {
        return Err(invalid(scene.name, "`conventions` names a file, and this page has no files: the built-in conventions apply (README, \"Scenes\")"));
    }
    let mut s = if table.is_empty() { Scene::default_scene() } else { Scene::parse(scene.text, Path::new(scene.name))? };
    if s.mesh.path.is_some() || s.mesh.kind == "obj" {
        return Err(invalid(
            scene.name,
            "`mesh` names an .obj file, and this page has no files: use a built-in mesh (uv-sphere, cube, plane, quad, torus, torus-knot)",
        ));
    }
    if let Some((i, t)) = s.textures.iter().enumerate().find(|(_, t)| t.kind == "png" || t.kind == "cube") {
        return Err(invalid(
            scene.name,
            format!("`texture[{i}]` ({}) reads PNG files, and this page has no files: use a generated one (checkerboard, sky)", t.kind),
        ));
    }
    for (path, value) in &settings.values {
        set(&mut s, path, *value).map_err(|m| invalid(scene.name, m))?;
    }
    orbit(&mut s, settings.orbit);
    Ok(s)
}

/// Turns the camera about its target: `yaw` degrees about the up axis, then `pitch` degrees
/// about the camera's right axis, kept short of the poles.
fn orbit(s: &mut Scene, [yaw, pitch]: [f32; 2]) {
    if yaw == 0.0 && pitch == 0.0 {
        return;
    }
    let (eye, target) = (Vec3::from(s.camera.eye), Vec3::from(s.camera.target));
    let up = Vec3::from(s.camera.up).try_normalize().unwrap_or(Vec3::Y);
    let offset = Quat::from_axis_angle(up, yaw.to_radians()) * (eye - target);
    let right = offset.cross(up).try_normalize().unwrap_or(Vec3::X);
    let elevation = offset.normalize_or_zero().dot(up).clamp(-1.0, 1.0).asin().to_degrees();
    let pitch = (elevation + pitch).clamp(-85.0, 85.0) - elevation;
    let offset = Quat::from_axis_angle(right, pitch.to_radians()) * offset;
    s.camera.eye = (target + offset).to_array();
}

/// Sets the number at `path` (see [`Control::path`]).
fn set(s: &mut Scene, path: &str, value: f32) -> Result<(), String> {
    if !value.is_finite() {
        return Err(format!("`{path}` = {value}: not a finite number"));
    }
    *slot(s, path)? = value;
    Ok(())
}

/// Component `i` of a vector value.
fn component<'s>(v: &'s mut [f32], i: &str, path: &str) -> Result<&'s mut f32, String> {
    i.parse::<usize>().ok().and_then(|i| v.get_mut(i)).ok_or_else(|| format!("`{path}`: no component {i}"))
}

/// The number a [`Control::path`] names.
fn slot<'s>(s: &'s mut Scene, path: &str) -> Result<&'s mut f32, String> {
    let parts: Vec<&str> = path.split('.').collect();
    match parts.as_slice() {
        ["light", i, key, rest @ ..] => {
            let light = i.parse::<usize>().ok().and_then(|i| s.lights.get_mut(i)).ok_or_else(|| format!("`{path}`: the scene has no light {i}"))?;
            match (*key, rest) {
                ("color", [c]) => component(&mut light.color, c, path),
                ("ambient", [c]) => component(&mut light.ambient, c, path),
                ("direction", [c]) => component(light.direction.get_or_insert([0.0; 3]), c, path),
                ("position", [c]) => component(light.position.get_or_insert([0.0; 3]), c, path),
                ("spot_direction", [c]) => component(light.spot_direction.get_or_insert([0.0, 0.0, -1.0]), c, path),
                ("constant", []) => Ok(&mut light.constant),
                ("linear", []) => Ok(&mut light.linear),
                ("quadratic", []) => Ok(&mut light.quadratic),
                ("spot_cutoff", []) => Ok(light.spot_cutoff.get_or_insert(180.0)),
                ("spot_exponent", []) => Ok(&mut light.spot_exponent),
                _ => Err(format!("`{path}`: no such light value")),
            }
        }
        ["material", key, rest @ ..] => {
            let m = &mut s.material;
            match (*key, rest) {
                ("ambient", [c]) => component(&mut m.ambient, c, path),
                ("diffuse", [c]) => component(&mut m.diffuse, c, path),
                ("specular", [c]) => component(&mut m.specular, c, path),
                ("shininess", []) => Ok(&mut m.shininess),
                ("strength", []) => Ok(&mut m.strength),
                _ => Err(format!("`{path}`: no such material value")),
            }
        }
        ["fog", key] => {
            let f = s.fog.as_mut().ok_or_else(|| format!("`{path}`: the scene has no [fog]"))?;
            match *key {
                "density" => Ok(&mut f.density),
                "start" => Ok(&mut f.start),
                "end" => Ok(&mut f.end),
                _ => Err(format!("`{path}`: no such fog value")),
            }
        }
        _ => Err(format!("`{path}`: not a light, material or fog value")),
    }
}

/// The sliders for `scene`: every light's colours and direction or position (and attenuation and
/// cone for point and spot lights), the material, the fog's range, at their current values.
pub fn controls(scene: &Scene) -> Vec<Control> {
    let mut out = Vec::new();
    let mut push = |path: String, label: String, value: f32, (min, max, step): (f32, f32, f32)| {
        out.push(Control { path, label, value, min: min.min(value), max: max.max(value), step });
    };
    let colour = (0.0, 1.0, 0.01);
    let rgb = ["r", "g", "b", "a"];
    let xyz = ["x", "y", "z"];
    for (i, l) in scene.lights.iter().enumerate() {
        let name = format!("light {i} ({})", l.kind);
        for (key, v) in [("color", l.color), ("ambient", l.ambient)] {
            for (c, x) in v.iter().enumerate() {
                push(format!("light.{i}.{key}.{c}"), format!("{name} {key} {}", rgb[c]), *x, colour);
            }
        }
        let placed = [
            ("direction", l.direction, (-1.0, 1.0, 0.01)),
            ("position", l.position, (-5.0, 5.0, 0.05)),
            ("spot_direction", l.spot_direction, (-1.0, 1.0, 0.01)),
        ];
        for (key, v, range) in placed {
            for (c, x) in v.iter().flatten().enumerate() {
                push(format!("light.{i}.{key}.{c}"), format!("{name} {key} {}", xyz[c]), *x, range);
            }
        }
        if l.kind != "directional" {
            for (key, v) in [("constant", l.constant), ("linear", l.linear), ("quadratic", l.quadratic)] {
                push(format!("light.{i}.{key}"), format!("{name} {key} attenuation"), v, (0.0, 2.0, 0.01));
            }
        }
        if let Some(cutoff) = l.spot_cutoff {
            push(format!("light.{i}.spot_cutoff"), format!("{name} spot cutoff (degrees)"), cutoff, (0.0, 90.0, 0.5));
            push(format!("light.{i}.spot_exponent"), format!("{name} spot exponent"), l.spot_exponent, (0.0, 64.0, 0.5));
        }
    }
    let m = &scene.material;
    for (key, v) in [("ambient", &m.ambient[..]), ("diffuse", &m.diffuse[..]), ("specular", &m.specular[..])] {
        for (c, x) in v.iter().enumerate() {
            push(format!("material.{key}.{c}"), format!("material {key} {}", rgb[c]), *x, colour);
        }
    }
    push("material.shininess".into(), "material shininess".into(), m.shininess, (1.0, 256.0, 1.0));
    push("material.strength".into(), "material specular strength".into(), m.strength, (0.0, 2.0, 0.01));
    if let Some(f) = &scene.fog {
        push("fog.density".into(), "fog density".into(), f.density, (0.0, 2.0, 0.01));
        push("fog.start".into(), "fog start".into(), f.start, (0.0, 20.0, 0.1));
        push("fog.end".into(), "fog end".into(), f.end, (0.0, 20.0, 0.1));
    }
    out
}

#[cfg(test)]
mod tests {
    // Tests stop at the first surprise: `unwrap` is how they say so.
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn text(t: &str) -> SceneText<'_> {
        SceneText { name: "scene.toml", text: t }
    }

    #[test]
    fn the_built_in_text_is_the_built_in_scene() {
        let s = scene_from_text(&text(BUILT_IN_SCENE_TEXT), &Settings::default()).unwrap();
        let d = Scene::default_scene();
        assert_eq!(s.window.size, d.window.size);
        assert_eq!(s.lights.len(), 1);
        assert_eq!(s.lights[0].direction, d.lights[0].direction);
        assert_eq!(s.textures.len(), d.textures.len());
    }

    #[test]
    fn sliders_set_the_values_they_show() {
        let scene = "[[light]]\nkind = \"point\"\nposition = [1.0, 2.0, 3.0]\n[fog]\nmode = \"linear\"\n";
        let s = scene_from_text(&text(scene), &Settings::default()).unwrap();
        let c = controls(&s);
        let pos_y = c.iter().find(|c| c.path == "light.0.position.1").unwrap();
        assert_eq!(pos_y.value, 2.0);
        assert!(c.iter().any(|c| c.path == "light.0.quadratic") && c.iter().any(|c| c.path == "fog.end"));
        let mut settings = Settings::default();
        for c in &c {
            settings.values.insert(c.path.clone(), c.value + 0.25);
        }
        let moved = scene_from_text(&text(scene), &settings).unwrap();
        assert_eq!(moved.lights[0].position, Some([1.25, 2.25, 3.25]));
        assert_eq!(moved.material.shininess, s.material.shininess + 0.25);
        for after in controls(&moved) {
            assert_eq!(after.value, settings.values[&after.path], "{}", after.path);
        }
    }

    #[test]
    fn orbit_keeps_the_distance_and_stops_short_of_the_pole() {
        let mut settings = Settings { orbit: [90.0, 0.0], ..Settings::default() };
        let s = scene_from_text(&text(""), &settings).unwrap();
        let eye = Vec3::from(s.camera.eye);
        assert!((eye - Vec3::new(3.0, 0.0, 0.0)).length() < 1e-4, "{eye}");
        settings.orbit = [0.0, 120.0];
        let s = scene_from_text(&text(""), &settings).unwrap();
        let eye = Vec3::from(s.camera.eye);
        assert!((eye.length() - 3.0).abs() < 1e-4 && eye.y > 2.9 && eye.y < 3.0, "{eye}");
    }

    #[test]
    fn files_are_refused_with_the_reason() {
        for (scene, word) in [
            ("[mesh]\nkind = \"obj\"\npath = \"bunny.obj\"\n", ".obj"),
            ("[[texture]]\nunit = 0\nkind = \"png\"\npath = \"brick.png\"\n", "PNG"),
            ("conventions = \"my-course.toml\"\n", "conventions"),
        ] {
            let e = scene_from_text(&text(scene), &Settings::default()).unwrap_err().to_string();
            assert!(e.contains(word) && e.contains("no files"), "{e}");
        }
        let e = scene_from_text(&text("[[light]]\nkind = \"sun\"\n"), &Settings::default()).unwrap_err().to_string();
        assert!(e.starts_with("scene.toml:"), "{e}");
    }
}
