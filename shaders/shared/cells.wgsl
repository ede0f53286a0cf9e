// The uniform cell grid and neighbour-list entries.
#import params

// A neighbour-list entry holds the neighbour's index in its low 27 bits and, in the top 5, which
// periodic image of it is meant: code = (sx+1) + 3 (sy+1) + 9 (sz+1), s in {-1, 0, 1} per axis.
const INDEX_BITS: u32 = 27u;
const INDEX_MASK: u32 = 0x07ffffffu;
const SAME_IMAGE: u32 = 13u;

fn cell_coord(p: vec3<f32>) -> vec3<i32> {
    let c = vec3<i32>(floor(p * params.inv_cell.xyz));
    return clamp(c, vec3<i32>(0), vec3<i32>(params.dims) - vec3<i32>(1));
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

// Neighbour cell `c + d` on one axis (|d| <= reach <= the axis's cells where it is periodic):
// the wrapped coordinate and the image shift (-1, 0, 1), or shift 2 where the cell lies outside
// a non-periodic domain.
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

// Sorted slot range of every cell: cell c holds slots cell_start[c] .. cell_start[c + 1].
@group(0) @binding(24) var<storage, read> cell_start: array<u32>;

// One contiguous range of candidate neighbours and the image shift it carries.
struct Segment {
    a: u32,
    b: u32,
    // image offset (m) to add to the candidates' positions, and its entry code bits
    offset: vec3<f32>,
    code: u32,
}

// Candidates around cell c come in segments: rows of x-adjacent cells, w = 2 reach + 1 of them
// along y by w along z, each row one contiguous range unless x is periodic (then every cell is
// a segment of its own: w^3).
fn segment_count() -> u32 {
    let w = 2u * params.reach + 1u;
    if (params.periodic.x == 1u) {
        return w * w * w;
    }
    return w * w;
}

// Segment s of the candidates around cell c; empty (a == b) where it lies outside the domain.
fn cell_segment(c: vec3<i32>, s: u32) -> Segment {
    var out: Segment;
    out.a = 0u;
    out.b = 0u;
    let n = vec3<i32>(params.dims);
    let per = params.periodic.xyz == vec3<u32>(1u);
    let reach = i32(params.reach);
    let w = 2u * params.reach + 1u;
    var row = s;
    var sx = 0;
    var xcell = 0;
    if (per.x) {
        row = s / w;
        let x = neighbour_cell(c.x, i32(s % w) - reach, n.x, true);
        sx = x.y;
        xcell = x.x;
    }
    let z = neighbour_cell(c.z, i32(row / w) - reach, n.z, per.z);
    let y = neighbour_cell(c.y, i32(row % w) - reach, n.y, per.y);
    if (z.y == 2 || y.y == 2) {
        return out;
    }
    let base = u32(n.x) * (u32(y.x) + u32(n.y) * u32(z.x));
    if (per.x) {
        out.a = cell_start[base + u32(xcell)];
        out.b = cell_start[base + u32(xcell) + 1u];
    } else {
        out.a = cell_start[base + u32(max(c.x - reach, 0))];
        out.b = cell_start[base + u32(min(c.x + reach, n.x - 1)) + 1u];
    }
    let shift = vec3<i32>(sx, y.y, z.y);
    out.offset = vec3<f32>(shift) * params.length.xyz;
    out.code = image_code(shift) << INDEX_BITS;
    return out;
}
