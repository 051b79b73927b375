// The 3D scene: Lambert diffuse + Blinn–Phong specular, written to a non-sRGB target, so the
// shader encodes linear colour to sRGB itself (egui composites in gamma space).
// Uniform structs are padded to 16 bytes (WebGL2); the Rust side mirrors them exactly.

struct Globals {
    view_proj: mat4x4<f32>,
    camera_pos: vec4<f32>,   // xyz; w unused (padding)
    light_dir: vec4<f32>,    // towards the light, xyz; w unused (padding)
};

struct Draw {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>, // inverse transpose of model's 3×3, in a mat4 for alignment
    color: vec4<f32>,           // linear RGB, alpha
};

@group(0) @binding(0) var<uniform> globals: Globals;
@group(1) @binding(0) var<uniform> draw: Draw;

struct VsIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
};

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
};

@vertex
fn vs_main(v: VsIn) -> VsOut {
    var out: VsOut;
    let world = draw.model * vec4<f32>(v.position, 1.0);
    out.clip = globals.view_proj * world;
    out.world_pos = world.xyz;
    out.normal = (draw.normal_matrix * vec4<f32>(v.normal, 0.0)).xyz;
    return out;
}

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

@fragment
fn fs_main(in: VsOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal);
    if (!front) {
        n = -n;
    }
    let l = normalize(globals.light_dir.xyz);
    let v = normalize(globals.camera_pos.xyz - in.world_pos);
    let diffuse = max(dot(n, l), 0.0);
    let h = normalize(l + v);
    let specular = pow(max(dot(n, h), 0.0), 48.0) * select(0.0, 1.0, diffuse > 0.0);
    let linear = draw.color.rgb * (0.22 + 0.78 * diffuse) + vec3<f32>(0.3 * specular);
    return vec4<f32>(linear_to_srgb(clamp(linear, vec3<f32>(0.0), vec3<f32>(1.0))), draw.color.a);
}

// The disc's soft shadow on the ground: a flat unit disc (mapped onto the shadow's ellipse by
// the model matrix), black, its alpha fading from the centre to nothing at the edge.
struct ShadowOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) local: vec2<f32>,
};

@vertex
fn vs_shadow(v: VsIn) -> ShadowOut {
    var out: ShadowOut;
    out.clip = globals.view_proj * (draw.model * vec4<f32>(v.position, 1.0));
    out.local = v.position.xy;
    return out;
}

@fragment
fn fs_shadow(in: ShadowOut) -> @location(0) vec4<f32> {
    let fade = 1.0 - smoothstep(0.3, 1.0, length(in.local));
    return vec4<f32>(linear_to_srgb(draw.color.rgb), draw.color.a * fade);
}
