//! How the [`Scene`](crate::scene::Scene) is drawn: a wgpu pipeline (WGSL shaders, depth
//! buffer, MSAA, simple lighting) behind an egui_wgpu paint callback. What a frame draws is
//! plain data ([`GpuFrame`], in `frame`); the meshes are in `mesh`.
//!
//! The GPU objects live in [`SceneRenderer`], stored in egui_wgpu's `callback_resources`
//! (they must outlive egui's render pass). Each frame the app adds a [`SceneCallback`]
//! carrying a plain snapshot ([`GpuFrame`]); its `prepare` renders the scene into an
//! offscreen colour + depth target with our own render pass, and its `paint` copies that
//! picture into egui's pass. Drawing offscreen keeps the depth buffer and multisampling ours,
//! so the same code works whatever egui's own pass has (native, WebGPU, WebGL2, and the
//! test renderer, which has no depth attachment).

use core::mem::size_of;

use bytemuck::{Pod, Zeroable};
use eframe::egui;
use eframe::egui_wgpu::{self, wgpu};
use glam::Vec3;
use wgpu::util::DeviceExt as _;

mod frame;
mod mesh;
pub use frame::{GpuFrame, Instance};
use mesh::{MeshVertex, cone_mesh, cylinder_mesh};

const PICTURE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;

#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct Uniforms {
    clip_from_world: [[f32; 4]; 4],
    light: [f32; 4],
    eye: [f32; 4],
}

/// The paint callback: one frame's snapshot and the size of its picture.
pub struct SceneCallback {
    /// What to draw.
    pub frame: GpuFrame,
    /// The size of the view in physical pixels.
    pub size_px: [u32; 2],
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &egui_wgpu::ScreenDescriptor,
        egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(renderer) = callback_resources.get_mut::<SceneRenderer>() {
            renderer.prepare(device, queue, egui_encoder, &self.frame, self.size_px);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = callback_resources.get::<SceneRenderer>() {
            renderer.paint(render_pass);
        }
    }
}

struct Mesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

struct Target {
    size: [u32; 2],
    multisampled: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
    picture: wgpu::TextureView,
    blit_bind_group: wgpu::BindGroup,
}

/// The GPU side of the 3D view: pipelines, meshes, buffers and the offscreen target.
pub struct SceneRenderer {
    solid_pipeline: wgpu::RenderPipeline,
    translucent_pipeline: wgpu::RenderPipeline,
    blit_pipeline: wgpu::RenderPipeline,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    uniforms: wgpu::Buffer,
    uniform_bind_group: wgpu::BindGroup,
    cylinder: Mesh,
    cone: Mesh,
    instances: wgpu::Buffer,
    sample_count: u32,
    target: Option<Target>,
    counts: [u32; 3],
}

impl SceneRenderer {
    /// Creates the pipelines for drawing into a framebuffer of `target_format`.
    #[must_use]
    #[allow(clippy::too_many_lines)] // one wgpu descriptor after another; read top to bottom
    pub fn new(
        adapter: &wgpu::Adapter,
        device: &wgpu::Device,
        target_format: wgpu::TextureFormat,
    ) -> Self {
        // 4× MSAA on a GPU; none on a software rasterizer (SwiftShader, lavapipe), which
        // pays for every sample on the CPU the UI also runs on.
        let software = adapter.get_info().device_type == wgpu::DeviceType::Cpu;
        let candidates: &[u32] = if software { &[1] } else { &[4, 1] };
        let sample_count = candidates
            .iter()
            .copied()
            .find(|&n| {
                let ok = |f| {
                    adapter
                        .get_texture_format_features(f)
                        .flags
                        .sample_count_supported(n)
                };
                ok(PICTURE_FORMAT) && ok(DEPTH_FORMAT)
            })
            .unwrap_or(1);

        let scene_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("fluxgate scene"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shaders/scene.wgsl").into()),
        });
        let blit_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("fluxgate blit"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shaders/blit.wgsl").into()),
        });

        let uniform_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("fluxgate uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("fluxgate uniforms"),
            size: size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniform_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("fluxgate uniforms"),
            layout: &uniform_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        let scene_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("fluxgate scene"),
            bind_group_layouts: &[Some(&uniform_layout)],
            immediate_size: 0,
        });

        let solid_buffers = [
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<MeshVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<Instance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &wgpu::vertex_attr_array![
                    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
                    6 => Float32x3, 7 => Float32x3, 8 => Float32x3, 9 => Float32x4,
                ],
            }),
        ];
        let multisample = wgpu::MultisampleState {
            count: sample_count,
            ..Default::default()
        };
        let depth = |write: bool| wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(write),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        };
        let pipeline = |label: &str, cull_mode: Option<wgpu::Face>, depth_write: bool| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&scene_layout),
                vertex: wgpu::VertexState {
                    module: &scene_shader,
                    entry_point: Some("vs_solid"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &solid_buffers,
                },
                primitive: wgpu::PrimitiveState {
                    cull_mode,
                    ..Default::default()
                },
                depth_stencil: Some(depth(depth_write)),
                multisample,
                fragment: Some(wgpu::FragmentState {
                    module: &scene_shader,
                    entry_point: Some("fs_solid"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: PICTURE_FORMAT,
                        blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let solid_pipeline = pipeline("fluxgate solids", Some(wgpu::Face::Back), true);
        // The housing: both faces, no depth writes, drawn last.
        let translucent_pipeline = pipeline("fluxgate translucent", None, false);
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("fluxgate blit"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("fluxgate blit"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });
        let blit_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("fluxgate blit"),
            layout: Some(&blit_pipeline_layout),
            vertex: wgpu::VertexState {
                module: &blit_shader,
                entry_point: Some("vs_blit"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &blit_shader,
                entry_point: Some(if target_format.is_srgb() {
                    "fs_blit_decode"
                } else {
                    "fs_blit"
                }),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("fluxgate picture"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });

        Self {
            solid_pipeline,
            translucent_pipeline,
            blit_pipeline,
            blit_layout,
            sampler,
            uniforms,
            uniform_bind_group,
            cylinder: upload_mesh(device, "cylinder", &cylinder_mesh()),
            cone: upload_mesh(device, "cone", &cone_mesh()),
            instances: vertex_buffer(device, "fluxgate instances", 64 * size_of::<Instance>()),
            sample_count,
            target: None,
            counts: [0; 3],
        }
    }

    /// The MSAA sample count in use (4 where the formats allow it, else 1).
    #[must_use]
    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    fn ensure_target(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        if self.target.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let texture = |label, format, sample_count, usage| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d {
                        width: size[0],
                        height: size[1],
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let attachment = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let picture = texture(
            "fluxgate picture",
            PICTURE_FORMAT,
            1,
            attachment | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let multisampled = (self.sample_count > 1).then(|| {
            texture(
                "fluxgate picture (multisampled)",
                PICTURE_FORMAT,
                self.sample_count,
                attachment,
            )
        });
        let depth = texture(
            "fluxgate depth",
            DEPTH_FORMAT,
            self.sample_count,
            attachment,
        );
        let blit_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("fluxgate blit"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&picture),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        self.target = Some(Target {
            size,
            multisampled,
            depth,
            picture,
            blit_bind_group,
        });
    }

    /// Uploads `frame` and renders it into the offscreen picture of `size_px`.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        frame: &GpuFrame,
        size_px: [u32; 2],
    ) {
        let max_side = device.limits().max_texture_dimension_2d;
        let size = size_px.map(|s| s.clamp(1, max_side));
        self.ensure_target(device, size);

        let light =
            (frame.eye.normalize_or_zero() + Vec3::new(0.3, -0.4, -0.8)).normalize_or_zero();
        let uniforms = Uniforms {
            clip_from_world: frame.clip_from_world.to_cols_array_2d(),
            light: light.extend(0.0).to_array(),
            eye: frame.eye.extend(1.0).to_array(),
        };
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));

        let all: Vec<Instance> = [&frame.cylinders, &frame.cones, &frame.translucent_cylinders]
            .into_iter()
            .flatten()
            .copied()
            .collect();
        grow(
            device,
            &mut self.instances,
            "fluxgate instances",
            bytemuck::cast_slice(&all),
        );
        queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&all));
        self.counts = [
            frame.cylinders.len(),
            frame.cones.len(),
            frame.translucent_cylinders.len(),
        ]
        .map(|n| u32::try_from(n).unwrap_or(u32::MAX));

        let Some(target) = &self.target else {
            return;
        };
        let [r, g, b, a] = frame.background.map(f64::from);
        let (view, resolve_target) = match &target.multisampled {
            Some(ms) => (ms, Some(&target.picture)),
            None => (&target.picture, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("fluxgate scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &target.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let [cylinders, cones, translucent] = self.counts;
        pass.set_bind_group(0, &self.uniform_bind_group, &[]);
        pass.set_vertex_buffer(1, self.instances.slice(..));

        pass.set_pipeline(&self.solid_pipeline);
        draw_mesh(&mut pass, &self.cylinder, 0..cylinders);
        draw_mesh(&mut pass, &self.cone, cylinders..cylinders + cones);

        pass.set_pipeline(&self.translucent_pipeline);
        let start = cylinders + cones;
        draw_mesh(&mut pass, &self.cylinder, start..start + translucent);
    }

    /// Copies the picture into egui's render pass (whose viewport egui has set to the view).
    pub fn paint(&self, render_pass: &mut wgpu::RenderPass<'static>) {
        let Some(target) = &self.target else {
            return;
        };
        render_pass.set_pipeline(&self.blit_pipeline);
        render_pass.set_bind_group(0, &target.blit_bind_group, &[]);
        render_pass.draw(0..3, 0..1);
    }
}

fn draw_mesh(pass: &mut wgpu::RenderPass<'_>, mesh: &Mesh, instances: core::ops::Range<u32>) {
    if instances.is_empty() {
        return;
    }
    pass.set_vertex_buffer(0, mesh.vertices.slice(..));
    pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint16);
    pass.draw_indexed(0..mesh.index_count, 0, instances);
}

fn vertex_buffer(device: &wgpu::Device, label: &str, bytes: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: bytes.max(16) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Replaces `buffer` by a larger one when `data` does not fit.
fn grow(device: &wgpu::Device, buffer: &mut wgpu::Buffer, label: &str, data: &[u8]) {
    if data.len() as u64 > buffer.size() {
        *buffer = vertex_buffer(device, label, data.len().next_power_of_two());
    }
}

fn upload_mesh(
    device: &wgpu::Device,
    label: &str,
    (vertices, indices): &(Vec<MeshVertex>, Vec<u16>),
) -> Mesh {
    Mesh {
        vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(vertices),
            usage: wgpu::BufferUsages::VERTEX,
        }),
        indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(indices),
            usage: wgpu::BufferUsages::INDEX,
        }),
        index_count: u32::try_from(indices.len()).unwrap_or(0),
    }
}
