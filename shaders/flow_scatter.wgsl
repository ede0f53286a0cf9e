// Index lists for the flow, step 2 (after the scans of the marks): the sorted indices of the
// moving particles and of the solids next to them.
#import index
#import params
#import particle_entry

@group(0) @binding(14) var<storage, read> mark_mobile: array<u32>;
@group(0) @binding(15) var<storage, read> mark_wall: array<u32>;
@group(0) @binding(16) var<storage, read_write> mobile_idx: array<u32>;
@group(0) @binding(17) var<storage, read_write> wall_idx: array<u32>;

fn per_particle(i: u32) {
    // The marks were scanned in place: a particle is marked where its offset steps up.
    let m = mark_mobile[i];
    if (mark_mobile[i + 1u] > m) {
        mobile_idx[m] = i;
    }
    let w = mark_wall[i];
    if (mark_wall[i + 1u] > w) {
        wall_idx[w] = i;
    }
}
