// One neighbour j of a particle at `pi` in a pair loop, seen through the periodic image that
// its cell or list entry names (`shift`): its pos (xyz, mass in w), r = pi - (x_j + shift) and
// |r|, and its info word. A removed particle is not `live`, and its position is not read
// (lavapipe is load-bound).
// The stage declares `pos` and `info`.
#import flags

struct Neighbour {
    j: u32,
    info: u32,
    live: bool,
    p: vec4<f32>,
    r: vec3<f32>,
    len: f32,
}

fn neighbour_image(j: u32, shift: vec3<f32>, pi: vec3<f32>) -> Neighbour {
    let inf = info[j];
    var n = Neighbour(j, inf, !has(inf, REMOVED), vec4<f32>(0.0), vec3<f32>(0.0), 0.0);
    if (n.live) {
        n.p = pos[j];
        n.r = pi - (n.p.xyz + shift);
        n.len = length(n.r);
    }
    return n;
}
