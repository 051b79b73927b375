//! Triangle meshes for the scene, generated on the CPU: a disc with thickness, a cylinder, a
//! sphere, an arrow. All closed, with outward normals and counter-clockwise outward faces.

use std::f32::consts::{PI, TAU};

use glam::Vec3;

/// An indexed triangle mesh (positions and normals per vertex).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions [m, in the mesh's own frame].
    pub positions: Vec<[f32; 3]>,
    /// Unit normals, one per vertex.
    pub normals: Vec<[f32; 3]>,
    /// Triangles, three indices each, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

impl Mesh {
    fn vertex(&mut self, p: Vec3, n: Vec3) -> u32 {
        let i = self.positions.len() as u32;
        self.positions.push(p.to_array());
        self.normals.push(n.normalize_or_zero().to_array());
        i
    }

    fn triangle(&mut self, a: u32, b: u32, c: u32) {
        self.indices.extend_from_slice(&[a, b, c]);
    }

    /// Appends another mesh.
    pub fn append(&mut self, other: &Mesh) {
        let base = self.positions.len() as u32;
        self.positions.extend_from_slice(&other.positions);
        self.normals.extend_from_slice(&other.normals);
        self.indices.extend(other.indices.iter().map(|i| i + base));
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Enclosed volume by the divergence theorem (positive for outward-facing triangles).
    pub fn signed_volume(&self) -> f32 {
        self.indices
            .chunks_exact(3)
            .map(|t| {
                let [a, b, c] = [t[0], t[1], t[2]].map(|i| Vec3::from(self.positions[i as usize]));
                a.dot(b.cross(c)) / 6.0
            })
            .sum()
    }

    /// Axis-aligned bounds (min, max).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        self.positions.iter().fold(
            (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(Vec3::from(*p)), hi.max(Vec3::from(*p))),
        )
    }
}

/// A closed cylinder along +z from z = z0 to z = z1, radius r, `segments` around (≥ 3), with
/// flat caps (sharp edges: the caps have their own vertices).
pub fn cylinder(radius: f32, z0: f32, z1: f32, segments: u32) -> Mesh {
    let n = segments.max(3);
    let mut m = Mesh::default();
    // Side.
    let ring = |m: &mut Mesh, z: f32| -> Vec<u32> {
        (0..n)
            .map(|k| {
                let a = TAU * k as f32 / n as f32;
                let (s, c) = a.sin_cos();
                m.vertex(Vec3::new(radius * c, radius * s, z), Vec3::new(c, s, 0.0))
            })
            .collect()
    };
    let bottom = ring(&mut m, z0);
    let top = ring(&mut m, z1);
    for k in 0..n as usize {
        let j = (k + 1) % n as usize;
        m.triangle(bottom[k], bottom[j], top[j]);
        m.triangle(bottom[k], top[j], top[k]);
    }
    // Caps.
    for (z, normal) in [(z0, -Vec3::Z), (z1, Vec3::Z)] {
        let centre = m.vertex(Vec3::new(0.0, 0.0, z), normal);
        let rim: Vec<u32> = (0..n)
            .map(|k| {
                let a = TAU * k as f32 / n as f32;
                m.vertex(Vec3::new(radius * a.cos(), radius * a.sin(), z), normal)
            })
            .collect();
        for k in 0..n as usize {
            let j = (k + 1) % n as usize;
            if normal.z > 0.0 {
                m.triangle(centre, rim[k], rim[j]);
            } else {
                m.triangle(centre, rim[j], rim[k]);
            }
        }
    }
    m
}

/// The disc: a cylinder of radius r and thickness t centred on z = 0 (its plane is z = 0,
/// normal +z), as the body frame of `physics::geometry::disc_from_body` expects.
pub fn disc(radius: f32, thickness: f32, segments: u32) -> Mesh {
    cylinder(radius, -0.5 * thickness, 0.5 * thickness, segments)
}

/// A UV sphere of radius r centred on the origin.
pub fn sphere(radius: f32, rings: u32, segments: u32) -> Mesh {
    let (rings, segments) = (rings.max(2), segments.max(3));
    let mut m = Mesh::default();
    for i in 0..=rings {
        let theta = PI * i as f32 / rings as f32;
        for k in 0..=segments {
            let phi = TAU * k as f32 / segments as f32;
            let n = Vec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            );
            m.vertex(radius * n, n);
        }
    }
    let row = segments + 1;
    for i in 0..rings {
        for k in 0..segments {
            let a = i * row + k;
            let b = a + row;
            // From the north pole down: a (upper) → b (lower), CCW seen from outside.
            if i != 0 {
                m.triangle(a, b, a + 1);
            }
            if i != rings - 1 {
                m.triangle(a + 1, b, b + 1);
            }
        }
    }
    m
}

/// An arrow along +z from the origin, of total length `length`: a shaft of radius
/// `shaft_radius` and a cone head of radius `head_radius` and length `head_length`
/// (shortened to the total length when the arrow is short).
pub fn arrow(
    length: f32,
    shaft_radius: f32,
    head_radius: f32,
    head_length: f32,
    segments: u32,
) -> Mesh {
    let n = segments.max(3);
    let head = head_length.min(length);
    let shaft_end = length - head;
    let mut m = if shaft_end > 0.0 {
        cylinder(shaft_radius, 0.0, shaft_end, n)
    } else {
        Mesh::default()
    };
    // Cone: base at shaft_end, tip at length.
    let slope = head_radius / head.max(1e-9);
    let base_centre = m.vertex(Vec3::new(0.0, 0.0, shaft_end), -Vec3::Z);
    let mut base = Vec::new();
    let mut side = Vec::new();
    let mut tips = Vec::new();
    for k in 0..n {
        let a = TAU * k as f32 / n as f32;
        let (s, c) = a.sin_cos();
        let p = Vec3::new(head_radius * c, head_radius * s, shaft_end);
        base.push(m.vertex(p, -Vec3::Z));
        let normal = Vec3::new(c, s, slope);
        side.push(m.vertex(p, normal));
        let mid = TAU * (k as f32 + 0.5) / n as f32;
        tips.push(m.vertex(
            Vec3::new(0.0, 0.0, length),
            Vec3::new(mid.cos(), mid.sin(), slope),
        ));
    }
    for k in 0..n as usize {
        let j = (k + 1) % n as usize;
        m.triangle(base_centre, base[j], base[k]);
        m.triangle(side[k], side[j], tips[k]);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_normals(m: &Mesh) {
        for n in &m.normals {
            assert!((Vec3::from(*n).length() - 1.0).abs() < 1e-5, "unit normals");
        }
        assert_eq!(m.positions.len(), m.normals.len());
        assert!(m.indices.iter().all(|&i| (i as usize) < m.positions.len()));
    }

    /// Every triangle faces the way its vertex normals point (outward, CCW).
    fn check_winding(m: &Mesh) {
        for t in m.indices.chunks_exact(3) {
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| Vec3::from(m.positions[i as usize]));
            let face = (b - a).cross(c - a);
            if face.length() < 1e-12 {
                continue;
            }
            let avg: Vec3 = [t[0], t[1], t[2]]
                .iter()
                .map(|&i| Vec3::from(m.normals[i as usize]))
                .sum();
            assert!(face.dot(avg) > 0.0, "a triangle faces inward");
        }
    }

    #[test]
    fn cylinder_is_closed_outward_and_of_the_right_size() {
        let m = cylinder(0.5, -1.0, 2.0, 64);
        check_normals(&m);
        check_winding(&m);
        let exact = PI * 0.25 * 3.0;
        let v = m.signed_volume();
        // A 64-gon has area (n/2) r² sin(2π/n): 0.16 % below the circle.
        assert!((v - exact).abs() / exact < 2e-3, "volume {v} vs {exact}");
        let (lo, hi) = m.bounds();
        assert!((lo.z + 1.0).abs() < 1e-6 && (hi.z - 2.0).abs() < 1e-6);
        assert!((hi.x - 0.5).abs() < 1e-6);
        assert_eq!(m.triangle_count(), 4 * 64);
    }

    #[test]
    fn disc_lies_in_its_plane() {
        let m = disc(0.12, 0.01, 96);
        let (lo, hi) = m.bounds();
        assert!((lo.z + 0.005).abs() < 1e-7 && (hi.z - 0.005).abs() < 1e-7);
        assert!((hi.x - 0.12).abs() < 1e-6 && (lo.y + 0.12).abs() < 1e-3);
        check_winding(&m);
    }

    #[test]
    fn sphere_volume_and_normals() {
        let m = sphere(0.3, 32, 64);
        check_normals(&m);
        check_winding(&m);
        let exact = 4.0 / 3.0 * PI * 0.027;
        assert!((m.signed_volume() - exact).abs() / exact < 1e-2);
        for (p, n) in m.positions.iter().zip(&m.normals) {
            assert!(
                (Vec3::from(*p) - 0.3 * Vec3::from(*n)).length() < 1e-5,
                "radial normals"
            );
        }
    }

    #[test]
    fn arrow_spans_its_length() {
        let m = arrow(1.0, 0.02, 0.05, 0.15, 24);
        check_normals(&m);
        check_winding(&m);
        let (lo, hi) = m.bounds();
        assert!(lo.z.abs() < 1e-6 && (hi.z - 1.0).abs() < 1e-6);
        assert!((hi.x - 0.05).abs() < 1e-6);
        assert!(m.signed_volume() > 0.0);
        // A short arrow is all head.
        let short = arrow(0.1, 0.02, 0.05, 0.15, 24);
        let (_, hi) = short.bounds();
        assert!((hi.z - 0.1).abs() < 1e-6);
    }
}
