// Draws the scene's colour target into egui's render pass (already gamma-encoded: copied as
// it is). One triangle covering the viewport that egui sets to the callback's rectangle.

@group(0) @binding(0) var scene_texture: texture_2d<f32>;
@group(0) @binding(1) var scene_sampler: sampler;

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> VsOut {
    var out: VsOut;
    let x = f32((i << 1u) & 2u);
    let y = f32(i & 2u);
    out.clip = vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
    out.uv = vec2<f32>(x, y);
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    return textureSample(scene_texture, scene_sampler, in.uv);
}

// The same copy with FXAA (Lottes' compact variant): for a scene target drawn without
// multisampling (the web build on a software rasterizer), edges are smoothed along their
// direction from the luma of the 3×3 neighbourhood corners. The target is gamma-encoded, as
// FXAA expects. One fragment per target pixel: the callback's rectangle is the target's size.
const FXAA_SPAN_MAX: f32 = 8.0;
const FXAA_REDUCE_MUL: f32 = 1.0 / 8.0;
const FXAA_REDUCE_MIN: f32 = 1.0 / 128.0;

fn luma(rgb: vec3<f32>) -> f32 {
    return dot(rgb, vec3<f32>(0.299, 0.587, 0.114));
}

fn tap(uv: vec2<f32>) -> vec3<f32> {
    return textureSampleLevel(scene_texture, scene_sampler, uv, 0.0).rgb;
}

@fragment
fn fs_fxaa(in: VsOut) -> @location(0) vec4<f32> {
    let texel = 1.0 / vec2<f32>(textureDimensions(scene_texture, 0));
    let uv = in.uv;
    let centre = textureSampleLevel(scene_texture, scene_sampler, uv, 0.0);
    let l_nw = luma(tap(uv + vec2<f32>(-1.0, -1.0) * texel));
    let l_ne = luma(tap(uv + vec2<f32>(1.0, -1.0) * texel));
    let l_sw = luma(tap(uv + vec2<f32>(-1.0, 1.0) * texel));
    let l_se = luma(tap(uv + vec2<f32>(1.0, 1.0) * texel));
    let l_m = luma(centre.rgb);
    let l_min = min(l_m, min(min(l_nw, l_ne), min(l_sw, l_se)));
    let l_max = max(l_m, max(max(l_nw, l_ne), max(l_sw, l_se)));
    var dir = vec2<f32>(-((l_nw + l_ne) - (l_sw + l_se)), (l_nw + l_sw) - (l_ne + l_se));
    let reduce = max((l_nw + l_ne + l_sw + l_se) * (0.25 * FXAA_REDUCE_MUL), FXAA_REDUCE_MIN);
    let scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
    dir = clamp(dir * scale, vec2<f32>(-FXAA_SPAN_MAX), vec2<f32>(FXAA_SPAN_MAX)) * texel;
    let a = 0.5 * (tap(uv + dir * (1.0 / 3.0 - 0.5)) + tap(uv + dir * (2.0 / 3.0 - 0.5)));
    let b = 0.5 * a + 0.25 * (tap(uv - 0.5 * dir) + tap(uv + 0.5 * dir));
    let l_b = luma(b);
    if l_b < l_min || l_b > l_max {
        return vec4<f32>(a, centre.a);
    }
    return vec4<f32>(b, centre.a);
}
