//! Meshes: the built-in shapes and `.obj` files, as indexed triangle lists.
//!
//! Every mesh has positions, normals, texture coordinates and counter-clockwise front faces
//! (seen from outside), as OpenGL expects by default; tangents are generated from them for the
//! programs that read a tangent frame.

use glam::Vec3;

#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub texcoords: Vec<[f32; 2]>,
    pub indices: Vec<u32>,
}

impl Mesh {
    pub fn triangles(&self) -> usize {
        self.indices.len() / 3
    }

    /// Per-vertex tangents (xyz: along increasing u, orthogonal to the normal; w: ±1, the
    /// handedness, with bitangent = cross(normal, tangent) * w along increasing v), summed over the
    /// triangles around each vertex (Lengyel's method). Where the texture coordinates give no
    /// direction (a pole, a degenerate triangle) the tangent is any unit vector orthogonal to the
    /// normal.
    pub fn tangents(&self) -> Vec<[f32; 4]> {
        let n = self.positions.len();
        let (mut along_u, mut along_v) = (vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
        for t in self.indices.chunks_exact(3) {
            let [a, b, c] = [t[0] as usize, t[1] as usize, t[2] as usize];
            if a.max(b).max(c) >= n || a.max(b).max(c) >= self.texcoords.len() {
                continue;
            }
            let (p, uv) = (|i: usize| Vec3::from(self.positions[i]), |i: usize| self.texcoords[i]);
            let (e1, e2) = (p(b) - p(a), p(c) - p(a));
            let (du1, dv1, du2, dv2) = (uv(b)[0] - uv(a)[0], uv(b)[1] - uv(a)[1], uv(c)[0] - uv(a)[0], uv(c)[1] - uv(a)[1]);
            let det = du1 * dv2 - du2 * dv1;
            if det.abs() < 1e-12 {
                continue;
            }
            let (s, tv) = ((e1 * dv2 - e2 * dv1) / det, (e2 * du1 - e1 * du2) / det);
            for i in [a, b, c] {
                along_u[i] += s;
                along_v[i] += tv;
            }
        }
        (0..n)
            .map(|i| {
                let normal = self.normals.get(i).map_or(Vec3::Z, |x| Vec3::from(*x));
                let t = (along_u[i] - normal * normal.dot(along_u[i])).normalize_or_zero();
                let t = if t == Vec3::ZERO { normal.any_orthonormal_vector() } else { t };
                let w = if normal.cross(t).dot(along_v[i]) < 0.0 { -1.0 } else { 1.0 };
                [t.x, t.y, t.z, w]
            })
            .collect()
    }

    /// Two triangles per cell of a (`segments` + 1) × (`rings` + 1) vertex grid laid out ring
    /// by ring (the torus and the torus knot), counter-clockwise seen along the normals.
    fn grid_indices(&mut self, segments: u32, rings: u32) {
        let row = rings + 1;
        for i in 0..segments {
            for j in 0..rings {
                let a = i * row + j;
                let b = a + row;
                self.indices.extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
            }
        }
    }

    fn push(&mut self, p: Vec3, n: Vec3, uv: [f32; 2]) -> u32 {
        self.positions.push(p.to_array());
        self.normals.push(n.to_array());
        self.texcoords.push(uv);
        self.positions.len() as u32 - 1
    }
}

/// One triangle in the z = 0 plane, facing +z.
pub fn triangle() -> Mesh {
    let mut m = Mesh::default();
    let n = Vec3::Z;
    m.push(Vec3::new(-0.8, -0.8, 0.0), n, [0.0, 0.0]);
    m.push(Vec3::new(0.8, -0.8, 0.0), n, [1.0, 0.0]);
    m.push(Vec3::new(0.0, 0.8, 0.0), n, [0.5, 1.0]);
    m.indices = vec![0, 1, 2];
    m
}

/// The square [-1, 1]² in the z = 0 plane, facing +z.
pub fn quad() -> Mesh {
    let mut m = Mesh::default();
    let n = Vec3::Z;
    m.push(Vec3::new(-1.0, -1.0, 0.0), n, [0.0, 0.0]);
    m.push(Vec3::new(1.0, -1.0, 0.0), n, [1.0, 0.0]);
    m.push(Vec3::new(1.0, 1.0, 0.0), n, [1.0, 1.0]);
    m.push(Vec3::new(-1.0, 1.0, 0.0), n, [0.0, 1.0]);
    m.indices = vec![0, 1, 2, 0, 2, 3];
    m
}

/// An axis-aligned cube of edge `size` centred at the origin, with one normal per face.
pub fn cube(size: f32) -> Mesh {
    let h = size / 2.0;
    let mut m = Mesh::default();
    // (normal, u axis, v axis): u × v = normal, so the face winds counter-clockwise outside.
    let faces = [
        (Vec3::X, Vec3::NEG_Z, Vec3::Y),
        (Vec3::NEG_X, Vec3::Z, Vec3::Y),
        (Vec3::Y, Vec3::X, Vec3::NEG_Z),
        (Vec3::NEG_Y, Vec3::X, Vec3::Z),
        (Vec3::Z, Vec3::X, Vec3::Y),
        (Vec3::NEG_Z, Vec3::NEG_X, Vec3::Y),
    ];
    for (n, u, v) in faces {
        let c = n * h;
        let a = m.push(c - u * h - v * h, n, [0.0, 0.0]);
        m.push(c + u * h - v * h, n, [1.0, 0.0]);
        m.push(c + u * h + v * h, n, [1.0, 1.0]);
        m.push(c - u * h + v * h, n, [0.0, 1.0]);
        m.indices.extend_from_slice(&[a, a + 1, a + 2, a, a + 2, a + 3]);
    }
    m
}

/// A UV sphere: `segments` around the axis (longitude), `rings` from pole to pole; normals are
/// exact (the position divided by the radius). 2 × segments × rings triangles, minus the
/// degenerate ones at the poles.
pub fn uv_sphere(radius: f32, segments: u32, rings: u32) -> Mesh {
    let mut m = Mesh::default();
    for r in 0..=rings {
        let v = r as f32 / rings as f32;
        let theta = v * std::f32::consts::PI; // from +y down to -y
        for s in 0..=segments {
            let u = s as f32 / segments as f32;
            let phi = u * std::f32::consts::TAU;
            let n = Vec3::new(theta.sin() * phi.sin(), theta.cos(), theta.sin() * phi.cos());
            m.push(n * radius, n, [u, 1.0 - v]);
        }
    }
    let row = segments + 1;
    for r in 0..rings {
        for s in 0..segments {
            let a = r * row + s;
            let b = a + row;
            if r != 0 {
                m.indices.extend_from_slice(&[a, b, a + 1]);
            }
            if r != rings - 1 {
                m.indices.extend_from_slice(&[a + 1, b, b + 1]);
            }
        }
    }
    m
}

/// A torus around the y axis.
pub fn torus(major: f32, minor: f32, segments: u32, rings: u32) -> Mesh {
    let mut m = Mesh::default();
    for i in 0..=segments {
        let u = i as f32 / segments as f32;
        let a = u * std::f32::consts::TAU;
        let centre = Vec3::new(a.sin(), 0.0, a.cos()) * major;
        for j in 0..=rings {
            let v = j as f32 / rings as f32;
            let b = v * std::f32::consts::TAU;
            let out = Vec3::new(a.sin(), 0.0, a.cos());
            let n = out * b.cos() + Vec3::Y * b.sin();
            m.push(centre + n * minor, n, [u, v]);
        }
    }
    m.grid_indices(segments, rings);
    m
}

/// A (p, q) torus knot (the tube winds `p` times around the axis and `q` times through the
/// hole), the shape books render beside the teapot: a tube of radius `tube` along the curve
/// ((2 + cos(q t/p)) cos t, (2 + cos(q t/p)) sin t, sin(q t/p)) · radius / 2, t in [0, 2πp];
/// `segments` along the curve, `rings` around the tube. Each ring's frame comes from the curve's
/// direction and the sum of two nearby points (as three.js builds it), so it turns smoothly.
pub fn torus_knot(radius: f32, tube: f32, p: u32, q: u32, segments: u32, rings: u32) -> Mesh {
    let (pf, qf) = (p.max(1) as f32, q.max(1) as f32);
    let curve = |t: f32| {
        let c = (qf / pf * t).cos();
        Vec3::new((2.0 + c) * t.cos(), (2.0 + c) * t.sin(), (qf / pf * t).sin()) * (radius * 0.5)
    };
    let mut m = Mesh::default();
    for i in 0..=segments {
        let u = i as f32 / segments as f32;
        let t = u * pf * std::f32::consts::TAU;
        let (p1, p2) = (curve(t), curve(t + 0.01));
        let along = p2 - p1;
        let b = along.cross(p2 + p1).normalize_or_zero();
        let n = b.cross(along).normalize_or_zero();
        for j in 0..=rings {
            let v = j as f32 / rings as f32;
            let a = v * std::f32::consts::TAU;
            let out = (n * -a.cos() + b * a.sin()).normalize_or_zero();
            m.push(p1 + out * tube, out, [u * pf, v]);
        }
    }
    m.grid_indices(segments, rings);
    m
}

/// A square of edge `size` in the y = 0 plane facing +y, split into `subdivisions`² quads.
pub fn plane(size: f32, subdivisions: u32) -> Mesh {
    let mut m = Mesh::default();
    let n = subdivisions.max(1);
    for z in 0..=n {
        for x in 0..=n {
            let (u, v) = (x as f32 / n as f32, z as f32 / n as f32);
            m.push(Vec3::new((u - 0.5) * size, 0.0, (0.5 - v) * size), Vec3::Y, [u, v]);
        }
    }
    let row = n + 1;
    for z in 0..n {
        for x in 0..n {
            let a = z * row + x;
            m.indices.extend_from_slice(&[a, a + 1, a + row + 1, a, a + row + 1, a + row]);
        }
    }
    m
}

/// The largest `.obj` file read (checked before reading).
pub const MAX_OBJ_BYTES: u64 = 256 << 20;

/// An `.obj` file, triangulated, one index per vertex; faces without normals get smooth normals
/// computed from the faces around each vertex. A file over [`MAX_OBJ_BYTES`] is refused before it
/// is read, one with more than [`crate::MAX_VERTICES`] vertices once loaded; `mtllib` files are
/// not read (meshes use the scene's material).
pub fn obj(path: &std::path::Path) -> Result<Mesh, String> {
    obj_limited(path, MAX_OBJ_BYTES, crate::MAX_VERTICES)
}

/// [`obj`] with other limits: the largest file in bytes and the most vertices.
pub fn obj_limited(path: &std::path::Path, max_bytes: u64, max_vertices: u64) -> Result<Mesh, String> {
    use std::io::Read;
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let len = file.metadata().map_err(|e| e.to_string())?.len();
    if len > max_bytes {
        return Err(format!("the file has {len} bytes; glsl-run reads .obj files of at most {} MiB", max_bytes >> 20));
    }
    // `take`: a file that grows after the check is still read no further than the limit.
    let mut reader = std::io::BufReader::new(file.take(max_bytes));
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let (models, _) = tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::OpenFileFailed)).map_err(|e| e.to_string())?;
    let vertices: usize = models.iter().map(|m| m.mesh.positions.len() / 3).sum();
    if vertices as u64 > max_vertices.min(crate::MAX_VERTICES) {
        return Err(format!("the file has {vertices} vertices; a mesh may have at most {}", max_vertices.min(crate::MAX_VERTICES)));
    }
    let mut m = Mesh::default();
    for model in models {
        let mesh = model.mesh;
        // At most MAX_VERTICES in all: the index base fits a u32.
        let base = m.positions.len() as u32;
        let n = mesh.positions.len() / 3;
        for i in 0..n {
            m.positions.push([mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]]);
            m.normals.push(if mesh.normals.len() >= 3 * n { [mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]] } else { [0.0; 3] });
            m.texcoords.push(if mesh.texcoords.len() >= 2 * n { [mesh.texcoords[2 * i], mesh.texcoords[2 * i + 1]] } else { [0.0; 2] });
        }
        if let Some(bad) = mesh.indices.iter().find(|&&i| i as usize >= n) {
            return Err(format!("a face uses vertex {bad} of a model with {n}"));
        }
        m.indices.extend(mesh.indices.iter().map(|i| base + i));
        if mesh.normals.len() < 3 * n {
            let mut acc = vec![Vec3::ZERO; n];
            for t in mesh.indices.chunks_exact(3) {
                let p = |k: u32| Vec3::from(m.positions[(base + k) as usize]);
                let fnorm = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
                for &k in t {
                    acc[k as usize] += fnorm;
                }
            }
            for (i, a) in acc.iter().enumerate() {
                m.normals[base as usize + i] = a.normalize_or_zero().to_array();
            }
        }
    }
    if m.indices.is_empty() {
        return Err("the file has no faces".into());
    }
    Ok(m)
}

#[cfg(test)]
// Tests stop at the first surprise: `unwrap` is how they say so.
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn outward_ccw(m: &Mesh) -> bool {
        m.indices.chunks_exact(3).all(|t| {
            let p = |k: u32| Vec3::from(m.positions[k as usize]);
            let n = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
            let centre = (p(t[0]) + p(t[1]) + p(t[2])) / 3.0;
            n.length() < 1e-9 || n.dot(centre) > 0.0
        })
    }

    #[test]
    fn closed_shapes_wind_counter_clockwise_outside() {
        assert!(outward_ccw(&cube(1.0)));
        assert!(outward_ccw(&uv_sphere(1.0, 16, 8)));
        assert_eq!(uv_sphere(1.0, 32, 16).triangles(), 32 * 16 * 2 - 2 * 32);
    }

    #[test]
    fn torus_knot_faces_wind_counter_clockwise_along_their_normals() {
        let m = torus_knot(0.55, 0.18, 2, 3, 128, 12);
        assert_eq!(m.positions.len(), 129 * 13);
        assert_eq!(m.triangles(), 128 * 12 * 2);
        for t in m.indices.chunks_exact(3) {
            let p = |k: u32| Vec3::from(m.positions[k as usize]);
            let face = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
            let normal: Vec3 = t.iter().map(|&k| Vec3::from(m.normals[k as usize])).sum();
            assert!(face.length() < 1e-9 || face.dot(normal) > 0.0, "triangle {t:?} winds against its normals");
        }
        for n in &m.normals {
            assert!((Vec3::from(*n).length() - 1.0).abs() < 1e-4, "{n:?}");
        }
        // Within the unit sphere the built-in camera frames.
        assert!(m.positions.iter().all(|p| Vec3::from(*p).length() < 1.1));
    }

    #[test]
    fn tangents_follow_the_texture_coordinates() {
        // The quad: u along +x, v along +y, normal +z.
        for t in quad().tangents() {
            assert_eq!(t, [1.0, 0.0, 0.0, 1.0]);
        }
        // The sphere: unit, orthogonal to the normal, right-handed (u grows with the longitude
        // about +y, v from the south pole to the north).
        let s = uv_sphere(1.0, 16, 8);
        for (t, n) in s.tangents().iter().zip(&s.normals) {
            let (t3, n) = (Vec3::new(t[0], t[1], t[2]), Vec3::from(*n));
            assert!((t3.length() - 1.0).abs() < 1e-4 && t3.dot(n).abs() < 1e-4 && t[3] == 1.0, "{t:?} at {n}");
        }
        // The cube's +x face: u runs along -z.
        let c = cube(1.0);
        assert_eq!(c.tangents()[0], [0.0, 0.0, -1.0, 1.0]);
    }

    #[test]
    fn built_in_vertex_counts_match_the_validation() {
        use crate::MeshSpec;
        let spec = |kind: &str, segments, rings, subdivisions| MeshSpec { kind: kind.into(), segments, rings, subdivisions, ..MeshSpec::default() };
        let count = |s: &MeshSpec| s.built_in_vertices().ok().flatten();
        assert_eq!(count(&spec("uv-sphere", Some(16), Some(8), None)), Some(uv_sphere(1.0, 16, 8).positions.len() as u64));
        assert_eq!(count(&spec("uv-sphere", None, None, None)), Some(uv_sphere(1.0, 64, 32).positions.len() as u64));
        assert_eq!(count(&spec("torus", Some(5), Some(3), None)), Some(torus(0.7, 0.3, 5, 3).positions.len() as u64));
        assert_eq!(count(&spec("plane", None, None, Some(7))), Some(plane(2.0, 7).positions.len() as u64));
        assert_eq!(count(&spec("cube", None, None, None)), Some(cube(1.0).positions.len() as u64));
    }

    #[test]
    fn an_obj_over_the_limits_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let temp = |name: &str| dir.path().join(name);
        // 257 MiB of nothing (a sparse file): refused from its length, never read.
        let p = temp("long.obj");
        std::fs::File::create(&p).unwrap().set_len(257 << 20).unwrap();
        let e = obj(&p).unwrap_err();
        assert!(e.contains("256 MiB"), "{e}");
        let _ = std::fs::remove_file(&p);
        // Vertices are counted once loaded.
        let p = temp("quad.obj");
        std::fs::write(&p, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").unwrap();
        assert_eq!(obj(&p).map(|m| m.positions.len()), Ok(4));
        let e = obj_limited(&p, MAX_OBJ_BYTES, 3).unwrap_err();
        assert!(e.contains("4 vertices") && e.contains("at most 3"), "{e}");
        // A material library is not opened (it could name anything, `/dev/zero` included).
        std::fs::write(&p, "mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n").unwrap();
        assert_eq!(obj(&p).map(|m| m.triangles()), Ok(1));
        // Faces that name missing vertices are an error, not a panic.
        std::fs::write(&p, "v 0 0 0\nf 1 2 3\n").unwrap();
        assert!(obj(&p).is_err());
    }
}
