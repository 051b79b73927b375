// Fills the callback's rectangle with one colour, without blending: plot backgrounds on the
// web (ui::plot_background). One triangle covering the viewport egui sets to the rectangle.

// 16 bytes: the colour, gamma-encoded as egui's target expects (WebGL: uniform blocks are
// padded to 16 bytes, as the Rust side's [f32; 4] is).
@group(0) @binding(0) var<uniform> fill_color: vec4<f32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let x = f32((i << 1u) & 2u);
    let y = f32(i & 2u);
    return vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return fill_color;
}
