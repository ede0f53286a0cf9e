// Reorders a particle array into cell order: dst[i] = src[perm[i]]. Elements are WIDTH 32-bit
// words (1 for u32/f32 arrays, 4 for vec4 arrays), moved as bit patterns; one thread per word.
#import index
#import params

override WIDTH: u32 = 1u;

@group(0) @binding(1) var<storage, read> perm: array<u32>;
@group(0) @binding(2) var<storage, read> src: array<u32>;
@group(0) @binding(3) var<storage, read_write> dst: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let w = thread_index(gid, nwg);
    let i = w / WIDTH;
    if (i >= params.particles) {
        return;
    }
    dst[w] = src[perm[i] * WIDTH + w % WIDTH];
}
