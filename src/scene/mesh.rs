//! Triangle meshes for the scene, generated on the CPU: a disc with thickness (in two-colour
//! sectors inside a rim), a cylinder, a bearing housing, a sphere, an arrow, a tube along a
//! polyline, and the flat disc of the ground shadow. All closed, with outward normals and
//! counter-clockwise outward faces, except the shadow's flat disc (a decal facing +z).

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

/// Every other sector of a disc of radius r and thickness t centred on z = 0: `sectors`
/// equal wedges (≥ 2) round the z axis starting at the body x axis, of which those with
/// index ≡ `parity` (mod 2) are built, each a closed solid (two faces, the arc of the rim
/// with `segments_per_sector` segments, two radial sides). The two parities together are
/// the whole disc, drawn in two colours.
pub fn disc_sectors(
    radius: f32,
    thickness: f32,
    sectors: u32,
    parity: u32,
    segments_per_sector: u32,
) -> Mesh {
    let sectors = sectors.max(2);
    let per = segments_per_sector.max(1);
    let (z0, z1) = (-0.5 * thickness, 0.5 * thickness);
    let mut m = Mesh::default();
    for k in (0..sectors).filter(|k| k % 2 == parity % 2) {
        let angle = |i: u32| TAU * (k * per + i) as f32 / (sectors * per) as f32;
        let point = |i: u32, z: f32| {
            let (s, c) = angle(i).sin_cos();
            Vec3::new(radius * c, radius * s, z)
        };
        // Faces.
        for (z, normal) in [(z1, Vec3::Z), (z0, -Vec3::Z)] {
            let centre = m.vertex(Vec3::new(0.0, 0.0, z), normal);
            let arc: Vec<u32> = (0..=per).map(|i| m.vertex(point(i, z), normal)).collect();
            for i in 0..per as usize {
                if normal.z > 0.0 {
                    m.triangle(centre, arc[i], arc[i + 1]);
                } else {
                    m.triangle(centre, arc[i + 1], arc[i]);
                }
            }
        }
        // The arc of the rim.
        let radial = |i: u32| {
            let (s, c) = angle(i).sin_cos();
            Vec3::new(c, s, 0.0)
        };
        let bottom: Vec<u32> = (0..=per)
            .map(|i| m.vertex(point(i, z0), radial(i)))
            .collect();
        let top: Vec<u32> = (0..=per)
            .map(|i| m.vertex(point(i, z1), radial(i)))
            .collect();
        for i in 0..per as usize {
            m.triangle(bottom[i], bottom[i + 1], top[i + 1]);
            m.triangle(bottom[i], top[i + 1], top[i]);
        }
        // The radial sides, at the first angle (outward: clockwise of it) and the last.
        for (i, first) in [(0, true), (per, false)] {
            let (s, c) = angle(i).sin_cos();
            let normal = if first {
                Vec3::new(s, -c, 0.0)
            } else {
                Vec3::new(-s, c, 0.0)
            };
            let c0 = m.vertex(Vec3::new(0.0, 0.0, z0), normal);
            let c1 = m.vertex(Vec3::new(0.0, 0.0, z1), normal);
            let q = m.vertex(point(i, z0), normal);
            let p = m.vertex(point(i, z1), normal);
            if first {
                m.triangle(c0, q, p);
                m.triangle(c0, p, c1);
            } else {
                m.triangle(c0, p, q);
                m.triangle(c0, c1, p);
            }
        }
    }
    m
}

/// A closed ring (a flat annulus with thickness) round the z axis: radii `inner` to `outer`,
/// z from z0 to z1, `segments` round (≥ 3). The disc's rim.
pub fn ring(inner: f32, outer: f32, z0: f32, z1: f32, segments: u32) -> Mesh {
    let n = segments.max(3);
    let mut m = Mesh::default();
    let at = |k: u32, radius: f32, z: f32| {
        let (s, c) = (TAU * k as f32 / n as f32).sin_cos();
        (Vec3::new(radius * c, radius * s, z), Vec3::new(c, s, 0.0))
    };
    let wall = |m: &mut Mesh, radius: f32, z: f32, outward: bool| -> Vec<u32> {
        (0..n)
            .map(|k| {
                let (p, radial) = at(k, radius, z);
                m.vertex(p, if outward { radial } else { -radial })
            })
            .collect()
    };
    let (outer_bottom, outer_top) = (wall(&mut m, outer, z0, true), wall(&mut m, outer, z1, true));
    let (inner_bottom, inner_top) = (
        wall(&mut m, inner, z0, false),
        wall(&mut m, inner, z1, false),
    );
    let face = |m: &mut Mesh, radius: f32, z: f32, normal: Vec3| -> Vec<u32> {
        (0..n)
            .map(|k| m.vertex(at(k, radius, z).0, normal))
            .collect()
    };
    let (top_inner, top_outer) = (
        face(&mut m, inner, z1, Vec3::Z),
        face(&mut m, outer, z1, Vec3::Z),
    );
    let (bottom_inner, bottom_outer) = (
        face(&mut m, inner, z0, -Vec3::Z),
        face(&mut m, outer, z0, -Vec3::Z),
    );
    for k in 0..n as usize {
        let j = (k + 1) % n as usize;
        m.triangle(outer_bottom[k], outer_bottom[j], outer_top[j]);
        m.triangle(outer_bottom[k], outer_top[j], outer_top[k]);
        m.triangle(inner_bottom[k], inner_top[j], inner_bottom[j]);
        m.triangle(inner_bottom[k], inner_top[k], inner_top[j]);
        m.triangle(top_inner[k], top_outer[k], top_outer[j]);
        m.triangle(top_inner[k], top_outer[j], top_inner[j]);
        m.triangle(bottom_inner[k], bottom_outer[j], bottom_outer[k]);
        m.triangle(bottom_inner[k], bottom_inner[j], bottom_outer[j]);
    }
    m
}

/// A bearing housing along +z from 0 to 1: a body of radius 0.8 between two flanges of
/// radius 1 (each 0.18 long), three closed cylinders.
pub fn bearing(segments: u32) -> Mesh {
    let mut m = cylinder(1.0, 0.0, BEARING_FLANGE, segments);
    m.append(&cylinder(
        BEARING_BODY_RADIUS,
        BEARING_FLANGE,
        1.0 - BEARING_FLANGE,
        segments,
    ));
    m.append(&cylinder(1.0, 1.0 - BEARING_FLANGE, 1.0, segments));
    m
}

/// Length of each flange of [`bearing`] (of its unit length).
pub const BEARING_FLANGE: f32 = 0.18;
/// Radius of the body of [`bearing`] (of the flanges' unit radius).
pub const BEARING_BODY_RADIUS: f32 = 0.8;

/// A tube of radius r along the polyline `points`, `sides` round (≥ 3), closed by flat caps
/// at both ends. Each ring of vertices lies across the mean direction of its two segments and
/// is turned along the line by parallel transport (no twist). Points closer than 10⁻⁴ r to
/// the previous one are skipped; fewer than two distinct points give an empty mesh.
pub fn tube(points: &[Vec3], radius: f32, sides: u32) -> Mesh {
    let n = sides.max(3);
    let mut path: Vec<Vec3> = Vec::with_capacity(points.len());
    for &p in points {
        if !p.is_finite() {
            continue;
        }
        if path
            .last()
            .is_none_or(|&q: &Vec3| (p - q).length() > 1e-4 * radius)
        {
            path.push(p);
        }
    }
    let mut m = Mesh::default();
    if path.len() < 2 || radius.is_nan() || radius <= 0.0 {
        return m;
    }
    let last = path.len() - 1;
    let tangents: Vec<Vec3> = (0..path.len())
        .map(|i| {
            let ahead = path[(i + 1).min(last)] - path[i];
            let behind = path[i] - path[i.saturating_sub(1)];
            let mean = (ahead.normalize_or_zero() + behind.normalize_or_zero()).normalize_or_zero();
            if mean == Vec3::ZERO {
                // A reversal: across the segment ahead (or behind, at the end).
                if ahead != Vec3::ZERO { ahead } else { behind }.normalize()
            } else {
                mean
            }
        })
        .collect();
    let mut u = tangents[0].any_orthonormal_vector();
    let mut rings: Vec<Vec<u32>> = Vec::with_capacity(path.len());
    for (i, (&p, &t)) in path.iter().zip(&tangents).enumerate() {
        if i > 0 {
            let transported = (u - u.dot(t) * t).normalize_or_zero();
            u = if transported == Vec3::ZERO {
                t.any_orthonormal_vector()
            } else {
                transported
            };
        }
        let v = t.cross(u);
        rings.push(
            (0..n)
                .map(|k| {
                    let (s, c) = (TAU * k as f32 / n as f32).sin_cos();
                    let radial = c * u + s * v;
                    m.vertex(p + radius * radial, radial)
                })
                .collect(),
        );
    }
    for pair in rings.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        for k in 0..n as usize {
            let j = (k + 1) % n as usize;
            m.triangle(a[k], a[j], b[j]);
            m.triangle(a[k], b[j], b[k]);
        }
    }
    // Caps, with their own vertices (sharp edges).
    for (i, outward) in [(0, -tangents[0]), (last, tangents[last])] {
        let centre = m.vertex(path[i], outward);
        let around: Vec<Vec3> = rings[i]
            .iter()
            .map(|&k| Vec3::from(m.positions[k as usize]))
            .collect();
        let rim: Vec<u32> = around.into_iter().map(|p| m.vertex(p, outward)).collect();
        for k in 0..n as usize {
            let j = (k + 1) % n as usize;
            if i == 0 {
                m.triangle(centre, rim[j], rim[k]);
            } else {
                m.triangle(centre, rim[k], rim[j]);
            }
        }
    }
    m
}

/// A flat strip of half-width w along the polyline `points`, turned to face `eye` (each
/// point's cross direction is across both the line and the view): a line of constant width
/// on screen-facing triangles, two per segment, one-sided (a decal, not a solid) — the trail
/// of C, six times fewer triangles than a tube, which counts on a CPU rasterizer. Points
/// closer than 10⁻⁴ w to the previous one are skipped; fewer than two distinct points, a
/// width ≤ 0, or an eye on the line give an empty mesh.
pub fn ribbon(points: &[Vec3], half_width: f32, eye: Vec3) -> Mesh {
    let mut path: Vec<Vec3> = Vec::with_capacity(points.len());
    for &p in points {
        if p.is_finite()
            && path
                .last()
                .is_none_or(|&q: &Vec3| (p - q).length() > 1e-4 * half_width)
        {
            path.push(p);
        }
    }
    let mut m = Mesh::default();
    if path.len() < 2 || half_width.is_nan() || half_width <= 0.0 {
        return m;
    }
    let last = path.len() - 1;
    let mut pairs = Vec::with_capacity(path.len());
    let mut previous = Vec3::ZERO;
    for (i, &p) in path.iter().enumerate() {
        let ahead = path[(i + 1).min(last)] - path[i];
        let behind = path[i] - path[i.saturating_sub(1)];
        let tangent = (ahead.normalize_or_zero() + behind.normalize_or_zero()).normalize_or_zero();
        let towards_eye = (eye - p).normalize_or_zero();
        let mut across = tangent.cross(towards_eye).normalize_or_zero();
        if across == Vec3::ZERO {
            continue; // seen end-on here (or a reversal): no width to draw
        }
        // No half-turn between neighbours where the line runs towards the eye.
        if across.dot(previous) < 0.0 {
            across = -across;
        }
        previous = across;
        let left = m.vertex(p - half_width * across, towards_eye);
        let right = m.vertex(p + half_width * across, towards_eye);
        pairs.push((left, right));
    }
    for w in pairs.windows(2) {
        let ((l0, r0), (l1, r1)) = (w[0], w[1]);
        // Each triangle wound to face the eye (the cross direction may have been turned).
        for [a, b, c] in [[l0, r0, r1], [l0, r1, l1]] {
            let [pa, pb, pc] = [a, b, c].map(|i| Vec3::from(m.positions[i as usize]));
            if (pb - pa).cross(pc - pa).dot(eye - pa) >= 0.0 {
                m.triangle(a, b, c);
            } else {
                m.triangle(a, c, b);
            }
        }
    }
    m
}

/// A flat disc of radius 1 in the plane z = 0, facing +z (one-sided: a decal, not a solid),
/// `segments` round: the ground shadow, whose shader fades it out towards the edge.
pub fn flat_disc(segments: u32) -> Mesh {
    let n = segments.max(3);
    let mut m = Mesh::default();
    let centre = m.vertex(Vec3::ZERO, Vec3::Z);
    let rim: Vec<u32> = (0..n)
        .map(|k| {
            let (s, c) = (TAU * k as f32 / n as f32).sin_cos();
            m.vertex(Vec3::new(c, s, 0.0), Vec3::Z)
        })
        .collect();
    for k in 0..n as usize {
        m.triangle(centre, rim[k], rim[(k + 1) % n as usize]);
    }
    m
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
        check_closed(&m);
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

    /// Closed: every edge (by position) is met once in each direction (triangles of a union
    /// of closed solids included).
    fn check_closed(m: &Mesh) {
        use std::collections::HashMap;
        let key = |i: u32| {
            Vec3::from(m.positions[i as usize])
                .to_array()
                .map(|x| (x * 1e5).round() as i64)
        };
        let mut edges: HashMap<([i64; 3], [i64; 3]), i32> = HashMap::new();
        for t in m.indices.chunks_exact(3) {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                let (ka, kb) = (key(a), key(b));
                if ka == kb {
                    continue;
                }
                *edges.entry((ka, kb)).or_default() += 1;
                *edges.entry((kb, ka)).or_default() -= 1;
            }
        }
        let open = edges.values().filter(|&&n| n != 0).count();
        assert_eq!(open, 0, "{open} open edge directions");
        assert!(!m.indices.is_empty());
    }

    #[test]
    fn the_closedness_check_finds_a_hole() {
        let mut m = cylinder(1.0, 0.0, 1.0, 8);
        m.indices.truncate(m.indices.len() - 3);
        let caught = std::panic::catch_unwind(|| check_closed(&m));
        assert!(caught.is_err());
        check_closed(&cylinder(1.0, 0.0, 1.0, 8));
    }

    #[test]
    fn the_sectors_are_closed_and_make_up_the_disc_between_them() {
        let (r, t) = (0.12, 0.005);
        let a = disc_sectors(r, t, 8, 0, 12);
        let b = disc_sectors(r, t, 8, 1, 12);
        for m in [&a, &b] {
            check_normals(m);
            check_winding(m);
            check_closed(m);
            let (lo, hi) = m.bounds();
            assert!((lo.z + 0.5 * t).abs() < 1e-7 && (hi.z - 0.5 * t).abs() < 1e-7);
            assert!(hi.x <= r + 1e-6 && hi.y <= r + 1e-6);
        }
        // Half the disc each; together the 96-gon's volume.
        let n = 96.0;
        let whole = 0.5 * n * r * r * (TAU / n).sin() * t;
        let (va, vb) = (a.signed_volume(), b.signed_volume());
        assert!((va - 0.5 * whole).abs() / whole < 1e-4, "{va} vs {whole}");
        assert!((va - vb).abs() / whole < 1e-4);
        // Sector k spans [k, k + 1) · 45° from the body x axis: the even ones in `a`.
        for (m, parity) in [(&a, 0), (&b, 1)] {
            for tri in m.indices.chunks_exact(3) {
                let centroid: Vec3 = tri
                    .iter()
                    .map(|&i| Vec3::from(m.positions[i as usize]))
                    .sum::<Vec3>()
                    / 3.0;
                if centroid.truncate().length() < 1e-3 * r {
                    continue;
                }
                let angle = centroid.y.atan2(centroid.x).rem_euclid(TAU);
                let in_sectors = angle / (TAU / 8.0);
                if (in_sectors - in_sectors.round()).abs() < 1e-4 {
                    continue; // a radial side, on the boundary itself
                }
                let sector = in_sectors.floor() as u32;
                assert_eq!(
                    sector % 2,
                    parity,
                    "triangle at {angle} rad in sector {sector}"
                );
            }
        }
    }

    #[test]
    fn the_rim_is_a_closed_ring() {
        let m = ring(0.8, 1.0, -0.1, 0.2, 96);
        check_normals(&m);
        check_winding(&m);
        check_closed(&m);
        let polygon = |radius: f32| 48.0 * radius * radius * (TAU / 96.0).sin();
        let exact = (polygon(1.0) - polygon(0.8)) * 0.3;
        assert!((m.signed_volume() - exact).abs() / exact < 1e-4);
        // The inner wall faces the axis.
        for (p, n) in m.positions.iter().zip(&m.normals) {
            let (p, n) = (Vec3::from(*p), Vec3::from(*n));
            if n.z == 0.0 {
                let rho = p.truncate().length();
                let facing = n.truncate().dot(p.truncate()) / rho;
                let expected = if (rho - 0.8).abs() < 1e-5 { -1.0 } else { 1.0 };
                assert!((facing - expected).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn the_bearing_housing_is_closed_with_flanges() {
        let m = bearing(48);
        check_normals(&m);
        check_winding(&m);
        check_closed(&m);
        let area = |radius: f32| 24.0 * radius * radius * (TAU / 48.0).sin();
        let exact = area(1.0) * 2.0 * BEARING_FLANGE
            + area(BEARING_BODY_RADIUS) * (1.0 - 2.0 * BEARING_FLANGE);
        assert!((m.signed_volume() - exact).abs() / exact < 1e-4);
        let (lo, hi) = m.bounds();
        assert!(lo.z.abs() < 1e-7 && (hi.z - 1.0).abs() < 1e-7 && (hi.x - 1.0).abs() < 1e-6);
    }

    #[test]
    fn a_straight_tube_is_a_closed_cylinder() {
        let m = tube(
            &[
                Vec3::ZERO,
                Vec3::new(0.0, 0.0, 1.0),
                Vec3::new(0.0, 0.0, 3.0),
            ],
            0.5,
            64,
        );
        check_normals(&m);
        check_winding(&m);
        check_closed(&m);
        let c = cylinder(0.5, 0.0, 3.0, 64);
        assert!((m.signed_volume() - c.signed_volume()).abs() < 1e-4);
    }

    #[test]
    fn a_tube_follows_a_helix_at_its_radius() {
        let points: Vec<Vec3> = (0..=200)
            .map(|i| {
                let a = 0.05 * i as f32;
                Vec3::new(a.cos(), a.sin(), 0.1 * a)
            })
            .collect();
        let r = 0.05;
        let m = tube(&points, r, 8);
        check_normals(&m);
        check_winding(&m);
        check_closed(&m);
        // Every vertex but the two cap centres is r from the polyline (its nearest point),
        // within the bends' sag.
        let mut on_the_line = 0;
        for p in &m.positions {
            let p = Vec3::from(*p);
            let nearest = points
                .windows(2)
                .map(|s| {
                    let d = s[1] - s[0];
                    let u = ((p - s[0]).dot(d) / d.length_squared()).clamp(0.0, 1.0);
                    (s[0] + u * d - p).length()
                })
                .fold(f32::INFINITY, f32::min);
            assert!(nearest <= r * 1.001 + 1e-6, "{nearest}");
            if nearest < 1e-6 {
                on_the_line += 1;
            } else {
                assert!(nearest >= 0.99 * r, "{nearest}");
            }
        }
        assert_eq!(on_the_line, 2, "the cap centres");
        // A tube of 201 rings of 8, two caps of 8 + 1.
        assert_eq!(m.positions.len(), 201 * 8 + 2 * 9);
        assert!(m.signed_volume() > 0.0);
    }

    #[test]
    fn a_tube_skips_repeated_points_and_needs_two() {
        assert!(tube(&[], 0.1, 8).indices.is_empty());
        assert!(tube(&[Vec3::ONE], 0.1, 8).indices.is_empty());
        assert!(tube(&[Vec3::ONE, Vec3::ONE], 0.1, 8).indices.is_empty());
        assert!(tube(&[Vec3::ZERO, Vec3::X], 0.0, 8).indices.is_empty());
        let m = tube(
            &[
                Vec3::ZERO,
                Vec3::ZERO,
                Vec3::X,
                Vec3::X,
                Vec3::new(f32::NAN, 0.0, 0.0),
            ],
            0.1,
            8,
        );
        assert_eq!(m.positions.len(), 2 * 8 + 2 * 9);
        check_closed(&m);
    }

    #[test]
    fn the_shadow_disc_faces_up() {
        let m = flat_disc(32);
        check_normals(&m);
        check_winding(&m);
        assert!(m.normals.iter().all(|n| *n == [0.0, 0.0, 1.0]));
        let (lo, hi) = m.bounds();
        assert!(lo.z == 0.0 && hi.z == 0.0 && (hi.x - 1.0).abs() < 1e-6);
        // Its area: the 32-gon's.
        let area: f32 = m
            .indices
            .chunks_exact(3)
            .map(|t| {
                let [a, b, c] = [t[0], t[1], t[2]].map(|i| Vec3::from(m.positions[i as usize]));
                0.5 * (b - a).cross(c - a).z
            })
            .sum();
        assert!((area - 16.0 * (TAU / 32.0).sin()).abs() < 1e-5);
    }

    #[test]
    fn every_solid_the_renderer_draws_is_closed_and_outward() {
        use crate::scene::renderer::{MeshKind, mesh_of};
        for kind in [
            MeshKind::Cylinder,
            MeshKind::Sphere,
            MeshKind::Arrow,
            MeshKind::Cone,
            MeshKind::Bearing,
            MeshKind::DiscEven,
            MeshKind::DiscOdd,
            MeshKind::DiscRim,
        ] {
            let m = mesh_of(kind, 0.12);
            check_normals(&m);
            check_winding(&m);
            if kind != MeshKind::Sphere {
                // (The UV sphere's poles are fans of zero-length edges.)
                check_closed(&m);
            }
            assert!(m.signed_volume() > 0.0, "{kind:?}");
        }
        // The disc's three parts fill the disc of radius r and the rim's thickness round it.
        let r = 0.12;
        let (lo, hi) = mesh_of(MeshKind::DiscRim, r).bounds();
        assert!((hi.x - r).abs() < 1e-6 && (lo.x + r).abs() < 1e-6);
        let (_, sectors_hi) = mesh_of(MeshKind::DiscEven, r).bounds();
        assert!(sectors_hi.z < hi.z, "the rim stands out of the face");
    }

    #[test]
    fn a_ribbon_faces_the_eye_at_its_width() {
        let points: Vec<Vec3> = (0..=100)
            .map(|i| {
                let a = 0.06 * i as f32;
                Vec3::new(a.cos(), a.sin(), 0.2 * a)
            })
            .collect();
        let eye = Vec3::new(3.0, -4.0, 2.0);
        let w = 0.01;
        let m = ribbon(&points, w, eye);
        check_normals(&m);
        check_winding(&m);
        assert_eq!(m.positions.len(), 2 * points.len());
        assert_eq!(m.triangle_count(), 2 * (points.len() - 1));
        for t in m.indices.chunks_exact(3) {
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| Vec3::from(m.positions[i as usize]));
            let face = (b - a).cross(c - a);
            assert!(
                face.dot(eye - a) > 0.0,
                "a triangle turned away from the eye"
            );
        }
        // Each pair of vertices straddles its point, 2w apart.
        for (k, pair) in m.positions.chunks_exact(2).enumerate() {
            let (l, r) = (Vec3::from(pair[0]), Vec3::from(pair[1]));
            assert!(((l + r) * 0.5 - points[k]).length() < 1e-6);
            assert!(((r - l).length() - 2.0 * w).abs() < 1e-6);
        }
        assert!(ribbon(&points[..1], w, eye).indices.is_empty());
        assert!(ribbon(&points, 0.0, eye).indices.is_empty());
    }
}
