// Neighbour lists (CSR) from the cell grid. Two pipelines from this file: FILL = false counts each
// particle's neighbours into `nbr_offset[i]` (then scanned into offsets); FILL = true writes the
// entries of particle i from `nbr_offset[i]` on. A neighbour is any other particle, or periodic
// image, closer than the search radius. Candidate order is fixed (cells in z, y, x order, cell
// contents in sorted order), so lists are reproducible.
#import index
#import cells
#import chunk

override FILL: bool = false;

@group(0) @binding(1) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read> cell_start: array<u32>;
@group(0) @binding(3) var<storage, read_write> nbr_offset: array<u32>;
@group(1) @binding(1) var<storage, read_write> nbr_list: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let t = thread_index(gid, nwg);
    if (t >= chunk.count) {
        return;
    }
    let i = chunk.first + t;
    let pi = pos[i].xyz;
    let c = cell_coord(pi);
    let n = vec3<i32>(params.dims.xyz);
    let per = params.periodic.xyz == vec3<u32>(1u);
    let r2max = params.sph.y;
    var k = 0u;
    if (FILL) {
        k = nbr_offset[i] - chunk.base;
    }
    var count = 0u;
    for (var dz = -1; dz <= 1; dz = dz + 1) {
        let z = neighbour_cell(c.z, dz, n.z, per.z);
        if (z.y == 2) { continue; }
        for (var dy = -1; dy <= 1; dy = dy + 1) {
            let y = neighbour_cell(c.y, dy, n.y, per.y);
            if (y.y == 2) { continue; }
            let row = u32(n.x) * (u32(y.x) + u32(n.y) * u32(z.x));
            // Along x the three cells are one contiguous range unless x is periodic.
            var segments = 1;
            if (per.x) { segments = 3; }
            for (var s = 0; s < segments; s = s + 1) {
                var a: u32;
                var b: u32;
                var sx = 0;
                if (per.x) {
                    let x = neighbour_cell(c.x, s - 1, n.x, true);
                    sx = x.y;
                    a = cell_start[row + u32(x.x)];
                    b = cell_start[row + u32(x.x) + 1u];
                } else {
                    a = cell_start[row + u32(max(c.x - 1, 0))];
                    b = cell_start[row + u32(min(c.x + 1, n.x - 1)) + 1u];
                }
                let shift = vec3<i32>(sx, y.y, z.y);
                let off = vec3<f32>(shift) * params.length.xyz;
                let code = image_code(shift) << INDEX_BITS;
                for (var j = a; j < b; j = j + 1u) {
                    let d = pi - (pos[j].xyz + off);
                    if (dot(d, d) < r2max && j != i) {
                        if (FILL) {
                            nbr_list[k] = j | code;
                            k = k + 1u;
                        }
                        count = count + 1u;
                    }
                }
            }
        }
    }
    if (!FILL) {
        nbr_offset[i] = count;
    }
}
