// The uniform cell grid and neighbour-list entries.
#import params

// A neighbour-list entry holds the neighbour's index in its low 27 bits and, in the top 5, which
// periodic image of it is meant: code = (sx+1) + 3 (sy+1) + 9 (sz+1), s in {-1, 0, 1} per axis.
const INDEX_BITS: u32 = 27u;
const INDEX_MASK: u32 = 0x07ffffffu;
const SAME_IMAGE: u32 = 13u;

fn cell_coord(p: vec3<f32>) -> vec3<i32> {
    let c = vec3<i32>(floor(p * params.inv_cell.xyz));
    return clamp(c, vec3<i32>(0), vec3<i32>(params.dims.xyz) - vec3<i32>(1));
}

fn cell_id(c: vec3<i32>) -> u32 {
    return u32(c.x) + params.dims.x * (u32(c.y) + params.dims.y * u32(c.z));
}

fn entry_index(e: u32) -> u32 {
    return e & INDEX_MASK;
}

fn image_code(s: vec3<i32>) -> u32 {
    return u32(s.x + 1) + 3u * u32(s.y + 1) + 9u * u32(s.z + 1);
}

// Offset (m) to add to the neighbour's stored position to get the image the entry means.
fn entry_shift(e: u32) -> vec3<f32> {
    let c = e >> INDEX_BITS;
    let s = vec3<i32>(i32(c % 3u), i32((c / 3u) % 3u), i32(c / 9u)) - vec3<i32>(1);
    return vec3<f32>(s) * params.length.xyz;
}

// Neighbour cell `c + d` on one axis: the wrapped coordinate and the image shift (-1, 0, 1), or
// shift 2 where the cell lies outside a non-periodic domain.
fn neighbour_cell(c: i32, d: i32, n: i32, periodic: bool) -> vec2<i32> {
    let x = c + d;
    if (x < 0) {
        if (periodic) { return vec2<i32>(x + n, -1); }
        return vec2<i32>(0, 2);
    }
    if (x >= n) {
        if (periodic) { return vec2<i32>(x - n, 1); }
        return vec2<i32>(0, 2);
    }
    return vec2<i32>(x, 0);
}
