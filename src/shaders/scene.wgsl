// The 3D scene: lit instanced solids (cylinders, cones; thin lines are thin cylinders).
// Colours are sRGB-encoded throughout (the offscreen target is Rgba8Unorm, like egui's own
// framebuffer on the web).

struct Uniforms {
    clip_from_world: mat4x4<f32>,
    // Direction towards the light, world space (w unused).
    light: vec4<f32>,
    // Eye position, world space (w unused).
    eye: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

struct SolidIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // world_from_model, by columns.
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    // Normal matrix (inverse transpose of the model's 3x3), by columns.
    @location(6) n0: vec3<f32>,
    @location(7) n1: vec3<f32>,
    @location(8) n2: vec3<f32>,
    @location(9) color: vec4<f32>,
};

struct SolidOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) world: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_solid(v: SolidIn) -> SolidOut {
    let world_from_model = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let world = world_from_model * vec4<f32>(v.position, 1.0);
    var out: SolidOut;
    out.clip = u.clip_from_world * world;
    out.normal = mat3x3<f32>(v.n0, v.n1, v.n2) * v.normal;
    out.world = world.xyz;
    out.color = v.color;
    return out;
}

@fragment
fn fs_solid(in: SolidOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal);
    if !front {
        n = -n;
    }
    let to_light = normalize(u.light.xyz);
    let to_eye = normalize(u.eye.xyz - in.world);
    let diffuse = max(dot(n, to_light), 0.0);
    let half_way = normalize(to_light + to_eye);
    let specular = pow(max(dot(n, half_way), 0.0), 40.0) * 0.35;
    // A little rim light so silhouettes read against the dark background.
    let rim = pow(1.0 - max(dot(n, to_eye), 0.0), 3.0) * 0.15;
    let rgb = in.color.rgb * (0.32 + 0.68 * diffuse) + vec3<f32>(specular + rim);
    // Premultiplied alpha.
    return vec4<f32>(min(rgb, vec3<f32>(1.0)) * in.color.a, in.color.a);
}
